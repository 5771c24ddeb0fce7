"""What the household knowledge table makes of a scene's names, and of public vocabularies.

A name the table does not know is judged by the towers alone, which send everyday things to
the kitchen cabinets; a user cannot see that from a plan. ``tidyscene graph categories --check
SCENE`` lists, for every room, carriable and receptacle of a scene, how its name was matched
(:data:`HOW`), to which kind and at what strength, as the default judge's matcher reads it, and
:func:`coverage` measures the same for a public vocabulary's whole list (``docs/names.md``).

Strength is the object match's (1 for an exact name or a vocabulary's alias, less for a
sub-phrase or an embedding; the table's credit is multiplied by it). A receptacle or room kind
counts fully once found, so its strength is 1, or 0 when none is found; ``how`` says how the
name reached it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from tidyscene.prior.knowledge import Knowledge
from tidyscene.scene.model import SceneGraph

#: How a name is matched, strongest first (``not a receptacle``: the table knows it holds
#: nothing put away, a mirror or a lamp).
HOW = ("exact", "alias", "sub-phrase", "embedding", "not a receptacle", "none")


@dataclass(frozen=True)
class NameMatch:
    id: str
    type: str  # room | carriable | receptacle
    category: str
    room: str  # the room's category ("" for a room itself)
    how: str
    kind: str | None
    strength: float
    modifiers: tuple[str, ...] = ()

    def as_dict(self) -> dict:
        d = asdict(self)
        d["modifiers"] = list(self.modifiers)
        return d

    @property
    def full(self) -> bool:
        return self.kind is not None and self.strength >= 1.0 - 1e-9


def scene_names(g: SceneGraph, kn: Knowledge) -> list[NameMatch]:
    """Every room, carriable and receptacle of ``g`` as ``kn`` matches its name, in file
    order (rooms first). Receptacles are read in their room (matcher 3: a side table in a
    bedroom is a nightstand)."""
    rooms = g.room_index()
    kn = kn.in_house(tuple(sorted({r.category for r in g.rooms})))  # the house's convention
    out: list[NameMatch] = []
    for r in g.rooms:
        known = kn.room(r.category)
        how = "none" if known is None else _room_how(kn, r.category, known)
        out.append(NameMatch(r.id, "room", r.category, "", how, known,
                             1.0 if known is not None else 0.0))
    for o in g.objects:
        room = rooms[o.room].category if o.room in rooms else ""
        if o.type == "carriable":
            m = kn.match(o.category)
            out.append(NameMatch(o.id, o.type, o.category, room, m.how,
                                 m.entry.kind if m.entry is not None else None,
                                 round(float(m.strength), 4), tuple(m.modifiers)))
        elif o.type == "receptacle":
            kind, how = kn.receptacle_match(o.category, kn.room(room) if room else None)
            out.append(NameMatch(o.id, o.type, o.category, room, how, kind,
                                 1.0 if kind is not None else 0.0))
    return out


def _room_how(kn: Knowledge, category: str, known: str) -> str:
    snake = kn.clean(category)
    if snake == known:
        return "exact"
    if kn._room_exact(snake) is not None:
        return "alias"
    return "sub-phrase" if any(sub in (*kn.rooms, *kn.room_synonyms)
                               for sub in snake.split("_")) else "embedding"


def summary(matches: list[NameMatch]) -> dict[str, dict[str, int]]:
    """Per type: how many names were matched each way, and how many at full strength."""
    out: dict[str, dict[str, int]] = {}
    for m in matches:
        row = out.setdefault(m.type, {"names": 0, "full": 0, **{h: 0 for h in HOW}})
        row["names"] += 1
        row["full"] += int(m.full)
        row[m.how] += 1
    return out


@dataclass(frozen=True)
class Coverage:
    vocabulary: str
    names: int
    full: int  # matched at full strength as an object or a receptacle kind
    fixtures: int  # known to hold nothing put away (mirror, window, lamp)

    @property
    def share(self) -> float:
        return self.full / self.names if self.names else 0.0


def coverage(kn: Knowledge, vocabulary: str) -> Coverage:
    """The share of a shipped vocabulary's names (``vocabularies/NAME.yaml``) the table
    matches at full strength without an embedding (:meth:`Knowledge.full_name`)."""
    names = kn.vocabularies[vocabulary]["names"]
    full = fixtures = 0
    for n in names:
        if kn.full_name(n) is not None:
            full += 1
        elif _fixture(kn, n):
            fixtures += 1
    return Coverage(kn.vocabularies[vocabulary].get("vocabulary", vocabulary), len(names),
                    full, fixtures)


def _fixture(kn: Knowledge, name: str) -> bool:
    """Whether the table knows ``name`` as holding nothing put away (its ``not_receptacles``),
    read without any embedding."""
    words = kn.clean(name).split("_")
    return bool(words[0]) and kn._not_a_receptacle(words)
