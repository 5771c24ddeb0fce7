"""TidyBot scenarios (Wu et al. 2023) -> scene graph + ground truth.

A scenario names a room, 2-5 receptacles, *seen* objects with their placements (the user's
examples) and *unseen* objects whose placements are the test. The scene graph holds:

* one room (``living room`` -> ``living_room_0``, category ``living_room``);
* the receptacles (type receptacle);
* every seen object, carriable, ``on`` the receptacle the user put it on, and the same placement
  as an example in the graph's ``preferences``: context a method learns the user's way from,
  never an object to move;
* every unseen object, carriable, ``on`` a neutral ``floor`` object of type "other". Putting the
  items to place somewhere keeps the graph uniform (every carriable has a current place, so
  detection and planning need no special case) while "other" keeps the floor out of the
  candidate receptacles. Their correct receptacle goes to the truth file only.

TidyBot has no geometry. Boxes are a synthetic layout -- receptacles in a row 1.5 m apart with
per-category sizes, items on top of their receptacle, the floor pile in front -- so plots and
area clustering work; every box says so in ``Box.source``. No ``near`` relations are derived
from this made-up layout.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from tidyscene.errors import InputError
from tidyscene.scene.importers.sizes import carriable_size, furniture_size
from tidyscene.scene.io import yaml_loader
from tidyscene.scene.model import (
    Box,
    Placement,
    Preferences,
    Relation,
    Room,
    SceneGraph,
    SceneObject,
)
from tidyscene.scene.relations import NEAR_DISTANCE
from tidyscene.scene.taxonomy import normalise
from tidyscene.scene.truth import Truth, TruthItem

FLOOR_ID = "floor"
_LAYOUT = "estimated: synthetic layout (TidyBot scenarios have no geometry), size from "
_KEYS = ("room", "receptacles", "seen_objects", "seen_placements", "unseen_objects",
         "unseen_placements")




def load_scenarios(path: str | Path) -> list[dict[str, Any]]:
    """The parsed scenario list, cached while the file is unchanged (YAML parsing is slow and
    benchmarks import the 96 scenarios one by one). Treat the result as read-only."""
    p = Path(path)
    if not p.exists():
        raise InputError("no such file", file=str(p))
    st = p.stat()
    return _load_cached(str(p), st.st_mtime_ns, st.st_size)


@lru_cache(maxsize=2)
def _load_cached(file: str, mtime_ns: int, size: int) -> list[dict[str, Any]]:
    p = Path(file)
    try:
        data = yaml.load(p.read_text(encoding="utf-8"), Loader=yaml_loader())  # noqa: S506 (safe)
    except yaml.YAMLError as e:
        raise InputError(f"invalid YAML: {str(e).splitlines()[0]}", file=file) from None
    except UnicodeDecodeError:
        raise InputError("not UTF-8 text", file=file) from None
    except OSError as e:
        raise InputError(f"cannot read: {e.strerror or e}", file=file) from None
    except RecursionError:
        raise InputError("YAML nested too deeply", file=file) from None
    if not isinstance(data, list) or not data:
        raise InputError("expected a non-empty list of scenarios", file=file, path="$")
    return data


def _names(s: dict, key: str, file: str, base: str) -> list[str]:
    v = s[key]
    if not isinstance(v, list) or not all(isinstance(x, str) and x.strip() for x in v):
        raise InputError("expected a list of names", file=file, path=f"{base}.{key}")
    return v


def _placements(s: dict, key: str, objs: list[str], recs: list[str], file: str,
                base: str) -> dict[str, str]:
    v = s[key]
    if not isinstance(v, list):
        raise InputError("expected a list of [object, receptacle] pairs", file=file,
                         path=f"{base}.{key}")
    out: dict[str, str] = {}
    for i, pair in enumerate(v):
        if not (isinstance(pair, list) and len(pair) == 2):
            raise InputError("expected an [object, receptacle] pair", file=file,
                             path=f"{base}.{key}[{i}]")
        o, r = pair
        if o not in objs:
            raise InputError(f"object {o!r} is not listed in the scenario", file=file,
                             path=f"{base}.{key}[{i}][0]")
        if r not in recs:
            raise InputError(f"receptacle {r!r} is not listed in the scenario", file=file,
                             path=f"{base}.{key}[{i}][1]")
        out[o] = r
    for o in objs:
        if o not in out:
            raise InputError(f"object {o!r} has no placement", file=file, path=f"{base}.{key}")
    return out


def import_scenario(path: str | Path, n: int, near_threshold: float = NEAR_DISTANCE
                    ) -> tuple[SceneGraph, Truth]:
    """Scenario ``n`` (0-based) of a TidyBot ``scenarios.yml``. ``near_threshold`` is unused
    (no geometry to measure) and accepted only so every importer has the same call shape."""
    from tidyscene.scene.io import model_errors

    with model_errors(str(path), f"$[{n}]"):
        return _import_scenario(path, n)


def _import_scenario(path: str | Path, n: int) -> tuple[SceneGraph, Truth]:
    file = str(path)
    data = load_scenarios(path)
    if not 0 <= n < len(data):
        raise InputError(f"scenario {n} is out of range (the file has scenarios "
                         f"0..{len(data) - 1})", file=file, path="$")
    s = data[n]
    base = f"$[{n}]"
    if not isinstance(s, dict):
        raise InputError(f"expected a mapping, got {type(s).__name__}", file=file, path=base)
    for k in _KEYS:
        if k not in s:
            raise InputError("required field is missing", file=file, path=f"{base}.{k}")
    if not isinstance(s["room"], str) or not s["room"].strip():
        raise InputError("expected a room name", file=file, path=f"{base}.room")
    recs = _names(s, "receptacles", file, base)
    seen = _names(s, "seen_objects", file, base)
    unseen = _names(s, "unseen_objects", file, base)
    seen_at = _placements(s, "seen_placements", seen, recs, file, base)
    unseen_at = _placements(s, "unseen_placements", unseen, recs, file, base)

    room_cat = normalise(s["room"])
    room = Room(id=f"{room_cat}_0", category=room_cat)
    ids: dict[str, str] = {}
    used = {FLOOR_ID}

    def new_id(name: str) -> str:
        base_id = normalise(name) or "object"
        oid, k = base_id, 1
        while oid in used:
            oid, k = f"{base_id}_{k}", k + 1
        used.add(oid)
        return oid

    objects: list[SceneObject] = []
    x = 0.0
    tops: dict[str, tuple[float, float, float]] = {}
    for r in recs:
        oid = ids[r] = new_id(r)
        ext, how = furniture_size(r)
        center = (x + ext[0] / 2, 0.0, ext[2] / 2)
        tops[oid] = (center[0], center[1], ext[2])
        x += ext[0] + 1.5
        objects.append(SceneObject(id=oid, category=normalise(r), room=room.id,
                                   type="receptacle",
                                   box=Box(center=center, extent=ext, source=_LAYOUT + how),
                                   attributes={"name": r}))
    floor_center = (x / 2, -2.0, 0.0)
    objects.append(SceneObject(
        id=FLOOR_ID, category="floor", room=room.id, type="other",
        box=Box(center=floor_center, extent=(1.0, 1.0, 0.0),
                source="estimated: synthetic layout, the pile of items to put away"),
        attributes={"name": "floor", "role": "where the items to put away lie"}))
    tops[FLOOR_ID] = (floor_center[0], floor_center[1], 0.0)

    relations: list[Relation] = []
    items: list[TruthItem] = []
    examples: list[Placement] = []
    stack: dict[str, int] = {}
    for names, placed, role in ((seen, seen_at, "seen"), (unseen, unseen_at, "unseen")):
        for o in names:
            oid = ids[o] = new_id(o)
            under = ids[placed[o]] if role == "seen" else FLOOR_ID
            ext, how = carriable_size(o)
            cx, cy, top = tops[under]
            k = stack.get(under, 0)
            stack[under] = k + 1
            center = (cx + 0.25 * (k % 4 - 1.5), cy + 0.25 * (k // 4), top + ext[2] / 2)
            objects.append(SceneObject(id=oid, category=normalise(o), room=room.id,
                                       type="carriable",
                                       box=Box(center=center, extent=ext, source=_LAYOUT + how),
                                       attributes={"name": o, "tidybot": role}))
            relations.append(Relation(kind="on", source=oid, target=under))
            relations.append(Relation(kind="support", source=under, target=oid))
            if role == "seen":
                examples.append(Placement(object=o, receptacle=under, object_id=oid))
            else:
                items.append(TruthItem(object=oid, start=FLOOR_ID,
                                       correct=[ids[unseen_at[o]]], misplaced=True))
    tags = s.get("tags") if isinstance(s.get("tags"), list) else []
    name = f"tidybot_{n}"
    src = {"kind": "tidybot", "file": Path(file).name, "scenario": n, "tags": tags,
           "unseen_on": FLOOR_ID, "boxes": "synthetic layout; see each Box.source"}
    meta = {"annotator_notes": s.get("annotator_notes")} if s.get("annotator_notes") else {}
    g = SceneGraph(name=name, source=src, rooms=[room], objects=objects, relations=relations,
                   preferences=Preferences(examples=examples), meta=meta)
    truth = Truth(scene=name, source=src, items=items)
    return g, truth
