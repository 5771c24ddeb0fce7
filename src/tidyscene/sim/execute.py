"""Carry out a plan in the physics simulator and check what came of it.

``execute_plan`` builds the world (:mod:`tidyscene.sim.world`), works out for every move a base
pose from which the arm reaches the object and a free spot on the target's top (free-space
packing: :func:`free_spots`) with a pose that reaches it, orders the moves to minimise
driving (:mod:`tidyscene.sim.route`, against the plan's own order), then drives and
manipulates with position servos, step by step in MuJoCo:

1. drive the base along the shortest free path to the pick pose, turning to face the object;
2. raise the lift above the object, extend the arm, open the fingers, lower to the object;
3. when the grip site is within ``GRASP_TOL`` of the object's grasp point, close the fingers
   and switch on the weld that holds it (Habitat-style grasp); otherwise the move fails;
4. lift, retract, drive to the place pose carrying it, raise above the target's top, extend,
   lower to ``RELEASE_GAP`` above the surface, open and release: it falls and settles;
5. verify after settling: touching the target's surface it was put on, centre inside the
   target's footprint, at rest. On the plan's next choice instead (the target had no room) it
   is an ``alternative``, not a success; anything else is a failure with its reason.

A move that cannot be done (nowhere to stand, no free space on the target, top out of the
lift's reach, grasp missed, fell off) is reported, never raised. Bad plans (unknown objects, a
target that is not a receptacle, missing boxes) raise :class:`~tidyscene.errors.InputError`.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tidyscene.errors import InputError
from tidyscene.scene.model import Box, Relation, SceneGraph
from tidyscene.sim.grid import Grid, polyline_length
from tidyscene.sim.robot import Envelope, envelope, use_egl
from tidyscene.sim.route import solve_order
from tidyscene.sim.world import Placed, World, build_world, rects_overlap

#: Grip site must be this close (m) to the object's grasp point for the weld to switch on.
GRASP_TOL = 0.03
#: Height (m) above the target's top at which the object's bottom is released.
RELEASE_GAP = 0.02
#: Height (m) above the grasp or release height at which the hand travels out and back, and
#: the lowest it may skim when something hangs above (a wall cabinet over a counter).
APPROACH, LOW_APPROACH = 0.12, 0.04
#: How much lower (m) than planned a carried object may hang (lift servo tolerance, the grasp
#: offset within GRASP_TOL): the swept volumes keep this much more room below it.
CARRY_SAG = 0.02
#: How much wider (m, each side) than the object the fingers open to take it and let it go.
OPEN_MARGIN = 0.025
#: Room (m) planning keeps around the hand's footprint and above the arm for the servos'
#: errors: the base's yaw settles within 0.01 rad, a centimetre at the arm's full reach.
HAND_MARGIN = 0.01
#: At rest: linear (m/s) and angular (rad/s) speed limits of a settled object.
REST_SPEED, REST_SPIN = 0.02, 0.3
#: Servo speed limits: base (m/s), yaw (rad/s), lift and arm (m/s), fingers (m/s).
DRIVE_SPEED, TURN_SPEED, LIFT_SPEED, ARM_SPEED, FINGER_SPEED = 0.8, 1.5, 0.5, 0.5, 0.25
#: How many of the plan's next-ranked receptacles a move may fall back to.
FALLBACK_CHOICES = 2
#: Control period (s): servo targets are updated this often.
CONTROL_DT = 0.02
#: Video: one frame per this much simulated time, played at FPS (so 3x real time).
FRAME_DT, FPS = 0.2, 15


@dataclass
class MoveOutcome:
    """What happened to one planned move."""

    object: str
    target: str
    status: str = "pending"  # done (on the planned target) | alternative | failed
    reason: str | None = None
    path_m: float = 0.0  # driving for this move: to the pick pose, then to the place pose
    sim_seconds: float = 0.0
    position: list[float] | None = None  # where the object ended (x, y, z)
    on: str | None = None  # what it rests on at the end, by contact
    placed_on: str | None = None  # the receptacle it was put on (the target, or a fallback)
    fallback: str | None = None  # why it went to the plan's next choice instead of the target

    def as_dict(self) -> dict[str, Any]:
        return {
            "object": self.object, "target": self.target, "status": self.status,
            "reason": self.reason, "path_m": round(self.path_m, 3),
            "sim_seconds": round(self.sim_seconds, 2),
            "position": [round(x, 4) for x in self.position] if self.position else None,
            "on": self.on, "placed_on": self.placed_on, "fallback": self.fallback,
        }


@dataclass
class RunResult:
    """The outcome of a run; ``summary()`` is the ``execute --json`` result."""

    outcomes: list[MoveOutcome]
    order: list[str]
    travel_m: float
    baseline_travel_m: float
    driven_m: float
    sim_seconds: float
    wall_seconds: float
    scene: SceneGraph
    routes: list[dict[str, Any]] = field(default_factory=list)  # per leg: object, kind, points
    start: list[float] = field(default_factory=list)
    video: str | None = None
    world_xml: str = ""

    @property
    def succeeded(self) -> int:
        """Moves verified on the plan's own target (an alternative does not count)."""
        return sum(1 for o in self.outcomes if o.status == "done")

    def summary(self) -> dict[str, Any]:
        """The ``execute --json`` result: the issue's keys in their order, then
        ``placed_on_alternative`` (moves verified on the plan's next choice instead, which
        are listed in ``failed`` too, since they did not reach the planned target)."""
        return {
            "moves": len(self.outcomes),
            "succeeded": self.succeeded,
            "failed": [{"object": o.object, "reason": o.reason}
                       for o in self.outcomes if o.status != "done"],
            "order": self.order,
            "travel_m": round(self.travel_m, 3),
            "baseline_travel_m": round(self.baseline_travel_m, 3),
            "sim_seconds": round(self.sim_seconds, 2),
            "wall_seconds": round(self.wall_seconds, 2),
            "video": self.video,
            "placed_on_alternative": [
                {"object": o.object, "on": o.placed_on, "reason": o.fallback}
                for o in self.outcomes if o.status == "alternative"],
        }

    def as_dict(self) -> dict[str, Any]:
        """``result.json``: the summary, every move's outcome and the driven route."""
        return {
            "format": "tidyscene.run", "version": 1, **self.summary(),
            "driven_m": round(self.driven_m, 3),
            "outcomes": [o.as_dict() for o in self.outcomes],
            "start": [round(x, 3) for x in self.start],
            "routes": self.routes,
        }


# ---- validation --------------------------------------------------------------------------------


def check_plan(plan: Any, file: str | None = None) -> None:
    """Raise InputError (one line, exit 2) for a plan the simulator cannot carry out at all."""
    g: SceneGraph = plan.aeg
    index = g.index()
    seen: set[str] = set()
    for i, mv in enumerate(plan.moves):
        where = f"$.moves[{i}]"
        o = index.get(mv.object)
        if o is None:
            raise InputError(f"object {mv.object!r} is not in the plan's scene", file,
                             f"{where}.object")
        if o.type != "carriable":
            raise InputError(f"object {mv.object!r} is a {o.type}, not a carriable", file,
                             f"{where}.object")
        if mv.object in seen:
            raise InputError(f"object {mv.object!r} is moved twice", file, f"{where}.object")
        seen.add(mv.object)
        t = index.get(mv.to)
        if t is None:
            raise InputError(f"target {mv.to!r} is not in the plan's scene", file, f"{where}.to")
        if t.type != "receptacle":
            raise InputError(f"target {mv.to!r} is a {t.type}, not a receptacle", file,
                             f"{where}.to")
        for what, x in (("object", o), ("target", t)):
            if x.box is None:
                raise InputError(f"{what} {x.id!r} has no box; the simulator needs its geometry",
                                 file, f"{where}.{'object' if what == 'object' else 'to'}")


# ---- where to stand and where to put things ---------------------------------------------------


@dataclass
class Reach:
    """A base pose (grid cell, position, yaw facing the point) that reaches ``point``."""

    cell: int
    xy: np.ndarray
    yaw: float
    point: np.ndarray  # the gripper's target (x, y)
    clear_z: float  # the grip site's height while the arm travels out and back
    wrist: float  # wrist angle (0: fingers close along the arm)
    load_yaw: float = 0.0  # the object's yaw relative to the hand (fixed once grasped)
    hand_yaw: float | None = None  # the hand's world yaw asked for (mod pi); None: ``wrist``
    # relative to the arm, as the base finds itself (the hand along or across the arm)


def wrap_half_turn(a: np.ndarray | float) -> np.ndarray | float:
    """An angle taken modulo pi into [-pi/2, pi/2): a box's footprint and the two-finger hand
    look the same turned by half a turn, and the wrist reaches this whole range."""
    return (np.asarray(a) + math.pi / 2) % math.pi - math.pi / 2


@dataclass(frozen=True)
class Load:
    """The object in the hand, for the arm's swept volumes.

    ``half``: half sizes of its footprint; ``yaw``: its world yaw (``world``: at a pick, where
    the arm's line depends on the base pose) or its yaw relative to the hand (once held: the
    wrist turns it with the hand);
    ``depth``: how far its bottom hangs below the grip site; ``descends``: it is lowered with
    the hand (a place) rather than waiting below it (a pick); ``height``: its height; ``id``:
    which carriable it is (it is no obstacle to itself).
    """

    half: tuple[float, float]
    yaw: float
    depth: float
    world: bool
    descends: bool
    height: float = 0.0
    id: str = ""


class Planner:
    """Base poses and spots on the occupancy grid, checked against the reach envelope."""

    def __init__(self, world: World, env: Envelope):
        self.w, self.env = world, env
        g = world.grid
        idx, xy = g.free_xy()
        start = g.flat(g.cell(world.start_xy))
        keep = g.component[idx] == g.component[start]
        self.cells, self.cell_xy = idx[keep], xy[keep]
        # every solid the arm can hit, as (centre, half, yaw); a container's panels one by one
        solids = []
        for p in world.static.values():
            for c, h in (p.panels or [(p.center, p.half)]):
                solids.append((np.asarray(c, float), np.asarray(h, float), p.yaw, p.id))
        self.solids = solids
        #: other carriables (centre, half, yaw, id): obstacles for the object in the hand
        self.others: list[tuple[np.ndarray, np.ndarray, float, str]] = []

    def see(self, ctl: Controller,
            reserved: list[tuple[np.ndarray, np.ndarray, float, str]] = ()) -> None:
        """Take the carriables where the simulation has them now (plus ``reserved`` boxes:
        (centre (3,), half (3,), yaw, id) of spots promised to objects not yet there)."""
        self.others = [(ctl.obj_pos(o), p.half, ctl.obj_yaw(o), o)
                       for o, p in self.w.carriables.items()]
        self.others += [(c, h, y, oid) for c, h, y, oid in reserved]

    def _clear(self, rects: tuple[np.ndarray, np.ndarray, np.ndarray], z_lo: float,
               z_hi: float, solids: list | None = None) -> np.ndarray:
        """For rectangles (centres (k, 2), half sizes (k, 2), yaws (k,)): does none overlap
        the footprint of a solid that reaches into [z_lo, z_hi]? (Separating-axis test.)
        ``solids`` default to the house's."""
        centre, half, yaw = rects
        k = len(centre)
        ok = np.ones(k, bool)
        if k == 0:
            return ok
        reach = float(np.hypot(half[:, 0], half[:, 1]).max())
        lo, hi = centre.min(axis=0) - reach, centre.max(axis=0) + reach
        keep = []
        for c0, h, y, *_ in self.solids if solids is None else solids:
            if c0[2] + h[2] < z_lo or c0[2] - h[2] > z_hi:
                continue
            r = float(np.hypot(h[0], h[1]))
            if (c0[:2] + r < lo).any() or (c0[:2] - r > hi).any():
                continue
            keep.append((c0[0], c0[1], h[0], h[1], y))
        if not keep:
            return ok
        other = np.array(keep)
        return ~rects_overlap(centre, half, yaw, other[:, :2], other[:, 2:4], other[:, 4]).any(1)

    def arm_clear(self, base: np.ndarray, point: np.ndarray, grip_z: float,
                  clear_z: float, wrist: float | np.ndarray, load: Load | None = None
                  ) -> np.ndarray:
        """For bases (k, 2): can the arm reach over ``point`` at ``clear_z`` and lower the grip
        site to ``grip_z`` without touching the house, the hand turned by ``wrist`` (one angle,
        or one per base)?

        Two swept volumes are tested against every solid: the hand's travel (a rectangle from
        the retracted arm to ``point``, as long and wide as the hand turned by the wrist) from
        the fingertips to the top of the arm, and the hand's descent at ``point`` from
        ``clear_z`` down to ``grip_z``. ``load``: the object in the hand, which travels the
        same way (back from a pick, out to a place) and at a place descends too.
        """
        env = self.env
        along = point[None, :] - base
        dist = np.maximum(np.linalg.norm(along, axis=1), 1e-9)
        u = along / dist[:, None]
        yaw = np.arctan2(u[:, 1], u[:, 0])
        wrist = np.broadcast_to(np.asarray(wrist, float), (len(base),))
        c, s = np.abs(np.cos(wrist)), np.abs(np.sin(wrist))
        # the fingers open OPEN_MARGIN wider than the object: the hand is that long
        span = hand_half(env, None if load is None else load.half)
        hand_along = c * span + s * env.palm_half_across + HAND_MARGIN
        hand_across = s * span + c * env.palm_half_across + HAND_MARGIN
        fingers = env.finger_below_grip
        start = base + env.reach_min * u
        mid, length = (start + point[None, :]) / 2, (dist - env.reach_min) / 2
        at = np.repeat(point[None, :], len(base), 0)
        top = clear_z + env.arm_above_grip + HAND_MARGIN
        # the hand passes through objects (the robot does not touch them), not the house
        ok = self._clear((mid, np.stack([length + hand_along, hand_across], -1), yaw),
                         clear_z - fingers, top)
        ok &= self._clear((at, np.stack([hand_along, hand_across], -1), yaw),
                          grip_z - fingers, top)
        if load is not None:  # the object in the hand touches the house and other objects
            rel = (load.yaw - yaw) if load.world else load.yaw + wrist
            hx, hy = load.half
            if not load.descends:  # lifted straight up along a face it touches: 5 mm slack
                hx, hy = max(hx - 0.005, 0.0), max(hy - 0.005, 0.0)
            l_along = np.abs(np.cos(rel)) * hx + np.abs(np.sin(rel)) * hy
            l_across = np.abs(np.sin(rel)) * hx + np.abs(np.cos(rel)) * hy
            solids = self.solids + [o for o in self.others if o[3] != load.id]
            bottom = clear_z - load.depth - CARRY_SAG
            # carried between the retracted arm and the point: the box along the arm's line
            # from behind the retracted hand to the point itself (past the point it is the
            # object's own footprint, tested exactly below)
            tail = start - l_along[:, None] * u
            ok &= self._clear(((tail + point[None, :]) / 2,
                               np.stack([(dist - env.reach_min + l_along) / 2, l_across], -1),
                               yaw), bottom, bottom + load.height, solids)
            # at the point, its own footprint (square to its yaw), from 1 cm above the surface
            # it stands on (a pick) or is put on (a place) up to where it is carried
            ok &= self._clear((at, np.repeat([[hx, hy]], len(base), 0), yaw + rel),
                              grip_z - load.depth + 0.01, bottom + load.height, solids)
        return ok

    def reach(self, point: np.ndarray, grip_z: float, clear_z: float,
              front: Placed | None = None, ceiling: float = math.inf,
              hands: tuple[float, ...] = (0.0, math.pi / 2), load: Load | None = None,
              wrists: tuple[float, ...] = (), grasp: tuple[float, float, float] | None = None
              ) -> Reach | None:
        """The free pose nearest ``point`` from which the arm reaches it with nothing in the way.

        ``grip_z`` must be within the lift's range; the gripper travels at ``clear_z`` or, if
        something is in the way there, just above ``grip_z`` (``LOW_APPROACH``) or up to 0.4 m
        higher (the arm below ``ceiling``). With
        ``front`` (an open container) the base must stand before its opening. ``hands``: the
        world yaws (mod pi) the hand may have over the point, in order of preference -- at a
        pick the fingers close on a pair of the object's faces, at a place the object comes
        down square to the target -- the wrist turns to it from wherever the base stands;
        ``load`` as for :meth:`arm_clear`. ``wrists``: wrist angles (relative to the arm: the
        hand along or across it, which slips between furniture better) tried after ``hands``;
        at a pick ``grasp`` (the object's yaw and half sizes) keeps the bases from which the
        fingers, closing along the hand, span the object.
        """
        env = self.env
        if not (env.grip_z_min <= grip_z <= env.grip_z_max):
            return None
        dist = np.linalg.norm(self.cell_xy - point, axis=1)
        lo = max(env.reach_min, env.footprint_radius)
        ok = (dist >= lo) & (dist <= env.reach_max - 0.02)
        if front is not None and front.opening is not None:
            n = front.opening
            c, s = math.cos(front.yaw), math.sin(front.yaw)
            half_n = abs(n @ np.array([c, s])) * front.half[0] + abs(n @ np.array([-s, c])) \
                * front.half[1]
            ok &= (self.cell_xy - front.center[:2]) @ n > half_n
        cand = np.flatnonzero(ok)
        if len(cand) == 0:
            return None
        cand = cand[np.argsort(dist[cand], kind="stable")]
        # the 60 nearest cells, then every other cell each way (10 cm), at most 250 in all
        rows, cols = np.divmod(self.cells[cand], self.w.grid.shape[1])
        coarse = (rows % 2 == 0) & (cols % 2 == 0)
        coarse[:60] = True
        cand = cand[coarse][:250]
        arm_yaw = np.arctan2(point[1] - self.cell_xy[cand, 1], point[0] - self.cell_xy[cand, 0])
        # the usual approach, then skimming low (under wall cabinets), then higher and higher
        low = grip_z + LOW_APPROACH
        for cz in (clear_z, low, *(clear_z + x for x in (0.1, 0.2, 0.3, 0.4))):
            if cz < low - 1e-9 or cz > env.grip_z_max or cz + env.arm_above_grip > ceiling:
                continue
            for kind, a in [("hand", h) for h in hands] + [("wrist", w) for w in wrists]:
                wrist = wrap_half_turn(a - arm_yaw) if kind == "hand" else np.full(len(cand), a)
                ok = np.ones(len(cand), bool)
                if kind == "wrist" and grasp is not None:
                    r = grasp[0] - arm_yaw - wrist
                    width = np.abs(np.cos(r)) * grasp[1] + np.abs(np.sin(r)) * grasp[2]
                    ok &= width <= env.finger_open - 0.005
                hand = a if kind == "hand" else None
                if not ok.any():
                    continue
                ok[ok] = self.arm_clear(self.cell_xy[cand[ok]], point, grip_z, cz, wrist[ok],
                                        load)
                if ok.any():
                    i = int(np.flatnonzero(ok)[0])
                    k = cand[i]
                    xy = self.cell_xy[k]
                    yaw, w = float(arm_yaw[i]), float(wrist[i])
                    rel = 0.0
                    if load is not None:
                        rel = float(load.yaw - yaw - w) if load.world else load.yaw
                    return Reach(int(self.cells[k]), xy.copy(), yaw,
                                 np.asarray(point, float).copy(), float(cz), w, rel, hand)
        return None

    def spot(self, target: Placed, half: np.ndarray,
             occupied: list[tuple[np.ndarray, np.ndarray, float]], grip_offset: float,
             held_yaw: float, height: float = 0.0, oid: str = ""
             ) -> tuple[np.ndarray, Reach] | None:
        """A free spot on ``target``'s top (or a container's floor) for an object of footprint
        half sizes ``half``, and the pose that reaches it.

        Candidates come from :func:`free_spots` (the object square to the target, either way
        round, clear of ``occupied``: (centre xy, half sizes xy, yaw) of what is there), snug
        ones first; each is tried with the wrist turning the object (held at ``held_yaw`` to
        the hand) to that orientation, from any free side.
        """
        grip_z = target.put_z + RELEASE_GAP + grip_offset
        clear = approach_height(self.env, target, grip_z)
        if clear is None:
            return None
        ceiling = target.ceiling - 0.01
        load = Load((float(half[0]), float(half[1])), held_yaw, grip_offset, world=False,
                    descends=True, height=height, id=oid)
        headroom = RELEASE_GAP + max(height, grip_offset + self.env.arm_above_grip) + 0.02
        # wholly on the surface; else (an open top too small or too full for that) sticking
        # out over an edge as far as OVERHANG lets it
        for overhang in (False, True) if target.opening is None else (False,):
            for p, turn in free_spots(target, half, occupied, headroom=headroom,
                                      overhang=overhang):
                # what sticks out hangs over air, not on or just above another box (estimated
                # boxes overlap: a bed beside a cabinet at the same height)
                if overhang and not self._clear(
                        (p[None, :], np.asarray(half, float)[None, :2],
                         np.array([target.yaw + turn])), target.put_z - 0.05,
                        target.put_z + height, [x for x in self.solids if x[3] != target.id])[0]:
                    continue
                hand = float(wrap_half_turn(target.yaw + turn - held_yaw))
                r = self.reach(p, grip_z, clear, front=target, ceiling=ceiling, hands=(hand,),
                               load=load)
                if r is not None:
                    return p, r
        return None


#: Free-space raster on a target's surface (m per cell), gaps kept to what is already there, to
#: an open top's edges and to a container's panels, and how many candidate spots
#: :func:`free_spots` offers at most.
PACK_RES, PACK_GAP, EDGE_GAP, PANEL_GAP, PACK_SPOTS = 0.01, 0.01, 0.02, 0.01, 40
#: On an open top too shallow for an object, how much of its own length may stick out over an
#: edge (each side): a quarter, so at least half of it stands on the top.
OVERHANG = 0.25


def _cells(length: float) -> int:
    """How many raster cells cover ``length`` (rounding error aside)."""
    return int(math.ceil(length / PACK_RES - 1e-3))


def free_spots(target: Placed, half: np.ndarray,
               occupied: list[tuple[np.ndarray, np.ndarray, float]],
               limit: int = PACK_SPOTS, headroom: float = 0.0,
               overhang: bool = False) -> list[tuple[np.ndarray, float]]:
    """Where on ``target`` an object of footprint half sizes ``half`` fits, best first:
    (centre xy, yaw relative to the target: 0 or pi/2).

    The surface (a top, or a container's floor inside its panels; ``EDGE_GAP`` is kept from an
    open top's edges, ``PANEL_GAP`` from a container's sides) is rasterised at ``PACK_RES``;
    every footprint in ``occupied`` (rotated rectangles, grown by ``PACK_GAP``) blocks its
    cells. A centre is free for one of
    the two orientations square to the target when the object's whole rectangle covers free
    cells only (summed-area table). Free centres are ranked by how much of the rectangle's
    rim touches something -- an edge, a panel or a neighbour -- so objects pack against one
    another and leave the open area in one piece (the classic touching-perimeter rule of
    rectangle packing), then by nearness to the middle; near-duplicates within 5 cm are
    dropped, so the list spreads over the surface. Parts of the surface under a lower ceiling
    (``target.low``: under a shelf board) are blocked when they have less than ``headroom``
    above the surface (the object and the hand over it).

    ``overhang`` (open tops only: a shelf shallower than the object): the object may stick out
    over an edge by up to ``OVERHANG`` of its own length along that axis, so at least half of
    it stands on the top and its centre is well inside; no edge gap is kept then.
    """
    u0, u1, v0, v1 = target.inner
    nu, nv = int((u1 - u0) / PACK_RES + 1e-3), int((v1 - v0) / PACK_RES + 1e-3)
    if nu < 1 or nv < 1:
        return []
    overhang = overhang and target.opening is None
    mu, mv = (u0 + u1) / 2, (v0 + v1) / 2
    # overhang: the raster reaches past the edges by the most any orientation may stick out
    pad = int(OVERHANG * 2 * float(max(half[0], half[1])) / PACK_RES) if overhang else 0
    u0, v0, nu, nv = u0 - pad * PACK_RES, v0 - pad * PACK_RES, nu + 2 * pad, nv + 2 * pad
    us = u0 + (np.arange(nu) + 0.5) * PACK_RES
    vs = v0 + (np.arange(nv) + 0.5) * PACK_RES
    uu, vv = np.meshgrid(us, vs)  # (nv, nu)
    blocked = np.zeros((nv, nu), bool)
    # an open top's edges, a container's panels (not its open front)
    e = _cells(EDGE_GAP if target.opening is None else PANEL_GAP)
    c, s = math.cos(target.yaw), math.sin(target.yaw)
    sides = {"-v": blocked[:e], "+v": blocked[-e:], "-u": blocked[:, :e], "+u": blocked[:, -e:]}
    if target.opening is not None:
        fu = c * target.opening[0] + s * target.opening[1]
        fv = -s * target.opening[0] + c * target.opening[1]
        sides.pop(("+" if (fu if abs(fu) > abs(fv) else fv) > 0 else "-")
                  + ("u" if abs(fu) > abs(fv) else "v"))
    if not overhang:
        for side in sides.values():
            side[...] = True
    for (a0, a1, b0, b1), ceiling in target.low:
        if ceiling - target.put_z < headroom:
            blocked |= (uu > a0 - PACK_RES) & (uu < a1 + PACK_RES) & (vv > b0 - PACK_RES) \
                & (vv < b1 + PACK_RES)
    for oc, oh, oyaw in occupied:
        d = np.asarray(oc, float)[:2] - target.center[:2]
        lu, lv = c * d[0] + s * d[1], -s * d[0] + c * d[1]
        cr, sr = math.cos(oyaw - target.yaw), math.sin(oyaw - target.yaw)
        du, dv = uu - lu, vv - lv
        blocked |= ((np.abs(du * cr + dv * sr) <= oh[0] + PACK_GAP + PACK_RES / 2)
                    & (np.abs(-du * sr + dv * cr) <= oh[1] + PACK_GAP + PACK_RES / 2))
    padded = np.pad(blocked, 1, constant_values=True).astype(np.int32)
    table = np.pad(padded.cumsum(0).cumsum(1), ((1, 0), (1, 0)))

    def window(r0: np.ndarray, c0: np.ndarray, h: int, w: int) -> np.ndarray:
        return table[r0 + h, c0 + w] - table[r0, c0 + w] - table[r0 + h, c0] + table[r0, c0]

    found = []  # (score, distance from the middle, u, v, turn)
    for turn, (eu, ev) in ((0.0, (half[0], half[1])), (math.pi / 2, (half[1], half[0]))):
        ku, kv = _cells(2 * eu), _cells(2 * ev)
        if ku > nu or kv > nv:
            continue
        # how far past the edges this orientation may stick out (cells; 0 without overhang)
        ou = pad - int(OVERHANG * 2 * eu / PACK_RES) if overhang else 0
        ov = pad - int(OVERHANG * 2 * ev / PACK_RES) if overhang else 0
        ou, ov = max(ou, 0), max(ov, 0)
        r0, c0 = np.meshgrid(np.arange(1 + ov, nv - kv + 2 - ov),
                             np.arange(1 + ou, nu - ku + 2 - ou), indexing="ij")
        r0, c0 = r0.ravel(), c0.ravel()
        free = window(r0, c0, kv, ku) == 0
        if overhang:  # the ones wholly on the surface (edge gap kept) were offered before
            inside = ((c0 - 1 >= pad + e) & (c0 - 1 + ku <= nu - pad - e)
                      & (r0 - 1 >= pad + e) & (r0 - 1 + kv <= nv - pad - e))
            free &= ~inside
        r0, c0 = r0[free], c0[free]
        if len(r0) == 0:
            continue
        rim = window(r0 - 1, c0 - 1, kv + 2, ku + 2) / (2 * (ku + kv) + 4)
        u = u0 + (c0 - 1 + ku / 2) * PACK_RES
        v = v0 + (r0 - 1 + kv / 2) * PACK_RES
        mid = np.hypot(u - mu, v - mv)
        found.append(np.stack([rim, mid, u, v, np.full(len(u), turn)], -1))
    if not found:
        return []
    cand = np.concatenate(found)
    cand = cand[np.lexsort((cand[:, 1], -np.round(cand[:, 0], 3)))]
    kept: list[np.ndarray] = []
    while len(cand) and len(kept) < limit:  # the best left, then drop its near-duplicates
        best = cand[0]
        kept.append(best)
        near = (np.hypot(cand[:, 2] - best[2], cand[:, 3] - best[3]) < 0.05) \
            & (cand[:, 4] == best[4])
        cand = cand[~near]
    rot = np.array([[c, -s], [s, c]])
    return [(target.center[:2] + rot @ k[2:4], float(k[4])) for k in kept]


def approach_height(env: Envelope, target: Placed, grip_z: float) -> float | None:
    """Height the grip site travels at over ``target``: APPROACH above ``grip_z``, or less
    inside a container (the arm must stay under its roof); None when nothing fits."""
    room = target.ceiling - env.arm_above_grip - 0.02 - grip_z
    if room < 0.03:
        return None
    return grip_z + min(APPROACH, room)


def open_gap(env: Envelope, half: np.ndarray) -> float:
    """Half the finger gap that takes or lets go of an object of half sizes ``half``: its
    larger half width plus ``OPEN_MARGIN``, at most the widest the fingers open."""
    return float(min(env.finger_open, max(half[0], half[1]) + OPEN_MARGIN))


def hand_half(env: Envelope, half: np.ndarray | tuple[float, float] | None) -> float:
    """Half the hand's length along the fingers' line when they are open for an object of
    half sizes ``half`` (``None``: wide open): the palm, or the fingers' outer faces when
    their rails stick out of it."""
    gap = env.finger_open if half is None else open_gap(env, np.asarray(half, float))
    return float(max(env.palm_half_along, gap + 2 * env.finger_pad))


def grip_offset(half: np.ndarray) -> float:
    """Height of the grasp point above the object's bottom: its middle, at most 8 cm up, and
    high enough that the fingertips stay 1 cm above the surface it stands on."""
    return float(max(min(half[2], 0.08), envelope().finger_below_grip + 0.01))


# ---- the controller -----------------------------------------------------------------------------


class Controller:
    """Position-servo control of the robot in a running simulation, with optional recording."""

    def __init__(self, world: World, recorder: Any | None = None):
        import mujoco

        self.mj = mujoco
        self.w = world
        self.m, self.d = world.compile()
        self.rec = recorder
        self.next_frame = 0.0
        self.act = {self.m.actuator(i).name: i for i in range(self.m.nu)}
        self.qadr = {n: int(self.m.joint(n).qposadr[0]) for n in self.act}
        self.dadr = {n: int(self.m.joint(n).dofadr[0]) for n in self.act}
        self.body = {oid: self.m.body(p.geom).id for oid, p in world.carriables.items()}
        self.geom = {oid: self.m.geom(p.geom).id for oid, p in world.carriables.items()}
        # a container's panels are named static:<id>/<k>; all of them belong to <id>
        self.geom_owner = {}
        for gi in range(self.m.ngeom):
            name = self.m.geom(gi).name
            if name.startswith("static:"):
                self.geom_owner[gi] = name[len("static:"):].split("/")[0]
        self.weld = {oid: self.m.equality(n).id for oid, n in world.welds.items()}
        self.palm = self.m.body("palm").id
        self.grip = self.m.site("grip").id
        self.steps_per_control = max(1, round(CONTROL_DT / self.m.opt.timestep))
        self.odometer = 0.0
        x, y = world.start_xy
        self.set_joint("base_x", x)
        self.set_joint("base_y", y)
        self.set_joint("lift", 0.9)
        mujoco.mj_forward(self.m, self.d)

    # ---- low level
    def say(self, text: str) -> None:
        """The video's caption from now on."""
        if self.rec is not None:
            self.rec.caption = text

    def set_joint(self, name: str, value: float) -> None:
        self.d.qpos[self.qadr[name]] = value
        self.d.ctrl[self.act[name]] = value

    def q(self, name: str) -> float:
        return float(self.d.qpos[self.qadr[name]])

    @property
    def time(self) -> float:
        return float(self.d.time)

    def base_xy(self) -> np.ndarray:
        return np.array([self.q("base_x"), self.q("base_y")])

    def tick(self) -> None:
        """One control period of physics, recording a frame when one is due."""
        before = self.base_xy()
        self.mj.mj_step(self.m, self.d, nstep=self.steps_per_control)
        self.odometer += float(np.linalg.norm(self.base_xy() - before))
        if self.rec is not None and self.d.time >= self.next_frame:
            self.rec.frame(self.m, self.d)
            self.next_frame += FRAME_DT

    def wait(self, seconds: float) -> None:
        for _ in range(max(1, round(seconds / CONTROL_DT))):
            self.tick()

    def servo(self, targets: dict[str, float], tol: float = 0.01, timeout: float = 2.0) -> bool:
        """Move joints to ``targets`` at their speed limits, then wait until within ``tol``."""
        speed = {"lift": LIFT_SPEED, "arm_ext": ARM_SPEED, "wrist": TURN_SPEED,
                 "finger_l": FINGER_SPEED,
                 "finger_r": FINGER_SPEED, "base_yaw": TURN_SPEED}
        start = {n: float(self.d.ctrl[self.act[n]]) for n in targets}
        dur = max(abs(v - start[n]) / speed.get(n, DRIVE_SPEED) for n, v in targets.items())
        steps = max(1, math.ceil(dur / CONTROL_DT))
        for k in range(1, steps + 1):
            a = k / steps
            for n, v in targets.items():
                self.d.ctrl[self.act[n]] = start[n] + a * (v - start[n])
            self.tick()
        t_end = self.time + timeout
        while self.time < t_end:
            if all(abs(self.q(n) - v) < tol for n, v in targets.items()):
                return True
            self.tick()
        return False

    def drive(self, pts: np.ndarray, yaw: float) -> bool:
        """Follow the polyline ``pts`` at DRIVE_SPEED, turning to ``yaw`` on the way."""
        y0 = float(self.d.ctrl[self.act["base_yaw"]])
        dy = (yaw - y0 + math.pi) % (2 * math.pi) - math.pi
        length = polyline_length(pts)
        dur = max(length / DRIVE_SPEED, abs(dy) / TURN_SPEED, CONTROL_DT)
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1) if len(pts) > 1 else np.zeros(0)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        steps = max(1, math.ceil(dur / CONTROL_DT))
        for k in range(1, steps + 1):
            a = k / steps
            s = a * length
            if len(pts) > 1 and length > 0:
                x = np.interp(s, cum, pts[:, 0])
                y = np.interp(s, cum, pts[:, 1])
            else:
                x, y = pts[-1]
            self.d.ctrl[self.act["base_x"]] = x
            self.d.ctrl[self.act["base_y"]] = y
            self.d.ctrl[self.act["base_yaw"]] = y0 + a * dy
            self.tick()
        t_end = self.time + 2.0
        goal = pts[-1]
        while self.time < t_end:
            if (np.linalg.norm(self.base_xy() - goal) < 0.02
                    and abs(self.q("base_yaw") - (y0 + dy)) < 0.02):
                return True
            self.tick()
        return False

    # ---- object state
    def obj_pos(self, oid: str) -> np.ndarray:
        return self.d.xpos[self.body[oid]].copy()

    def obj_yaw(self, oid: str) -> float:
        w, x, y, z = self.d.xquat[self.body[oid]]
        return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))

    def obj_speed(self, oid: str) -> tuple[float, float]:
        v = np.zeros(6)
        self.mj.mj_objectVelocity(self.m, self.d, self.mj.mjtObj.mjOBJ_BODY, self.body[oid], v, 0)
        return float(np.linalg.norm(v[3:])), float(np.linalg.norm(v[:3]))

    def contacts(self, oid: str) -> list[tuple[str, float]]:
        """What ``oid`` touches (static object id, ``floor``, ``wall:k`` or another
        carriable's id) and the height of each contact point."""
        g = self.geom[oid]
        out = []
        for c in self.d.contact[: self.d.ncon]:
            other = c.geom2 if c.geom1 == g else c.geom1 if c.geom2 == g else None
            if other is None:
                continue
            owner = self.geom_owner.get(int(other))
            if owner is None:
                name = self.m.geom(int(other)).name
                owner = name[4:] if name.startswith("obj:") else name
            out.append((owner, float(c.pos[2])))
        return out

    def sink(self, oid: str) -> float:
        """How deep ``oid`` has sunk into what it touches (MuJoCo's soft contacts allow a
        fraction of a millimetre); measured boxes are raised by this so that "resting on"
        reads as touching, not interpenetrating, to the relation rules."""
        g = self.geom[oid]
        d = [c.dist for c in self.d.contact[: self.d.ncon] if g in (c.geom1, c.geom2)]
        return float(max(0.0, -min(d))) if d else 0.0

    def resting_on(self, oid: str) -> tuple[str | None, float]:
        """What ``oid`` rests on: the thing it touches lowest (its support), and at what height.

        Side contacts with neighbours are higher than the supporting face, so the lowest
        contact is the one bearing the weight.
        """
        cs = self.contacts(oid)
        if not cs:
            return None, -1.0
        return min(cs, key=lambda t: t[1])

    def occupants(self, t: Placed) -> list[tuple[str, np.ndarray, np.ndarray, float]]:
        """What takes room on the level ``t`` now: (id, centre xy, half sizes xy, yaw) of every
        carriable whose footprint overlaps the box's and whose bottom is on or above the
        level's surface (within its ``band``, below its roof) -- standing on it, or on
        something on it."""
        out = []
        for oid, p in self.w.carriables.items():
            pos, yaw = self.obj_pos(oid), self.obj_yaw(oid)
            bottom = pos[2] - p.half[2]
            if not (t.put_z - 0.03 <= bottom < min(t.ceiling, t.put_z + t.band)):
                continue
            if rects_overlap(pos[None, :2], p.half[None, :2], np.array([yaw]),
                             t.center[None, :2], t.half[None, :2], np.array([t.yaw]))[0, 0]:
                out.append((oid, pos[:2], p.half[:2].copy(), yaw))
        return out

    def settle(self, oids: list[str], timeout: float = 3.0, calm: float = 0.4) -> None:
        """Step until the objects have been at rest for ``calm`` seconds (or ``timeout``)."""
        t_end, still = self.time + timeout, 0.0
        while self.time < t_end and still < calm:
            self.tick()
            ok = all(v < REST_SPEED and w < REST_SPIN for v, w in map(self.obj_speed, oids))
            still = still + CONTROL_DT if ok else 0.0

    def grasp(self, oid: str) -> None:
        """Switch on the weld holding ``oid`` to the palm where it is now."""
        import mujoco

        e = self.weld[oid]
        pq = self.d.xquat[self.palm]
        oq = self.d.xquat[self.body[oid]]
        rel_q = np.zeros(4)
        inv = np.zeros(4)
        mujoco.mju_negQuat(inv, pq)
        mujoco.mju_mulQuat(rel_q, inv, oq)
        rel_p = np.zeros(3)
        mujoco.mju_rotVecQuat(rel_p, self.d.xpos[self.body[oid]] - self.d.xpos[self.palm], inv)
        # weld data: anchor (3), relpos (3), relquat (4), torquescale (1)
        self.m.eq_data[e, 0:3] = 0.0
        self.m.eq_data[e, 3:6] = rel_p
        self.m.eq_data[e, 6:10] = rel_q
        self.m.eq_data[e, 10] = 1.0
        self.d.eq_active[e] = 1

    def release(self, oid: str) -> None:
        self.d.eq_active[self.weld[oid]] = 0


def execute_plan(
    plan: Any,
    *,
    video: str | Path | None = None,
    optimise: bool = True,
    fallback: bool = True,
    file: str | None = None,
) -> RunResult:
    """Carry out ``plan`` (a :class:`tidyscene.aeg.results.Plan`) in MuJoCo and verify it.

    ``optimise``: order the moves to minimise driving (else the plan's order). ``fallback``:
    when the target has no reachable free space, use the plan's next choices from the move's
    ``ranking`` (at most ``FALLBACK_CHOICES``); the outcome says so in ``fallback``.
    """
    check_plan(plan, file)
    use_egl()
    t_wall = time.perf_counter()
    g: SceneGraph = plan.aeg
    env = envelope()
    try:
        world = build_world(g)
    except ValueError as e:
        raise InputError(str(e), file, "$.aeg") from e
    recorder = None
    if video is not None:
        from tidyscene.sim.video import Recorder

        recorder = Recorder(world, video, fps=FPS)
    try:
        return _run(plan, world, env, recorder, optimise=optimise, fallback=fallback,
                    t_wall=t_wall)
    except BaseException:
        if recorder is not None:  # no torn video: the partial file goes, an old one stays
            recorder.abort()
        raise


def _run(plan: Any, world: World, env: Envelope, recorder: Any | None, *, optimise: bool,
         fallback: bool, t_wall: float) -> RunResult:
    """``execute_plan`` once the world is built: plan the stops, order, carry out, measure."""
    g: SceneGraph = plan.aeg
    ctl = Controller(world, recorder)
    ctl.wait(0.6)  # the house settles before the robot moves
    planner = Planner(world, env)

    outcomes = [MoveOutcome(mv.object, mv.to) for mv in plan.moves]
    halves = {oid: p.half for oid, p in world.carriables.items()}

    # ---- the stops: a pick pose per object, a spot + place pose per target --------------------
    # what stands on each level of every receptacle a move may use: (target id, level) ->
    occupants: dict[tuple[str, int], list[tuple[str, np.ndarray, np.ndarray, float]]] = {
        (to, lv.level): ctl.occupants(lv)
        for to in {mv.to for mv in plan.moves} | {r for mv in plan.moves for r in mv.ranking}
        if to in world.static for lv in world.static[to].surfaces()}
    views: dict[int, Placed] = {}  # the level each move puts its object on
    picks: dict[int, Reach] = {}
    places: dict[int, tuple[np.ndarray, Reach]] = {}
    leaving = {mv.object for mv in plan.moves}
    reserved: list[tuple[np.ndarray, np.ndarray, float, str]] = []
    index = g.index()
    # spots are handed out biggest footprint first (the usual order for packing rectangles:
    # small things fit in the gaps big ones leave); the moves keep their plan index
    by_size = sorted(range(len(plan.moves)),
                     key=lambda k: -float(np.prod(halves[plan.moves[k].object][:2])))
    for k in by_size:
        mv = plan.moves[k]
        planner.see(ctl, reserved)
        half = halves[mv.object]
        pos = ctl.obj_pos(mv.object)
        gz = pos[2] - half[2] + grip_offset(half)
        below = world.static.get(ctl.resting_on(mv.object)[0] or "")
        yaw_o = ctl.obj_yaw(mv.object)
        # the fingers close on a pair of opposite faces: the narrower pair first
        graspable = tuple(yaw_o + turn for turn, w in sorted(
            ((0.0, half[0]), (math.pi / 2, half[1])), key=lambda t: t[1])
            if 2 * w <= 2 * env.finger_open - 0.01)
        if not graspable:
            outcomes[k].status, outcomes[k].reason = "failed", (
                "too wide to grasp: wider than the open fingers either way round")
            continue
        load = Load((float(half[0]), float(half[1])), yaw_o, grip_offset(half), world=True,
                    descends=False, height=2 * float(half[2]), id=mv.object)

        def pick_with(hands: tuple[float, ...], wrists: tuple[float, ...], pos=pos, gz=gz,
                      below=below, yaw_o=yaw_o, half=half, load=load) -> Reach | None:
            return planner.reach(pos[:2], gz, max(gz, pos[2] + half[2]) + APPROACH,
                                 front=below,
                                 ceiling=below.ceiling - 0.01 if below else math.inf,
                                 hands=hands, wrists=wrists,
                                 grasp=(yaw_o, float(half[0]), float(half[1])), load=load)

        pick = pick_with(graspable, (0.0, math.pi / 2))
        if pick is None:
            outcomes[k].status, outcomes[k].reason = "failed", (
                "unreachable: no free base pose from which the arm reaches the object")
            continue
        # the planned target, then (with fallback) the plan's own next choices, best first
        choices = [mv.to]
        if fallback:
            choices += [r for r in mv.ranking if r != mv.to and r in world.static
                        and index[r].type == "receptacle"][:FALLBACK_CHOICES]
        first_reason = None
        for to in choices:
            reason = None
            found = None
            levels = [lv for lv in world.static[to].surfaces()
                      if lv.put_z + RELEASE_GAP + grip_offset(half) + LOW_APPROACH
                      <= env.grip_z_max]
            if not levels:
                reason = ("unreachable: the target's top "
                          f"({world.static[to].put_z:.2f} m) is above the lift")
            else:
                # the grasp decides how the object can turn in the hand: on the planned target
                # every other way of grasping it is tried before giving up on it
                grasps = [pick]
                if to == mv.to:
                    grasps += [g for g in (pick_with((h,), ()) for h in graspable)
                               if g is not None]
                    grasps += [g for g in (pick_with((), (w,)) for w in (0.0, math.pi / 2))
                               if g is not None]
                # inside a container (every grasp) before its top, which is a last resort
                on_top = [lv.opening is None and world.static[to].opening is not None
                          for lv in levels]
                inside = [lv for lv, t in zip(levels, on_top, strict=True) if not t]
                tops = [lv for lv, t in zip(levels, on_top, strict=True) if t]
                for grip, tgt in [(g_, lv) for lvs in (inside, tops) for g_ in grasps
                                  for lv in lvs]:
                    here = occupants.get((to, tgt.level), [])
                    occ_all = [(c, h, y) for _, c, h, y in here]
                    occ_stay = [(c, h, y) for o, c, h, y in here if o not in leaving]
                    # room beside what is there now, else once the objects leaving have gone
                    found = (planner.spot(tgt, half[:2], occ_all, grip_offset(half),
                                          grip.load_yaw, 2 * float(half[2]), mv.object)
                             or (planner.spot(tgt, half[:2], occ_stay, grip_offset(half),
                                              grip.load_yaw, 2 * float(half[2]), mv.object)
                                 if len(occ_stay) < len(occ_all) else None))
                    if found is not None:
                        pick = grip
                        break
                if found is None:
                    reason = "no free space on the target within the arm's reach"
            if found is not None:
                picks[k], places[k], views[k] = pick, found, tgt
                outcomes[k].placed_on = to
                if to != mv.to:
                    rank = mv.ranking.index(to) + 1
                    outcomes[k].fallback = (f"{to} (the plan's choice #{rank}); "
                                            f"{mv.to}: {first_reason}")
                yaw_put = float(found[1].hand_yaw or 0.0) + pick.load_yaw
                occupants.setdefault((to, tgt.level), []).append(
                    (f"reserved:{k}", found[0], half[:2], yaw_put))
                centre = np.array([found[0][0], found[0][1], tgt.put_z + half[2]])
                reserved.append((centre, half, yaw_put, mv.object))
                break
            first_reason = first_reason or reason
        if k not in picks:
            outcomes[k].status, outcomes[k].reason = "failed", first_reason

    # ---- order: distances between the stops over the grid ---------------------------------
    todo = [k for k in range(len(plan.moves)) if k in picks]
    grid: Grid = world.grid
    start_cell = grid.flat(grid.cell(world.start_xy))
    sources = [start_cell] + [picks[k].cell for k in todo] + [places[k][1].cell for k in todo]
    dist, pred = grid.distances(sources)
    n = len(todo)
    start_cost = np.array([dist[0, picks[k].cell] for k in todo]).reshape(n)
    within = np.array([dist[1 + i, places[k][1].cell] for i, k in enumerate(todo)]).reshape(n)
    cost = np.array([[dist[1 + n + i, picks[kj].cell] for kj in todo]
                     for i in range(n)]).reshape(n, n)
    finite = np.isfinite(start_cost) & np.isfinite(within)
    for i in np.flatnonzero(~finite):
        k = todo[i]
        outcomes[k].status, outcomes[k].reason = "failed", "unreachable: no free path to it"
    keep = np.flatnonzero(finite)
    todo = [todo[i] for i in keep]
    start_cost, within, cost = start_cost[keep], within[keep], cost[np.ix_(keep, keep)]
    src_row = {("start", None): 0}
    for i, k in enumerate([k for k in range(len(plan.moves)) if k in picks]):
        src_row[("pick", k)] = 1 + i
        src_row[("place", k)] = 1 + n + i

    def leg(row_key: tuple, target_cell: int) -> np.ndarray:
        r = src_row[row_key]
        pts = grid.path(pred[r], sources[r], target_cell)
        return grid.shorten(pts) if pts is not None else np.zeros((0, 2))

    def driven(order: list[int]) -> float:
        """Length of the shortened paths the base drives for ``order`` (indices into todo)."""
        total, prev = 0.0, ("start", None)
        for i in order:
            k = todo[i]
            total += polyline_length(leg(prev, picks[k].cell))
            total += polyline_length(leg(("pick", k), places[k][1].cell))
            prev = ("place", k)
        return total

    baseline = list(range(len(todo)))
    order = solve_order(start_cost, cost) if optimise else baseline
    travel, base_travel = driven(order), driven(baseline)
    if travel > base_travel:  # the grid-distance optimum lost to the shortened paths: keep plan's
        order, travel = baseline, base_travel

    # ---- carry out ----------------------------------------------------------------------------
    routes: list[dict[str, Any]] = []
    prev: tuple = ("start", None)
    for j, i in enumerate(order):
        k = todo[i]
        mv, out = plan.moves[k], outcomes[k]
        t0 = ctl.time
        ctl.say(f"move {j + 1}/{len(order)}: {mv.object} -> {mv.to}")
        pick = picks[k]
        path = leg(prev, pick.cell)
        routes.append({"object": mv.object, "kind": "to_pick",
                       "points": np.round(path, 3).tolist()})
        out.path_m += polyline_length(path)
        _do_move(ctl, planner, world, mv.object, views[k], pick, places[k], path,
                 leg, k, out, routes)
        prev = ("place", k)
        out.sim_seconds = ctl.time - t0
    done = sum(1 for o in outcomes if o.status == "done")
    alt = sum(1 for o in outcomes if o.status == "alternative")
    ctl.say(f"finished: {done}/{len(outcomes)} moves done"
            + (f", {alt} placed on an alternative" if alt else ""))
    ctl.wait(1.0)

    # ---- the tidied scene as measured -------------------------------------------------------
    for out in outcomes:
        p = ctl.obj_pos(out.object)
        out.position = [float(x) for x in p]
        out.on = ctl.resting_on(out.object)[0]
    measured = measured_scene(g, ctl, world, {o.object: o for o in outcomes})
    video_path = None
    if recorder is not None:
        video_path = recorder.close()
    return RunResult(
        outcomes=outcomes,
        order=[plan.moves[todo[i]].object for i in order],
        travel_m=travel,
        baseline_travel_m=base_travel,
        driven_m=ctl.odometer,
        sim_seconds=ctl.time,
        wall_seconds=time.perf_counter() - t_wall,
        scene=measured,
        routes=routes,
        start=[float(x) for x in world.start_xy],
        video=video_path,
        world_xml=world.xml,
    )


def _do_move(ctl: Controller, planner: Planner, world: World, oid: str, tgt: Placed,
             pick: Reach, place: tuple[np.ndarray, Reach], path: np.ndarray, leg, k: int,
             out: MoveOutcome, routes: list) -> None:
    """Drive, pick, carry, place on the level ``tgt`` and verify one move, filling ``out``."""
    env = planner.env
    half = world.carriables[oid].half
    if not ctl.drive(path, pick.yaw):
        out.status, out.reason = "failed", "blocked: the base could not reach the pick pose"
        return
    # the object may have moved since planning (knocked, settled): aim at where it is now
    pos = ctl.obj_pos(oid)
    off = grip_offset(half)
    grip_z = pos[2] - half[2] + off
    clear = pick.clear_z
    ok = _reach_to(ctl, env, pos[:2], clear, open_to=open_gap(env, half),
                   hand_yaw=pick.hand_yaw, wrist=pick.wrist)
    ctl.servo({"lift": _lift_for(ctl, env, grip_z)}, timeout=1.5)
    err = float(np.linalg.norm(ctl.d.site_xpos[ctl.grip] - np.array([pos[0], pos[1], grip_z])))
    if not ok or err > GRASP_TOL:
        out.status, out.reason = "failed", (
            f"grasp failed: the gripper stopped {err * 100:.0f} cm from the object")
        _stow(ctl, env, clear)
        return
    width = _width(half, ctl.obj_yaw(oid), ctl.q("wrist"), ctl.q("base_yaw"))
    close = float(np.clip(env.finger_open - width - 0.004, *env.finger_range))
    ctl.servo({"finger_l": close, "finger_r": close}, tol=0.01, timeout=0.5)
    ctl.grasp(oid)
    # its yaw in the hand as grasped (the plan assumed pick.load_yaw); the place measures the
    # grip again and aims the object itself, not the grip site
    held, _, depth = _in_hand(ctl, oid, half)
    _stow(ctl, env, clear)
    # carry to the place pose; first check the spot is still free and reachable with the
    # objects where they are now (they may have been moved or knocked since planning)
    spot, reach = place
    put_yaw = float(reach.hand_yaw or 0.0) + pick.load_yaw  # the object's yaw when put down
    path2 = None
    planner.see(ctl)
    to = tgt.id
    load = Load((float(half[0]), float(half[1])), held, off, world=False, descends=True,
                height=2 * float(half[2]), id=oid)
    grip_z = tgt.put_z + RELEASE_GAP + off
    if not planner.arm_clear(reach.xy[None, :], spot, grip_z, reach.clear_z,
                             wrap_half_turn(put_yaw - held - reach.yaw), load)[0]:
        occ = [(c, h, y) for o, c, h, y in ctl.occupants(tgt) if o != oid]
        found = planner.spot(tgt, half[:2], occ, off, held, 2 * float(half[2]), oid)
        if found is not None:
            put_yaw = float(found[1].hand_yaw or 0.0) + held
    else:
        found = None
    if found is not None:  # a better spot now; else the planned one, and physics decides
        spot, reach = found
        here = ctl.w.grid.flat(ctl.w.grid.cell(ctl.base_xy()))
        _, pred = ctl.w.grid.distances([here])
        pts = ctl.w.grid.path(pred[0], here, reach.cell)
        path2 = ctl.w.grid.shorten(pts) if pts is not None else None
    if path2 is None:
        path2 = leg(("pick", k), reach.cell)
    routes.append({"object": oid, "kind": "to_place", "points": np.round(path2, 3).tolist()})
    out.path_m += polyline_length(path2)
    # turn the object in the hand now, with the arm in: held this close it stays inside the
    # base's clearance circle, which the grid keeps free of furniture; turned beside the
    # target it could sweep into it
    ctl.servo({"wrist": float(wrap_half_turn(put_yaw - held - reach.yaw))}, timeout=1.5)
    # the object sits off the grip site (within GRASP_TOL, and it sags in the hand): the base
    # stops that much to the side, so the object itself travels the line that was checked
    held, in_hand, depth = _in_hand(ctl, oid, half)
    # the hand's yaw there: the wrist turns at most a quarter turn, so it may end half a turn
    # from put_yaw - held, which turns the offset with it
    hand_at = reach.yaw + float(wrap_half_turn(put_yaw - held - reach.yaw))
    off_world = _rot(hand_at) @ in_hand
    side = np.array([-math.sin(reach.yaw), math.cos(reach.yaw)])
    path2 = np.vstack([path2, path2[-1:] - (off_world @ side) * side])
    if not ctl.drive(path2, reach.yaw):
        ctl.release(oid)
        out.status, out.reason = "failed", "blocked: the base could not reach the place pose"
        return
    clear = reach.clear_z
    held, in_hand, depth = _in_hand(ctl, oid, half)  # again, as it hangs now
    base = ctl.base_xy()
    face = math.atan2(spot[1] - base[1], spot[0] - base[0])
    aim = spot - _rot(face + float(wrap_half_turn(put_yaw - held - face))) @ in_hand
    arrived = _reach_to(ctl, env, aim, clear, open_to=None, hand_yaw=put_yaw - held)
    grip_z = tgt.put_z + RELEASE_GAP + depth
    ctl.servo({"lift": _lift_for(ctl, env, grip_z)}, timeout=1.5)
    # let go: the fingers open as wide as they were to take it (so the hand stays as long
    # as planning assumed), not wide open
    let_go = float(np.clip(env.finger_open - open_gap(env, half), *env.finger_range))
    ctl.release(oid)
    ctl.servo({"finger_l": let_go, "finger_r": let_go}, tol=0.02, timeout=0.5)
    _stow(ctl, env, clear)
    ctl.settle([oid])
    pos = ctl.obj_pos(oid)
    v, w = ctl.obj_speed(oid)
    touching = [z for owner, z in ctl.contacts(oid) if owner == to]
    if not touching or max(touching) < tgt.put_z - 0.02:
        on = ctl.resting_on(oid)[0]
        where = ("on the floor" if on == "floor" else f"lower down in {on}" if on == to
                 else f"on {on}" if on else "in the air")
        why = "the arm was blocked before the spot; " if not arrived else ""
        out.status, out.reason = "failed", f"fell off: {why}it came to rest {where}"
    elif not tgt.inside(pos[:2]):
        out.status, out.reason = "failed", "fell off: its centre is outside the target's top"
    elif v >= REST_SPEED or w >= REST_SPIN:
        out.status, out.reason = "failed", f"not at rest after settling ({v:.2f} m/s)"
    elif to != out.target:
        out.status = "alternative"
        out.reason = f"placed on alternative: {out.fallback}"
    else:
        out.status = "done"
    ctl.say(f"{oid} -> {to}: {out.status}" + (f" ({out.reason})" if out.reason else ""))


def _in_hand(ctl: Controller, oid: str, half: np.ndarray) -> tuple[float, np.ndarray, float]:
    """How ``oid`` sits in the hand: its yaw to the hand, its centre's offset (x, y) from the
    grip site in the hand's frame and its bottom's depth below the grip site."""
    hand = ctl.q("base_yaw") + ctl.q("wrist")
    d = ctl.obj_pos(oid) - ctl.d.site_xpos[ctl.grip]
    return (float(wrap_half_turn(ctl.obj_yaw(oid) - hand)), _rot(-hand) @ d[:2],
            float(-d[2] + half[2]))


def _rot(a: float) -> np.ndarray:
    """The 2-D rotation by ``a``."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


def _width(half: np.ndarray, obj_yaw: float, wrist: float, base_yaw: float) -> float:
    """Half the object's width along the line the fingers close on."""
    r = obj_yaw - (base_yaw + wrist)
    return float(abs(math.cos(r)) * half[0] + abs(math.sin(r)) * half[1])


def _lift_for(ctl: Controller, env: Envelope, grip_z: float) -> float:
    """Lift joint value that puts the grip site at height ``grip_z``."""
    return float(np.clip(ctl.q("lift") + grip_z - ctl.d.site_xpos[ctl.grip][2], *env.lift_range))


def _reach_to(ctl: Controller, env: Envelope, point: np.ndarray, clear_z: float,
              open_to: float | None, hand_yaw: float | None, wrist: float = 0.0) -> bool:
    """Raise to ``clear_z``, face ``point``, turn the wrist so the hand has world yaw
    ``hand_yaw`` (mod pi) -- or, without one, to ``wrist`` from the arm as the base finds
    itself facing -- and extend the arm over it."""
    base = ctl.base_xy()
    want = math.atan2(point[1] - base[1], point[0] - base[0])
    if hand_yaw is not None:
        wrist = float(wrap_half_turn(hand_yaw - want))
    ctl.servo({"lift": _lift_for(ctl, env, clear_z), "wrist": wrist}, timeout=1.5)
    yaw_now = ctl.q("base_yaw")
    dy = (want - yaw_now + math.pi) % (2 * math.pi) - math.pi
    ctl.servo({"base_yaw": yaw_now + dy}, tol=0.01, timeout=1.0)
    # the grip site's horizontal distance from the base centre grows one to one with arm_ext
    r = float(np.linalg.norm(point - base))
    ext = r - env.reach_min
    targets = {"arm_ext": float(np.clip(ext, *env.arm_range))}
    if open_to is not None:
        q = float(np.clip(env.finger_open - open_to, *env.finger_range))
        targets.update(finger_l=q, finger_r=q)
    return ctl.servo(targets, timeout=1.5) and env.arm_range[0] <= ext <= env.arm_range[1]


def _stow(ctl: Controller, env: Envelope, clear_z: float) -> None:
    """Lift clear, retract the arm: the carrying pose."""
    ctl.servo({"lift": _lift_for(ctl, env, clear_z)}, timeout=1.0)
    ctl.servo({"arm_ext": env.arm_range[0]}, timeout=1.5)


# ---- the measured scene ---------------------------------------------------------------------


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
