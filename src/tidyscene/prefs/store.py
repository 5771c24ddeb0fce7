"""Preferences as data: read a preferences file, add it to a scene, record a correction.

A preferences file (YAML or JSON) holds the same section as the scene file::

    examples:
      - {object: toy car, receptacle: storage_box}
      - {object: banana, receptacle: coffee_table}
    rules:
      - Toys go in the storage box, fruit on the coffee table.

(``format: tidyscene.preferences`` and ``version: 1`` may head it.) Receptacles are named by
their id in the scene the file is used with; an unknown id, a wrong type or a missing field is
one :class:`~tidyscene.errors.InputError` naming the file and the field.

A correction (``tidyscene prefer``) is a :class:`Placement` with ``source="correction"``: it
replaces any earlier statement about the same object, and the scene file is rewritten
atomically under its lock, so an interrupted write never loses what the user taught before and
two corrections taught at once are both kept.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tidyscene.errors import InputError
from tidyscene.scene.model import Placement, Preferences, SceneGraph, a_kind

PREFS_FORMAT = "tidyscene.preferences"
PREFS_VERSION = 1


def read_preferences_data(path: str | Path) -> Any:
    """The parsed file: JSON (``.json``, optionally gzipped) or YAML (anything else)."""
    from tidyscene.scene.io import read_json, read_yaml

    p = Path(path)
    if p.suffix in (".json", ".gz"):
        return read_json(p)
    data = read_yaml(p, "a YAML or JSON file")
    if data is None:
        raise InputError("empty file", file=str(p))
    return data


def preferences_from_data(data: Any, file: str | None = None) -> Preferences:
    """Validate the section (types and fields); receptacle ids are checked against a scene
    by :func:`add_preferences`."""
    from tidyscene.scene.io import validate_model

    if not isinstance(data, dict):
        raise InputError(f"expected a mapping with 'examples' and/or 'rules', got "
                         f"{type(data).__name__}", file=file, path="$")
    data = dict(data)
    fmt = data.pop("format", PREFS_FORMAT)
    if fmt != PREFS_FORMAT:
        raise InputError(f"'format' must be {PREFS_FORMAT!r} (got {fmt!r})", file=file,
                         path="$.format")
    ver = data.pop("version", PREFS_VERSION)
    if ver != PREFS_VERSION:
        raise InputError(f"unsupported preferences version {ver!r}; this tidyscene reads "
                         f"version {PREFS_VERSION}", file=file, path="$.version")
    return validate_model(Preferences, data, file)


def load_preferences(path: str | Path) -> Preferences:
    return preferences_from_data(read_preferences_data(path), file=str(path))


def add_preferences(g: SceneGraph, prefs: Preferences, file: str | None = None) -> SceneGraph:
    """``g`` with ``prefs`` added after its own (a later statement about the same object wins
    where judges look objects up); raises InputError if ``prefs`` names what ``g`` lacks."""
    from tidyscene.scene.io import check_preferences

    check_preferences(g.model_copy(update={"preferences": prefs}), file, base="$")
    merged = Preferences(
        examples=[*g.preferences.examples, *prefs.examples],
        rules=[*g.preferences.rules, *[r for r in prefs.rules if r not in g.preferences.rules]],
    )
    return g.model_copy(update={"preferences": merged})


def object_words(g: SceneGraph, oid: str) -> str:
    """How an example names a scene object: the importer's own name, else the category."""
    o = g.obj(oid)
    return str(o.attributes.get("name") or o.category.replace("_", " "))


def resolve_receptacle(g: SceneGraph, ref: str) -> str:
    """A receptacle id from an id or a unique name ('coffee table' -> 'coffee_table')."""
    index = g.index()
    if ref in index:
        if index[ref].type != "receptacle":
            raise InputError(f"{ref!r} is {a_kind(index[ref].type)}, not a receptacle")
        return ref
    recs = g.receptacles
    hits = [r.id for r in recs if ref.strip().lower() in (r.name.lower(), object_words(g, r.id)
                                                          .lower())]
    if len(hits) == 1:
        return hits[0]
    if len(hits) > 1:
        raise InputError(f"receptacle {ref!r} is ambiguous: {', '.join(hits)}; give the id")
    known = ", ".join(sorted(r.id for r in recs)[:12])
    raise InputError(f"unknown receptacle {ref!r} (receptacles: {known or 'none'})")


def prefer(g: SceneGraph, obj: str, receptacle: str) -> SceneGraph:
    """``g`` taught that ``obj`` -- an object id of the scene, or an object in words -- and
    objects like it belong on ``receptacle`` (an id or a unique receptacle name).

    Earlier statements about the same object (same id, or same words) are replaced: the
    latest correction is what the user means now.
    """
    rid = resolve_receptacle(g, receptacle)
    index = g.index()
    if obj in index:
        if index[obj].type != "carriable":
            raise InputError(f"{obj!r} is {a_kind(index[obj].type)}; only carriables move")
        new = Placement(object=object_words(g, obj), receptacle=rid, object_id=obj,
                        source="correction")
    else:
        if not obj.strip():
            raise InputError("the object is empty: give an object id or words such as 'mug'")
        new = Placement(object=obj, receptacle=rid, source="correction")
    key = new.object.lower()
    kept = [
        e for e in g.preferences.examples
        if not ((new.object_id and e.object_id == new.object_id)
                or (not new.object_id and not e.object_id and e.object.lower() == key))
    ]
    prefs = g.preferences.model_copy(update={"examples": [*kept, new]})
    return g.model_copy(update={"preferences": prefs})


def prefer_file(path: str | Path, obj: str, receptacle: str) -> SceneGraph:
    """:func:`prefer` on a scene file, written back atomically; returns the new graph.

    The read and the write hold the file's lock (:func:`tidyscene.outputs.locked`), so
    corrections taught at the same time by several processes are all kept."""
    from tidyscene.outputs import locked
    from tidyscene.scene.io import load_scene, save_scene

    with locked(path):
        g = prefer(load_scene(path), obj, receptacle)
        save_scene(g, path)
    return g


def carry_corrections(old: SceneGraph, new: SceneGraph, file: str | None = None) -> SceneGraph:
    """``new`` (a fresh import) with the corrections the user taught ``old`` (the file it
    replaces), so a re-import never loses them. A correction that names a receptacle or object
    the new import lacks is an InputError: dropping it silently would lose what was taught."""
    taught = [e for e in old.preferences.examples if e.source == "correction"]
    if not taught and not old.preferences.rules:
        return new
    index = new.index()
    for e in taught:
        for ref in (e.receptacle, e.object_id):
            if ref is not None and ref not in index:
                raise InputError(
                    f"it holds a correction ({e.object!r} -> {e.receptacle!r}) that names "
                    f"{ref!r}, which the new import lacks; write to another file, or remove "
                    "the correction first", file=file)
    keys = {(e.object_id or e.object.lower()) for e in taught}
    own = [e for e in new.preferences.examples if (e.object_id or e.object.lower()) not in keys]
    rules = [*new.preferences.rules,
             *[r for r in old.preferences.rules if r not in new.preferences.rules]]
    prefs = Preferences(examples=[*own, *taught], rules=rules)
    from tidyscene.scene.io import check_preferences

    out = new.model_copy(update={"preferences": prefs})
    check_preferences(out, file)
    return out
