"""Planning the stops of a run: for every move a pick pose, a free spot on a target and the pose
that puts the object there, before the robot moves.

Spots are handed out biggest footprint first (the usual order for packing rectangles: small
things fit in the gaps big ones leave), and each spot is reserved as it is handed out, so two
moves never count on the same room. A move whose planned target has no reachable free space may
go to the plan's next choices (its ``ranking``); the outcome says why.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from tidyscene.sim.moves import Session, Stop
from tidyscene.sim.planning import Load, Reach, grip_offset
from tidyscene.sim.results import MoveOutcome
from tidyscene.sim.world import Placed

#: What stands on a level: (id, centre xy, half sizes xy, yaw) of each object there.
Occupants = list[tuple[str, np.ndarray, np.ndarray, float]]
#: A spot promised to a move: (centre (3,), half sizes (3,), yaw, object id).
Reserved = tuple[np.ndarray, np.ndarray, float, str]


@dataclass
class _Pickup:
    """An object where it stands when planning starts, and how it can be picked there."""

    run: Session
    oid: str
    pos: np.ndarray
    half: np.ndarray
    yaw: float
    below: Placed | None  # the furniture it stands on (an open container limits the approach)

    def graspable(self) -> tuple[float, ...]:
        """The hand's world yaws that close the fingers on a pair of opposite faces, the
        narrower pair first; empty when it is wider than the open fingers either way round."""
        env = self.run.planner.env
        return tuple(self.yaw + turn for turn, w in sorted(
            ((0.0, self.half[0]), (math.pi / 2, self.half[1])), key=lambda t: t[1])
            if 2 * w <= 2 * env.finger_open - 0.01)

    def reach(self, hands: tuple[float, ...], wrists: tuple[float, ...]) -> Reach | None:
        """A base pose that reaches the object with the hand at one of ``hands`` (world yaws)
        or ``wrists`` (angles to the arm), the object's own sweep clear of the house."""
        half, pos = self.half, self.pos
        gz = pos[2] - half[2] + grip_offset(half)
        load = Load((float(half[0]), float(half[1])), self.yaw, grip_offset(half), world=True,
                    descends=False, height=2 * float(half[2]), id=self.oid)
        below = self.below
        return self.run.planner.reach(
            pos[:2], gz, max(gz, pos[2] + half[2]) + self.run.params.approach, front=below,
            ceiling=below.ceiling - 0.01 if below else math.inf, hands=hands, wrists=wrists,
            grasp=(self.yaw, float(half[0]), float(half[1])), load=load)


class StopPlanner:
    """Plans the stops of ``plan``'s moves in one simulation, as the objects stand now; the
    moves in ``skip`` (no-ops: the object is on its target already) are left out."""

    def __init__(self, run: Session, plan: Any, fallback: bool, skip: frozenset[int] = frozenset()):
        self.run, self.plan, self.fallback, self.skip = run, plan, fallback, skip
        ctl, static = run.ctl, run.world.static
        targets = {mv.to for mv in plan.moves} | {r for mv in plan.moves for r in mv.ranking}
        #: what stands on each level of every receptacle a move may use: id -> level ->
        self.occupants: dict[str, dict[int, Occupants]] = {
            to: {lv.level: ctl.occupants(lv) for lv in static[to].surfaces()}
            for to in targets if to in static}
        self.leaving = {mv.object for k, mv in enumerate(plan.moves) if k not in skip}
        self.reserved: list[Reserved] = []
        self.index = plan.aeg.index()

    def plan_all(self, outcomes: list[MoveOutcome]) -> list[Stop]:
        """A stop for every move that can be planned, in the plan's order; the others' outcomes
        are failed with their reason."""
        halves = self.run.world.carriables
        moves = self.plan.moves
        by_size = sorted(range(len(moves)),
                         key=lambda k: -float(np.prod(halves[moves[k].object].half[:2])))
        stops = {}
        for k in by_size:
            if k in self.skip:
                continue
            stop = self.plan_one(k, outcomes[k])
            if stop is not None:
                stops[k] = stop
        return [stops[k] for k in sorted(stops)]

    def plan_one(self, k: int, out: MoveOutcome) -> Stop | None:
        """Plan move ``k``: the pick, then the planned target or (with fallback) the plan's
        next choices, best first. None (``out`` failed with the reason) when nothing works."""
        run, mv = self.run, self.plan.moves[k]
        ctl = run.ctl
        run.planner.see(ctl, self.reserved)
        below = run.world.static.get(ctl.resting_on(mv.object)[0] or "")
        obj = _Pickup(run, mv.object, ctl.obj_pos(mv.object), run.world.carriables[mv.object].half,
                      ctl.obj_yaw(mv.object), below)
        graspable = obj.graspable()
        if not graspable:
            out.status, out.reason = "failed", (
                "too wide to grasp: wider than the open fingers either way round")
            return None
        pick = obj.reach(graspable, (0.0, math.pi / 2))
        if pick is None:
            out.status, out.reason = "failed", (
                "unreachable: no free base pose from which the arm reaches the object")
            return None
        first_reason = None
        for to in self._choices(mv):
            found = self._place_on(to, to == mv.to, obj, pick)
            if isinstance(found, Stop):
                found.index = k
                self._reserve(found, out, first_reason)
                return found
            first_reason = first_reason or found
        out.status, out.reason = "failed", first_reason
        return None

    def _choices(self, mv: Any) -> list[str]:
        """The planned target, then (with fallback) the plan's own next choices."""
        choices = [mv.to]
        if self.fallback:
            choices += [r for r in mv.ranking if r != mv.to and r in self.run.world.static
                        and self.index[r].type == "receptacle"][:self.run.params.fallback_choices]
        return choices

    def _place_on(self, to: str, planned: bool, obj: _Pickup, pick: Reach) -> Stop | str:
        """A stop that puts ``obj`` on ``to``, or why there is none. On the ``planned`` target
        every other way of grasping it is tried before giving up on it (the grasp decides how
        the object can turn in the hand)."""
        run, half = self.run, obj.half
        env, static = run.planner.env, run.world.static
        off = grip_offset(half)
        levels = [lv for lv in static[to].surfaces()
                  if lv.put_z + run.params.release_gap + off + run.params.low_approach
                  <= env.grip_z_max]
        if not levels:
            return f"unreachable: the target's top ({static[to].put_z:.2f} m) is above the lift"
        grasps = [pick]
        if planned:
            grasps += [g for g in (obj.reach((h,), ()) for h in obj.graspable()) if g is not None]
            grasps += [g for g in (obj.reach((), (w,)) for w in (0.0, math.pi / 2))
                       if g is not None]
        # inside a container (every grasp) before its top, which is a last resort
        on_top = [lv.opening is None and static[to].opening is not None for lv in levels]
        inside = [lv for lv, t in zip(levels, on_top, strict=True) if not t]
        tops = [lv for lv, t in zip(levels, on_top, strict=True) if t]
        for grip, level in [(g, lv) for lvs in (inside, tops) for g in grasps for lv in lvs]:
            here = self.occupants.get(to, {}).get(level.level, [])
            occ_all = [(c, h, y) for _, c, h, y in here]
            occ_stay = [(c, h, y) for o, c, h, y in here if o not in self.leaving]
            # room beside what is there now, else once the objects leaving have gone
            found = (run.planner.spot(level, half[:2], occ_all, off, grip.load_yaw,
                                      2 * float(half[2]), obj.oid)
                     or (run.planner.spot(level, half[:2], occ_stay, off, grip.load_yaw,
                                          2 * float(half[2]), obj.oid)
                         if len(occ_stay) < len(occ_all) else None))
            if found is not None:
                return Stop(-1, obj.oid, grip, found[0], found[1], level)
        return "no free space on the target within the arm's reach"

    def _reserve(self, stop: Stop, out: MoveOutcome, first_reason: str | None) -> None:
        """Promise ``stop``'s spot to its object, and say in ``out`` where it goes and why."""
        mv, to = self.plan.moves[stop.index], stop.level.id
        half = self.run.world.carriables[stop.object].half
        out.placed_on = to
        if to != mv.to:
            rank = mv.ranking.index(to) + 1
            out.fallback = f"{to} (the plan's choice #{rank}); {mv.to}: {first_reason}"
        yaw_put = float(stop.place.hand_yaw or 0.0) + stop.pick.load_yaw
        self.occupants.setdefault(to, {}).setdefault(stop.level.level, []).append(
            (f"reserved:{stop.index}", stop.spot, half[:2], yaw_put))
        centre = np.array([stop.spot[0], stop.spot[1], stop.level.put_z + half[2]])
        self.reserved.append((centre, half, yaw_put, stop.object))
