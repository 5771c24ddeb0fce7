"""Turning an AEG into judge requests: what each judge is told about a subject and a place.

Language-model judges read the affordance paragraphs when the graph has them (the point of the
AEG) and the templated neighbourhood sentence otherwise (the ``vanilla`` ablation). Structured
fields (categories, room, what the place holds, its area) are always filled for judges that
look things up or embed short phrases.
"""

from __future__ import annotations

from tidyscene.judging import TASK, JudgeRequest, Wording
from tidyscene.scene.model import NO_ROOM, SceneGraph, SceneObject
from tidyscene.scene.text import Sentences

FLOOR = "floor"
#: ``place_category`` of a request about a room as a whole (hierarchical retrieval)
ROOM_PLACE = "room"


class Context:
    """Per-graph lookups the request builders need, computed once per stage."""

    def __init__(self, g: SceneGraph, task: str = TASK):
        self.g = g
        self.task = task
        self.index = g.index()
        self.rooms = g.room_index()
        self._sentences: Sentences | None = None  # built on first use (lookups once)
        self._texts: dict[str, str] = {}
        self.holds: dict[str, list[str]] = {}
        for r in g.relations:
            if (
                r.kind == "on"
                and r.source in self.index
                and self.index[r.source].type == "carriable"
            ):
                self.holds.setdefault(r.target, []).append(r.source)
        self.area_name = {m: a.name for a in g.areas if a.name for m in a.members}
        #: the house's room categories, as every placement request carries them
        self.house_rooms = tuple(sorted({r.category for r in g.rooms}))
        #: the house's (room category, receptacle category) pairs, as they carry them too
        self.house_places = frozenset((self.room_category(r), r.category)
                                      for r in g.receptacles)
        self._held_by: dict[str, tuple[tuple[str, ...], dict[str, list[int]]]] = {}

    def _held(self, place_id: str, subject_id: str) -> tuple[str, ...]:
        """Categories of the carriables on ``place_id`` but ``subject_id``, in edge order.
        Kept per place: the verify stage asks about hundreds of objects moved onto the same
        counter, and rebuilding its list per request was quadratic."""
        if place_id not in self._held_by:
            ids = self.holds.get(place_id, [])
            at: dict[str, list[int]] = {}
            for i, h in enumerate(ids):
                at.setdefault(h, []).append(i)
            self._held_by[place_id] = (tuple(self.index[h].category for h in ids), at)
        cats, at = self._held_by[place_id]
        pos = at.get(subject_id)
        if not pos:
            return cats
        if len(pos) == 1:
            return cats[: pos[0]] + cats[pos[0] + 1 :]
        return tuple(c for i, c in enumerate(cats) if i not in pos)

    def room_category(self, o: SceneObject) -> str:
        room = self.rooms.get(o.room) if o.room else None
        return room.category if room else (o.room or NO_ROOM)

    def text(self, oid: str) -> str:
        if oid not in self._texts:
            o = self.index[oid]
            text = o.affordance.text() if o.affordance is not None else ""
            if text:
                self._texts[oid] = text
            else:
                if self._sentences is None:
                    self._sentences = Sentences(self.g)
                self._texts[oid] = self._sentences(oid)
        return self._texts[oid]

    def request(
        self, wording: Wording, subject: SceneObject, place: SceneObject | None
    ) -> JudgeRequest:
        """A (carriable, receptacle) question; ``place=None`` is the floor of its room."""
        holds = self._held(place.id, subject.id) if place is not None else ()
        return JudgeRequest(
            wording=wording,
            subject_id=subject.id,
            subject_category=subject.category,
            subject_text=self.text(subject.id),
            place_id=place.id if place is not None else "",
            place_category=place.category if place is not None else FLOOR,
            room_category=self.room_category(place if place is not None else subject),
            place_text=self.text(place.id) if place is not None else "",
            place_holds=holds,
            area_name=self.area_name.get(place.id) if place is not None else None,
            task=self.task,
            house_rooms=self.house_rooms,
            house_places=self.house_places,
        )

    def room_request(self, subject: SceneObject, room_id: str) -> JudgeRequest:
        """How well would ``subject`` go somewhere in room ``room_id``? (no place texts)"""
        room = self.rooms.get(room_id)
        return JudgeRequest(
            wording="place",
            subject_id=subject.id,
            subject_category=subject.category,
            subject_text="",
            place_id=room_id,
            place_category=ROOM_PLACE,
            room_category=room.category if room else room_id,
            place_text="",
            task=self.task,
            house_rooms=self.house_rooms,
            house_places=self.house_places,
        )

    def activity_request(self, activity: str, obj: SceneObject) -> JudgeRequest:
        return JudgeRequest(
            wording="activity",
            subject_id=activity,
            subject_category=activity,
            subject_text=activity,
            place_id=obj.id,
            place_category=obj.category,
            room_category=self.room_category(obj),
            place_text=self.text(obj.id),
            area_name=self.area_name.get(obj.id),
            task=activity,
        )
