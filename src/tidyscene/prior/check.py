"""The commonsense check: does a judge put everyday things where people keep them?

Two files share one scorer:

- ``data/commonsense_check.yaml`` (the *evaluation* set, ``--set check``): a plain five-room
  house and 113 everyday objects, each with the places where it is acceptable. It was written
  before any design of the prior was chosen and steers nothing; it is reported once per shipped
  prior.
- ``data/naming/*.yaml`` (the *naming* sets, ``--set camelcase|freetext|scannet|snake_case|
  replicacad|mixed|mixed2|mixed3|mixed4|mixed5|mixed6|mixed7|plain2|plain3|plain4|plain5|
  plain6|plain7``): one
  house each, named in one convention (AI2-THOR CamelCase, LVIS-style free text, ScanNet200 labels,
  snake_case, ReplicaCAD + YCB asset names, plain English words: ``plain2``, six rooms with a
  kids' room and a hallway, no dining room, office, laundry room or garage; ``plain3``, six rooms
  with a study, a garage and a utility room, the kitchen the only sitting room: no living room,
  dining room, hallway or laundry room; ``plain4``, a six-room city flat with a nursery and a
  hallway whose cabinet is the store, the only desk in the living room and the washing machine in
  the bathroom: no dining room, study, utility room, laundry room or garage; ``plain5``, a small
  terraced house of eight rooms with a dining room that is the desk room, a kids' room, a porch, a
  garden shed and the washing machine in the kitchen: no hallway, study, utility room, laundry
  room, storage room or garage; ``plain6``, a two-storey house of nine rooms with a hall, an
  upstairs landing whose cupboard is the linen cupboard, a study with the only desk, a utility
  room with the washing machine and a garage that keeps the tools, the garden things and the
  sports gear, the couple eating in the kitchen: no dining room, kids' room, laundry room,
  storage room or shed; ``plain7``, a country cottage of eight rooms with a kitchen diner, a
  sitting room whose cabinet is the bureau, a conservatory for the plants, a cloakroom at the
  back door that is the only toilet and holds the washing machine, a box room that is the sewing
  room and the store, a shower room and a potting shed for the garden things, tools and sports
  gear: no hallway, dining room, office, kids' room, utility room, laundry room or garage, and no
  desk) or in several mixed
  (``mixed``: CamelCase types beside snake_case names, six rooms with a garage and a laundry
  room; ``mixed2``: CamelCase beside free text, ScanNet200, HSSD and Objects365 names, a
  five-room flat with no hallway, garage or laundry room; ``mixed3``: CamelCase beside
  snake_case again, another six-room house with a garage and a laundry room that is the
  mudroom, no office or hallway, the desk in the living room; ``mixed4``: CamelCase beside
  snake_case, LVIS and ScanNet200 words and Objects365 names as published, seven rooms with a
  kids' room, a home office and an entry hallway whose closet holds the washer-dryer, no
  garage, laundry room, utility room or dining room; ``mixed5``: the same four conventions, a
  single-floor six-room house with a kids' room and a garage that is the entry from the car,
  the laundry and the store, the only desk in the master bedroom, the family eating in the
  kitchen: no hallway, office, dining room, laundry room or utility room; ``mixed6``: the same
  four conventions, an eight-room farmhouse with a pantry, a guest bedroom that is the only desk
  room, a boot room at the back door that is the mudroom and the laundry, and a tool shed for
  the tools, garden and sports things: no garage, kids' room, office, dining room, hallway,
  laundry room, utility room or storage room; ``mixed7``: the same four conventions, a
  nine-room duplex apartment on two floors with a loft bedroom that is the only desk room, a
  walk-in closet that holds the washer-dryer, a home gym, a half bathroom downstairs, a balcony
  that is the only garden and a bike storage room in the basement for the bikes, tools and
  camping things, the family eating at the living room's dining table: no dining room,
  hallway, office, kids' room, laundry room, utility room, garage or shed) and lacking some usual
  rooms, at least 40 objects each, each written before any judge ran on it. ``replicacad`` and
  the ``mixed*`` and ``plain*`` houses were held out when written: run once on a candidate of
  the judge's reading of names; some were studied after that run and are seen now (the table
  of sets in docs/names.md says which).
- ``data/commonsense_dev.yaml`` (the *development* set, ``--set dev``): 201 everyday objects in
  3 houses with different layouts and spellings, written independently of the check set and of
  the knowledge table. It is one of the two criteria that chose the knowledge term's weight
  (docs/history.md); it must not be used for final evaluation.

Formats: the check set's single house, ``{house: {room: [recs]}, objects: {obj: [room/rec]}}``,
or several, ``{houses: [{name, rooms: {room: [recs]}, objects: {obj: [room/rec]}}]}``. For each
object the judge rates every receptacle of its house (placement wording); the object passes when
its top-rated place is acceptable (ties broken by place id, as the planner breaks them).

:func:`house_scene` lays a check house out as a scene graph, every object on a receptacle that
is not one of its places, so ``tidy`` has a move to make and explain for each: what the plan's
texts say about a house named in a convention can then be checked against that house.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from tidyscene.errors import InputError
from tidyscene.judging import Judge, JudgeRequest
from tidyscene.prior.texts import phrase

if TYPE_CHECKING:
    from tidyscene.scene.model import SceneGraph

DATA = Path(__file__).resolve().parent / "data"
CHECK_FILE = DATA / "commonsense_check.yaml"
DEV_FILE = DATA / "commonsense_dev.yaml"
#: The naming check sets (``data/naming/``): one house each, named in one convention and
#: lacking some usual rooms; evaluation sets like ``check`` (module docstring).
NAMING_SETS = {n: DATA / "naming" / f"{n}.yaml" for n in ("camelcase", "freetext", "scannet",
                                                          "snake_case", "replicacad", "mixed",
                                                          "mixed2", "mixed3", "mixed4", "mixed5",
                                                          "mixed6", "mixed7", "plain2", "plain3",
                                                          "plain4", "plain5", "plain6", "plain7")}
#: ``--set`` names of the bundled files.
SETS = {"check": CHECK_FILE, "dev": DEV_FILE, **NAMING_SETS}


@dataclass(frozen=True)
class CheckHouse:
    name: str
    places: tuple[tuple[str, str], ...]  # (room, receptacle)
    objects: dict[str, frozenset[tuple[str, str]]]  # object -> acceptable places
    #: object -> its acceptable places in the file's order (the first is the one a person
    #: who knows the house names first: :mod:`tidyscene.prior.asking` answers with it)
    listed: dict[str, tuple[tuple[str, str], ...]] = field(default_factory=dict)

    def first_place(self, obj: str) -> tuple[str, str]:
        """The first acceptable place of ``obj`` as the set lists it (a house made without
        the list: the first by name)."""
        return (self.listed[obj] if obj in self.listed else sorted(self.objects[obj]))[0]


@dataclass(frozen=True)
class CheckSet:
    houses: tuple[CheckHouse, ...]

    @property
    def total(self) -> int:
        return sum(len(h.objects) for h in self.houses)


@dataclass
class CheckResult:
    top1: float
    passed: int
    total: int
    misses: dict[str, str] = field(default_factory=dict)  # [house/]object -> its wrong top place

    def as_dict(self) -> dict:
        return {
            "top1": round(self.top1, 4),
            "passed": self.passed,
            "total": self.total,
            "misses": self.misses,
        }


def resolve_set(name_or_path: str | Path) -> Path:
    """``dev``/``check`` name the bundled files; anything else is a path."""
    return SETS.get(str(name_or_path), Path(name_or_path))


def _house(name: str, rooms: object, objs: object, file: str, at: str, objs_at: str) -> CheckHouse:
    if not isinstance(rooms, dict) or not rooms:
        raise InputError("expected a mapping of rooms to receptacles", file=file, path=at)
    places = []
    for r, recs in rooms.items():
        if not isinstance(recs, list) or not recs:
            raise InputError("expected a list of receptacles", file=file, path=f"{at}.{r}")
        places += [(str(r), str(c)) for c in recs]
    places = tuple(places)
    if not isinstance(objs, dict) or not objs:
        raise InputError("expected a mapping of objects", file=file, path=objs_at)
    known = set(places)
    objects, listed = {}, {}
    for obj, acc in objs.items():
        ok: dict[tuple[str, str], None] = {}
        for p in acc or []:
            room, _, rec = str(p).partition("/")
            if (room, rec) not in known:
                raise InputError(f"unknown place {p!r}", file=file, path=f"{objs_at}.{obj}")
            ok[(room, rec)] = None
        if not ok:
            raise InputError("no acceptable place", file=file, path=f"{objs_at}.{obj}")
        objects[str(obj)] = frozenset(ok)
        listed[str(obj)] = tuple(ok)
    return CheckHouse(name=name, places=places, objects=objects, listed=listed)


def load_check(path: str | Path = CHECK_FILE) -> CheckSet:
    """Read either file format (module docstring); bad input is an :class:`InputError`."""
    path = resolve_set(path)
    file = str(path)
    try:
        data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise InputError(f"cannot read the check set ({e})".splitlines()[0], file=file) from None
    if isinstance(data, dict) and isinstance(data.get("houses"), list) and data["houses"]:
        houses = []
        for i, h in enumerate(data["houses"]):
            at = f"$.houses[{i}]"
            if not isinstance(h, dict):
                raise InputError("expected a mapping with 'rooms'", file=file, path=at)
            name = str(h.get("name") or f"house{i}")
            houses.append(
                _house(name, h.get("rooms"), h.get("objects"), file, f"{at}.rooms", f"{at}.objects")
            )
        return CheckSet(houses=tuple(houses))
    if not isinstance(data, dict) or not isinstance(data.get("house"), dict):
        raise InputError("expected a mapping with 'house' or 'houses'", file=file, path="$.house")
    if not isinstance(data.get("objects"), dict) or not data["objects"]:
        raise InputError("expected a mapping of objects", file=file, path="$.objects")
    return CheckSet(
        houses=(_house("house", data["house"], data["objects"], file, "$.house", "$.objects"),)
    )


def load_key(path: str | Path, house: CheckHouse) -> CheckHouse:
    """``house`` with the places of another key for it (a file of ``{objects: {obj: [room/rec]}}``,
    best first): every object of the house exactly once, every place one of the house's."""
    file = str(path)
    try:
        data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise InputError(f"cannot read the key ({e})".splitlines()[0], file=file) from None
    objs = data.get("objects") if isinstance(data, dict) else None
    rooms: dict[str, list[str]] = {}
    for room, rec in house.places:
        rooms.setdefault(room, []).append(rec)
    key = _house(house.name, rooms, objs, file, "$.house", "$.objects")
    strange = sorted(set(key.objects) - set(house.objects))
    missing = sorted(set(house.objects) - set(key.objects))
    if strange:
        raise InputError("not an object of the set's house", file=file,
                         path=f"$.objects.{strange[0]}")
    if missing:
        raise InputError(f"no places for {len(missing)} objects of the set ({missing[0]!r}...)",
                         file=file, path="$.objects")
    return key


def house_requests(house: CheckHouse) -> list[JudgeRequest]:
    """Placement requests for every object x every place of ``house`` (object-major)."""
    rooms = tuple(sorted({room for room, _ in house.places}))
    places = frozenset(house.places)
    return [
        JudgeRequest(
            wording="place",
            subject_id=obj,
            subject_category=obj,
            subject_text=phrase(obj),
            place_id=f"{room}/{rec}",
            place_category=rec,
            room_category=room,
            place_text=f"{phrase(rec)} in the {phrase(room)}",
            house_rooms=rooms,
            house_places=places,
        )
        for obj in house.objects
        for room, rec in house.places
    ]


def top_places(house: CheckHouse, scores: Sequence[float]) -> dict[str, tuple[str, str]]:
    """Object -> its top-rated place (scores object-major, as :func:`house_requests` lays them
    out; ties broken by place id, as the planner breaks them)."""
    n = len(house.places)
    out = {}
    for k, obj in enumerate(house.objects):
        row = scores[k * n : (k + 1) * n]
        out[obj] = house.places[min(range(n), key=lambda i: (-float(row[i]),
                                                              "/".join(house.places[i])))]
    return out


def score_house(house: CheckHouse, scores: Sequence[float]) -> dict[str, str | None]:
    """Object -> its top place ``room/rec`` when that is wrong, else None."""
    return {obj: None if top in house.objects[obj] else "/".join(top)
            for obj, top in top_places(house, scores).items()}


def run_check(judge: Judge, check: CheckSet | None = None) -> CheckResult:
    check = check or load_check()
    passed, misses = 0, {}
    for house in check.houses:
        scores = [j.score for j in judge.rate(house_requests(house))]
        for obj, miss in score_house(house, scores).items():
            if miss is None:
                passed += 1
            else:
                misses[obj if len(check.houses) == 1 else f"{house.name}/{obj}"] = miss
    total = check.total
    return CheckResult(top1=passed / total, passed=passed, total=total, misses=misses)


#: a receptacle's box (metres) and the spacing of the grid laid out in each room
_REC_SIZE, _REC_PITCH, _ROOM_GAP = (1.2, 0.8, 0.8), 1.6, 2.0
#: a carriable's box edge and its spacing on its receptacle's top
_OBJ_SIZE, _OBJ_PITCH = 0.08, 0.1


def _slug(name: str) -> str:
    """An id stem for any spelling: ``mouse (computer equipment)`` -> ``mouse_computer_
    equipment``, ``SideTable`` -> ``side_table``, ``Wallet/Purse`` -> ``wallet_purse``."""
    from tidyscene.scene.taxonomy import spelled

    return re.sub(r"_+", "_", re.sub(r"[^a-z0-9]+", "_", spelled(name))).strip("_") or "x"


def house_scene(house: CheckHouse, seed: int = 0) -> SceneGraph:
    """``house`` as a scene graph: one room per room (category as the set names it), its
    receptacles in a grid inside it (boxes, as the set names them), and every object on a
    receptacle of the house that is *not* one of its acceptable places (drawn with ``seed``;
    every receptacle when all are acceptable), its ``on`` relation inferred from the boxes as
    for any scene with boxes (:func:`tidyscene.scene.relations.relate`)."""
    import random

    from tidyscene.scene.model import Box, Room, SceneGraph, SceneObject
    from tidyscene.scene.relations import relate

    rng = random.Random(seed)
    rooms: dict[str, Room] = {}
    ids: dict[str, int] = {}

    def new_id(name: str) -> str:
        stem = _slug(name)
        ids[stem] = ids.get(stem, -1) + 1
        return f"{stem}_{ids[stem]}"

    objects: list[SceneObject] = []
    place_of: dict[tuple[str, str], SceneObject] = {}
    x0 = 0.0
    for room in dict.fromkeys(r for r, _ in house.places):
        rooms[room] = Room(id=new_id(room), category=room)
        recs = [rec for r, rec in house.places if r == room]
        cols = math.ceil(math.sqrt(len(recs)))
        for i, rec in enumerate(recs):
            cx, cy = x0 + (i % cols) * _REC_PITCH, (i // cols) * _REC_PITCH
            o = SceneObject(id=new_id(rec), category=rec, room=rooms[room].id, type="receptacle",
                            box=Box(center=(cx, cy, _REC_SIZE[2] / 2), extent=_REC_SIZE))
            objects.append(o)
            place_of[(room, rec)] = o
        x0 += cols * _REC_PITCH + _ROOM_GAP
    held: dict[str, int] = {}
    per_row = int(_REC_SIZE[0] / _OBJ_PITCH)
    for obj, ok in house.objects.items():
        wrong = [p for p in house.places if p not in ok] or list(house.places)
        rec = place_of[rng.choice(wrong)]
        k = held[rec.id] = held.get(rec.id, -1) + 1
        cx, cy, _ = rec.box.center
        x = cx - _REC_SIZE[0] / 2 + _OBJ_PITCH * (k % per_row + 0.5)
        y = cy - _REC_SIZE[1] / 2 + _OBJ_PITCH * (k // per_row + 0.5)
        objects.append(SceneObject(
            id=new_id(obj), category=obj, room=rec.room, type="carriable",
            box=Box(center=(x, y, _REC_SIZE[2] + _OBJ_SIZE / 2), extent=(_OBJ_SIZE,) * 3)))
    g = SceneGraph(name=house.name, rooms=list(rooms.values()), objects=objects,
                   source={"check_house": house.name, "seed": seed})
    return relate(g)
