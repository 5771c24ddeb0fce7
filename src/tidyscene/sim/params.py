"""The simulator's tuning values, as one frozen object passed to the parts that read them.

habitat-lab passes a typed ``SimulatorConfig`` to the component that needs it (its grasp manager
reads ``hold_thresh`` from it); :class:`SimParams` is that shape here. The planner, the packing
raster, the servo controller, a move and the video recorder each read the fields they need from
the instance they were given, so a test or a benchmark can run with other values
(``dataclasses.replace(PARAMS, grasp_tol=0.05)``) without patching module globals.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SimParams:
    """Lengths in metres, speeds in m/s (rad/s for turning), times in seconds."""

    #: The grip site must be this close to the object's grasp point for the weld to switch on.
    grasp_tol: float = 0.03
    #: Height above the target's top at which the object's bottom is released.
    release_gap: float = 0.02
    #: Height above the grasp or release height at which the hand travels out and back ...
    approach: float = 0.12
    #: ... and the lowest it may skim when something hangs above (a wall cabinet over a counter).
    low_approach: float = 0.04
    #: How much lower than planned a carried object may hang (lift servo tolerance, the grasp
    #: offset within ``grasp_tol``): the swept volumes keep this much more room below it.
    carry_sag: float = 0.02
    #: How much wider (each side) than the object the fingers open to take it and let it go.
    open_margin: float = 0.025
    #: Room planning keeps around the hand's footprint and above the arm for the servos' errors:
    #: the base's yaw settles within 0.01 rad, a centimetre at the arm's full reach.
    hand_margin: float = 0.01
    #: At rest: linear and angular speed limits of a settled object.
    rest_speed: float = 0.02
    rest_spin: float = 0.3
    #: Servo speed limits: base, yaw (and wrist), lift, arm, fingers.
    drive_speed: float = 0.8
    turn_speed: float = 1.5
    lift_speed: float = 0.5
    arm_speed: float = 0.5
    finger_speed: float = 0.25
    #: How many of the plan's next-ranked receptacles a move may fall back to.
    fallback_choices: int = 2
    #: Control period: servo targets are updated this often.
    control_dt: float = 0.02
    #: Video: one frame per ``frame_dt`` of simulated time, played at ``fps`` (so 3x real time).
    frame_dt: float = 0.2
    fps: int = 15
    #: Free-space raster on a target's surface (per cell), the gaps kept to what is already
    #: there, to an open top's edges and to a container's panels, and how many candidate spots
    #: :func:`tidyscene.sim.packing.free_spots` offers at most.
    pack_res: float = 0.01
    pack_gap: float = 0.01
    edge_gap: float = 0.02
    panel_gap: float = 0.01
    pack_spots: int = 40
    #: On an open top too shallow for an object, how much of its own length may stick out over
    #: an edge (each side): a quarter, so at least half of it stands on the top.
    overhang: float = 0.25


#: The values every command runs with.
PARAMS = SimParams()
