"""Reading what the pictures draw: a scene graph, an AEG, or a plan, told apart by ``format``."""

from __future__ import annotations

from pathlib import Path

from tidyscene.aeg.results import PLAN_FORMAT, Plan, plan_from_data
from tidyscene.errors import InputError
from tidyscene.scene.io import read_json, scene_from_data
from tidyscene.scene.model import FORMAT, SceneGraph


def load_drawable(path: str | Path) -> SceneGraph | Plan:
    """A scene/AEG file or a plan file; anything else is an InputError naming ``$.format``."""
    file = str(path)
    data = read_json(path)
    if not isinstance(data, dict):
        raise InputError(f"expected a JSON object, got {type(data).__name__}", file=file, path="$")
    fmt = data.get("format")
    if fmt == PLAN_FORMAT:
        return plan_from_data(data, file)
    if fmt == FORMAT:
        return scene_from_data(data, file)
    raise InputError(f"'format' must be {FORMAT!r} or {PLAN_FORMAT!r} (got {fmt!r})",
                     file=file, path="$.format")
