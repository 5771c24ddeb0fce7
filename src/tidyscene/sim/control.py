"""The servo controller: position control of the robot in a running MuJoCo simulation.

:class:`Controller` owns the compiled model and its state. It moves joints at their speed limits
(:meth:`~Controller.servo`), drives the base along a path (:meth:`~Controller.drive`), switches
the grasp weld on and off, and reads back where objects are, what they touch and whether they are
at rest. Every step goes through :meth:`~Controller.tick`, which also records a video frame when
one is due. Speeds, the control period and the rest thresholds come from
:class:`~tidyscene.sim.params.SimParams`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tidyscene.sim.grid import polyline_length
from tidyscene.sim.params import PARAMS, SimParams
from tidyscene.sim.world import Placed, World, rects_overlap


class Controller:
    """Position-servo control of the robot in a running simulation, with optional recording."""

    def __init__(self, world: World, recorder: Any | None = None, params: SimParams = PARAMS):
        import mujoco

        self.mj = mujoco
        self.w = world
        self.p = params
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
        self.steps_per_control = max(1, round(params.control_dt / self.m.opt.timestep))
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

    def show(self, text: str, seconds: float) -> None:
        """Hold the video on the present state, captioned ``text``, for ``seconds`` of video:
        frames of the same state, without stepping, so the run is the same with or without a
        video."""
        if self.rec is None:
            return
        self.rec.caption = text
        for _ in range(max(1, round(seconds / self.p.frame_dt))):
            self.rec.frame(self.m, self.d)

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
            self.next_frame += self.p.frame_dt

    def wait(self, seconds: float) -> None:
        for _ in range(max(1, round(seconds / self.p.control_dt))):
            self.tick()

    def servo(self, targets: dict[str, float], tol: float = 0.01, timeout: float = 2.0) -> bool:
        """Move joints to ``targets`` at their speed limits, then wait until within ``tol``."""
        p = self.p
        speed = {"lift": p.lift_speed, "arm_ext": p.arm_speed, "wrist": p.turn_speed,
                 "finger_l": p.finger_speed, "finger_r": p.finger_speed,
                 "base_yaw": p.turn_speed}
        start = {n: float(self.d.ctrl[self.act[n]]) for n in targets}
        dur = max(abs(v - start[n]) / speed.get(n, p.drive_speed) for n, v in targets.items())
        steps = max(1, math.ceil(dur / p.control_dt))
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
        """Follow the polyline ``pts`` at ``drive_speed``, turning to ``yaw`` on the way."""
        p = self.p
        y0 = float(self.d.ctrl[self.act["base_yaw"]])
        dy = (yaw - y0 + math.pi) % (2 * math.pi) - math.pi
        length = polyline_length(pts)
        dur = max(length / p.drive_speed, abs(dy) / p.turn_speed, p.control_dt)
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1) if len(pts) > 1 else np.zeros(0)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        steps = max(1, math.ceil(dur / p.control_dt))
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
            ok = all(v < self.p.rest_speed and w < self.p.rest_spin
                     for v, w in map(self.obj_speed, oids))
            still = still + self.p.control_dt if ok else 0.0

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
