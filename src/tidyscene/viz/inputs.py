"""Reading what the pictures draw: a scene graph, an AEG, or a plan, told apart by ``format``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tidyscene.aeg.results import PLAN_FORMAT, PLAN_VERSION, Plan
from tidyscene.errors import InputError
from tidyscene.scene.io import (
    check_references,
    complete_relations,
    read_json,
    scene_from_data,
    validate_model,
)
from tidyscene.scene.model import FORMAT, SceneGraph


def plan_from_data(data: Any, file: str | None = None) -> Plan:
    """Validate a plan: fields, its AEG's references, and moves that can be carried out.

    Every move names existing objects, targets a receptacle, never an object onto itself, and
    no object is moved twice -- what ``apply`` needs to write a scene ``graph check`` accepts.
    """
    if not isinstance(data, dict):
        raise InputError(f"expected a JSON object, got {type(data).__name__}", file=file, path="$")
    ver = data.get("version")
    if type(ver) is not int or ver != PLAN_VERSION:  # ``true == 1`` in Python
        raise InputError(f"unsupported plan version {data.get('version')!r}; this tidyscene "
                         f"reads version {PLAN_VERSION}", file=file, path="$.version")
    aeg = data.get("aeg")
    if isinstance(aeg, dict) and aeg.get("format") != FORMAT:
        raise InputError(f"'format' must be {FORMAT!r} (got {aeg.get('format')!r})",
                         file=file, path="$.aeg.format")
    plan = validate_model(Plan, data, file)
    try:
        check_references(plan.aeg, file)
    except InputError as e:  # re-anchor the paths inside the plan
        raise InputError.combine([
            InputError(x.problem, file=file, path="$.aeg" + (x.path or "$")[1:])
            for x in e.problems
        ]) from None
    ids = plan.aeg.index()
    for i, j in enumerate(plan.judgements):
        if j.object not in ids:
            raise InputError(f"unknown object id {j.object!r}", file=file,
                             path=f"$.judgements[{i}].object")
    moved: dict[str, int] = {}
    for i, m in enumerate(plan.moves):
        for field, oid in (("object", m.object), ("to", m.to)):
            if oid not in ids:
                raise InputError(f"unknown object id {oid!r}", file=file,
                                 path=f"$.moves[{i}].{field}")
        if m.object == m.to:
            raise InputError(f"moves {m.object!r} onto itself", file=file, path=f"$.moves[{i}]")
        if m.object in moved:  # done twice, the object would end up on two receptacles
            raise InputError(f"moves {m.object!r} twice (first at $.moves[{moved[m.object]}])",
                             file=file, path=f"$.moves[{i}]")
        moved[m.object] = i
        if ids[m.to].type != "receptacle":
            raise InputError(f"target {m.to!r} is not a receptacle ({ids[m.to].type})",
                             file=file, path=f"$.moves[{i}].to")
    return plan.model_copy(update={"aeg": complete_relations(plan.aeg)})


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


def load_plan(path: str | Path) -> Plan:
    file = str(path)
    data = read_json(path)
    fmt = data.get("format") if isinstance(data, dict) else None
    if fmt != PLAN_FORMAT:
        hint = " (a scene graph: make a plan with `tidyscene tidy` first)" if fmt == FORMAT else ""
        raise InputError(f"not a plan file: 'format' must be {PLAN_FORMAT!r} (got {fmt!r}){hint}",
                         file=file, path="$.format")
    return plan_from_data(data, file)
