"""Where the robot stands and where things go: base poses that reach a point, spots on a target.

:class:`Planner` works on the world's occupancy grid (:mod:`tidyscene.sim.grid`) and the reach
envelope read off the robot's MJCF (:mod:`tidyscene.sim.robot`): for a point it finds the free
base pose nearest it from which the arm, and the object in the hand, sweep past nothing
(:meth:`Planner.arm_clear`), and for a target a free spot (:mod:`tidyscene.sim.packing`) with
such a pose. It plans only; the controller (:mod:`tidyscene.sim.control`) carries it out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from tidyscene.sim.packing import free_spots
from tidyscene.sim.params import PARAMS, SimParams
from tidyscene.sim.robot import Envelope, envelope
from tidyscene.sim.world import Placed, World, rects_overlap

if TYPE_CHECKING:
    from tidyscene.sim.control import Controller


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

    def __init__(self, world: World, env: Envelope, params: SimParams = PARAMS):
        self.w, self.env, self.p = world, env, params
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
        # the fingers open open_margin wider than the object: the hand is that long
        span = hand_half(env, None if load is None else load.half, self.p)
        hand_along = c * span + s * env.palm_half_across + self.p.hand_margin
        hand_across = s * span + c * env.palm_half_across + self.p.hand_margin
        fingers = env.finger_below_grip
        start = base + env.reach_min * u
        mid, length = (start + point[None, :]) / 2, (dist - env.reach_min) / 2
        at = np.repeat(point[None, :], len(base), 0)
        top = clear_z + env.arm_above_grip + self.p.hand_margin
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
            bottom = clear_z - load.depth - self.p.carry_sag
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
        something is in the way there, just above ``grip_z`` (``low_approach``) or up to 0.4 m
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
        low = grip_z + self.p.low_approach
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
        grip_z = target.put_z + self.p.release_gap + grip_offset
        clear = approach_height(self.env, target, grip_z, self.p)
        if clear is None:
            return None
        ceiling = target.ceiling - 0.01
        load = Load((float(half[0]), float(half[1])), held_yaw, grip_offset, world=False,
                    descends=True, height=height, id=oid)
        headroom = self.p.release_gap + max(height, grip_offset + self.env.arm_above_grip) + 0.02
        # wholly on the surface; else (an open top too small or too full for that) sticking
        # out over an edge as far as the overhang parameter lets it
        for overhang in (False, True) if target.opening is None else (False,):
            for p, turn in free_spots(target, half, occupied, headroom=headroom,
                                      overhang=overhang, params=self.p):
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


def approach_height(env: Envelope, target: Placed, grip_z: float,
                    params: SimParams = PARAMS) -> float | None:
    """Height the grip site travels at over ``target``: ``approach`` above ``grip_z``, or less
    inside a container (the arm must stay under its roof); None when nothing fits."""
    room = target.ceiling - env.arm_above_grip - 0.02 - grip_z
    if room < 0.03:
        return None
    return grip_z + min(params.approach, room)


def open_gap(env: Envelope, half: np.ndarray, params: SimParams = PARAMS) -> float:
    """Half the finger gap that takes or lets go of an object of half sizes ``half``: its
    larger half width plus ``open_margin``, at most the widest the fingers open."""
    return float(min(env.finger_open, max(half[0], half[1]) + params.open_margin))


def hand_half(env: Envelope, half: np.ndarray | tuple[float, float] | None,
              params: SimParams = PARAMS) -> float:
    """Half the hand's length along the fingers' line when they are open for an object of
    half sizes ``half`` (``None``: wide open): the palm, or the fingers' outer faces when
    their rails stick out of it."""
    gap = env.finger_open if half is None else open_gap(env, np.asarray(half, float), params)
    return float(max(env.palm_half_along, gap + 2 * env.finger_pad))


def grip_offset(half: np.ndarray) -> float:
    """Height of the grasp point above the object's bottom: its middle, at most 8 cm up, and
    high enough that the fingertips stay 1 cm above the surface it stands on."""
    return float(max(min(half[2], 0.08), envelope().finger_below_grip + 0.01))
