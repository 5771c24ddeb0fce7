"""The planner on its own: base poses that reach a point, spots on a target (no stepping)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from sim_fixtures import small_scene

from tidyscene.sim.params import PARAMS
from tidyscene.sim.planning import Planner, grip_offset
from tidyscene.sim.robot import envelope
from tidyscene.sim.world import build_world


@pytest.fixture(scope="module")
def world():
    return build_world(small_scene())


def test_a_reachable_point_gets_a_free_base_pose_within_the_arms_reach(world):
    env = envelope()
    planner = Planner(world, env)
    cup = world.carriables["cup"]
    gz = cup.center[2] - cup.half[2] + grip_offset(cup.half)
    r = planner.reach(cup.center[:2], gz, gz + PARAMS.approach)
    assert r is not None
    d = float(np.linalg.norm(r.xy - cup.center[:2]))
    assert max(env.reach_min, env.footprint_radius) <= d <= env.reach_max
    assert world.grid.is_free(r.xy[None])[0]  # it stands on a free cell
    # it faces the point
    assert abs(r.yaw - math.atan2(*(cup.center[:2] - r.xy)[::-1])) < 1e-9
    # and the arm's sweep from there is clear of the house
    assert planner.arm_clear(r.xy[None], cup.center[:2], gz, r.clear_z, r.wrist)[0]


def test_a_point_above_the_lift_or_inside_furniture_gets_no_pose(world):
    env = envelope()
    planner = Planner(world, env)
    assert planner.reach(np.array([1.0, 1.0]), env.grip_z_max + 0.1,
                         env.grip_z_max + 0.2) is None
    # under table_a's top (grip at 0.4 m, the table reaches 0.75 m): the hand would go through it
    assert planner.reach(np.array([1.0, 1.0]), 0.4, 0.5) is None


def test_a_spot_on_an_empty_table_is_on_its_top_and_reachable(world):
    env = envelope()
    planner = Planner(world, env)
    table = world.static["table_b"]
    half = world.carriables["cup"].half
    found = planner.spot(table, half[:2], [], grip_offset(half), 0.0, 2 * float(half[2]), "cup")
    assert found is not None
    spot, reach = found
    assert table.inside(spot)
    assert np.linalg.norm(reach.xy - spot) <= env.reach_max
    # a top covered edge to edge by something else has no room
    full = [(table.center[:2], table.half[:2], table.yaw)]
    assert planner.spot(table, half[:2], full, grip_offset(half), 0.0, 0.1, "cup") is None


def test_the_planner_reads_its_margins_from_the_params_it_was_given(world):
    env = envelope()
    cup = world.carriables["cup"]
    gz = cup.center[2] - cup.half[2] + grip_offset(cup.half)
    # a hand margin wider than the room anywhere: no sweep is clear
    wide = Planner(world, env, replace(PARAMS, hand_margin=5.0))
    assert wide.reach(cup.center[:2], gz, gz + PARAMS.approach) is None
