"""The robot's size and reach, read off its MJCF, and what a small base buys (real MuJoCo)."""

from __future__ import annotations

import numpy as np
from sim_fixtures import plan_for, small_scene

from tidyscene.scene.model import Box, SceneObject
from tidyscene.sim.execute import execute_plan
from tidyscene.sim.robot import envelope


def test_a_stretch_sized_base_with_the_stowed_hand_inside_it():
    env = envelope()
    # 0.36 m across (Hello Robot Stretch: 0.34 x 0.33 m); the retracted hand hangs over the
    # base, so the base alone sets how much floor the robot needs
    assert 2 * env.base_radius <= 0.36 + 1e-9
    assert env.footprint_radius == env.base_radius
    assert env.reach_min < env.base_radius < env.reach_max
    assert env.reach_max >= 1.0 and env.grip_z_max >= 1.9 and env.grip_z_min <= 0.0


def test_the_robot_drives_through_a_passage_narrower_than_half_a_metre_plus_clearance():
    g = small_scene()
    # a partition at x = 2.0 with a 0.5 m gap (y 1.75-2.25): table_a's side is reachable only
    # through it; a 0.5 m base plus clearance could not pass
    for k, (y, h) in enumerate(((0.85, 1.7), (3.15, 1.7))):
        g.objects.append(SceneObject(id=f"partition_{k}", category="partition",
                                     room="kitchen_0", type="other",
                                     box=Box(center=(2.0, y, 0.5), extent=(0.1, h, 1.0))))
    # the start is on the bigger side: widen the house to the right
    g.objects.append(SceneObject(id="cupboard", category="cupboard", room="kitchen_0",
                                 type="other", box=Box(center=(6.8, 2.0, 0.4),
                                                       extent=(0.4, 0.4, 0.8))))
    r = execute_plan(plan_for([("cup", "table_b")], g))
    cup = r.outcomes[0]
    assert cup.status == "done", cup.reason
    assert r.start[0] > 2.0
    to_pick = np.array(r.routes[0]["points"])
    assert (to_pick[:, 0] < 2.0).any()  # it drove through the gap to table_a
    assert (np.abs(to_pick[:, 1] - 2.0) < 0.3).any()


def test_the_hand_is_only_as_long_as_its_fingers_are_open():
    from tidyscene.sim.params import PARAMS
    from tidyscene.sim.planning import hand_half

    env = envelope()
    small, wide = hand_half(env, (0.04, 0.03)), hand_half(env, None)
    assert small == 0.04 + PARAMS.open_margin + 2 * env.finger_pad
    assert wide == env.finger_open + 2 * env.finger_pad and small < wide / 2


def test_a_cup_in_a_wall_cabinets_corner_comes_out():
    from tidyscene.scene.model import Relation

    g = small_scene()
    # a wall cabinet 0.8 m wide, too low inside for a shelf board; the cup stands in its back
    # corner, 7 cm from a side panel and 6 cm from the back: fingers wide open (0.34 m) would
    # strike a panel whichever way they close
    g.objects.append(SceneObject(id="cabinet2", category="top_cabinet", room="kitchen_0",
                                 type="receptacle",
                                 box=Box(center=(2.5, 3.75, 1.85), extent=(0.8, 0.4, 0.5))))
    cup = g.obj("cup")
    cup.box = cup.box.model_copy(update={"center": (2.23, 3.82, 1.67)})
    g.relations = [r for r in g.relations if "cup" not in (r.source, r.target)]
    g.relations += [Relation(kind="on", source="cup", target="cabinet2"),
                    Relation(kind="support", source="cabinet2", target="cup")]
    r = execute_plan(plan_for([("cup", "table_b")], g))
    assert r.outcomes[0].status == "done", r.outcomes[0].reason
