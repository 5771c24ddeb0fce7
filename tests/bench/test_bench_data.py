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
