"""Warnings about a valid scene graph that will still tidy badly: what ``graph check`` prints.

A file can pass the schema and still mislead the method without a word: a category the judge
does not know is judged by its name alone (``shelf`` and ``bookshelf`` score a plate 95 and 21),
a carriable with no ``on`` edge is judged as lying on the floor, and a room without receptacles
can never receive anything. Each warning names the JSON path of what it is about and, for an
unknown category, the nearest known ones, so a user writing a scene by hand can fix it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from tidyscene.scene.model import SceneGraph
from tidyscene.scene.taxonomy import (
    known_categories,
    nearest_known,
    normalise,
    spelled,
    table_spellings,
)


@dataclass(frozen=True)
class SceneWarning:
    code: str  # unknown-category | unknown-room-category | no-support | empty-room | no-relations
    path: str  # JSON path in the file
    problem: str

    def as_dict(self) -> dict[str, str]:
        return asdict(self)

    def line(self, file: str | None = None) -> str:
        return ": ".join(p for p in (file, self.path, self.problem) if p)


def _unknown(category: str, kind: str) -> str:
    near = nearest_known(category, kind)
    hint = f"; nearest known: {', '.join(near)}" if near else ""
    return (
        f"unknown {kind} category {category!r} (judged by its name alone; "
        f"`tidyscene graph categories` lists the known ones){hint}"
    )


def scene_warnings(g: SceneGraph) -> list[SceneWarning]:
    """Everything about ``g`` that is valid but likely wrong, in file order."""
    known = known_categories()
    table = table_spellings()
    out: list[SceneWarning] = []
    for i, r in enumerate(g.rooms):
        if normalise(r.category) not in known["room"]:
            out.append(SceneWarning("unknown-room-category", f"$.rooms[{i}].category",
                                    _unknown(r.category, "room")))
    has_on = {rel.source for rel in g.relations if rel.kind == "on"}
    for i, o in enumerate(g.objects):
        c = normalise(o.category)
        if c not in known[o.type] and spelled(o.category) not in table.get(o.type, ()):
            out.append(SceneWarning("unknown-category", f"$.objects[{i}].category",
                               _unknown(o.category, o.type)))
        if o.type == "carriable" and o.id not in has_on:
            fix = (
                "run `tidyscene graph relate` to derive it from the boxes"
                if o.box is not None
                else "add an 'on' relation to its receptacle"
            )
            out.append(SceneWarning("no-support", f"$.objects[{i}]",
                               f"carriable {o.id!r} rests on nothing, so it is judged as lying "
                               f"on the floor; {fix}"))
    receiving = {o.room for o in g.objects if o.type == "receptacle"}
    for i, r in enumerate(g.rooms):
        if r.id not in receiving:
            out.append(SceneWarning("empty-room", f"$.rooms[{i}]",
                               f"room {r.id!r} has no receptacles: nothing can be put away there"))
    boxes = sum(1 for o in g.objects if o.box is not None)
    if boxes >= 2 and not any(rel.kind in ("near", "on", "support") for rel in g.relations):
        out.append(SceneWarning("no-relations", "$.relations",
                           f"{boxes} objects have boxes but the file has no near/on/support "
                           "relations; `tidyscene graph relate` derives them"))
    return out
