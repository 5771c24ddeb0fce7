"""The simulator carries out real plans on a small house (MuJoCo runs for real)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from sim_fixtures import plan_for, small_scene

from tidyscene.sim.execute import execute_plan

SUMMARY_KEYS = ["moves", "succeeded", "failed", "order", "travel_m", "baseline_travel_m",
                "sim_seconds", "wall_seconds", "video"]


@pytest.fixture(scope="module")
def two_moves():
    return execute_plan(plan_for([("cup", "table_b"), ("book", "counter")]))


def test_moves_are_done_and_verified(two_moves):
    r = two_moves
    s = r.summary()
    assert list(s)[:9] == SUMMARY_KEYS and list(s)[9:] == ["placed_on_alternative", "no_op"]
    assert s["moves"] == 2 and s["succeeded"] == 2, s["failed"]
    assert s["placed_on_alternative"] == []
    assert sorted(s["order"]) == ["book", "cup"]
    assert s["travel_m"] <= s["baseline_travel_m"] + 1e-9
    assert s["sim_seconds"] > 5  # it drove and manipulated, step by step
    cup = next(o for o in r.outcomes if o.object == "cup")
    assert cup.on == "table_b"
    # the cup stands on table_b's top (0.75 m) and inside its footprint
    x, y, z = cup.position
    assert abs(x - 4.0) < 0.5 and abs(y - 3.0) < 0.3 and abs(z - (0.75 + 0.05)) < 0.01


def test_tidied_scene_is_measured_with_relations_recomputed(two_moves):
    g = two_moves.scene
    on = {(r.source, r.target) for r in g.relations if r.kind == "on"}
    assert ("cup", "table_b") in on and ("book", "counter") in on
    assert ("cup", "table_a") not in on
    assert g.obj("cup").box.source.startswith("measured")
    # furniture did not move
    assert g.obj("table_a").box == small_scene().obj("table_a").box


def test_route_and_outcome_records_are_json(two_moves):
    d = two_moves.as_dict()
    json.dumps(d, allow_nan=False)
    kinds = [leg["kind"] for leg in d["routes"]]
    assert kinds == ["to_pick", "to_place", "to_pick", "to_place"]
    for leg in d["routes"]:
        pts = np.array(leg["points"])
        assert pts.shape[1] == 2 and len(pts) >= 1


def test_into_an_open_container_and_impossible_moves_are_reported():
    g = small_scene()
    # a shelf far above any reach, and a cabinet built as an open box
    g.objects.append(g.obj("table_b").model_copy(update={
        "id": "high_shelf", "box": g.obj("table_b").box.model_copy(
            update={"center": (2.5, 3.7, 2.6), "extent": (0.8, 0.3, 0.1)})}))
    r = execute_plan(plan_for([("cup", "wall_cabinet"), ("book", "high_shelf")], g))
    by = {o.object: o for o in r.outcomes}
    assert by["cup"].status == "done", by["cup"].reason
    assert by["cup"].on == "wall_cabinet"
    assert by["cup"].position[2] < 1.9  # inside, on its inner floor, not on its roof
    assert by["book"].status == "failed" and by["book"].reason.startswith("unreachable")
    assert r.summary()["failed"] == [{"object": "book", "reason": by["book"].reason}]


def test_report_shows_the_run(two_moves):
    from tidyscene.viz.report import render_report

    page = render_report(plan_for([("cup", "table_b"), ("book", "counter")]),
                         run=two_moves.as_dict(), video_href="run.mp4")
    assert 'id="run"' in page and 'src="run.mp4"' in page
    assert page.count('class="leg"') == 4  # two drives to a pick, two carrying
    assert "2 of 2 moves done in the simulator" in page


def test_a_full_target_sends_the_object_to_the_plans_next_choice_not_counted_as_success():
    from tidyscene.aeg.results import Move, Plan

    g = small_scene()
    # a post whose top is less than half as wide as the cup: no room on it, even sticking out
    g.objects.append(g.obj("table_b").model_copy(update={
        "id": "stool", "box": g.obj("table_b").box.model_copy(
            update={"center": (2.5, 3.3, 0.25), "extent": (0.04, 0.04, 0.5)})}))
    plan = Plan(aeg=g, judgements=[], moves=[Move(object="cup", to="stool",
                                                  ranking=["stool", "table_b"],
                                                  **{"from": "table_a"})])
    r = execute_plan(plan)
    cup = r.outcomes[0]
    assert cup.status == "alternative" and cup.placed_on == "table_b" and cup.on == "table_b"
    s = r.summary()
    assert s["succeeded"] == 0
    assert s["failed"][0]["reason"].startswith("placed on alternative: table_b")
    assert s["placed_on_alternative"] == [{"object": "cup", "on": "table_b",
                                           "reason": cup.fallback}]
    assert "no free space" in cup.fallback


def test_a_ball_goes_onto_the_top_of_a_tall_shallow_shelf_sticking_out_and_stays():
    from tidyscene.scene.model import Box, SceneObject

    g = small_scene()
    # 1.75 m tall, 16 cm deep: too shallow inside for a 20 cm ball; its top within reach
    g.objects.append(SceneObject(id="tall_shelf", category="shelf", room="kitchen_0",
                                 type="receptacle",
                                 box=Box(center=(2.5, 3.8, 0.875), extent=(0.8, 0.16, 1.75))))
    g.objects.append(SceneObject(id="ball", category="ball", room="kitchen_0", type="carriable",
                                 box=Box(center=(1.3, 0.9, 0.85), extent=(0.2, 0.2, 0.2))))
    r = execute_plan(plan_for([("ball", "tall_shelf")], g))
    ball = r.outcomes[0]
    assert ball.status == "done", ball.reason
    assert ball.on == "tall_shelf" and abs(ball.position[2] - (1.75 + 0.1)) < 0.01
