"""One move on its own: planned by the stop planner, carried out by ``do_move`` (MuJoCo)."""

from __future__ import annotations

import numpy as np
from sim_fixtures import plan_for

from tidyscene.sim.control import Controller
from tidyscene.sim.moves import Session, do_move
from tidyscene.sim.params import PARAMS
from tidyscene.sim.planning import Planner
from tidyscene.sim.results import MoveOutcome
from tidyscene.sim.robot import envelope
from tidyscene.sim.route import Legs
from tidyscene.sim.stops import StopPlanner
from tidyscene.sim.world import build_world


def _one_move(obj: str, to: str):
    plan = plan_for([(obj, to)])
    world = build_world(plan.aeg)
    ctl = Controller(world)
    ctl.wait(0.6)
    run = Session(ctl, Planner(world, envelope()), world, PARAMS)
    out = MoveOutcome(obj, to)
    (stop,) = StopPlanner(run, plan, fallback=False).plan_all([out])
    grid = world.grid
    legs = Legs(grid, grid.flat(grid.cell(world.start_xy)), [(stop.pick.cell, stop.place.cell)])
    stop.leg = 0
    return run, stop, legs, out


def test_one_move_picks_carries_puts_down_and_verifies():
    run, stop, legs, out = _one_move("cup", "table_b")
    assert stop.level.id == "table_b" and stop.level.inside(stop.spot)
    do_move(run, stop, legs.to_pick(None, 0), legs, out)
    assert out.status == "done", out.reason
    assert run.ctl.resting_on("cup")[0] == "table_b"
    pos = run.ctl.obj_pos("cup")
    assert np.linalg.norm(pos[:2] - stop.spot) < 0.05  # where the plan put it
    assert [r["kind"] for r in run.routes] == ["to_place"]
    assert out.path_m > 0


def test_an_object_moved_out_of_reach_after_planning_is_a_missed_grasp():
    run, stop, legs, out = _one_move("cup", "table_b")
    ctl = run.ctl
    # knock the cup 2 m away (onto the floor) once the move is planned
    adr = ctl.m.jnt_qposadr[ctl.m.body_jntadr[ctl.body["cup"]]]
    ctl.d.qpos[adr:adr + 3] = [0.9, 3.0, 0.05]
    ctl.mj.mj_forward(ctl.m, ctl.d)
    do_move(run, stop, legs.to_pick(None, 0), legs, out)
    assert out.status == "failed"
    assert out.reason.startswith("grasp failed: the gripper stopped")
    assert not ctl.d.eq_active[ctl.weld["cup"]]  # nothing was welded to the hand
