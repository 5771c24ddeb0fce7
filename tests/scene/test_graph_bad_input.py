"""Every malformed input: exit 2, one stderr line naming file, JSON path and problem."""

import gzip
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tidyscene.paths import HOUSEKEEP_DIR

EXE = Path(sys.executable).parent / "tidyscene"
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"
EPISODES = HOUSEKEEP_DIR / "episodes" / "val__Merom_1_int.json.gz"


def run_process(*args):
    """The installed console script, as a user runs it."""
    env = {**os.environ, "HF_HUB_OFFLINE": "1"}
    return subprocess.run([str(EXE), *map(str, args)], capture_output=True, text=True, env=env,
                          timeout=120)


def run(*args):
    """The same entry point in-process (``tidyscene.cli.main``), to keep the suite fast."""
    from tidyscene.cli import run_captured

    return run_captured(list(args))


def good():
    return json.loads(EXAMPLE.read_text())


def write(tmp_path, name, data):
    p = tmp_path / name
    if isinstance(data, bytes):
        p.write_bytes(data)
    elif isinstance(data, str):
        p.write_text(data)
    else:
        p.write_text(json.dumps(data))
    return p


def mutate(fn):
    d = good()
    fn(d)
    return d


def _set(path, value):
    def f(d):
        cur = d
        for k in path[:-1]:
            cur = cur[k]
        cur[path[-1]] = value
    return f


def _del(path):
    def f(d):
        cur = d
        for k in path[:-1]:
            cur = cur[k]
        del cur[path[-1]]
    return f


def _dup_object(d):
    d["objects"][1]["id"] = d["objects"][0]["id"]


def _dup_room(d):
    d["rooms"][1]["id"] = d["rooms"][0]["id"]


EX_TEXT = EXAMPLE.read_text()

SCENE_CASES = [
    # (name, file content, JSON path expected in the message or None, words in the problem)
    ("truncated", EX_TEXT[: len(EX_TEXT) // 2], None, "truncated JSON"),
    ("invalid_json", '{"format": "tidyscene.scene", version: 1}', None, "invalid JSON"),
    ("gz_garbage", b"\x1f\x8b\x08\x00garbage-not-gzip", None, "gzip"),
    ("empty", "", None, "empty file"),
    ("not_object", "[1, 2, 3]", "$", "expected a JSON object"),
    ("wrong_format", mutate(_set(["format"], "other.scene")), "$.format", "'format' must be"),
    ("wrong_version", mutate(_set(["version"], 99)), "$.version", "unsupported schema version"),
    ("missing_field", mutate(_del(["objects", 3, "category"])), "$.objects[3].category",
     "required field is missing"),
    ("mistyped_field", mutate(_set(["objects", 2, "box", "center"], "here")),
     "$.objects[2].box.center", "tuple"),
    ("duplicate_object", mutate(_dup_object), "$.objects[1].id", "duplicate object id"),
    ("duplicate_room", mutate(_dup_room), "$.rooms[1].id", "duplicate room id"),
    ("unknown_relation_end", mutate(_set(["relations", 0, "target"], "ghost_9")),
     "$.relations[0].target", "unknown object id"),
    ("nan", EX_TEXT.replace('"extent": [\n     0.38', '"extent": [\n     NaN', 1), None, "NaN"),
    ("negative_extent", mutate(_set(["objects", 0, "box", "extent"], [1.0, -0.5, 1.0])),
     "$.objects[0].box.extent", ">= 0"),
    ("unknown_type", mutate(_set(["objects", 0, "type"], "furniture")), "$.objects[0].type",
     "furniture"),
    ("unknown_room", mutate(_set(["objects", 0, "room"], "attic_9")), "$.objects[0].room",
     "unknown room"),
    ("unknown_relation_kind", mutate(_set(["relations", 0, "kind"], "under")),
     "$.relations[0].kind", "under"),
    ("unknown_area_member", mutate(_set(["areas", 0, "members", 0], "ghost_1")),
     "$.areas[0].members[0]", "area member"),
    ("unknown_field", mutate(_set(["objects", 0, "colour"], "red")), "$.objects[0].colour",
     "unknown field"),
    ("self_relation",
     mutate(lambda d: d["relations"][0].update(target=d["relations"][0]["source"])),
     "$.relations[0]", "itself"),
]


def assert_one_line_error(res, file, path, words, *, only=True):
    """The problem is the first error line; ``only``: and the only one. Every line is one whole
    error naming the file (a file with several problems lists each on its own line)."""
    assert res.returncode == 2, (res.returncode, res.stdout, res.stderr)
    lines = res.stderr.strip().splitlines()
    if only:
        assert len(lines) == 1, res.stderr
    assert all(ln.startswith(f"tidyscene: error: {file}") for ln in lines), res.stderr
    line = lines[0]
    assert "Traceback" not in res.stderr
    assert str(file) in line
    if path is not None:
        assert f": {path}: " in line, line
    assert words.lower() in line.lower(), line
    assert res.stdout == ""


def test_nan_case_really_has_nan():
    assert "NaN" in dict((c[0], c[1]) for c in SCENE_CASES)["nan"]


@pytest.mark.parametrize("name,content,path,words", SCENE_CASES, ids=[c[0] for c in SCENE_CASES])
def test_graph_check_rejects(tmp_path, name, content, path, words):
    suffix = ".json.gz" if name == "gz_garbage" else ".json"
    f = write(tmp_path, name + suffix, content)
    # a duplicated id also leaves the references to the renamed one dangling: said too
    only = not name.startswith("duplicate_")
    assert_one_line_error(run("graph", "check", f, "--json"), f, path, words, only=only)


def test_every_schema_error_of_a_file_at_once(tmp_path):
    def three(d):
        del d["objects"][3]["category"]
        d["objects"][5]["type"] = "furniture"
        d["objects"][7]["box"]["extent"] = [1.0, -0.5, 1.0]

    f = write(tmp_path, "three.json", mutate(three))
    res = run("graph", "check", f)
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert [ln.split(": ")[3] for ln in lines] == [
        "$.objects[3].category", "$.objects[5].type", "$.objects[7].box.extent"], res.stderr
    assert all(ln.startswith(f"tidyscene: error: {f}: ") for ln in lines)


def test_every_broken_reference_at_once(tmp_path):
    def two(d):
        d["relations"][0]["target"] = "ghost_1"
        d["objects"][4]["room"] = "attic_9"

    f = write(tmp_path, "refs.json", mutate(two))
    lines = run("graph", "check", f).stderr.strip().splitlines()
    assert len(lines) == 2, lines
    assert "$.objects[4].room: unknown room" in lines[0]
    assert "$.relations[0].target: relation to unknown object id 'ghost_1'" in lines[1]


def test_missing_file(tmp_path):
    f = tmp_path / "nope.json"
    assert_one_line_error(run_process("graph", "check", f), f, None, "no such file")


def test_real_process_truncated(tmp_path):
    f = write(tmp_path, "t.json", EX_TEXT[:500])
    assert_one_line_error(run_process("graph", "check", f, "--json"), f, None, "truncated JSON")


def _episodes_with(tmp_path, fn):
    data = json.loads(gzip.decompress(EPISODES.read_bytes()))
    data["episodes"] = data["episodes"][:2]
    fn(data)
    p = tmp_path / "eps.json.gz"
    p.write_bytes(gzip.compress(json.dumps(data).encode()))
    return p


HOUSEKEEP_CASES = [
    ("missing_key", lambda d: d["episodes"][1].pop("start_matrix"), 1,
     "$.episodes[1].start_matrix", "required field is missing"),
    ("no_episodes", lambda d: d.pop("episodes"), 0, "$.episodes", "episodes"),
    ("bad_matrix_shape", lambda d: d["episodes"][0].update(
        start_matrix=[row[:-1] for row in d["episodes"][0]["start_matrix"]]), 0,
     "$.episodes[0].start_matrix", "shape"),
    ("length_mismatch", lambda d: d["episodes"][0]["objs_cats"].pop(), 0,
     "$.episodes[0].objs_cats", "entries"),
    ("bad_position", lambda d: d["episodes"][0]["recs_pos"].__setitem__(2, [1, 2]), 0,
     "$.episodes[0].recs_pos[2]", "3 finite numbers"),
]


@pytest.mark.parametrize("name,fn,episode,path,words", HOUSEKEEP_CASES,
                         ids=[c[0] for c in HOUSEKEEP_CASES])
def test_housekeep_import_rejects(tmp_path, name, fn, episode, path, words):
    src = _episodes_with(tmp_path, fn)
    res = run("graph", "import", "housekeep", src, "--episode", episode, "-o", tmp_path / "o.json")
    assert_one_line_error(res, src, path, words)
    assert not (tmp_path / "o.json").exists()


def test_housekeep_bad_episode_index(tmp_path):
    res = run("graph", "import", "housekeep", EPISODES, "--episode", 5000,
              "-o", tmp_path / "o.json")
    assert_one_line_error(res, EPISODES, "$.episodes", "out of range")


def test_tidybot_bad_scenario(tmp_path):
    from tidyscene.paths import TIDYBOT_SCENARIOS

    res = run("graph", "import", "tidybot", TIDYBOT_SCENARIOS, "--scenario", 96,
              "-o", tmp_path / "o.json")
    assert_one_line_error(res, TIDYBOT_SCENARIOS, "$", "out of range")


def test_tidybot_unknown_receptacle(tmp_path):
    f = write(tmp_path, "s.yml", "- room: kitchen\n  receptacles: [shelf]\n  seen_objects: [cup]\n"
              "  seen_placements: [[cup, sink]]\n  unseen_objects: []\n  unseen_placements: []\n")
    res = run("graph", "import", "tidybot", f, "--scenario", 0, "-o", tmp_path / "o.json")
    assert_one_line_error(res, f, "$[0].seen_placements[0][1]", "not listed")


def test_conceptgraphs_bad_extent(tmp_path):
    f = write(tmp_path, "cg.json", {"objects": [
        {"id": 0, "object_tag": "mug", "bbox_center": [0, 0, 0], "bbox_extent": [0.1, -1, 0.1]}]})
    res = run("graph", "import", "conceptgraphs", f, "-o", tmp_path / "o.json")
    assert_one_line_error(res, f, "$.objects[0].bbox_extent", ">= 0")


def test_conceptgraphs_edge_to_unknown(tmp_path):
    f = write(tmp_path, "cg.json", {"objects": [
        {"id": 0, "object_tag": "mug", "bbox_center": [0, 0, 0], "bbox_extent": [0.1, 0.1, 0.1]}],
        "edges": [{"object1": {"id": 0}, "object2": {"id": 7}, "object_relation": "a on b"}]})
    res = run("graph", "import", "conceptgraphs", f, "-o", tmp_path / "o.json")
    assert_one_line_error(res, f, "$.edges[0].object2", "unknown object id")
