"""The place credit of the household knowledge table (:mod:`tidyscene.prior.knowledge`): how
well a (room, receptacle) matches an object's entry places, and the term the prior adds.

Parts of a kind. A kitchen has upper and lower cabinets and drawers, all of kind
``kitchen_cabinet``; most things may go in any of them (the entry says ``kitchen_cabinet`` and
every part gets full credit), but pans go low and cutlery in a drawer: an entry's place
``kitchen/kitchen_cabinet:lower`` names a part, and a scene receptacle known to be another part
of the kind (the table's ``receptacle_parts``: its spellings, then its words, ``top`` -> upper)
gets ``DECAY`` times the credit, as if the place came one rank later. A receptacle whose part is
not known (a plain ``cupboard``) gets full credit.

The place credit: the entry's places are tried best first, place ``i`` worth ``DECAY ** i``
times 1 (room and kind match), ``STAR`` (``*/kind``), ``OTHER_ROOM`` (kind matches, another
room) or ``GENERIC`` (the scene's receptacle is a generic ``cabinet``/``shelf`` and the place is
a specific one of that family, or the reverse, or the two kinds are declared ``related`` in the
table, e.g. a linen cupboard and a bathroom cabinet; times ``OTHER_ROOM`` in another room); the
best is taken and multiplied by the match strength. These constants were fixed before any
measurement; only the term's weight and gate are chosen by cross-validation, and so is the
other-room credit: ``OTHER_ROOM`` is the table's constant, and a weights file may store its own
value (the default file: 0, no credit for the right kind in the wrong room, since at 0.5 a hat
on a kitchen shelf gained half a shelf's credit), passed as ``other_room``.

The rules of matcher 3 (a room serving as others, rooms the house lacks, unknown parts) are
described in :mod:`tidyscene.prior.knowledge`'s docstring ("Matcher version 3"). The constants
live here, where the credit reads them: a study that changes one (``ABSENT_ROOM``, ...) sets
it on this module (the knowledge module re-exports ``DECAY``, ``STAR`` and ``OTHER_ROOM``).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from tidyscene.prior.entries import Entry


class Roles(dict[str, frozenset[str]]):
    """The rooms each table room of a house is furnished as (:meth:`PlaceCredit.room_roles`),
    and ``kinds``: the receptacle kinds each table room holds, where the house's receptacles
    are known (a room not in it: not known)."""

    kinds: dict[str, frozenset[str]]

    def __init__(self, roles=(), kinds: dict[str, frozenset[str]] | None = None):
        super().__init__(roles)
        self.kinds = kinds or {}


#: From this many distinct (object, room, receptacle) questions a progress bar is drawn (on
#: a terminal): objects in words that the table does not name are each embedded
PROGRESS_FROM = 500

DECAY = 0.75
STAR = 0.75
OTHER_ROOM = 0.5
GENERIC = 0.5
#: Generic receptacle kinds and the family word a specific kind must contain to be "of" them.
GENERIC_FAMILY = {"cabinet": "cabinet", "shelf": "shelf"}
#: Matcher 3: a room that serves as another (a child's room is a bedroom) gets this factor for
#: the other room's places: as if the place came one rank later.
ROOM_ALSO = DECAY
#: Matcher 3: when the house has none of an entry's rooms, its places credit their kinds in
#: any room at this factor (as a ``*`` place does), so the object goes to its usual kind of
#: receptacle wherever that stands (a stapler to the bedroom desk in a house without a home
#: office). A house with one of its rooms keeps the other rooms' places at ``other_room``.
ABSENT_ROOM = STAR
#: Matcher 3: a place of a room the house lacks, in the first room standing in for it
#: (``room_stands_in``; later ones a rank later each), as one rank later; a generic kind
#: (``GENERIC_KINDS``) only when the house has none of the entry's rooms (as ``"specific"``).
STAND_IN = ABSENT_ROOM
#: Matcher 3: a kind standing in for a place's kind (``receptacle_stands_in``: a wardrobe for
#: a shoe rack; ``corridor/wardrobe``, the hall closet, only in a corridor or a room serving as
#: one), for a place of a room the house lacks or of any room: as one rank later, the
#: next stand-in kind a rank later again. The judge is not told which kinds the house has, so
#: a house with the place's own kind ranks it first, by that rank.
KIND_STAND_IN = DECAY
#: Matcher 3: which places of such an entry the absent-room rule credits: ``"all"``,
#: ``"first"`` (its usual place only) or ``"specific"`` (not a generic kind: cabinet, shelf,
#: box, table, floor -- the towers judge those).
ABSENT_PLACES = "first"
#: the generic kinds ``"specific"`` leaves out
GENERIC_KINDS = frozenset({"cabinet", "shelf", "storage_box", "table", "carpet"})
#: Matcher 3: a place names a part (``kitchen_cabinet:drawer``) and the scene's receptacle is of
#: the kind but its part is not known (a plain ``Cabinet`` in a kitchen): halfway, in rank,
#: between the named part (1) and another part (``DECAY``).
PART_UNKNOWN = DECAY**0.5
#: Matcher 3: a room holding this many of the kinds that furnish a room the house lacks
#: (``room_furnished_as``: a sofa, a coffee table, a tv stand for a living room) serves as that
#: room: one such piece may stand anywhere, two make the corner a room of that kind.
FURNISHED_FROM = 2
#: Matcher 3's place rules (module docstring): a named part before an unknown one, rooms that
#: serve as others, rooms the house lacks, rooms furnished as a missing one (``roles``), the
#: kinds the names file relates (``kin``: a toy box and a storage box). Reading 4
#: (:mod:`tidyscene.prior.reading`) keeps only ``serves`` for the names matcher 1 reads.
RULES = frozenset({"parts", "serves", "absent", "roles", "kin"})


class PlaceCredit:
    """The place-credit and term methods of :class:`tidyscene.prior.knowledge.Knowledge`
    (which provides ``match``, ``room``, ``receptacle_kind``, ``clean`` and the tables read
    here: ``part_words``, ``part_spelling``, ``serves``, ``stands_in``, ``related``)."""

    matcher: int
    part_words: dict[str, dict[str, str]]
    part_spelling: dict[str, str]
    serves: dict[str, tuple[str, ...]]
    stands_in: dict[str, tuple[str, ...]]
    kind_stands_in: dict[str, tuple[tuple[str, ...], ...]]
    furnished_as: dict[str, frozenset[str]]
    related: set[frozenset[str]]
    kin: set[frozenset[str]]
    outdoor_rooms: frozenset[str]
    outdoor_kinds: frozenset[str]
    single_purpose: frozenset[str]

    @lru_cache(maxsize=4096)  # noqa: B019 - one instance per process
    def receptacle_part(self, category: str, room: str | None = None) -> str | None:
        """The part of its kind a scene receptacle is (``top_cabinet`` -> ``upper``), or None
        when its kind has no parts or its spelling and words do not tell."""
        kind = self.receptacle_kind(category, room)
        if kind not in self.part_words:
            return None
        snake = self.clean(category)
        if snake in self.part_spelling:
            return self.part_spelling[snake]
        words = self.part_words[kind]
        return next((words[w] for w in reversed(snake.split("_")) if w in words), None)

    def place_credit(
        self,
        entry: Entry,
        room: str | None,
        kind: str | None,
        part: str | None = None,
        other_room: float = OTHER_ROOM,
        house: frozenset[str] | None = None,
        rules: frozenset[str] | None = None,
        roles: Roles | None = None,
    ) -> float:
        """How well (room, kind[, part]) matches the entry's places, 0..1 (module docstring);
        ``other_room``: the factor of a place of the right kind in another room. Matcher 3 also
        reads ``house``, the table rooms of the house (None: not known), for the rooms that
        serve as others and the places of rooms the house lacks. ``rules``: which of matcher
        3's place rules apply (:data:`RULES`; None: all of them for matcher 3, none before);
        ``roles``: the rooms each room of the house is furnished as (:meth:`room_roles`)."""
        return max((c for _, c, _ in self._place_credits(entry, room, kind, part, other_room,
                                                           house, rules, roles)), default=0.0)

    def place_match(
        self,
        entry: Entry,
        room: str | None,
        kind: str | None,
        part: str | None = None,
        other_room: float = OTHER_ROOM,
        house: frozenset[str] | None = None,
        rules: frozenset[str] | None = None,
        roles: Roles | None = None,
    ) -> tuple[int, str] | None:
        """Which of the entry's places gives :meth:`place_credit` its value, and how it fits:
        ``"place"`` (its room and kind), ``"any room"`` (a ``*`` place), ``"part"`` (its room
        and kind, another or an unknown part), ``"serves"`` (a room that serves as its room),
        ``"absent room"`` (its kind; the house has none of the entry's rooms), ``"usual room
        absent"`` (its kind; the house lacks the usual room, the first place's),
        ``"stands in"`` (its kind, in a room standing in for its room, which the house lacks),
        ``"kind stands in"`` (a kind standing in for its kind, ``receptacle_stands_in``, where
        its room is absent or any), ``"other room"`` or
        ``"related"`` (a kind of its family, or declared related). None: no credit. Explanations
        say which (:mod:`tidyscene.aeg.explain`)."""
        best = None
        for i, c, how in self._place_credits(entry, room, kind, part, other_room, house, rules,
                                             roles):
            if c > 0 and (best is None or c > best[0]):
                best = (c, i, how)
        return None if best is None else (best[1], best[2])

    def _rules(self, rules: frozenset[str] | None) -> frozenset[str]:
        if rules is None:
            return RULES if self.matcher >= 3 else frozenset()
        return rules

    def _place_credits(self, entry, room, kind, part, other_room, house, rules=None,
                       roles=None):
        """``(place index, credit, how)`` of every entry place that fits (:meth:`place_match`).

        Each place's credit is a room factor times a kind factor times ``DECAY ** i``, each
        factor read from a table of ``(condition, factor, how)`` rows: the room factor is the
        largest factor whose condition holds (the first among equals names the rule), the
        kind factor the first row that holds (:func:`_best`, :func:`_first`)."""
        if kind is None:
            return
        rules = self._rules(rules)
        if "absent" not in rules:
            house = None
        if house is None or "roles" not in rules:
            roles = None
        # the kinds each room of the house holds (known where its receptacles are given)
        held = getattr(roles, "kinds", {})
        roles = roles or {}
        # rooms the house has only as a room furnished as them (an open-plan kitchen's sitting
        # corner is the living room): present, and serving as them, like a room_serves room
        furnished = frozenset().union(*roles.values())
        serving = (*self.serves.get(room, ()), *roles.get(room, ())) if room is not None else ()
        parts = kind in self.part_words
        # the absent-room rule speaks for the places of rooms the house lacks: a place of such
        # a room credits its kind in a room that stands in for it (room_stands_in: a bedroom
        # for a home office); where none stands in, the usual place (the first) credits its
        # kind anywhere -- any kind when the house has none of the object's rooms, only a
        # specific kind (a desk, not a shelf) otherwise. The same holds for the rooms standing
        # in: where the house has one of the object's rooms, they take only a specific kind
        # (a suitcase's closet shelf is no bedroom shelf beside the bedroom's wardrobe)
        none_present = house is not None and not any(
            self.present(r, house) or r in furnished for r, _ in entry.places if r != "*")
        absent_how = "absent room" if none_present else "usual room absent"
        # the usual kind of receptacle: the first place of a specific kind (a washing machine
        # after a laundry room's shelf, a desk)
        usual = next((i for i, (_, p) in enumerate(entry.places)
                      if p.partition(":")[0] not in GENERIC_KINDS), None)
        # a room outside the house (a garden shed) keeps only its own things: a place of any
        # room ("*": a cleaning cupboard, a freezer) means any room indoors, but for a kind at
        # home outdoors (garden storage); the vacuum cleaner is no garden shed's, though a
        # garage shelf is a cleaning cupboard's kin
        outdoors = house is not None and room in self.outdoor_rooms
        # a fallback place (``also_kept``: an iron in the bedroom's wardrobe) is for a house
        # without the entry's own rooms: none where the house has one, or a room furnished as
        # one (a boot room with the washing machine and the dryer is the laundry room)
        own_rooms = house is not None and bool(entry.fallback) and any(
            self.present(r, house) or r in furnished
            for r, k in entry.places if r != "*" and (r, k) not in entry.fallback)
        for i, (p_room, p_full) in enumerate(entry.places):
            p_kind, _, p_part = p_full.partition(":")
            if outdoors and p_room == "*" and p_kind not in self.outdoor_kinds:
                continue
            if own_rooms and (p_room, p_full) in entry.fallback:
                continue
            own = house is not None and p_room != "*" and self.present(p_room, house)
            absent = house is not None and p_room != "*" and not own and p_room not in furnished
            # a room furnished as the place's room need not have all its kinds: the kinds
            # standing in count there as where the room is missing
            by_furniture = house is not None and p_room in furnished and not own
            lacking = absent or by_furniture
            # a room the house has without the place's kind (a hallway with no coat rack): the
            # kinds standing in take the place there (its closet keeps the coats)
            unheld = own and p_room in held and p_kind not in held[p_room]
            # a kind standing in for the place's kind (a wardrobe for a shoe rack) takes the
            # place as its own kind would, a rank later per stand-in kind: for a place of a room
            # the house lacks, or of any room ("*"); never a generic kind (load refuses one)
            stand_kind = 1.0
            if p_kind != kind and (lacking or unheld or (house is not None and p_room == "*")):
                kinds = (*self.kind_stands_in.get(p_kind, ()),
                         *(self.kind_stands_in.get(f"{p_room}/*", ()) if lacking else ()))
                at = self._stand_index(kinds, kind, room, serving)
                if at is not None:
                    stand_kind = KIND_STAND_IN * DECAY ** at[0]
                    p_kind, p_part = kind, at[1]
            stands = ([r for r in self.stands_in.get(p_room, ()) if r in house or r in furnished]
                      if absent and (none_present or p_kind not in GENERIC_KINDS) else [])
            applies = absent and _absent_applies(i, p_kind, none_present, usual)
            away = p_room not in (room, "*")
            serves = "serves" in rules and away and p_room in serving
            # the first room standing in takes the place at STAND_IN, later ones a rank later
            # (a room furnished as one standing in is that one)
            at_stand = next((j for j, r in enumerate(stands)
                             if r == room or r in roles.get(room, ())), None)
            stand_in = (at_stand is not None, STAND_IN * DECAY ** at_stand
                        if at_stand is not None else 0.0, "stands in")
            if p_kind == kind:
                c, how = _best((
                    (p_room == room, 1.0, "place"),
                    (p_room == "*", STAR, "any room"),
                    (away, other_room, "other room"),
                    (serves, ROOM_ALSO, "serves"),
                    # no room standing in: the usual place's kind counts anywhere
                    (away and applies and not stands, ABSENT_ROOM, absent_how),
                    stand_in,
                    # the usual kind still counts wherever else it stands, a rank after the
                    # first room standing in (a shoe rack in the bedroom of a house without a
                    # hallway; desk things to the kids' room desk before the bedroom's
                    # nightstand; not a shelf: that would be whatever shelf the towers like)
                    (away and applies and bool(stands) and at_stand is None
                     and p_kind not in GENERIC_KINDS, ABSENT_ROOM * DECAY, absent_how),
                    # a room furnished as the place's room is as its first room standing in:
                    # the usual kind counts elsewhere a rank later (a study's bookcase for a
                    # book where the kitchen's sitting corner has none)
                    (away and by_furniture and i == usual and p_kind not in GENERIC_KINDS,
                     ABSENT_ROOM * DECAY, absent_how),
                ))
                # a kind standing in may name its part (the kitchen's cupboard under the sink
                # for a cleaning cupboard): the part counts as a place's would
                f, k_how = _first((
                    (bool(p_part and part and p_part != part), DECAY, "part"),
                    (bool(p_part and part is None and parts and "parts" in rules),
                     PART_UNKNOWN, "part"),
                ))
                if stand_kind < 1.0:
                    f, k_how = f * stand_kind, "kind stands in"
                c *= f
                # a kind standing in is what is said of the place; a part's note replaces
                # only a plain "place" (a room standing in keeps its own reason)
                if k_how == "kind stands in" or (how == "place" and k_how):
                    how = k_how
            elif (_same_family(p_kind, kind) or frozenset((p_kind, kind)) in self.related
                  or "kin" in rules and frozenset((p_kind, kind)) in self.kin):
                # a related kind counts in the place's room, one serving as it or standing in
                # for it; not anywhere for a room the house lacks: the kin of a garage shelf
                # anywhere is whatever shelf the towers like. A room standing in lends its
                # shelves and cupboards for a generic place, not a store kept for one kind of
                # thing (``single_purpose``): a playroom's shelf in the living room is no
                # bookcase, a bookcase is the books'
                lends = not (p_kind in GENERIC_FAMILY and kind in self.single_purpose)
                c, how = _best((
                    (not away, 1.0, "related"),
                    (away, other_room, "related"),
                    (serves, ROOM_ALSO, "related"),
                    stand_in if lends else (False, 0.0, ""),
                ))
                c, how = GENERIC * c, "related"
            else:
                continue
            yield i, c * DECAY**i, how

    def _stand_index(self, kinds: tuple[tuple[str, ...], ...], kind: str, room: str | None,
                     serving: tuple[str, ...] = ()) -> tuple[int, str] | None:
        """The rank of ``kind`` in ``room`` among the kinds standing in, best first
        (``receptacle_stands_in``: each rank a kind or ``room/kind`` -- a wardrobe in a corridor
        is the hall closet, in a bedroom it is not -- or several of them; ``serving``: the rooms
        ``room`` serves as), and the part it names (``kitchen_cabinet:lower``; "" for none), or
        None."""
        for j, group in enumerate(kinds):
            for k in group:
                k_room, _, k_full = k.rpartition("/")
                k_kind, _, k_part = k_full.partition(":")
                if k_kind == kind and (not k_room or k_room == room or k_room in serving):
                    return j, k_part
        return None

    @lru_cache(maxsize=256)  # noqa: B019 - one instance per process
    def room_roles(self, places: frozenset[tuple[str, str]],
                   house: frozenset[str] | None) -> Roles:
        """The rooms each table room of a house is furnished as: a room the house lacks
        (nor a room serving as it) whose furnishing kinds (``room_furnished_as``) stand, at
        least :data:`FURNISHED_FROM` of them, in one room (an open-plan kitchen with a sofa and
        a coffee table is the sitting room; a utility room with the coat rack and the shoe
        rack by the back door is the entry). ``places``: the house's (room category,
        receptacle category) pairs."""
        if not places or house is None:
            return Roles()
        kinds: dict[str, set[str]] = {}
        for room_category, receptacle in places:
            r = self.room(room_category)
            k = self.receptacle_kind(receptacle, r) if r is not None else None
            if r is not None:
                kinds.setdefault(r, set())
                if k is not None:
                    kinds[r].add(k)
        out = {}
        for r, ks in sorted(kinds.items()):
            got = frozenset(role for role, marks in self.furnished_as.items()
                            if role != r and not self.present(role, house)
                            and len(ks & marks) >= FURNISHED_FROM)
            if got:
                out[r] = got
        return Roles(out, {r: frozenset(ks) for r, ks in kinds.items()})

    def present(self, room: str, house: frozenset[str]) -> bool:
        """Whether a house of these table rooms has ``room``, or a room that serves as it."""
        return room in house or any(room in self.serves.get(h, ()) for h in house)

    @lru_cache(maxsize=1024)  # noqa: B019 - one instance per process
    def house(self, room_categories: tuple[str, ...]) -> frozenset[str] | None:
        """The table rooms of a house's room categories (None: none given, not known)."""
        if not room_categories:
            return None
        return frozenset(r for r in map(self.room, room_categories) if r is not None)

    def term(
        self,
        obj: str,
        room: str,
        receptacle: str,
        other_room: float = OTHER_ROOM,
        house: tuple[str, ...] = (),
        places: frozenset[tuple[str, str]] = frozenset(),
    ) -> float:
        """Match strength times place credit for one (object, room, receptacle); ``house``,
        the house's room categories, ``places`` its (room, receptacle) categories (matcher 3
        reads them; empty: not known)."""
        m = self.match(obj)
        if m.entry is None:
            return 0.0
        args, roles = self._question(room, receptacle, other_room, house, places)
        return m.strength * self.place_credit(m.entry, *args, roles=roles)

    def term_match(
        self,
        obj: str,
        room: str,
        receptacle: str,
        other_room: float = OTHER_ROOM,
        house: tuple[str, ...] = (),
        places: frozenset[tuple[str, str]] = frozenset(),
    ) -> tuple[int, str] | None:
        """Which of the object's entry places gives :meth:`term` its value, and how
        (:meth:`place_match`); None where the table gives the place no credit."""
        m = self.match(obj)
        if m.entry is None:
            return None
        args, roles = self._question(room, receptacle, other_room, house, places)
        return self.place_match(m.entry, *args, roles=roles)

    def _question(self, room: str, receptacle: str, other_room: float,
                  house: tuple[str, ...], places: frozenset[tuple[str, str]]
                  ) -> tuple[tuple, Roles | None]:
        """The credit's arguments after the entry for one place -- (room, kind, part,
        other_room, house rooms) -- and the rooms' roles, as :meth:`term` and
        :meth:`term_match` both ask them (matcher 3 reads the room and the house)."""
        r = self.room(room)
        at = r if self.matcher >= 3 else None
        rooms = self.house(tuple(house)) if self.matcher >= 3 else None
        roles = self.room_roles(frozenset(places), rooms) if self.matcher >= 3 else None
        return (r, self.receptacle_kind(receptacle, at), self.receptacle_part(receptacle, at),
                other_room, rooms), roles

    def terms(
        self, triples: list[tuple], other_room: float = OTHER_ROOM
    ) -> np.ndarray:
        """:meth:`term` of many ``(object, room, receptacle[, house rooms[, house places]])``."""
        # a house asks about few distinct triples many times: each is worked out once
        distinct = list(dict.fromkeys(triples))
        if len(distinct) >= PROGRESS_FROM:  # thousands of objects in words: show the work
            from tqdm import tqdm

            from tidyscene.bars import bar_options

            distinct = tqdm(distinct, desc="matching objects to the knowledge table",
                            **bar_options())
        got = {
            t: self.term(*t[:3], other_room=other_room, house=t[3] if len(t) > 3 else (),
                         places=t[4] if len(t) > 4 else frozenset())
            for t in distinct
        }
        return np.array([got[t] for t in triples], dtype=np.float64)


def _absent_applies(i: int, kind: str, none_present: bool = True,
                    usual: int | None = 0) -> bool:
    """Whether the absent-room rule credits an entry's place ``i`` of ``kind``
    (:data:`ABSENT_PLACES` when the house has none of the entry's rooms, and the usual kind;
    else only the usual kind). ``usual``: the entry's first place of a specific kind, its
    usual kind of receptacle (a laundry room's washer after its shelf)."""
    if not none_present:
        return i == usual and kind not in GENERIC_KINDS
    if ABSENT_PLACES == "first":
        return i in (0, usual)
    if ABSENT_PLACES == "specific":
        return kind not in GENERIC_KINDS
    return True



def _best(rows) -> tuple[float, str]:
    """The largest factor of the ``(condition, factor, how)`` rows whose condition holds, and
    its ``how`` (the first among equals); ``(0.0, "")`` when none holds."""
    best = (0.0, "")
    found = False
    for holds, factor, how in rows:
        if holds and (not found or factor > best[0]):
            best, found = (factor, how), True
    return best


def _first(rows) -> tuple[float, str]:
    """The factor and ``how`` of the first ``(condition, factor, how)`` row that holds;
    ``(1.0, "")`` when none does."""
    return next(((f, how) for holds, f, how in rows if holds), (1.0, ""))


def _same_family(a: str, b: str) -> bool:
    """A generic kind (``cabinet``, ``shelf``) and a specific kind of its family."""
    for g, word in GENERIC_FAMILY.items():
        if (a == g and b != g and word in b) or (b == g and a != g and word in a):
            return True
    return False

