"""What the simulator needs of a plan beyond the checks every plan gets.

:func:`tidyscene.aeg.results.check_plan` is the one set of checks of a plan, for every command
that reads one (``load_plan``) and for a plan made in code: its scene's references, moves that
name existing objects, target receptacles, move nothing twice and agree with the scene about
where each object is. The simulator needs more of the scene: geometry (a box) for everything a
move touches, carriables as the things it picks up, a house of a plausible size (boxes in
metres) and a GL it can render with.
"""

from __future__ import annotations

from typing import Any

from tidyscene.errors import InputError
from tidyscene.scene.model import a_kind
from tidyscene.scene.plausible import check_plausible


def check_simulable(plan: Any, file: str | None = None) -> None:
    """Raise InputError (one line, exit 2) for a checked plan the simulator cannot carry out
    at all."""
    index = plan.aeg.index()
    for i, mv in enumerate(plan.moves):
        where = f"$.moves[{i}]"
        o, t = index[mv.object], index[mv.to]
        if o.type != "carriable":
            raise InputError(f"object {mv.object!r} is {a_kind(o.type)}, not a carriable", file,
                             f"{where}.object")
        for field, x in (("object", o), ("to", t)):
            if x.box is None:
                what = "object" if field == "object" else "target"
                raise InputError(f"{what} {x.id!r} has no box; the simulator needs its geometry",
                                 file, f"{where}.{field}")
    # the one plausibility check (scene.plausible), as before tidy: a house in millimetres
    # would make an occupancy grid (5 cm cells) of gigabytes
    check_plausible(plan.aeg, file, prefix="$.aeg")


def check_gl(video: bool) -> None:
    """MuJoCo starts under the chosen ``MUJOCO_GL`` (egl unless set), and with ``video`` it can
    render offscreen: one InputError (exit 2) before any work or any output, rather than a
    traceback after the run has made its folder."""
    import os
    import warnings

    from tidyscene.sim.robot import use_egl

    use_egl()
    gl = os.environ.get("MUJOCO_GL", "")
    hint = "unset it, or set MUJOCO_GL=egl (offscreen through EGL, no display needed)"
    with warnings.catch_warnings():  # glfw warns on stderr before it fails; the error says it
        warnings.simplefilter("ignore")
        try:
            import mujoco
        except Exception as e:  # an invalid value, or a GL library missing
            raise InputError(f"MuJoCo cannot start with MUJOCO_GL={gl!r} ({_first_line(e)}); "
                             f"{hint}", path="MUJOCO_GL") from None
        if not video:
            return
        try:
            model = mujoco.MjModel.from_xml_string(
                '<mujoco><worldbody><geom size="1"/></worldbody></mujoco>')
            mujoco.Renderer(model, 8, 8).close()
        except Exception as e:  # no display for glfw, no OSMesa library, no EGL device
            raise InputError(f"cannot render the video offscreen with MUJOCO_GL={gl!r} "
                             f"({_first_line(e)}); {hint}", path="--video") from None


def _first_line(e: BaseException) -> str:
    text = str(e).strip().splitlines()
    return f"{type(e).__name__}: {text[0]}" if text else type(e).__name__
