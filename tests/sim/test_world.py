"""World building from estimated boxes (pure geometry, no stepping)."""

from __future__ import annotations

from sim_fixtures import small_scene

from tidyscene.scene.model import Box, Relation, SceneObject
from tidyscene.sim.world import build_world


def _with_covered_washer():
    g = small_scene()
    # a dishwasher-like box whose whole top lies under an estimated counter box: a thing on it
    # cannot start there anywhere (the counter's box fills the room above it)
    g.objects += [
        SceneObject(id="washer", category="dishwasher", room="kitchen_0", type="receptacle",
                    box=Box(center=(2.5, 2.0, 0.4), extent=(0.6, 0.6, 0.8))),
        SceneObject(id="worktop", category="counter", room="kitchen_0", type="receptacle",
                    box=Box(center=(2.5, 2.0, 0.95), extent=(1.0, 0.7, 0.3))),
        SceneObject(id="helmet", category="helmet", room="kitchen_0", type="carriable",
                    box=Box(center=(2.5, 2.0, 0.9), extent=(0.15, 0.15, 0.15))),
    ]
    g.relations += [Relation(kind="on", source="helmet", target="washer"),
                    Relation(kind="support", source="washer", target="helmet")]
    return g


def test_a_thing_that_would_start_inside_a_box_starts_on_that_boxs_top():
    w = build_world(_with_covered_washer())
    helmet = w.carriables["helmet"]
    # on the counter's top (1.10 m), not inside it to be thrown out by the physics
    assert abs(helmet.center[2] - helmet.half[2] - 1.10) < 0.005
    assert abs(helmet.center[0] - 2.5) < 1e-6 and abs(helmet.center[1] - 2.0) < 1e-6


def test_things_that_fit_beside_one_another_start_where_the_graph_has_them():
    w = build_world(small_scene())
    cup = w.carriables["cup"]
    assert abs(cup.center[0] - 0.9) < 1e-6 and abs(cup.center[2] - cup.half[2] - 0.75) < 0.005
