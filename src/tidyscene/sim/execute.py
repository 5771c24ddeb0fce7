"""Carry out a plan in the physics simulator and check what came of it.

``execute_plan`` runs the phases of a run, each a part of its own:

- build the world (:mod:`tidyscene.sim.world`) and let the house settle;
- plan the stops (:mod:`tidyscene.sim.stops`): for every move a base pose from which the arm
  reaches the object and a free spot on the target (free-space packing,
  :mod:`tidyscene.sim.packing`) with a pose that reaches it (:mod:`tidyscene.sim.planning`);
- order them to minimise driving (:mod:`tidyscene.sim.route`, against the plan's own order);
- carry them out (:mod:`tidyscene.sim.moves`) with position servos
  (:mod:`tidyscene.sim.control`), step by step in MuJoCo;
- measure where everything ended (:func:`measured_scene`).

One move goes:

1. drive the base along the shortest free path to the pick pose, turning to face the object;
2. raise the lift above the object, extend the arm, open the fingers, lower to the object;
3. when the grip site is within ``grasp_tol`` of the object's grasp point, close the fingers
   and switch on the weld that holds it (Habitat-style grasp); otherwise the move fails;
4. lift, retract, drive to the place pose carrying it, raise above the target's top, extend,
   lower to ``release_gap`` above the surface, open and release: it falls and settles;
5. verify after settling: touching the target's surface it was put on, centre inside the
   target's footprint, at rest. On the plan's next choice instead (the target had no room) it
   is an ``alternative``, not a success; anything else is a failure with its reason.

A move that cannot be done (nowhere to stand, no free space on the target, top out of the
lift's reach, grasp missed, fell off) is reported, never raised. Bad plans (unknown objects, a
target that is not a receptacle, missing boxes) raise :class:`~tidyscene.errors.InputError`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tidyscene.aeg.results import check_plan
from tidyscene.errors import InputError
from tidyscene.scene.model import Box, Relation, SceneGraph
from tidyscene.sim.checks import check_simulable
from tidyscene.sim.control import Controller
from tidyscene.sim.grid import polyline_length
from tidyscene.sim.moves import Session, Stop, do_move
from tidyscene.sim.params import PARAMS, SimParams
from tidyscene.sim.planning import Planner
from tidyscene.sim.results import MoveOutcome, RunResult, scene_digest
from tidyscene.sim.robot import envelope, use_egl
from tidyscene.sim.route import Legs
from tidyscene.sim.stops import StopPlanner
from tidyscene.sim.world import World, build_world


def execute_plan(
    plan: Any,
    *,
    video: str | Path | None = None,
    optimise: bool = True,
    fallback: bool = True,
    file: str | None = None,
    params: SimParams = PARAMS,
) -> RunResult:
    """Carry out ``plan`` (a :class:`tidyscene.aeg.results.Plan`) in MuJoCo and verify it.

    ``optimise``: order the moves to minimise driving (else the plan's order). ``fallback``:
    when the target has no reachable free space, use the plan's next choices from the move's
    ``ranking`` (at most ``params.fallback_choices``); the outcome says so in ``fallback``.
    """
    from tidyscene.errors import require

    require("sim", "the simulated robot")
    plan = check_plan(plan, file)
    check_simulable(plan, file)
    use_egl()
    t_wall = time.perf_counter()
    try:
        world = build_world(plan.aeg)
    except ValueError as e:
        raise InputError(str(e), file, "$.aeg") from e
    recorder = None
    if video is not None:
        from tidyscene.sim.video import Recorder

        recorder = Recorder(world, video, fps=params.fps)
    try:
        ctl = Controller(world, recorder, params)
        ctl.wait(0.6)  # the house settles before the robot moves
        run = Session(ctl, Planner(world, envelope(), params), world, params)
        outcomes = [MoveOutcome(mv.object, mv.to) for mv in plan.moves]
        no_ops = _no_ops(plan, outcomes)
        stops = StopPlanner(run, plan, fallback, no_ops).plan_all(outcomes)
        route = _order(run, stops, outcomes, optimise)
        _carry_out(run, plan, route, outcomes)
        scene = _measure(run, plan.aeg, outcomes)
        video_path = recorder.close() if recorder is not None else None
    except BaseException:
        if recorder is not None:  # no torn video: the partial file goes, an old one stays
            recorder.abort()
        raise
    return RunResult(
        outcomes=outcomes,
        order=[s.object for s in route.order],
        travel_m=route.travel_m,
        baseline_travel_m=route.baseline_m,
        driven_m=ctl.odometer,
        sim_seconds=ctl.time,
        wall_seconds=time.perf_counter() - t_wall,
        scene=scene,
        routes=run.routes,
        start=[float(x) for x in world.start_xy],
        video=video_path,
        world_xml=world.xml,
        house=scene_digest(plan.aeg),
    )


def _no_ops(plan: Any, outcomes: list[MoveOutcome]) -> frozenset[int]:
    """The moves whose object the plan's scene has on the target already: nothing to carry
    out, so neither done nor failed (``no-op``)."""
    skip = set()
    for k, mv in enumerate(plan.moves):
        if plan.aeg.support_of(mv.object) == mv.to:
            outcomes[k].status, outcomes[k].reason = "no-op", f"already on {mv.to}"
            outcomes[k].placed_on = mv.to
            skip.add(k)
    return frozenset(skip)


@dataclass
class _Route:
    """The stops in the order they are done, the legs between them, and the driving of that
    order and of the plan's own."""

    legs: Legs
    order: list[Stop]
    travel_m: float
    baseline_m: float


def _order(run: Session, stops: list[Stop], outcomes: list[MoveOutcome], optimise: bool
           ) -> _Route:
    """Distances between the stops over the grid; a stop the base cannot drive to fails; the
    rest in the order that minimises driving (``optimise``) or the plan's."""
    grid = run.world.grid
    legs = Legs(grid, grid.flat(grid.cell(run.world.start_xy)),
                [(s.pick.cell, s.place.cell) for s in stops])
    for i, s in enumerate(stops):
        s.leg = i
    ok = legs.reachable()
    for s in stops:
        if not ok[s.leg]:
            outcomes[s.index].status = "failed"
            outcomes[s.index].reason = "unreachable: no free path to it"
    rows, travel, baseline = legs.order([s.leg for s in stops if ok[s.leg]], optimise)
    return _Route(legs, [stops[i] for i in rows], travel, baseline)


def _carry_out(run: Session, plan: Any, route: _Route, outcomes: list[MoveOutcome]) -> None:
    """Drive and manipulate, stop by stop, filling each move's outcome. The video's captions
    count every planned move: the ones carried out in their order, each followed by its outcome
    on a still frame, then those that were not (failed before the robot set off, or no-ops),
    each shown with its reason."""
    ctl = run.ctl
    prev = None
    total = len(plan.moves)
    for j, stop in enumerate(route.order):
        mv, out = plan.moves[stop.index], outcomes[stop.index]
        t0 = ctl.time
        ctl.say(f"move {j + 1}/{total}: {mv.object} -> {mv.to}")
        path = route.legs.to_pick(prev, stop.leg)
        run.routes.append({"object": mv.object, "kind": "to_pick",
                           "points": np.round(path, 3).tolist()})
        out.path_m += polyline_length(path)
        do_move(run, stop, path, route.legs, out)
        prev = stop.leg
        out.sim_seconds = ctl.time - t0
        ctl.show(f"move {j + 1}/{total}: {mv.object} -> {mv.to}: {out.status}"
                 + (f" ({out.reason})" if out.reason else ""), 1.0)
    carried = {s.index for s in route.order}
    rest = [k for k in range(total) if k not in carried]
    for j, k in enumerate(rest, start=len(route.order) + 1):
        o = outcomes[k]
        ctl.show(f"move {j}/{total}: {o.object} -> {o.target}: {o.status} ({o.reason})", 1.0)
    done = sum(1 for o in outcomes if o.status == "done")
    alt = sum(1 for o in outcomes if o.status == "alternative")
    ctl.say(f"finished: {done}/{len(outcomes)} moves done"
            + (f", {alt} placed on an alternative" if alt else ""))
    ctl.wait(1.0)


def _measure(run: Session, g: SceneGraph, outcomes: list[MoveOutcome]) -> SceneGraph:
    """Where every moved object came to rest and on what, and the tidied scene as measured."""
    for out in outcomes:
        out.position = [float(x) for x in run.ctl.obj_pos(out.object)]
        out.on = run.ctl.resting_on(out.object)[0]
    return measured_scene(g, run.ctl, run.world, {o.object: o for o in outcomes})

def measured_scene(g: SceneGraph, ctl: Controller, world: World,
                   outcomes: dict[str, MoveOutcome]) -> SceneGraph:
    """The plan's scene with every carriable where the simulator left it.

    Boxes of carriables take the measured centre (raised by the contact's sink depth) and
    yaw; a moved object that was placed takes
    the target's room. Geometric relations touching a carriable are recomputed with
    :func:`tidyscene.scene.relations.infer_relations` (same near threshold as the source);
    relations among furniture, which did not move, and semantic edges are kept as they were.
    """
    from tidyscene.scene.relations import NEAR_DISTANCE, infer_relations

    out = g.model_copy(deep=True)
    index = out.index()
    carriable = set()
    for oid in world.carriables:
        o = index[oid]
        carriable.add(oid)
        p = ctl.obj_pos(oid)
        p[2] += ctl.sink(oid) + 1e-6
        o.box = Box(center=(float(p[0]), float(p[1]), float(p[2])), extent=o.box.extent,
                    yaw=ctl.obj_yaw(oid), source="measured: tidyscene execute (MuJoCo)")
        oc = outcomes.get(oid)
        if oc is not None and oc.status in ("done", "alternative"):
            o.room = index[oc.placed_on or oc.target].room
    near = (float(g.source.get("near_threshold", NEAR_DISTANCE)) if isinstance(g.source, dict)
            else NEAR_DISTANCE)
    fresh = [r for r in infer_relations(out.objects, near_threshold=near)
             if r.source in carriable or r.target in carriable]
    kept = [r for r in out.relations
            if r.kind == "semantic" or (r.source not in carriable and r.target not in carriable)]
    out.relations = kept + [Relation(kind=r.kind, source=r.source, target=r.target)
                            for r in fresh]
    out.meta = {**out.meta, "executed": {
        "moves": len(outcomes),
        "succeeded": sum(1 for o in outcomes.values() if o.status == "done"),
        "placed_on_alternative": sum(1 for o in outcomes.values() if o.status == "alternative"),
    }}
    return out
