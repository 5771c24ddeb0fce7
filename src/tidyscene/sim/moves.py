"""One move carried out: drive to the pick pose, grasp, carry, put down, verify.

A move is planned beforehand (:class:`Stop`: where to stand to pick, the spot and the pose to put
it down, from :mod:`tidyscene.sim.planning`); :func:`do_move` carries it out through the servo
controller (:mod:`tidyscene.sim.control`) and fills its :class:`~tidyscene.sim.results.
MoveOutcome`. Physics decides how it goes: the object may have moved since planning, the grasp
may miss, what is put down may fall off. Each of those ends the move with its reason.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tidyscene.sim.control import Controller
from tidyscene.sim.grid import polyline_length
from tidyscene.sim.params import SimParams
from tidyscene.sim.planning import Load, Planner, Reach, grip_offset, open_gap, wrap_half_turn
from tidyscene.sim.results import MoveOutcome
from tidyscene.sim.route import Legs
from tidyscene.sim.world import Placed, World


@dataclass
class Session:
    """What every move works with: the running simulation, the planner, the world, the
    tuning values, and the driven legs so far (``routes``: object, kind, points)."""

    ctl: Controller
    planner: Planner
    world: World
    params: SimParams
    routes: list[dict[str, Any]] = field(default_factory=list)


@dataclass
class Stop:
    """A planned move: the pose from which to pick ``object`` and the ``spot`` (x, y) on the
    surface ``level`` with the pose (``place``) that puts it there. ``index``: the move's place
    in the plan; ``leg``: its row among the driving legs (:class:`~tidyscene.sim.route.Legs`)."""

    index: int
    object: str
    pick: Reach
    spot: np.ndarray
    place: Reach
    level: Placed
    leg: int = -1


def do_move(run: Session, stop: Stop, path: np.ndarray, legs: Legs, out: MoveOutcome) -> None:
    """Drive along ``path`` to the pick pose, pick, carry, put down on the planned level and
    verify, filling ``out``; a failure at any step ends the move with its reason."""
    if not run.ctl.drive(path, stop.pick.yaw):
        out.status, out.reason = "failed", "blocked: the base could not reach the pick pose"
        return
    held = _pick(run, stop, out)
    if held is None:
        return
    where = _carry(run, stop, legs, held, out)
    if where is None:
        return
    spot, reach, put_yaw = where
    arrived = _put_down(run, stop, spot, reach, put_yaw)
    _verify(run, stop, arrived, out)


def _pick(run: Session, stop: Stop, out: MoveOutcome) -> float | None:
    """Reach for the object where it is now (it may have been knocked or have settled since
    planning), grasp it when the grip site got within ``grasp_tol`` of its grasp point, and
    stow the arm. Its yaw relative to the hand as grasped, or None (``out`` failed) when the
    grasp missed."""
    ctl, env, oid = run.ctl, run.planner.env, stop.object
    half = run.world.carriables[oid].half
    pos = ctl.obj_pos(oid)
    grip_z = pos[2] - half[2] + grip_offset(half)
    clear = stop.pick.clear_z
    ok = _reach_to(run, pos[:2], clear, open_gap(env, half, run.params), stop.pick.hand_yaw,
                   stop.pick.wrist)
    ctl.servo({"lift": _lift_for(run, grip_z)}, timeout=1.5)
    err = float(np.linalg.norm(ctl.d.site_xpos[ctl.grip] - np.array([pos[0], pos[1], grip_z])))
    if not ok or err > run.params.grasp_tol:
        out.status, out.reason = "failed", (
            f"grasp failed: the gripper stopped {err * 100:.0f} cm from the object")
        _stow(run, clear)
        return None
    width = _width(half, ctl.obj_yaw(oid), ctl.q("wrist"), ctl.q("base_yaw"))
    close = float(np.clip(env.finger_open - width - 0.004, *env.finger_range))
    ctl.servo({"finger_l": close, "finger_r": close}, tol=0.01, timeout=0.5)
    ctl.grasp(oid)
    # its yaw in the hand as grasped (the plan assumed pick.load_yaw); the place measures the
    # grip again and aims the object itself, not the grip site
    held = _in_hand(ctl, oid, half)[0]
    _stow(run, clear)
    return held


def _replan(run: Session, stop: Stop, held: float) -> tuple[np.ndarray, Reach, float, bool]:
    """The spot and pose to put the object down with the objects where they are now (they may
    have been moved or knocked since planning): the planned ones while the arm's sweep is still
    clear, else a fresh spot when there is one (else the planned one, and physics decides).
    Returns (spot, pose, the object's yaw when put down, whether it is a fresh spot)."""
    ctl, planner, tgt, oid = run.ctl, run.planner, stop.level, stop.object
    half = run.world.carriables[oid].half
    off = grip_offset(half)
    spot, reach = stop.spot, stop.place
    put_yaw = float(reach.hand_yaw or 0.0) + stop.pick.load_yaw  # the object's yaw when put
    planner.see(ctl)
    load = Load((float(half[0]), float(half[1])), held, off, world=False, descends=True,
                height=2 * float(half[2]), id=oid)
    grip_z = tgt.put_z + run.params.release_gap + off
    if planner.arm_clear(reach.xy[None, :], spot, grip_z, reach.clear_z,
                         wrap_half_turn(put_yaw - held - reach.yaw), load)[0]:
        return spot, reach, put_yaw, False
    occ = [(c, h, y) for o, c, h, y in ctl.occupants(tgt) if o != oid]
    found = planner.spot(tgt, half[:2], occ, off, held, 2 * float(half[2]), oid)
    if found is None:
        return spot, reach, put_yaw, False
    return found[0], found[1], float(found[1].hand_yaw or 0.0) + held, True


def _carry(run: Session, stop: Stop, legs: Legs, held: float, out: MoveOutcome
           ) -> tuple[np.ndarray, Reach, float] | None:
    """Drive to the place pose carrying the object, the object turned in the hand on the way.
    Returns (spot, pose, the object's yaw when put down), or None (``out`` failed) when the
    base was blocked."""
    ctl, grid, oid = run.ctl, run.world.grid, stop.object
    half = run.world.carriables[oid].half
    spot, reach, put_yaw, fresh = _replan(run, stop, held)
    path = None
    if fresh:
        here = grid.flat(grid.cell(ctl.base_xy()))
        _, pred = grid.distances([here])
        pts = grid.path(pred[0], here, reach.cell)
        path = grid.shorten(pts) if pts is not None else None
    if path is None:
        path = legs.from_pick(stop.leg, reach.cell)
    run.routes.append({"object": oid, "kind": "to_place", "points": np.round(path, 3).tolist()})
    out.path_m += polyline_length(path)
    # turn the object in the hand now, with the arm in: held this close it stays inside the
    # base's clearance circle, which the grid keeps free of furniture; turned beside the
    # target it could sweep into it
    ctl.servo({"wrist": float(wrap_half_turn(put_yaw - held - reach.yaw))}, timeout=1.5)
    # the object sits off the grip site (within grasp_tol, and it sags in the hand): the base
    # stops that much to the side, so the object itself travels the line that was checked
    yaw_in_hand, in_hand, _ = _in_hand(ctl, oid, half)
    # the hand's yaw there: the wrist turns at most a quarter turn, so it may end half a turn
    # from put_yaw - held, which turns the offset with it
    hand_at = reach.yaw + float(wrap_half_turn(put_yaw - yaw_in_hand - reach.yaw))
    off_world = _rot(hand_at) @ in_hand
    side = np.array([-math.sin(reach.yaw), math.cos(reach.yaw)])
    path = np.vstack([path, path[-1:] - (off_world @ side) * side])
    if not ctl.drive(path, reach.yaw):
        ctl.release(oid)
        out.status, out.reason = "failed", "blocked: the base could not reach the place pose"
        return None
    return spot, reach, put_yaw


def _put_down(run: Session, stop: Stop, spot: np.ndarray, reach: Reach, put_yaw: float
              ) -> bool:
    """Reach over ``spot``, lower the object to ``release_gap`` above the surface, let go and
    stow; it falls and settles. Whether the arm got all the way over the spot."""
    ctl, env, oid = run.ctl, run.planner.env, stop.object
    half = run.world.carriables[oid].half
    clear = reach.clear_z
    held, in_hand, depth = _in_hand(ctl, oid, half)  # again, as it hangs now
    base = ctl.base_xy()
    face = math.atan2(spot[1] - base[1], spot[0] - base[0])
    aim = spot - _rot(face + float(wrap_half_turn(put_yaw - held - face))) @ in_hand
    arrived = _reach_to(run, aim, clear, None, put_yaw - held)
    grip_z = stop.level.put_z + run.params.release_gap + depth
    ctl.servo({"lift": _lift_for(run, grip_z)}, timeout=1.5)
    # let go: the fingers open as wide as they were to take it (so the hand stays as long
    # as planning assumed), not wide open
    let_go = float(np.clip(env.finger_open - open_gap(env, half, run.params), *env.finger_range))
    ctl.release(oid)
    ctl.servo({"finger_l": let_go, "finger_r": let_go}, tol=0.02, timeout=0.5)
    _stow(run, clear)
    ctl.settle([oid])
    return arrived


def _verify(run: Session, stop: Stop, arrived: bool, out: MoveOutcome) -> None:
    """After settling: touching the surface it was put on, centre inside the target's
    footprint, at rest. On a fallback target it is an ``alternative``, not a success."""
    ctl, tgt, oid = run.ctl, stop.level, stop.object
    to = tgt.id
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
    elif v >= run.params.rest_speed or w >= run.params.rest_spin:
        out.status, out.reason = "failed", f"not at rest after settling ({v:.2f} m/s)"
    elif to != out.target:
        out.status = "alternative"
        out.reason = f"placed on alternative: {out.fallback}"
    else:
        out.status = "done"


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


def _lift_for(run: Session, grip_z: float) -> float:
    """Lift joint value that puts the grip site at height ``grip_z``."""
    ctl = run.ctl
    return float(np.clip(ctl.q("lift") + grip_z - ctl.d.site_xpos[ctl.grip][2],
                         *run.planner.env.lift_range))


def _reach_to(run: Session, point: np.ndarray, clear_z: float, open_to: float | None,
              hand_yaw: float | None, wrist: float = 0.0) -> bool:
    """Raise to ``clear_z``, face ``point``, turn the wrist so the hand has world yaw
    ``hand_yaw`` (mod pi) -- or, without one, to ``wrist`` from the arm as the base finds
    itself facing -- and extend the arm over it, the fingers opened to ``open_to`` (half the
    gap; None: as they are)."""
    ctl, env = run.ctl, run.planner.env
    base = ctl.base_xy()
    want = math.atan2(point[1] - base[1], point[0] - base[0])
    if hand_yaw is not None:
        wrist = float(wrap_half_turn(hand_yaw - want))
    ctl.servo({"lift": _lift_for(run, clear_z), "wrist": wrist}, timeout=1.5)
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


def _stow(run: Session, clear_z: float) -> None:
    """Lift clear, retract the arm: the carrying pose."""
    run.ctl.servo({"lift": _lift_for(run, clear_z)}, timeout=1.0)
    run.ctl.servo({"arm_ext": run.planner.env.arm_range[0]}, timeout=1.5)
