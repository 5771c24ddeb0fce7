"""The household memory: what the people of one house answered, for every later tidy-up there.

A household file (YAML) outlives one scene file. ``tidy``, ``plan`` and ``rank`` read it
(``--household FILE``) and add what it holds to the scene's preferences; a run that asks
(``--ask N``) appends each answer the moment it is given, written atomically, so an
interrupted session (Ctrl-C, a crash, a full disk) never loses what was already said::

    format: tidyscene.household
    version: 1
    answers:
      - object: golf ball            # the object in words: what later scenes are matched by
        receptacle: garage_0-shelf_1 # the receptacle id the answer named
        receptacle_category: shelf   # and what it is, for scenes whose ids differ
        room: garage_0
        room_category: garage
        leave: false                 # true: "leave it where it is" -- it belongs there
        object_id: golf_ball_3       # the object asked about, in the scene it was asked in
        scene: Merom_1_ep12

**Keyed for later scenes of the same house.** An entry applies to a scene as a correction of
every object of the scene with those words (``object`` -> receptacle), exactly as if the
question had been asked and answered there: the preference judge pins them and generalises to
the scene's objects like them (:mod:`tidyscene.prefs.judge`). An entry about an object the
scene does not hold is not added: with every answer of a long memory added as an example,
the examples' own words fill the judge's "most alike objects in play" and the bar that keeps
an example from speaking for unlike objects no longer holds (measured on the train houses:
``docs/ask.md``). The
receptacle is the entry's id when the scene has it with the same category in the same kind of
room -- the importers keep receptacle ids across the episodes of a house (Housekeep's
``recs_keys``) -- else the receptacle of the same category in a room of the same category (the
first by id when there are several), else the entry does not apply to this scene (``applies``
says which did not).
A later answer about the same object words replaces an earlier one, as a ``prefer``
correction does. A "leave it" answer is remembered too: the object belongs where it was.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from tidyscene.errors import InputError
from tidyscene.scene.model import Placement, SceneGraph

HOUSEHOLD_FORMAT = "tidyscene.household"
HOUSEHOLD_VERSION = 1
_FIELDS = {
    "object": str, "receptacle": str, "receptacle_category": str, "room": (str, type(None)),
    "room_category": (str, type(None)), "leave": bool, "object_id": (str, type(None)),
    "scene": (str, type(None)),
}
_REQUIRED = ("object", "receptacle", "receptacle_category")


@dataclass(frozen=True)
class Remembered:
    """One answer, as the memory keeps it (see the module docstring)."""

    object: str
    receptacle: str
    receptacle_category: str
    room: str | None = None
    room_category: str | None = None
    leave: bool = False
    object_id: str | None = None
    scene: str | None = None

    @property
    def key(self) -> str:
        return self.object.strip().lower()

    def to_data(self) -> dict[str, Any]:
        return {k: v for k, v in asdict(self).items() if v is not None}


@dataclass
class Household:
    """The answers of one house, oldest first; a later one about the same words wins."""

    answers: list[Remembered] = field(default_factory=list)

    def latest(self) -> list[Remembered]:
        """One entry per object words, the last given, in the order first asked."""
        by: dict[str, Remembered] = {}
        for a in self.answers:
            by[a.key] = a
        return list(by.values())

    def remember(self, entry: Remembered) -> None:
        self.answers = [a for a in self.answers if a.key != entry.key] + [entry]

    def forget(self, obj: str) -> list[Remembered]:
        """Drop every entry about ``obj`` (object words, or the id of the object asked);
        returns what was dropped."""
        k = obj.strip().lower()
        gone = [a for a in self.answers if a.key == k or (a.object_id or "").lower() == k]
        self.answers = [a for a in self.answers if a not in gone]
        return gone

    def to_data(self) -> dict[str, Any]:
        return {"format": HOUSEHOLD_FORMAT, "version": HOUSEHOLD_VERSION,
                "answers": [a.to_data() for a in self.answers]}


def household_from_data(data: Any, file: str | None = None) -> Household:
    """Validate a parsed household file; every problem names the file and the field."""
    if data is None:
        return Household()
    if not isinstance(data, dict):
        raise InputError(f"expected a mapping with 'answers', got {type(data).__name__}",
                         file=file, path="$")
    if data.get("format", HOUSEHOLD_FORMAT) != HOUSEHOLD_FORMAT:
        raise InputError(f"'format' must be {HOUSEHOLD_FORMAT!r} (got {data.get('format')!r})",
                         file=file, path="$.format")
    if data.get("version", HOUSEHOLD_VERSION) != HOUSEHOLD_VERSION:
        raise InputError(f"unsupported household version {data.get('version')!r}; this "
                         f"tidyscene reads version {HOUSEHOLD_VERSION}", file=file,
                         path="$.version")
    extra = sorted(set(data) - {"format", "version", "answers"})
    if extra:
        raise InputError(f"unknown field {extra[0]!r} (a household file has format, version "
                         "and answers)", file=file, path=f"$.{extra[0]}")
    raw = data.get("answers") or []
    if not isinstance(raw, list):
        raise InputError(f"expected a list, got {type(raw).__name__}", file=file,
                         path="$.answers")
    out = Household()
    for i, e in enumerate(raw):
        at = f"$.answers[{i}]"
        if not isinstance(e, dict):
            raise InputError(f"expected a mapping, got {type(e).__name__}", file=file, path=at)
        for k in e:
            if k not in _FIELDS:
                raise InputError(f"unknown field {k!r}", file=file, path=f"{at}.{k}")
        for k in _REQUIRED:
            if k not in e:
                raise InputError("required field is missing", file=file, path=f"{at}.{k}")
        for k, v in e.items():
            if not isinstance(v, _FIELDS[k]) or (isinstance(v, str) and not v.strip()):
                raise InputError(f"expected {_kind(_FIELDS[k])}, got {v!r:.40}", file=file,
                                 path=f"{at}.{k}")
        out.answers.append(Remembered(**e))
    return out


def _kind(t: Any) -> str:
    if t is bool:
        return "true or false"
    return "a non-empty string" if t is str else "a string or null"


def load_household(path: str | Path, *, missing_ok: bool = True) -> Household:
    """The memory in ``path``; a file that does not exist yet is an empty memory (the first
    tidy-up of a house creates it) unless ``missing_ok`` is False."""
    from tidyscene.scene.io import read_yaml

    p = Path(path)
    if not p.exists() and missing_ok:
        return Household()
    data = read_yaml(p, "a household YAML file")
    return household_from_data(data, str(p))


def household_text(h: Household) -> str:
    import yaml

    return yaml.safe_dump(h.to_data(), sort_keys=False, allow_unicode=True, width=100)


def save_household(h: Household, path: str | Path) -> Path:
    """Write atomically and durably (:func:`tidyscene.outputs.write_text`), replacing what the
    file holds. To change a file others may change too, use :func:`update_household`."""
    from tidyscene.outputs import write_text

    return write_text(path, household_text(h))


def update_household(path: str | Path,
                     change: Callable[[Household], Household | None]) -> Household | None:
    """Read-modify-write the household file under its lock
    (:func:`tidyscene.outputs.locked_update`): ``change(what the file holds now)`` returns the
    memory to write (None: leave the file as it is). Why: two tidy-ups of one house (two
    robots, two terminals) answering at the same time each add to what the *file* holds, so
    neither loses the other's answers, as a plain rewrite of the memory read at the start
    would. A missing file is an empty memory; a bad one is the reader's one-line error."""
    from tidyscene.outputs import locked_update

    p = Path(path)
    result: list[Household | None] = [None]

    def fn(old: bytes | None) -> bytes | None:
        # read through the one reader (its errors), under the lock taken around this
        h = load_household(p) if old is not None else Household()
        new = change(h)
        result[0] = new
        return None if new is None else household_text(new).encode("utf-8")

    locked_update(p, fn)
    return result[0]


def add_to_household(path: str | Path, entry: Remembered) -> Household:
    """``entry`` added to the household file as it is now (a later answer about the same
    object words replaces an earlier one), under the file's lock."""

    def change(h: Household) -> Household:
        h.remember(entry)
        return h

    out = update_household(path, change)
    assert out is not None
    return out


def entry_for(g: SceneGraph, object_id: str, receptacle: str, *, leave: bool) -> Remembered:
    """The memory entry of an answer about ``object_id`` of ``g``: it goes on ``receptacle``
    (for "leave it": the receptacle it rests on)."""
    from tidyscene.prefs.store import object_words

    idx = g.index()
    rooms = g.room_index()
    rec = idx[receptacle]
    room = rooms.get(rec.room) if rec.room else None
    return Remembered(
        object=object_words(g, object_id), receptacle=receptacle,
        receptacle_category=rec.category, room=rec.room,
        room_category=room.category if room else None, leave=leave, object_id=object_id,
        scene=g.name or None,
    )


def resolve(g: SceneGraph, e: Remembered) -> str | None:
    """The receptacle of ``g`` an entry names: its id with the same category and room
    category, else the first receptacle (by id) of that category in a room of the entry's room
    category; None: none."""
    rooms = g.room_index()

    def room_category(o) -> str | None:
        return rooms[o.room].category if o.room in rooms else None

    here = g.index().get(e.receptacle)
    if (here is not None and here.type == "receptacle" and here.category == e.receptacle_category
            and (e.room_category is None or room_category(here) == e.room_category)):
        return here.id
    same = sorted(r.id for r in g.receptacles
                  if r.category == e.receptacle_category and room_category(r) == e.room_category)
    return same[0] if same else None


def applies(h: Household, g: SceneGraph) -> tuple[list[Placement], list[Remembered]]:
    """``(corrections, not applied)``: the memory as corrections of the objects of ``g`` it
    knows by name, and the entries that do not apply (no such object in ``g``, or no such
    receptacle)."""
    from tidyscene.prefs.store import object_words

    by_words: dict[str, list[str]] = {}
    for o in g.carriables:
        by_words.setdefault(object_words(g, o.id).lower(), []).append(o.id)
    out: list[Placement] = []
    skipped: list[Remembered] = []
    for e in h.latest():
        rid = resolve(g, e)
        objs = by_words.get(e.key, [])
        if rid is None or not objs:
            skipped.append(e)
            continue
        out += [Placement(object=e.object, receptacle=rid, object_id=o, source="correction")
                for o in objs]
    return out, skipped


def with_household(g: SceneGraph, h: Household) -> SceneGraph:
    """``g`` with the memory added after its own preferences (a later statement wins)."""
    examples, _ = applies(h, g)
    if not examples:
        return g
    from tidyscene.prefs.store import add_preferences
    from tidyscene.scene.model import Preferences

    return add_preferences(g, Preferences(examples=examples))
