"""Free-space packing on a target's surface (pure geometry, no simulation)."""

from __future__ import annotations

import math

import numpy as np

from tidyscene.sim.packing import free_spots
from tidyscene.sim.params import PARAMS
from tidyscene.sim.world import Placed, rects_overlap

EDGE_GAP, PACK_GAP, OVERHANG = PARAMS.edge_gap, PARAMS.pack_gap, PARAMS.overhang


def _table(yaw: float = 0.0) -> Placed:
    return Placed("t", "static:t", np.array([1.0, 2.0, 0.375]), np.array([0.5, 0.3, 0.375]), yaw)


def _inside(t: Placed, xy: np.ndarray, half: np.ndarray, turn: float) -> bool:
    c, s = math.cos(t.yaw), math.sin(t.yaw)
    d = xy - t.center[:2]
    u, v = c * d[0] + s * d[1], -s * d[0] + c * d[1]
    hu, hv = (half[0], half[1]) if turn == 0 else (half[1], half[0])
    return (abs(u) + hu <= t.half[0] - EDGE_GAP + 1e-9
            and abs(v) + hv <= t.half[1] - EDGE_GAP + 1e-9)


def test_spots_are_on_the_top_clear_of_what_is_there_and_snug():
    t = _table(yaw=0.4)
    half = np.array([0.12, 0.05])
    there = [(t.center[:2] + np.array([0.05, -0.02]), np.array([0.2, 0.1]), 1.0)]
    spots = free_spots(t, half, there)
    assert len(spots) >= 10
    for xy, turn in spots:
        assert turn in (0.0, math.pi / 2)
        assert _inside(t, xy, half, turn)
        hit = rects_overlap(xy[None], half[None] + PACK_GAP / 2, np.array([t.yaw + turn]),
                            there[0][0][None], there[0][1][None], np.array([there[0][2]]))
        assert not hit.any()
    # the best spot touches something: an edge of the top (corners first) or the neighbour
    xy, turn = spots[0]
    c, s = math.cos(t.yaw), math.sin(t.yaw)
    d = xy - t.center[:2]
    u, v = c * d[0] + s * d[1], -s * d[0] + c * d[1]
    hu, hv = (half[0], half[1]) if turn == 0 else (half[1], half[0])
    assert (abs(abs(u) + hu - (t.half[0] - EDGE_GAP)) < 0.011
            or abs(abs(v) + hv - (t.half[1] - EDGE_GAP)) < 0.011)


def test_an_object_that_fits_only_turned_is_offered_turned_and_a_full_top_offers_nothing():
    t = Placed("s", "static:s", np.zeros(3), np.array([0.25, 0.08, 0.4]), 0.0)
    half = np.array([0.06, 0.2])  # 0.4 long in y: fits the 0.5 x 0.16 top only along x
    spots = free_spots(t, half, [])
    assert spots and all(turn == math.pi / 2 for _, turn in spots)
    assert free_spots(t, half, [(np.zeros(2), np.array([0.25, 0.08]), 0.0)]) == []


def test_a_tall_container_gets_a_half_width_shelf_the_robot_can_reach():
    from sim_fixtures import small_scene

    from tidyscene.sim.robot import envelope
    from tidyscene.sim.world import build_world

    w = build_world(small_scene())
    cab = w.static["wall_cabinet"]
    floor, board = cab.surfaces()
    assert floor.put_z < board.put_z < envelope().grip_z_max
    assert board.put_z - floor.put_z >= 0.25 and cab.ceiling - board.put_z >= 0.25
    u0, u1, v0, v1 = board.inner  # half the floor's width, the whole depth
    f0, f1, g0, g1 = floor.inner
    du, dv = (u1 - u0) / (f1 - f0), (v1 - v0) / (g1 - g0)
    assert sorted([round(du, 6), round(dv, 6)]) == [0.5, 1.0]
    assert len(cab.panels) == 6  # floor, roof, back, two sides and the board
    # under the board only what is low enough to fit below it
    small = np.array([0.05, 0.05])
    tall = free_spots(floor, small, [], headroom=board.put_z - floor.put_z)
    short = free_spots(floor, small, [], headroom=0.05)
    c, s = math.cos(cab.yaw), math.sin(cab.yaw)

    def under(xy):
        d = xy - cab.center[:2]
        u, v = c * d[0] + s * d[1], -s * d[0] + c * d[1]
        return u0 <= u <= u1 and v0 <= v <= v1

    assert tall and not any(under(xy) for xy, _ in tall)
    assert any(under(xy) for xy, _ in short)


def test_on_a_top_too_shallow_the_object_may_stick_out_by_a_quarter_each_side():

    shelf = Placed("s", "static:s", np.zeros(3), np.array([0.4, 0.08, 0.4]), 0.0)  # 16 cm deep
    ball = np.array([0.1, 0.1])  # 20 cm across
    assert free_spots(shelf, ball, []) == []
    spots = free_spots(shelf, ball, [], overhang=True)
    assert spots
    for xy, _ in spots:
        # at least half of it stands on the top along each axis; its centre is well inside
        assert abs(xy[1]) + ball[1] - shelf.half[1] <= OVERHANG * 2 * ball[1] + 1e-9
        assert abs(xy[0]) + ball[0] - shelf.half[0] <= OVERHANG * 2 * ball[0] + 1e-9
    # a post less than half as wide as the object takes nothing
    post = Placed("p", "static:p", np.zeros(3), np.array([0.04, 0.04, 0.4]), 0.0)
    assert free_spots(post, ball, [], overhang=True) == []
    # a container's floor never lets things stick out (it has panels)
    box = Placed("c", "static:c", np.zeros(3), np.array([0.4, 0.08, 0.4]), 0.0,
                 surface=-0.38, opening=np.array([0.0, 1.0]))
    assert free_spots(box, ball, [], overhang=True) == []


def test_a_container_whose_top_is_within_reach_takes_things_on_its_top_too():
    from sim_fixtures import small_scene

    from tidyscene.scene.model import Box, SceneObject
    from tidyscene.sim.world import build_world

    g = small_scene()
    g.objects.append(SceneObject(id="tall_shelf", category="shelf", room="kitchen_0",
                                 type="receptacle",
                                 box=Box(center=(2.5, 3.8, 0.875), extent=(0.8, 0.16, 1.75))))
    w = build_world(g)
    shelf = w.static["tall_shelf"]
    assert shelf.opening is not None  # a 1.75 m shelf is built open-fronted
    levels = shelf.surfaces()
    top = levels[-1]
    assert top.put_z == shelf.top and top.opening is None and top.level == len(levels) - 1
    assert top.ceiling == math.inf and top.inner == (-0.4, 0.4, -0.08, 0.08)
    # the wall cabinet's top (2.25 m) is out of reach: no top level
    assert all(lv.put_z < 2.0 for lv in w.static["wall_cabinet"].surfaces())
