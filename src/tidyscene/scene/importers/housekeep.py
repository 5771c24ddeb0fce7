"""Housekeep episodes (Kant et al. 2022) -> scene graph + ground truth.

An episode file (``{"episodes": [...]}``, usually gzipped) describes one iGibson house and many
episodes of misplaced objects in it. What each episode field becomes:

* ``recs_keys`` like ``kitchen_0-counter_3.urdf``: the prefix before ``-`` is the room
  (``kitchen_0`` of category ``kitchen``; ``None`` means the item belongs to no room, typical for
  doors and windows); the rest without ``.urdf`` is the object id. ``recs_cats`` gives the
  category; the taxonomy decides receptacle vs "other" (door, mirror, picture, plant, ...).
* ``objs_keys`` / ``objs_cats``: the carriables.
* ``start_matrix`` / ``end_matrix``: receptacle x object 0/1 matrices (rows = ``recs_keys``,
  columns = ``objs_keys``, checked against both lengths). A carriable is ``on`` the receptacle
  of its start entry and belongs on any receptacle of its end entries (truth file).
* positions are Habitat y-up ``(x, y, z)``; tidyscene is z-up: ``(x, -z, y)``.

Boxes: the file has positions, no sizes. A receptacle's footprint comes from its
``recs_packers`` rectangle (the planar packing area Housekeep places objects in, world axis
aligned and centred on the receptacle -- checked on the bundled scenes); its height, and the
whole box of carriables, come from the per-category table in
:mod:`tidyscene.scene.importers.sizes`. ``Box.source`` says which, per object.

Where the box sits in height (:data:`POSITION_ANCHOR`, :data:`MEASURED_HEIGHT`), measured on
the five shipped episode files (docs/sim.md, "Heights"): a receptacle's ``recs_pos`` is the
centre of its iGibson model's box (objects that start on a table, cabinet, sink, toilet, fridge
... rest at about twice its y), except for chests and stools, whose position is their bottom (y
0.00-0.01, the floor). Counters are boards: the objects that start on one rest 2-3 cm above its
position whatever its height (0.86 to 2.01 m), and some stand 0.35-0.44 m above another counter
of the same footprint or on a wall over a toilet, so a counter is a 5 cm board centred at its
position, not a 0.9 m block (which floated 0.45 m too high when centred there). A carriable's
``objs_pos`` is its centre (on a carpet a fork's y is 1 cm above the carpet's, a tennis ball's
its radius), so the carriable's box is centred there.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from tidyscene.errors import InputError
from tidyscene.scene.importers.sizes import carriable_size, furniture_size
from tidyscene.scene.io import read_json
from tidyscene.scene.model import Box, Relation, Room, SceneGraph, SceneObject
from tidyscene.scene.relations import NEAR_DISTANCE, BoxArrays, near_pairs
from tidyscene.scene.taxonomy import normalise, rearrangement_type
from tidyscene.scene.truth import Truth, TruthItem

#: What the y of a receptacle's ``recs_pos`` marks, by category (then head noun); any other
#: category: the centre of its box. Measured on the shipped episodes (see the module docstring).
POSITION_ANCHOR: dict[str, str] = {"chest": "bottom", "stool": "bottom"}

#: Heights measured on the shipped episodes (median of where the objects that start there rest:
#: their y minus their own half-height, from the size table or, for balls, their radius), used
#: instead of the by-eye table. Chests 0.25 m (148 starts on 3 chests, 0.18-0.30 each) and the one
#: stool 0.20 m (36 starts) stand at their position, which is the floor; the table's 0.8 / 0.6
#: would bury what starts on them. Counters: objects rest 2.5 cm above the position (balls of
#: known radius: 0.019-0.033 m on the 4 counters that have them; size table: +0.01, 1545 starts),
#: so the board is 5 cm thick, centred there.
MEASURED_HEIGHT: dict[str, float] = {"chest": 0.25, "stool": 0.20, "counter": 0.05}

_ANCHOR_WHY = {
    "bottom": "its bottom at the episode's position (Housekeep's position of a {c} is on the "
              "floor), the box above it",
    "centre": "centred at the episode's position (Housekeep's receptacle positions are the "
              "centres of their models' boxes, measured where objects start on them)",
}

REQUIRED = ("objs_keys", "objs_cats", "objs_pos", "recs_keys", "recs_cats", "recs_pos",
            "start_matrix", "end_matrix")


def habitat_to_zup(p: Any) -> tuple[float, float, float]:
    x, y, z = (float(v) for v in p)
    return (x, -z, y)


def room_of_key(key: str) -> tuple[str | None, str]:
    """``'kitchen_0-counter_3.urdf'`` -> ``('kitchen_0', 'counter_3')``; ``None-`` -> no room."""
    room, sep, rest = key.partition("-")
    if not sep:
        room, rest = "None", key
    return (None if room in ("None", "") else room), rest.removesuffix(".urdf")


def position_anchor(category: str) -> str:
    """``'bottom'`` or ``'centre'``: what a receptacle's position marks."""
    return _by_category(POSITION_ANCHOR, category) or "centre"


def _by_category(table: dict[str, Any], category: str) -> Any:
    """``table``'s entry for the normalised category, else for its head noun, else None."""
    c = normalise(category)
    return table.get(c, table.get(c.rsplit("_", 1)[-1]))


def receptacle_center(pos: Any, category: str, height: float) -> tuple[float, float, float]:
    """The z-up centre of a receptacle's box of ``height`` from its Habitat position."""
    x, y, z = habitat_to_zup(pos)
    if position_anchor(category) == "bottom":
        z += height / 2
    return (x, y, z)


def room_category(room_id: str) -> str:
    """``'living_room_0'`` -> ``'living_room'``."""
    head, sep, tail = room_id.rpartition("_")
    return head if sep and tail.isdigit() else room_id


def read_episodes(path: str | Path) -> Any:
    """The parsed episode file, cached while the file is unchanged: files hold up to 1,000
    episodes (2 MB gzipped, ~2 s to parse) and benchmarks import them one by one. Treat the
    result as read-only."""
    p = Path(path)
    try:
        st = p.stat()
    except OSError:
        return read_json(p)  # raises the InputError for a missing/unreadable file
    return _read_cached(str(p), st.st_mtime_ns, st.st_size)


@lru_cache(maxsize=2)
def _read_cached(path: str, mtime_ns: int, size: int) -> Any:
    return read_json(path)


def _episode(data: Any, episode: int, file: str) -> dict[str, Any]:
    if not isinstance(data, dict):
        raise InputError(f"expected a JSON object with 'episodes', got {type(data).__name__}",
                         file=file, path="$")
    eps = data.get("episodes")
    if not isinstance(eps, list):
        raise InputError("required field 'episodes' (a list) is missing", file=file,
                         path="$.episodes")
    if not eps:
        raise InputError("the file has no episodes", file=file, path="$.episodes")
    if not 0 <= episode < len(eps):
        raise InputError(f"episode {episode} is out of range (the file has episodes "
                         f"0..{len(eps) - 1})", file=file, path="$.episodes")
    return eps[episode]


def _check_episode(ep: Any, base: str, file: str) -> dict[str, Any]:
    if not isinstance(ep, dict):
        raise InputError(f"expected an object, got {type(ep).__name__}", file=file, path=base)
    for k in REQUIRED:
        if k not in ep:
            raise InputError("required field is missing", file=file, path=f"{base}.{k}")
    return ep


def _check_list(ep: dict, key: str, n: int, file: str, base: str, item: str) -> list:
    v = ep[key]
    if not isinstance(v, list):
        raise InputError(f"expected a list, got {type(v).__name__}", file=file,
                         path=f"{base}.{key}")
    if len(v) != n:
        raise InputError(f"has {len(v)} entries, expected {n} (one per {item})", file=file,
                         path=f"{base}.{key}")
    for i, x in enumerate(v):
        if key.endswith("_pos"):
            ok = (isinstance(x, list) and len(x) == 3
                  and all(isinstance(c, int | float) and np.isfinite(c) for c in x))
            if not ok:
                raise InputError("expected 3 finite numbers", file=file,
                                 path=f"{base}.{key}[{i}]")
        elif not isinstance(x, str) or not x:
            raise InputError(f"expected a non-empty string, got {x!r:.40}", file=file,
                             path=f"{base}.{key}[{i}]")
    return v


def _matrix(ep: dict, key: str, n_recs: int, n_objs: int, file: str, base: str) -> np.ndarray:
    try:
        m = np.asarray(ep[key], dtype=float)
    except (TypeError, ValueError):
        raise InputError("expected a matrix of numbers", file=file, path=f"{base}.{key}") from None
    if m.shape != (n_recs, n_objs):
        raise InputError(f"has shape {m.shape}, expected ({n_recs}, {n_objs}) "
                         "(receptacles x objects)", file=file, path=f"{base}.{key}")
    if not np.isfinite(m).all():
        raise InputError("contains non-finite values", file=file, path=f"{base}.{key}")
    return m


def import_episode(
    path: str | Path, episode: int, near_threshold: float = NEAR_DISTANCE
) -> tuple[SceneGraph, Truth]:
    """Read episode ``episode`` (0-based index into ``episodes``) of a Housekeep file."""
    file = str(path)
    ep = _episode(read_episodes(path), episode, file)
    return import_episode_data(ep, episode, file, near_threshold)


def import_episode_data(
    ep: Any, episode: int, file: str, near_threshold: float = 1.0
) -> tuple[SceneGraph, Truth]:
    """One already-parsed episode dict; errors name ``file`` and ``$.episodes[episode]``.

    Benchmarks parse a file once and import its episodes one by one through this, so a broken
    episode is reported in the user's file, at its own index.
    """
    from tidyscene.scene.io import model_errors

    base = f"$.episodes[{episode}]"
    with model_errors(file, base):
        return _import(_check_episode(ep, base, file), episode, file, near_threshold, base)


def _import(
    ep: dict[str, Any], episode: int, file: str, near_threshold: float, base: str
) -> tuple[SceneGraph, Truth]:
    recs_keys = ep["recs_keys"]
    if not isinstance(recs_keys, list):
        raise InputError("expected a list", file=file, path=f"{base}.recs_keys")
    objs_keys = ep["objs_keys"]
    if not isinstance(objs_keys, list):
        raise InputError("expected a list", file=file, path=f"{base}.objs_keys")
    nr, no = len(recs_keys), len(objs_keys)
    for key, n, item in (("recs_keys", nr, "receptacle"), ("recs_cats", nr, "receptacle"),
                         ("recs_pos", nr, "receptacle"), ("objs_keys", no, "object"),
                         ("objs_cats", no, "object"), ("objs_pos", no, "object")):
        _check_list(ep, key, n, file, base, item)
    start = _matrix(ep, "start_matrix", nr, no, file, base)
    end = _matrix(ep, "end_matrix", nr, no, file, base)
    packers = ep.get("recs_packers") if isinstance(ep.get("recs_packers"), dict) else {}

    rooms: dict[str, Room] = {}
    objects: list[SceneObject] = []
    rec_ids: list[str] = []
    seen: dict[str, str] = {}
    for i, (key, cat, pos) in enumerate(zip(recs_keys, ep["recs_cats"], ep["recs_pos"],
                                            strict=True)):
        room, oid = room_of_key(key)
        if oid in seen:
            raise InputError(f"duplicate receptacle id {oid!r} (also from {seen[oid]!r})",
                             file=file, path=f"{base}.recs_keys[{i}]")
        seen[oid] = key
        if room is not None and room not in rooms:
            rooms[room] = Room(id=room, category=room_category(room))
        typ = rearrangement_type(cat)
        objects.append(SceneObject(
            id=oid, category=cat, room=room,
            type="other" if typ == "other" else "receptacle",
            box=_receptacle_box(cat, pos, packers.get(key)),
            attributes={"housekeep_key": key},
        ))
        rec_ids.append(oid)

    relations: list[Relation] = []
    items: list[TruthItem] = []
    for j, (key, cat, pos) in enumerate(zip(objs_keys, ep["objs_cats"], ep["objs_pos"],
                                            strict=True)):
        if key in seen:
            raise InputError(f"object id {key!r} is also a receptacle id", file=file,
                             path=f"{base}.objs_keys[{j}]")
        seen[key] = key
        starts = np.flatnonzero(start[:, j] > 0)
        if len(starts) > 1:
            raise InputError(f"object {key!r} starts on {len(starts)} receptacles",
                             file=file, path=f"{base}.start_matrix")
        s = rec_ids[starts[0]] if len(starts) else None
        room = objects[starts[0]].room if len(starts) else None
        ext, how = carriable_size(cat)
        objects.append(SceneObject(
            id=key, category=cat, room=room, type="carriable",
            box=Box(center=habitat_to_zup(pos), extent=ext,
                    source=f"estimated: per-category size table ({how}), centred at the "
                           "episode's position (Housekeep's position of a carriable is its "
                           "centre)"),
            attributes={"housekeep_key": key},
        ))
        if s is not None:
            relations.append(Relation(kind="on", source=key, target=s))
            relations.append(Relation(kind="support", source=s, target=key))
        correct = [rec_ids[r] for r in np.flatnonzero(end[:, j] > 0)]
        items.append(TruthItem(object=key, start=s, correct=correct,
                               misplaced=s is not None and s not in correct))

    linked = {frozenset((r.source, r.target)) for r in relations}
    b = BoxArrays.from_objects(objects)
    ni, nj = near_pairs(b, near_threshold)
    for a, c in zip(ni.tolist(), nj.tolist(), strict=True):
        x, y = b.ids[a], b.ids[c]
        if frozenset((x, y)) in linked:
            continue
        relations.append(Relation(kind="near", source=x, target=y))
        relations.append(Relation(kind="near", source=y, target=x))

    scene = _scene_name(ep, file)
    name = f"{scene}_ep{episode}"
    src = {"kind": "housekeep", "file": Path(file).name, "episode": episode,
           "episode_id": ep.get("episode_id"), "scene_id": ep.get("scene_id"),
           "near_threshold": near_threshold,
           "boxes": "estimated; see each Box.source"}
    g = SceneGraph(name=name, source=src, rooms=sorted(rooms.values(), key=lambda r: r.id),
                   objects=objects, relations=relations)
    truth = Truth(scene=name, source={**src, "misplaced_count": ep.get("misplaced_count")},
                  items=items)
    return g, truth


def _receptacle_box(cat: str, pos, packer) -> Box:
    """A receptacle's box, estimated (Housekeep gives a position only): the footprint from the
    episode's ``recs_packers`` rectangle when it has one, else the per-category table; the
    height measured on the episodes where known, else the table's; the position anchored as
    the category's anchor says. ``Box.source`` says which."""
    ext, how = furniture_size(cat)
    height = f"height from the per-category table ({how})"
    h = _by_category(MEASURED_HEIGHT, cat)
    if h is not None:
        ext = (ext[0], ext[1], h)
        height = (f"height {h} m measured on Housekeep's episodes (from where the objects "
                  f"that start on a {normalise(cat)} rest)")
    center = receptacle_center(pos, cat, ext[2])
    where = _ANCHOR_WHY[position_anchor(cat)].format(c=normalise(cat))
    source = (f"estimated: footprint from the per-category table ({how}), {height}, "
              f"{where}")
    size = packer.get("size") if isinstance(packer, dict) else None
    if (isinstance(size, list) and len(size) == 2
            and all(isinstance(s, int | float) and s > 0 for s in size)):
        ext = (float(size[0]), float(size[1]), ext[2])
        source = (f"estimated: footprint from the episode's recs_packers rectangle, "
                  f"{height}, {where}")
    return Box(center=center, extent=ext, source=source)


def _scene_name(ep: dict, file: str) -> str:
    sid = ep.get("scene_id")
    if isinstance(sid, str) and sid:
        return Path(sid).name.removesuffix(".glb")
    return Path(file).name.split(".")[0].split("__")[-1]
