"""Importers: every shared Housekeep episode file, TidyBot scenarios, ConceptGraphs JSON."""

import json
from pathlib import Path

import numpy as np
import pytest

from tidyscene.paths import HOUSEKEEP_DIR, TIDYBOT_SCENARIOS
from tidyscene.scene.hierarchy import build_areas
from tidyscene.scene.importers.conceptgraphs import import_file
from tidyscene.scene.importers.housekeep import (
    habitat_to_zup,
    import_episode,
    read_episodes,
    room_of_key,
)
from tidyscene.scene.importers.tidybot import import_scenario, load_scenarios
from tidyscene.scene.io import load_scene, save_scene, scene_from_data
from tidyscene.scene.truth import check_against, load_truth, save_truth

EPISODE_FILES = sorted((HOUSEKEEP_DIR / "episodes").glob("*.json.gz"))


def test_there_are_episode_files():
    assert len(EPISODE_FILES) >= 5


def test_room_of_key_and_axes():
    assert room_of_key("kitchen_0-counter_3.urdf") == ("kitchen_0", "counter_3")
    assert room_of_key("None-door_74_0.urdf") == (None, "door_74_0")
    assert habitat_to_zup([1.0, 2.0, 3.0]) == (1.0, -3.0, 2.0)


@pytest.mark.parametrize("path", EPISODE_FILES, ids=[p.name for p in EPISODE_FILES])
def test_housekeep_file_imports_and_validates(path, tmp_path):
    raw = read_episodes(path)["episodes"]
    for ep in (0, len(raw) // 2, len(raw) - 1):
        g, truth = import_episode(path, ep)
        e = raw[ep]
        # round trip through the file format and the validator
        out = tmp_path / f"{ep}.json"
        save_scene(g, out)
        g2 = load_scene(out)
        assert g2 == g
        check_against(truth, {o.id for o in g.objects})
        # every carriable on its start receptacle, start_matrix is receptacles x objects
        start = np.array(e["start_matrix"])
        assert start.shape == (len(e["recs_keys"]), len(e["objs_keys"]))
        assert len(g.carriables) == len(e["objs_keys"])
        assert len(g.objects) == len(e["objs_keys"]) + len(e["recs_keys"])
        for j, key in enumerate(e["objs_keys"]):
            rec = room_of_key(e["recs_keys"][int(np.argmax(start[:, j]))])[1]
            assert g.support_of(key) == rec
            assert key in g.targets(rec, "support")
        assert sum(t.misplaced for t in truth.items) == int(e["misplaced_count"])
        # Habitat y-up -> z-up: the height of a carriable is its Habitat y
        mine = g.obj(e["objs_keys"][0]).box.center
        assert mine[2] == pytest.approx(e["objs_pos"][0][1])
        assert mine[1] == pytest.approx(-e["objs_pos"][0][2])
        assert all(o.box.source.startswith("estimated:") for o in g.objects)
        kinds = {o.category: o.type for o in g.objects if o.type != "carriable"}
        for c in ("door", "window", "picture", "mirror"):
            if c in kinds:
                assert kinds[c] == "other"
        for c in ("table", "bed", "bottom_cabinet", "counter", "shelf"):
            if c in kinds:
                assert kinds[c] == "receptacle"
        near = {(r.source, r.target) for r in g.relations if r.kind == "near"}
        assert all((b, a) in near for a, b in near)


def test_housekeep_with_areas_validates():
    g, _ = import_episode(EPISODE_FILES[0], 0)
    g = build_areas(g)
    assert g.areas and scene_from_data(g.model_dump(mode="json")) == g
    members = [m for a in g.areas for m in a.members]
    assert len(members) == len(set(members))


def test_demo_scene_is_current(tmp_path):
    """examples/merom_1_ep0.json is what the importer makes today."""
    root = Path(__file__).resolve().parents[2]
    g, truth = import_episode(HOUSEKEEP_DIR / "episodes" / "val__Merom_1_int.json.gz", 0)
    g = build_areas(g)
    assert load_scene(root / "examples" / "merom_1_ep0.json") == g
    assert load_truth(root / "examples" / "merom_1_ep0.truth.json") == truth


def test_tidybot_every_scenario():
    scenarios = load_scenarios(TIDYBOT_SCENARIOS)
    for n, s in enumerate(scenarios):
        g, truth = import_scenario(TIDYBOT_SCENARIOS, n)
        scene_from_data(g.model_dump(mode="json"))
        check_against(truth, {o.id for o in g.objects})
        assert len(g.receptacles) == len(s["receptacles"])
        assert len(g.carriables) == len(s["seen_objects"]) + len(s["unseen_objects"])
        assert len(truth.items) == len(s["unseen_objects"])
        idx = g.index()
        for o, r in s["seen_placements"]:
            oid = next(x.id for x in g.carriables if x.attributes["name"] == o)
            assert idx[g.support_of(oid)].attributes["name"] == r
        by = truth.by_object()
        for o, r in s["unseen_placements"]:
            oid = next(x.id for x in g.carriables if x.attributes["name"] == o)
            assert g.support_of(oid) == "floor" and idx["floor"].type == "other"
            assert [idx[c].attributes["name"] for c in by[oid].correct] == [r]


def test_conceptgraphs(tmp_path):
    f = tmp_path / "cg.json"
    f.write_text(json.dumps({
        "objects": [
            {"id": 0, "object_tag": "table", "caption": "a wooden table",
             "bbox_center": [0, 0, 0.375], "bbox_extent": [1.2, 0.8, 0.75]},
            {"id": 1, "object_tag": "coffee mug", "caption": "a white mug",
             "bbox_center": [0.2, 0.1, 0.8], "bbox_extent": [0.1, 0.1, 0.1]},
            {"id": 2, "object_tag": "chair", "bbox_center": [0, 1.0, 0.45],
             "bbox_extent": [0.5, 0.5, 0.9]},
            {"id": 3, "object_tag": "book", "bbox_center": [9, 9, 0.1],
             "bbox_extent": [0.2, 0.3, 0.05]}],
        "edges": [
            {"object1": {"id": 3}, "object2": {"id": 0}, "object_relation": "a on b"},
            {"object1": {"id": 0}, "object2": {"id": 2}, "object_relation": "none of these"},
            {"source": 2, "target": 0, "relationship": "pushed under"}]}))
    g = import_file(f)
    rels = {(r.kind, r.source, r.target, r.text) for r in g.relations}
    assert ("on", "1", "0", None) in rels  # from the boxes
    assert ("on", "3", "0", None) in rels and ("support", "0", "3", None) in rels  # from edge
    assert ("semantic", "2", "0", "pushed under") in rels
    assert g.obj("1").category == "coffee_mug" and g.obj("1").type == "carriable"
    assert g.obj("0").type == "receptacle"
    assert g.obj("0").attributes["caption"] == "a wooden table"
    assert [r.id for r in g.rooms] == ["room_0"]


def test_truth_roundtrip(tmp_path):
    _, truth = import_episode(EPISODE_FILES[0], 1)
    save_truth(truth, tmp_path / "t.json")
    assert load_truth(tmp_path / "t.json") == truth
