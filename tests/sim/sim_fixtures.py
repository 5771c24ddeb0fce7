"""A small house for the simulator tests: two tables, a shelf, a tall cabinet and a cup."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from tidyscene.aeg.results import Move, Plan
from tidyscene.scene.model import Box, Relation, Room, SceneGraph, SceneObject


def _obj(oid: str, cat: str, kind: str, center, extent) -> SceneObject:
    return SceneObject(id=oid, category=cat, room="kitchen_0", type=kind,
                       box=Box(center=center, extent=extent))


def small_scene() -> SceneGraph:
    """Tables 3 m apart in a 5 x 4 m room, a cup and a book on the first one."""
    objects = [
        _obj("table_a", "table", "receptacle", (1.0, 1.0, 0.375), (1.0, 0.6, 0.75)),
        _obj("table_b", "table", "receptacle", (4.0, 3.0, 0.375), (1.0, 0.6, 0.75)),
        _obj("counter", "counter", "receptacle", (4.2, 0.6, 0.45), (1.2, 0.6, 0.9)),
        # a wall cabinet: its top is out of reach, so it is built as an open container
        _obj("wall_cabinet", "top_cabinet", "receptacle", (4.35, 0.6, 1.9), (0.3, 0.9, 0.7)),
        _obj("plant", "plant", "other", (0.3, 3.6, 0.45), (0.4, 0.4, 0.9)),
        _obj("cup", "cup", "carriable", (0.9, 1.0, 0.80), (0.09, 0.09, 0.1)),
        _obj("book", "book", "carriable", (1.2, 1.1, 0.765), (0.16, 0.24, 0.03)),
    ]
    rels = []
    for c in ("cup", "book"):
        rels += [Relation(kind="on", source=c, target="table_a"),
                 Relation(kind="support", source="table_a", target=c)]
    return SceneGraph(name="small", rooms=[Room(id="kitchen_0", category="kitchen")],
                      objects=objects, relations=rels, source={"near_threshold": 1.0})


def plan_for(moves: list[tuple[str, str]], scene: SceneGraph | None = None) -> Plan:
    g = scene or small_scene()
    return Plan(aeg=g, judgements=[], moves=[
        Move(object=o, to=t, ranking=[t], **{"from": g.support_of(o)}) for o, t in moves])


ROOT = Path(__file__).resolve().parents[2]
#: The installed console script, next to the test interpreter; PYTHONPATH puts this checkout's
#: src first, so it runs the code under test.
EXE = Path(sys.executable).parent / "tidyscene"


def cli_env(**extra: str | None) -> dict[str, str]:
    """The environment of a console-script run: this checkout's code, EGL, one thread; a None
    value removes a variable."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src") + os.pathsep
           + os.environ.get("PYTHONPATH", ""), "MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl",
           "TIDYSCENE_THREADS": "1", "OMP_NUM_THREADS": "1", "COLUMNS": "200"}
    for k, v in extra.items():
        if v is None:
            env.pop(k, None)
        else:
            env[k] = v
    return env


def run_cli(*args, env: dict[str, str] | None = None, timeout: float = 900,
            **popen) -> subprocess.CompletedProcess:
    """``tidyscene ARGS`` through the installed console script, output captured."""
    return subprocess.run([str(EXE), *map(str, args)], capture_output=True, text=True,
                          env=env or cli_env(), timeout=timeout, **popen)
