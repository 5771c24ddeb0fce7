"""Reading 4: the table read by matcher 1 for the names a matcher-1 prior was trained on, by
matcher 3 for every other name.

Why: prior-v8's weights (towers, gate and calibration) were fitted with the table read by
matcher 1 over Housekeep's names. Retrained with matcher 3 (prior-v9) they read other
conventions far better but lost on Housekeep, because matcher 3 also re-reads Housekeep's own
names (``bottom_cabinet`` in a bedroom became a dresser, a plain kitchen cabinet lost part of a
drawer place's credit, the absent-room rule moved things in Housekeep houses). Reading 4 keeps
matcher 1 wherever it already knew the name as the weights saw it and lets matcher 3 speak only
where matcher 1 did not, at inference, with the weights unchanged:

- an **object** name in Housekeep's convention (lower-case snake_case: ``alarm_clock``,
  ``chocolate_box``) is matched by matcher 1, strength and all; any other spelling (CamelCase
  ``AlarmClock``, free text ``alarm clock``, LVIS ``stapler_(stapling_machine)``, YCB
  ``025_mug``, ReplicaCAD ``frl_apartment_cup_01``) by matcher 3, with the public
  vocabularies' aliases;
- a **receptacle** name of Housekeep's (the annotations' receptacle names and the importer's,
  ``vocabularies/housekeep.yaml``: ``bottom_cabinet``, ``table``, ``shower``) keeps matcher 1's
  kind and part, read without its room; every other name (``SideTable``, ``kitchen cabinet``,
  ``drawer``, ``desk``, ``frl_apartment_tvstand``) gets matcher 3's kind in its room (a
  ``SideTable`` in a bedroom is a nightstand, a kitchen ``drawer`` the kitchen cabinet's
  drawer);
- the **credit** of a place is matcher 1's when both names are read by matcher 1 and the house
  names its rooms as Housekeep does (``living_room``, not ``LivingRoom`` or ``living room``),
  plus one room rule of matcher 3's: a room that serves as another (a child's room is a
  bedroom too, so a pillow's bed there is a right place, at ``ROOM_ALSO``). Elsewhere matcher
  3's rules apply in full: the house's rooms (the absent-room rule and the rooms standing in
  for a missing one: desk things go to the desk wherever it stands) and a named part before an
  unknown one (a fork's drawer above a plain kitchen cabinet).

A **house named otherwise** (a room not spelled as Housekeep spells rooms: ``LivingRoom``,
``living room``, ``hallway``) is not a Housekeep graph, so none of its names is Housekeep's:
every object and receptacle name in it is read by matcher 3 (:meth:`Reading.in_house`), one
word or several. A single lower-case word (``bottle``, ``bag``, ``pillow``) is spelled alike
in Housekeep's convention and in ScanNet's, LVIS's or free text; the name alone cannot tell
which convention it is in, the house can. Without a house (a name asked about alone, the
training data) the name's own spelling decides, as above.

Rooms are read alike by every matcher. So a Housekeep object, receptacle or room name in a
Housekeep house keeps exactly the reading prior-v8 was trained and measured with, apart from
the child's room's bedroom places (``tests/prior/test_reading.py`` checks every name of the
annotations and of every shipped house).
"""

from __future__ import annotations

import re
from functools import lru_cache

import numpy as np

from tidyscene.prior.knowledge import MATCHERS, OTHER_ROOM, Entry, Knowledge, Match, knowledge
from tidyscene.scene.model import NO_ROOM

#: The reading's version number, after the matchers' (``tidyscene.prior.knowledge.MATCHERS``).
READING = 4
#: Every way the table can be read: the matchers, then reading 4.
READINGS = (*MATCHERS, READING)
#: Housekeep's naming convention: lower-case ASCII words, each starting with a letter, joined
#: by underscores (or a hyphen: ``set-top_box``); no instance or item numbers.
TRAINED_CONVENTION = re.compile(r"[a-z][a-z0-9]*(?:[_-][a-z][a-z0-9]*)*")
#: The vocabulary whose receptacle names the weights were trained on.
TRAINED_VOCABULARY = "housekeep"
#: Matcher 3's rules kept for names matcher 1 reads (module docstring).
TRAINED_RULES = frozenset({"serves"})


class Reading:
    """Matcher 1 (``trained``) where it knew the name, matcher 3 (``wide``) elsewhere; the
    methods the judge, the explanations and ``graph categories --check`` call, with
    :class:`~tidyscene.prior.knowledge.Knowledge`'s signatures."""

    matcher = READING

    def __init__(self, trained: Knowledge, wide: Knowledge):
        if trained.matcher != 1 or wide.matcher != 3:
            raise ValueError("reading 4 combines matcher 1 and matcher 3")
        self.trained = trained
        self.wide = wide
        # what the vocabularies, rooms and coverage read are matcher 3's
        self.sha = wide.sha
        self.rooms = wide.rooms
        self.room_synonyms = wide.room_synonyms
        self.serves = wide.serves
        self.vocabularies = wide.vocabularies
        self.names = wide.names
        self.rec_kind = wide.rec_kind
        self._room_names = frozenset(trained.rooms)
        vocab = wide.vocabularies[TRAINED_VOCABULARY]
        # the exact step alone (matcher 1's "exact"): no receptacle vectors loaded to tell
        self.trained_receptacles = frozenset(
            n for n in vocab["names"] if trained.exact_receptacle(n) is not None
        ) | frozenset(vocab.get("scene_receptacles") or ())

    # ------------------------------------------------------------------ which matcher reads
    def conventional(self, category: str) -> bool:
        """Whether ``category`` is spelled in Housekeep's convention, with no dataset prefix
        (module docstring)."""
        text = str(category)
        return (TRAINED_CONVENTION.fullmatch(text) is not None
                and not text.startswith(self.wide.strip_prefixes))

    def reads_object(self, category: str) -> Knowledge:
        """The matcher that reads an object name."""
        return self.trained if self.conventional(category) else self.wide

    @lru_cache(maxsize=4096)  # noqa: B019 - one instance per process
    def reads_receptacle(self, category: str) -> Knowledge:
        """The matcher that reads a receptacle name: matcher 1 for one of Housekeep's
        receptacle names (the weights were trained on them), else matcher 3, in its room."""
        return self.trained if category in self.trained_receptacles else self.wide

    @lru_cache(maxsize=1024)  # noqa: B019 - one instance per process
    def trained_house(self, house: tuple[str, ...]) -> bool:
        """Whether every room of a house is named as Housekeep names rooms (the table's room
        names: ``living_room``, ``childs_room``); a house with a ``LivingRoom`` or a
        ``living room`` is read by matcher 3's rules for every object and place in it, so one
        ranking never mixes the two readings' rules. ``house`` is no room: it is what the
        pipeline calls the room of a place outside every room (``aeg.requests``), in any
        convention, so it never makes a house read otherwise."""
        return all(h in self._room_names or h == NO_ROOM for h in house)

    def in_house(self, house: tuple[str, ...] = ()) -> Reading | Knowledge:
        """The reading of the names of a house with these room categories: matcher 3 for a
        house named otherwise than Housekeep's (module docstring), else this reading (also
        when no rooms are given)."""
        return self.wide if house and not self.trained_house(tuple(house)) else self

    # ------------------------------------------------------------------ names
    def match(self, category: str) -> Match:
        return self.reads_object(category).match(category)

    def named(self, category: str) -> bool:
        return self.reads_object(category).named(category)

    def opens(self, category: str, strength: float) -> bool:
        return self.reads_object(category).opens(category, strength)

    def is_rubbish(self, category: str, min_strength: float = 0.8) -> bool | None:
        return self.reads_object(category).is_rubbish(category, min_strength)

    def room(self, category: str) -> str | None:
        return self.trained.room(category)

    def house(self, room_categories: tuple[str, ...]) -> frozenset[str] | None:
        return self.wide.house(room_categories)

    def clean(self, category: str) -> str:
        return self.wide.clean(category)

    def receptacle_match(self, category: str, room: str | None = None) -> tuple[str | None, str]:
        kn = self.reads_receptacle(category)
        return kn.receptacle_match(category, room if kn is self.wide else None)

    def receptacle_kind(self, category: str, room: str | None = None) -> str | None:
        return self.receptacle_match(category, room)[0]

    def receptacle_part(self, category: str, room: str | None = None) -> str | None:
        kn = self.reads_receptacle(category)
        return kn.receptacle_part(category, room if kn is self.wide else None)

    def full_name(self, category: str) -> str | None:
        return self.wide.full_name(category)

    def _room_exact(self, snake: str) -> str | None:
        return self.wide._room_exact(snake)

    def _not_a_receptacle(self, words: list[str]) -> bool:
        return self.wide._not_a_receptacle(words)

    # ------------------------------------------------------------------ the term
    def _place(self, obj: str, room: str, receptacle: str, house: tuple[str, ...],
               places: frozenset[tuple[str, str]] = frozenset()):
        """``(entry, strength, credit arguments, rules, house, roles)`` of one question, or
        None when the object matches no entry."""
        m = self.match(obj)
        if m.entry is None:
            return None
        wide_place, args = self._at(room, receptacle)
        # a house named otherwise never gets here (:meth:`term`): matcher 3 reads it all
        wide = self.reads_object(obj) is self.wide or wide_place
        return m.entry, m.strength, args, *self._rules_in(wide, house, places)

    @lru_cache(maxsize=4096)  # noqa: B019 - one instance per process
    def _at(self, room: str, receptacle: str) -> tuple[bool, tuple]:
        """Whether matcher 3 reads the receptacle, and the place's (room, kind, part) as the
        credit reads them: the same for every object asked about there."""
        r = self.room(room)
        rec = self.reads_receptacle(receptacle)
        at = r if rec is self.wide else None
        return rec is self.wide, (r, rec.receptacle_kind(receptacle, at),
                                  rec.receptacle_part(receptacle, at))

    def _rules_in(self, wide: bool, house: tuple[str, ...],
                  places: frozenset[tuple[str, str]] = frozenset()) -> tuple:
        """The credit's rules, the house's table rooms and the rooms' roles: matcher 3's
        rules with the house where it reads the object or the place (module docstring), else
        the trained rules and no house."""
        rooms = self.wide.house(tuple(house)) if wide else None
        roles = self.wide.room_roles(frozenset(places), rooms) if wide else None
        return (None if wide else TRAINED_RULES), rooms, roles

    def term(self, obj: str, room: str, receptacle: str, other_room: float = OTHER_ROOM,
             house: tuple[str, ...] = (),
             places: frozenset[tuple[str, str]] = frozenset()) -> float:
        """Match strength times place credit (module docstring: which matcher's rules)."""
        if self.in_house(house) is self.wide:
            return self.wide.term(obj, room, receptacle, other_room, house, places)
        got = self._place(obj, room, receptacle, house, places)
        if got is None:
            return 0.0
        entry, strength, args, rules, at, roles = got
        return strength * self.wide.place_credit(entry, *args, other_room, at, rules=rules,
                                                 roles=roles)

    def term_match(self, obj: str, room: str, receptacle: str, other_room: float = OTHER_ROOM,
                   house: tuple[str, ...] = (),
                   places: frozenset[tuple[str, str]] = frozenset()) -> tuple[int, str] | None:
        """:meth:`Knowledge.term_match`: which entry place gives :meth:`term` its value."""
        if self.in_house(house) is self.wide:
            return self.wide.term_match(obj, room, receptacle, other_room, house, places)
        got = self._place(obj, room, receptacle, house, places)
        if got is None:
            return None
        entry, _, args, rules, at, roles = got
        return self.wide.place_match(entry, *args, other_room, at, rules=rules, roles=roles)

    def place_credit(self, entry: Entry, *args, **kwargs) -> float:
        return self.wide.place_credit(entry, *args, **kwargs)

    def terms(self, triples: list[tuple], other_room: float = OTHER_ROOM) -> np.ndarray:
        """:meth:`term` of many ``(object, room, receptacle[, house rooms[, house places]])``,
        each the value :meth:`term` gives it.

        Why not :meth:`term` per question: a house's explanations ask for every vocabulary
        category at every place of the house (thousands), a house's first episode spent most
        of its knowledge time there, and the work splits into what depends on the object
        alone (its match, once per object), on the place alone (:meth:`_at`) and on the
        entry and the place (the credit, once per entry a place: many categories share an
        entry)."""
        distinct = list(dict.fromkeys(triples))
        objects: dict[str, tuple] = {}
        credits: dict[tuple, float] = {}
        got: dict[tuple, float] = {}
        for t in distinct:
            obj, room, receptacle = t[:3]
            house = t[3] if len(t) > 3 else ()
            places = t[4] if len(t) > 4 else frozenset()
            if self.in_house(house) is self.wide:
                got[t] = self.wide.term(obj, room, receptacle, other_room, house, places)
                continue
            if obj not in objects:
                objects[obj] = (self.match(obj), self.reads_object(obj) is self.wide)
            m, wide_object = objects[obj]
            if m.entry is None:
                got[t] = 0.0
                continue
            wide_place, args = self._at(room, receptacle)
            wide = wide_object or wide_place
            key = (id(m.entry), args, wide, (house, places) if wide else ())
            if key not in credits:
                rules, at, roles = self._rules_in(wide, house, places)
                credits[key] = self.wide.place_credit(m.entry, *args, other_room, at,
                                                      rules=rules, roles=roles)
            got[t] = m.strength * credits[key]
        return np.array([got[t] for t in triples], dtype=np.float64)


def table(version: int) -> Knowledge | Reading:
    """The table as matcher ``version`` (1-3) or reading 4 reads it, one per process."""
    if version == READING:
        return _reading()
    return knowledge(version)


@lru_cache(maxsize=1)
def _reading() -> Reading:
    return Reading(knowledge(1), knowledge(3))
