from pathlib import Path

import networkx as nx
import pytest

from tidyscene.scene.io import load_scene
from tidyscene.scene.model import Box, Relation, Room, SceneGraph, SceneObject
from tidyscene.scene.nx import from_networkx, to_networkx
from tidyscene.scene.text import node_sentence, to_xml


def scene():
    objs = [
        SceneObject(id="table_1", category="dining_table", room="kitchen_0", type="receptacle",
                    box=Box(center=(0, 0, 0.4), extent=(1, 1, 0.8))),
        SceneObject(id="mug_1", category="mug", room="kitchen_0", type="carriable"),
        SceneObject(id="chair_1", category="chair", room="kitchen_0", type="receptacle"),
        SceneObject(id="chair_2", category="chair", room="kitchen_0", type="receptacle"),
        SceneObject(id="door_1", category="door", type="other"),
    ]
    rels = [Relation(kind="on", source="mug_1", target="table_1"),
            Relation(kind="support", source="table_1", target="mug_1"),
            Relation(kind="near", source="table_1", target="chair_1"),
            Relation(kind="near", source="chair_1", target="table_1"),
            Relation(kind="near", source="table_1", target="chair_2"),
            Relation(kind="near", source="chair_2", target="table_1"),
            Relation(kind="semantic", source="chair_1", target="table_1", text="seat at")]
    return SceneGraph(name="t", rooms=[Room(id="kitchen_0", category="kitchen")],
                      objects=objs, relations=rels)


def test_sentences_leave_out_missing_parts():
    g = scene()
    s = node_sentence(g, "table_1")
    # names in words; an id only beside a name two nodes share (the two chairs)
    assert s == ("The dining table is a receptacle in the kitchen. It is near the "
                 "chair (chair_1) and the chair (chair_2). It supports the mug.")
    assert node_sentence(g, "mug_1") == ("The mug is a carriable in the kitchen. "
                                         "It is supported by the dining table.")
    assert node_sentence(g, "door_1") == ("The door is neither a carriable nor a "
                                          "receptacle, not assigned to a room.")
    assert node_sentence(g, "chair_1").startswith("The chair (chair_1) is a receptacle")
    assert "1 more" in node_sentence(g, "table_1", max_items=1)


def test_sentences_name_every_convention_in_words():
    """What a language model reads of a node, and the default's affordance shown by ``graph
    show`` and the report: ``SideTable`` in ``LivingRoom`` is the side table in the living
    room; two rooms of one category keep their ids."""
    objs = [SceneObject(id="r_3", category="SideTable", room="lr", type="receptacle"),
            SceneObject(id="m_1", category="AlarmClock", room="lr", type="carriable"),
            SceneObject(id="c_1", category="childs_toy_01", room="kid", type="carriable")]
    rels = [Relation(kind="on", source="m_1", target="r_3"),
            Relation(kind="support", source="r_3", target="m_1")]
    rooms = [Room(id="lr", category="LivingRoom"), Room(id="kid", category="childs_room"),
             Room(id="kid2", category="childs_room")]
    g = SceneGraph(name="t", rooms=rooms, objects=objs, relations=rels)
    assert node_sentence(g, "r_3") == ("The side table is a receptacle in the living room. "
                                       "It supports the alarm clock.")
    assert node_sentence(g, "c_1") == "The childs toy is a carriable in the child's room (kid)."


def test_xml_subgraph():
    g = scene()
    x = to_xml(g, ["table_1", "mug_1"])
    assert '<object id="table_1" category="dining_table" type="receptacle">' in x
    assert '<supports id="mug_1" />' in x and '<on id="table_1" />' in x
    assert "chair" not in x  # edges leaving the subgraph are dropped
    full = to_xml(g)
    assert "<unassigned>" in full and '<related id="table_1">seat at</related>' in full


def test_networkx_roundtrip():
    g = scene()
    G = to_networkx(g)
    assert isinstance(G, nx.MultiDiGraph) and G.number_of_edges() == len(g.relations)
    assert from_networkx(G) == g
    demo = load_scene(Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json")
    assert from_networkx(to_networkx(demo)) == demo


@pytest.mark.parametrize("name,words", [
    ("SideTable", "side table"), ("TVStand", "TV stand"), ("CD", "CD"),
    ("chestOfDrawers_01", "chest of drawers"), ("kitchenCupboard_01", "kitchen cupboard"),
    ("002_master_chef_can", "master chef can"), ("Wallet/Purse", "wallet/purse"),
    ("mouse (computer equipment)", "mouse (computer equipment)"), ("iPhone", "iPhone"),
    ("Cutting/chopping Board", "cutting/chopping board"),
    # Housekeep's lower-case snake_case reads as it always did
    ("bottom_cabinet_no_top", "bottom cabinet no top"), ("set-top_box", "set-top box"),
])
def test_names_of_every_convention_read_as_words(name, words):
    from tidyscene.scene.text import in_words

    assert in_words(name) == words


def test_room_words_read_camelcase_rooms_too():
    from tidyscene.scene.text import room_words

    assert room_words("LivingRoom") == "living room"
    assert room_words("childs_room") == "child's room" and room_words("kids_room") == "kids' room"
