"""The servo controller on its own: joints, driving, the grasp weld, rest (MuJoCo steps)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from sim_fixtures import small_scene

from tidyscene.sim.control import Controller
from tidyscene.sim.params import PARAMS
from tidyscene.sim.world import build_world


@pytest.fixture(scope="module")
def world():
    return build_world(small_scene())


def test_servo_moves_a_joint_at_its_speed_limit_and_reports_arrival(world):
    ctl = Controller(world)
    lift0 = ctl.q("lift")
    t0 = ctl.time
    assert ctl.servo({"lift": lift0 + 0.5}, timeout=2.0)
    assert abs(ctl.q("lift") - (lift0 + 0.5)) < 0.01
    # 0.5 m at lift_speed takes at least 0.5 / 0.5 = 1 s of simulated time
    assert ctl.time - t0 >= 0.5 / PARAMS.lift_speed - PARAMS.control_dt
    # a target beyond the joint's range is never reached within the timeout
    assert not ctl.servo({"lift": 50.0}, timeout=0.2)


def test_drive_follows_the_path_and_a_slower_base_takes_longer(world):
    times = []
    for speed in (PARAMS.drive_speed, PARAMS.drive_speed / 2):
        ctl = Controller(world, params=replace(PARAMS, drive_speed=speed))
        start = ctl.base_xy()
        goal = start + np.array([0.0, 0.6])
        t0 = ctl.time
        assert ctl.drive(np.array([start, goal]), ctl.q("base_yaw"))
        assert np.linalg.norm(ctl.base_xy() - goal) < 0.02
        assert ctl.odometer == pytest.approx(0.6, abs=0.05)
        times.append(ctl.time - t0)
    assert times[1] > 1.6 * times[0]


def test_the_weld_holds_an_object_to_the_hand_until_released(world):
    ctl = Controller(world)
    ctl.settle(["cup"])
    assert ctl.resting_on("cup")[0] == "table_a"
    v, w = ctl.obj_speed("cup")
    assert v < PARAMS.rest_speed and w < PARAMS.rest_spin
    before = ctl.obj_pos("cup")
    ctl.grasp("cup")  # welded where it is now, wherever the hand is
    ctl.servo({"lift": ctl.q("lift") + 0.3}, timeout=1.0)
    held = ctl.obj_pos("cup")
    assert held[2] - before[2] > 0.25  # it went up with the hand
    ctl.release("cup")
    ctl.settle(["cup"])
    assert ctl.obj_pos("cup")[2] < held[2] - 0.2  # and fell once let go
