import gzip
import json

import pytest

from tidyscene.bench.annotations import load_annotations
from tidyscene.bench.episodes import (
    bundled_episode_files,
    load_truths,
    relevance,
    room_of_key,
    scene_name,
)
from tidyscene.bench.scenarios import CRITERIA, load_scenarios
from tidyscene.errors import InputError


def test_tidybot_scenarios_load():
    s = load_scenarios()
    assert len(s) == 96
    assert sum(len(x.unseen) for x in s) == 672
    assert {t for x in s for t in x.tags} == set(CRITERIA)
    assert s[0].unseen[0] == ("orange", "coffee table")


def test_tidybot_bad_file_names_path(tmp_path):
    f = tmp_path / "s.yml"
    f.write_text("- receptacles: [a]\n  seen_placements: [[x, b]]\n  unseen_placements: []\n")
    with pytest.raises(InputError) as e:
        load_scenarios(f)
    assert "$[0].seen_placements[0][1]" in str(e.value)


def test_room_of_key():
    assert room_of_key("bedroom_1-chair_18_0.urdf") == ("bedroom_1", "bedroom")
    assert room_of_key("None-window_88_0.urdf") == (None, None)
    assert scene_name("x/val__Ihlen_1_int.json.gz") == "Ihlen_1_int"


def test_episode_truth_matches_misplaced_count():
    f = [p for p in bundled_episode_files() if "Ihlen" in p.name][0]
    with gzip.open(f) as fh:
        eps = json.load(fh)["episodes"]
    for t in load_truths(f, [0, 1, 2]):
        assert len(t.misplaced_objects) == int(eps[t.episode]["misplaced_count"])


def test_relevance_from_votes():
    ann = load_annotations()
    f = bundled_episode_files(("val",))[0]
    t = load_truths(f, [0])[0]
    o = t.misplaced_objects[0]
    rel = relevance(ann, t.category(o), t.receptacles)
    assert set(rel) == {r.key for r in t.receptacles}
    # the episode's correct receptacles are the ones with >= 6 votes (up to annotation quirks)
    binary = relevance(ann, t.category(o), t.receptacles, gain="binary")
    assert {k for k, v in binary.items() if v} == set(t.correct[o])
    assert all(0 <= v <= 10 for v in rel.values())


def test_bad_episode_file(tmp_path):
    f = tmp_path / "val__X.json.gz"
    with gzip.open(f, "wt") as fh:
        json.dump(
            {
                "episodes": [
                    {
                        "objs_keys": ["a"],
                        "objs_cats": ["apple"],
                        "recs_keys": ["r"],
                        "recs_cats": ["table"],
                        "start_matrix": [[0, 1]],
                        "end_matrix": [[1]],
                    }
                ]
            },
            fh,
        )
    with pytest.raises(InputError) as e:
        load_truths(f)
    assert "$.episodes[0].start_matrix" in str(e.value)


def _episodes_text(tmp_path, text: str, name: str = "val__E.json.gz"):
    f = tmp_path / name
    with gzip.open(f, "wt", encoding="utf-8") as fh:
        fh.write(text)
    return f


def test_episode_file_parses_only_what_is_asked_and_equals_the_whole_parse(tmp_path):
    from tidyscene.bench.episodes import EpisodeFile, read_episode_file

    f = bundled_episode_files(("val",))[0]
    eps, whole = EpisodeFile(f), read_episode_file(f)
    assert eps._spans is not None  # the scan, not the fallback
    assert len(eps) == len(whole) and [eps[i] for i in (0, 7, len(whole) - 1)] == [
        whole[0], whole[7], whole[-1]]
    # brackets and quotes inside strings, other top-level keys, whitespace between episodes
    text = ('{"meta": {"x": [1, "]"]}, "episodes" : [ {"a": "{[", "b": [[1], {}]} ,\n'
            '{"a": "x}"} ], "after": []}\n')
    got = EpisodeFile(_episodes_text(tmp_path, text))
    assert got._spans is not None and len(got) == 2
    assert got[0] == {"a": "{[", "b": [[1], {}]} and got[1] == {"a": "x}"}


@pytest.mark.parametrize("text", [
    '{"episodes": [{"a": 1}, {"a": NaN}]}',           # the episode asked for is broken
    '{"episodes": [{"a": 1}, {"a": 1, "a": 2}]}',     # a key twice
    '{"episodes": [{"a": 1}, {"a": 1}',               # truncated
    '{"episodes": [{"a": 1}, {"a": 1}], "episodes": []}',
    '{"episodes": []}',
])
def test_episode_file_errors_are_the_whole_parses(tmp_path, text):
    from tidyscene.bench.episodes import EpisodeFile, read_episode_file

    f = _episodes_text(tmp_path, text)
    with pytest.raises(InputError) as whole:
        read_episode_file(f)[1]
    with pytest.raises(InputError) as scan:
        EpisodeFile(f)[1]
    assert str(scan.value) == str(whole.value) and str(f) in str(scan.value)


def test_episode_file_not_laid_out_as_expected_is_parsed_whole(tmp_path):
    from tidyscene.bench.episodes import EpisodeFile

    for text in ('{"episodes": [{"a": 1}, 3]}', '{"episodes": [{"a": "\\"\\u005d"}]}'):
        e = EpisodeFile(_episodes_text(tmp_path, text))
        assert e._spans is None and e[len(e) - 1] == json.loads(text)["episodes"][-1]
