"""graph check warnings, graph relate and the published categories."""

import json
from pathlib import Path

from tidyscene.scene.io import load_scene
from tidyscene.scene.lint import scene_warnings
from tidyscene.scene.model import Room, SceneObject
from tidyscene.scene.relations import relate
from tidyscene.scene.taxonomy import known_categories, nearest_known

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "two_rooms.json"


def run(*args):
    from tidyscene.cli import run_captured

    res = run_captured(list(args))
    return res.returncode, res.stdout, res.stderr


def test_boxes_without_relations_warn_then_relate_fixes():
    g = load_scene(EXAMPLE)
    codes = [(w.code, w.path) for w in scene_warnings(g)]
    assert codes == [("no-support", "$.objects[5]"), ("no-support", "$.objects[6]"),
                     ("no-support", "$.objects[7]"), ("no-relations", "$.relations")]
    r = relate(g)
    assert scene_warnings(r) == []
    assert r.support_of("plate_0") == "sofa_0"
    assert r.support_of("remote_control_0") == "counter_0"
    assert r.support_of("book_0") == "coffee_table_0"


def test_relate_keeps_semantic_and_boxless_edges():
    g = load_scene(EXAMPLE)
    extra = SceneObject(id="vase_9", category="vase", room="kitchen_0", type="carriable")
    g = g.model_copy(update={"objects": [*g.objects, extra]})
    from tidyscene.scene.model import Relation

    g.relations = [Relation(kind="on", source="vase_9", target="counter_0"),
                   Relation(kind="semantic", source="sofa_0", target="coffee_table_0",
                            text="used together"),
                   Relation(kind="on", source="book_0", target="sofa_0")]  # wrong by the boxes
    r = relate(g)
    assert r.support_of("vase_9") == "counter_0"
    assert r.support_of("book_0") == "coffee_table_0"
    assert any(x.kind == "semantic" for x in r.relations)


def test_unknown_category_names_nearest_known_and_empty_room():
    g = relate(load_scene(EXAMPLE))
    objs = [o.model_copy(update={"category": "shelfx"}) if o.id == "sofa_0" else o
            for o in g.objects]
    g = g.model_copy(update={"objects": objs,
                             "rooms": [*g.rooms, Room(id="attic_0", category="attic")]})
    ws = {w.code: w for w in scene_warnings(g)}
    assert "nearest known: shelf" in ws["unknown-category"].problem
    assert ws["unknown-category"].path == "$.objects[2].category"
    assert ws["empty-room"].path == "$.rooms[2]"
    assert "'attic'" in ws["unknown-room-category"].problem


def test_names_the_knowledge_table_knows_are_not_unknown():
    """Importer and simulator spellings the judge's table reads (``shower``,
    ``bottom_cabinet_no_top``, CamelCase ``SideTable``) draw no unknown-category warning."""
    g = relate(load_scene(EXAMPLE))
    for cat in ("shower", "bottom_cabinet_no_top", "SideTable", "GarbageCan", "bookshelf"):
        objs = [o.model_copy(update={"category": cat}) if o.id == "sofa_0" else o
                for o in g.objects]
        ws = scene_warnings(g.model_copy(update={"objects": objs}))
        assert not [w for w in ws if w.code == "unknown-category"], cat


def test_known_categories_published():
    k = known_categories()
    assert set(k) == {"carriable", "receptacle", "other", "room"}
    assert "plate" in k["carriable"] and "bottom_cabinet" in k["receptacle"]
    assert "door" in k["other"] and "kitchen" in k["room"]
    assert not set(k["carriable"]) & set(k["receptacle"])
    assert nearest_known("Kitchen Shelf", "receptacle")[0] == "shelf"


def test_cli_check_relate_categories(tmp_path):
    code, out, err = run("graph", "check", EXAMPLE, "--json")
    assert code == 0 and len(json.loads(out)["warnings"]) == 4
    assert err == ""
    code, out, err = run("graph", "check", EXAMPLE)
    assert code == 0 and err.count("warning:") == 4 and "graph relate" in err
    dst = tmp_path / "s.json"
    code, out, _ = run("graph", "relate", EXAMPLE, "-o", dst, "--json")
    assert code == 0 and json.loads(out)["warnings"] == []
    assert load_scene(dst).support_of("plate_0") == "sofa_0"
    code, out, _ = run("graph", "categories", "--type", "room", "--json")
    assert code == 0 and "living_room" in json.loads(out)["room"]
    code, _, err = run("graph", "categories", "--type", "furniture")
    assert code == 2 and "choose one of" in err
