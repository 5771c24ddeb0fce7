"""The robot's MJCF file and the reach envelope planning reads off it.

Planning needs to know where the gripper can be: how far from the base centre (the telescoping
arm's range), how low and how high (the lift's range), and how big the base is (for the
occupancy grid). All of it is measured from the compiled MJCF -- joint ranges, the grip site at
the extremes, the base cylinder -- so changing ``assets/robot.xml`` changes planning with it.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

ROBOT_XML = Path(__file__).resolve().parent / "assets" / "robot.xml"

#: Joints the controller drives, each with a position servo of the same name.
BASE_JOINTS = ("base_x", "base_y", "base_yaw")
ARM_JOINTS = ("lift", "arm_ext", "wrist", "finger_l", "finger_r")


def use_egl() -> None:
    """Offscreen rendering through EGL (Mesa's software renderer on a machine without a GPU).

    MuJoCo reads ``MUJOCO_GL`` when it is first imported, so this runs before that import; a
    value the user set is kept.
    """
    os.environ.setdefault("MUJOCO_GL", "egl")
    os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])


@dataclass(frozen=True)
class Envelope:
    """Where the gripper's grip site can be, relative to the base frame (x forward, z up).

    ``reach_min``/``reach_max``: horizontal distance from the base centre, arm retracted and
    fully out. ``grip_z_min``/``grip_z_max``: height of the grip site, lift down and up.
    ``finger_open``: half the widest finger gap (largest half-width it can close around).
    ``palm_half_along``: half the palm's length along the fingers' line; the fingers' rails
    slide out of it, so the hand reaches ``finger half-gap + 2 * finger_pad`` each way when
    that is longer (:func:`tidyscene.sim.planning.hand_half`).
    """

    base_radius: float
    footprint_radius: float  # base or stowed hand, whichever sticks out further
    base_height: float
    robot_height: float
    reach_min: float
    reach_max: float
    grip_z_min: float
    grip_z_max: float
    lift_range: tuple[float, float]
    arm_range: tuple[float, float]
    finger_open: float
    finger_range: tuple[float, float]
    finger_pad: float
    finger_below_grip: float
    palm_half_along: float
    palm_half_across: float
    arm_above_grip: float


@lru_cache(maxsize=1)
def envelope() -> Envelope:
    use_egl()
    import mujoco
    import numpy as np

    m = mujoco.MjModel.from_xml_path(str(ROBOT_XML))
    d = mujoco.MjData(m)

    def qadr(name: str) -> int:
        return int(m.joint(name).qposadr[0])

    def grip_at(lift: float, ext: float) -> np.ndarray:
        d.qpos[:] = 0
        d.qpos[qadr("lift")] = lift
        d.qpos[qadr("arm_ext")] = ext
        mujoco.mj_kinematics(m, d)
        return d.site("grip").xpos.copy()

    lift = tuple(float(x) for x in m.joint("lift").range)
    arm = tuple(float(x) for x in m.joint("arm_ext").range)
    fingers = tuple(float(x) for x in m.joint("finger_l").range)
    lo, hi = grip_at(lift[0], arm[0]), grip_at(lift[1], arm[1])
    base = m.geom("base")
    mujoco.mj_kinematics(m, d)
    # widest gap: the finger bodies' x at rest (they close along the arm), less their half
    # thickness
    finger_x = float(abs(m.body("finger_l").pos[0]))
    pad = float(m.geom("finger_l").size[0])
    arm_above_grip = float(d.geom("arm").xpos[2] + m.geom("arm").size[2] - d.site("grip").xpos[2])
    grip_at(lift[1], arm[0])
    top = max(float(d.geom_xpos[g][2] + m.geom_rbound[g]) for g in range(m.ngeom))
    grip_at(lift[0], arm[0])
    # the stowed hand with its fingers wide open: palm, rails and fingers
    hand = max(float(np.hypot(abs(d.geom(n).xpos[0]) + m.geom(n).size[0],
                              abs(d.geom(n).xpos[1]) + m.geom(n).size[1]))
               for n in ("palm", "finger_l", "finger_r", "rail_l", "rail_r"))
    finger_below = float(d.site("grip").xpos[2] - (d.geom("finger_l").xpos[2]
                                                  - m.geom("finger_l").size[2]))
    return Envelope(
        base_radius=float(base.size[0]),
        footprint_radius=max(float(base.size[0]), hand),
        finger_below_grip=finger_below,
        base_height=float(d.geom("base").xpos[2] + base.size[1]),
        robot_height=top,
        reach_min=float(lo[0]),
        reach_max=float(hi[0]),
        grip_z_min=float(lo[2]),
        grip_z_max=float(hi[2]),
        lift_range=lift,  # type: ignore[arg-type]
        arm_range=arm,  # type: ignore[arg-type]
        finger_open=finger_x - pad,
        finger_range=fingers,  # type: ignore[arg-type]
        finger_pad=pad,
        palm_half_along=float(m.geom("palm").size[0]),
        palm_half_across=float(m.geom("palm").size[1]),
        arm_above_grip=arm_above_grip,
    )
