"""ConceptGraphs-style JSON (Gu et al. 2023) -> scene graph.

Accepted layout (the fields ConceptGraphs writes for its objects and LLM-proposed edges)::

    {"objects": [ {"id": 0, "object_tag": "mug", "caption": "a white mug",
                   "bbox_center": [x, y, z], "bbox_extent": [dx, dy, dz],
                   "room": "kitchen_0"?}, ... ],          # or a mapping name -> object
     "edges":   [ {"object1": {"id": 0}, "object2": {"id": 3},
                   "object_relation": "a on b", "reason": "..."},
                  {"source": 0, "target": 3, "relationship": "next to"}, ... ]}

* ids become strings; ``object_tag`` (or ``class_name``) is the category; the caption and other
  scalar fields are kept in ``attributes``; the taxonomy gives the rearrangement type.
* boxes are axis-aligned (ConceptGraphs' ``bbox_extent``), coordinates taken as metres, z up.
* edges: ``a on b`` / ``a in b`` -> a on b; ``b on a`` / ``b in a`` -> b on a; ``none of
  these`` is dropped; any other text is a ``semantic`` edge carrying that text.
* near / on / support are also inferred from the boxes (the paper's rules).
* objects name a room with ``room``; without one, all objects go into one room ``room_0``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from tidyscene.errors import InputError
from tidyscene.scene.io import complete_relations, model_errors, read_json
from tidyscene.scene.model import Box, Relation, Room, SceneGraph, SceneObject
from tidyscene.scene.relations import NEAR_DISTANCE, infer_relations
from tidyscene.scene.taxonomy import normalise, rearrangement_type

_ON = {"a on b": (0, 1), "a in b": (0, 1), "b on a": (1, 0), "b in a": (1, 0)}


def _vec3(v: Any, file: str, path: str, nonneg: bool = False) -> tuple[float, float, float]:
    if not (isinstance(v, list) and len(v) == 3
            and all(isinstance(x, int | float) and not isinstance(x, bool) for x in v)):
        raise InputError("expected 3 numbers", file=file, path=path)
    if not all(math.isfinite(x) for x in v):
        raise InputError("must be finite numbers", file=file, path=path)
    if nonneg and any(x < 0 for x in v):
        raise InputError("extents must be >= 0", file=file, path=path)
    return (float(v[0]), float(v[1]), float(v[2]))


def _ref(v: Any) -> str | None:
    if isinstance(v, dict):
        v = v.get("id")
    if isinstance(v, bool) or not isinstance(v, int | str):
        return None
    return str(v)


def import_file(path: str | Path, near_threshold: float = NEAR_DISTANCE) -> SceneGraph:
    file = str(path)
    data = read_json(path)
    if not isinstance(data, dict):
        raise InputError(f"expected a JSON object, got {type(data).__name__}", file=file,
                         path="$")
    raw = data.get("objects")
    if isinstance(raw, dict):
        entries = [(f"$.objects.{k}", {"id": k, **v} if isinstance(v, dict) and "id" not in v
                    else v) for k, v in raw.items()]
    elif isinstance(raw, list):
        entries = [(f"$.objects[{i}]", v) for i, v in enumerate(raw)]
    else:
        raise InputError("required field 'objects' (a list or mapping) is missing", file=file,
                         path="$.objects")
    objects: list[SceneObject] = []
    rooms: dict[str, Room] = {}
    seen: set[str] = set()
    for i, (p, o) in enumerate(entries):
        if not isinstance(o, dict):
            raise InputError(f"expected an object, got {type(o).__name__}", file=file, path=p)
        oid = _ref(o.get("id", i))
        if oid is None:
            raise InputError("id must be a number or string", file=file, path=f"{p}.id")
        if oid in seen:
            raise InputError(f"duplicate object id {oid!r}", file=file, path=f"{p}.id")
        seen.add(oid)
        cat = o.get("object_tag", o.get("class_name"))
        if not isinstance(cat, str) or not cat.strip():
            raise InputError("required field 'object_tag' (a non-empty string) is missing",
                             file=file, path=f"{p}.object_tag")
        for k in ("bbox_center", "bbox_extent"):
            if k not in o:
                raise InputError("required field is missing", file=file, path=f"{p}.{k}")
        center = _vec3(o["bbox_center"], file, f"{p}.bbox_center")
        extent = _vec3(o["bbox_extent"], file, f"{p}.bbox_extent", nonneg=True)
        room = o.get("room")
        if room is not None and not (isinstance(room, str) and room):
            raise InputError("room must be a non-empty string", file=file, path=f"{p}.room")
        room = room or "room_0"
        if room not in rooms:
            head, _, tail = room.rpartition("_")
            with model_errors(file, f"{p}.room"):
                rooms[room] = Room(id=room, category=head if tail.isdigit() and head else room)
        attrs = {k: v for k, v in o.items()
                 if k not in ("id", "object_tag", "class_name", "bbox_center", "bbox_extent",
                              "room") and isinstance(v, str | int | float | bool)}
        with model_errors(file, p):
            objects.append(SceneObject(id=oid, category=normalise(cat), room=room,
                                       type=rearrangement_type(cat),
                                       box=Box(center=center, extent=extent), attributes=attrs))

    relations = list(infer_relations(objects, near_threshold))
    edges = data.get("edges", data.get("relations", []))
    if not isinstance(edges, list):
        raise InputError("expected a list of edges", file=file, path="$.edges")
    for i, e in enumerate(edges):
        p = f"$.edges[{i}]"
        if not isinstance(e, dict):
            raise InputError(f"expected an object, got {type(e).__name__}", file=file, path=p)
        a = _ref(e.get("object1", e.get("source")))
        b = _ref(e.get("object2", e.get("target")))
        for end, v in (("object1", a), ("object2", b)):
            if v is None:
                raise InputError("edge end is missing (object1/object2 or source/target)",
                                 file=file, path=f"{p}.{end}")
            if v not in seen:
                raise InputError(f"edge to unknown object id {v!r}", file=file,
                                 path=f"{p}.{end}")
        text = e.get("object_relation", e.get("relationship", e.get("relation")))
        if not isinstance(text, str) or not text.strip():
            raise InputError("edge has no relation text", file=file, path=f"{p}.object_relation")
        t = text.strip().lower()
        if a == b or t in ("none of these", "none"):
            continue
        if t in _ON:
            up, lo = (a, b) if _ON[t] == (0, 1) else (b, a)
            relations.append(Relation(kind="on", source=up, target=lo))
        else:
            relations.append(Relation(kind="semantic", source=a, target=b, text=text.strip()))
    uniq: dict[tuple[str, str, str, str | None], Relation] = {}
    for r in relations:
        uniq.setdefault((r.kind, r.source, r.target, r.text), r)
    g = SceneGraph(name=Path(file).name.split(".")[0], source={"kind": "conceptgraphs",
                   "file": Path(file).name, "near_threshold": near_threshold},
                   rooms=list(rooms.values()), objects=objects, relations=list(uniq.values()))
    return complete_relations(g)
