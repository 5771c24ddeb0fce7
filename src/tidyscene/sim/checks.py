"""What the simulator needs of a plan beyond what every plan reader checks.

The plan loader checks a plan file for every command that reads one (its version, its scene's
references, moves that name existing objects and receptacles). The simulator needs more:
geometry for everything a move touches, and carriables as the things it picks up.
"""

from __future__ import annotations

from typing import Any

from tidyscene.errors import InputError
from tidyscene.scene.model import SceneGraph


def check_simulable(plan: Any, file: str | None = None) -> None:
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
