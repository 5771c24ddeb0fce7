"""The household knowledge table's entries, match results and modifier rules, and the loading
of its name files (additions, ``household_names.yaml``, the public vocabularies), checked at
load (:mod:`tidyscene.prior.knowledge`, "Matcher version 2/3")."""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from pathlib import Path

from tidyscene.datafiles import load_yaml_file
from tidyscene.prior.texts import phrase


@dataclass(frozen=True)
class Entry:
    kind: str
    places: tuple[tuple[str, str], ...]  # (room or "*", receptacle kind), best first
    rubbish: bool
    #: places kept only in a house without the entry's other rooms (``also_kept``: an iron in
    #: the bedroom's wardrobe where there is no laundry or utility room)
    fallback: frozenset[tuple[str, str]] = frozenset()


@dataclass(frozen=True)
class Match:
    entry: Entry | None
    strength: float
    how: str  # "exact", "alias", "sub-phrase", "embedding" or "none"
    modifiers: tuple[str, ...] = ()  # state modifiers applied to the entry ("dirty", ...)


@dataclass(frozen=True)
class Rule:
    family: tuple[tuple[str, str], ...]  # (room or "*", kind or "*") patterns
    drop: frozenset[str]
    first: tuple[tuple[str, str], ...]
    last: tuple[tuple[str, str], ...]
    containers: dict[str, str]
    replace: str | None
    keep: bool

    def fits(self, entry: Entry) -> bool:
        return any(
            (fr == "*" or fr == r) and (fk == "*" or fk == _base(k))
            for r, k in entry.places
            for fr, fk in self.family
        )


_CAMEL = re.compile(r"(?<=[a-z0-9]{2})(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")


def _snake(category: str) -> str:
    """``DiningTable`` / ``dining table`` / ``dining_table_2`` -> ``dining_table``: CamelCase
    (AI2-THOR, ProcTHOR spellings) split here only, the embedded phrases are left alone."""
    return phrase(_CAMEL.sub("_", str(category))).replace(" ", "_")


def _singulars(word: str) -> list[str]:
    out = []
    if word.endswith("es") and len(word) > 4:
        out.append(word[:-2])
    if word.endswith("s") and len(word) > 3:
        out.append(word[:-1])
    return out


def _with_singulars(snake: str) -> tuple[str, ...]:
    """``snake`` and the spellings with its last word singular (``wine_glasses`` ->
    ``wine_glasses``, ``wine_glass``, ``wine_glasse``): the forms a spelling is looked up by."""
    words = snake.split("_")
    return (snake, *("_".join([*words[:-1], s]) for s in _singulars(words[-1])))


def _base(kind: str) -> str:
    """``kitchen_cabinet:lower`` -> ``kitchen_cabinet`` (an entry place may name a part)."""
    return kind.partition(":")[0]


def _place(text: str) -> tuple[str, str]:
    room, _, rec = str(text).partition("/")
    return room, rec



class TableLoading:
    """The loading methods of :class:`tidyscene.prior.knowledge.Knowledge`: its name files'
    entries, aliases, rooms and receptacles, and the modifier rules, each checked at load."""

    rooms: list[str]
    room_synonyms: dict[str, str]
    rec_kind: dict[str, str]
    generic_heads: dict[str, str]
    entries: dict[str, Entry]
    names: dict[str, str]
    flat: dict[str, str]
    modifiers: dict[str, tuple[Rule, ...]]
    part_words: dict[str, dict[str, str]]
    spelled: dict[str, str]
    told_apart: dict[str, str]

    def _add_names(self, extra: dict, kinds: set[str]) -> None:
        """The additions file's entries and aliases; a name the table already has, an alias of
        an unknown entry or a place of an unknown room or kind is a table error, found at load."""
        rooms = {*self.rooms, "*"}
        new = {
            kind: ((kind, *e.get("aliases", [])), tuple(_place(p) for p in e["places"]))
            for kind, e in (extra.get("objects") or {}).items()
        }
        for kind, (_, places) in new.items():
            for room, rec in places:
                if room not in rooms or _base(rec) not in kinds:
                    raise ValueError(f"addition {kind!r}: unknown place {room}/{rec}")
            self.entries[kind] = Entry(kind, places, False)
        named = [(kind, n) for kind, (names, _) in new.items() for n in names]
        for kind, names in (extra.get("aliases") or {}).items():
            if kind not in self.entries:
                raise ValueError(f"addition: aliases of unknown entry {kind!r}")
            named += [(kind, n) for n in names]
        for kind, n in named:
            if n in self.names:
                raise ValueError(f"addition {n!r}: already a name of {self.names[n]!r}")
            self.names[n] = kind

    def _load_names(self, names: Path, vocab_dir: Path | None, kinds: set[str],
                    generic: frozenset[str] = frozenset()) -> None:
        """Matcher 3's files (module docstring): ``household_names.yaml`` (rooms that serve as
        others, receptacle kinds by room, kinds standing in for others, entries and
        non-receptacles the vocabularies needed) and each vocabulary's aliases. A name of an
        unknown kind, room or entry is a table error, found at load; so is a ``generic`` kind
        standing in for another (any shelf would take a shoe rack's boots)."""
        data = load_yaml_file(names) or {}
        for room, spec in (data.get("rooms_told_apart") or {}).items():
            # a room the table files under another (a guest room is a bedroom), told apart:
            # its spellings name it, and it reads receptacle spellings as that room does
            spellings = [str(sp) for sp in spec.get("spellings") or ()]
            if room in self.rooms or spec.get("of") not in self.rooms or not spellings:
                raise ValueError(f"rooms_told_apart {room!r}: a room already, or unknown room "
                                 f"{spec.get('of')!r}, or no spellings")
            self.rooms.append(room)
            self.told_apart[room] = str(spec["of"])
            for sp in spellings:
                self.room_synonyms[sp] = room
        rooms = set(self.rooms)
        for kind, spellings in (data.get("receptacle_kinds") or {}).items():
            # a kind the table folds into another (a toilet-roll holder is no toilet: the
            # plunger and the brush stand by the toilet, only the roll hangs on the holder)
            if kind in kinds:
                raise ValueError(f"receptacle_kinds: {kind!r} is a kind already")
            kinds.add(kind)
            for sp in spellings:
                self.rec_kind[_snake(sp)] = kind
        before = set(self.names)
        self._add_names({"objects": data.get("objects") or {}}, kinds)
        for n in set(self.names) - before:
            self.flat.setdefault(n.replace("_", ""), self.names[n])
        for room, others in (data.get("room_serves") or {}).items():
            bad = [r for r in (room, *others) if r not in rooms]
            if bad:
                raise ValueError(f"room_serves: unknown room {bad[0]!r}")
            self.serves[room] = tuple(others)
        for room, others in (data.get("room_stands_in") or {}).items():
            bad = [r for r in (room, *others) if r not in rooms]
            if bad:
                raise ValueError(f"room_stands_in: unknown room {bad[0]!r}")
            self.stands_in[room] = tuple(others)
        for kind, ranks in (data.get("receptacle_stands_in") or {}).items():
            # a kind, or "room/*": every place of that room, when the house lacks the room
            room, _, star = str(kind).partition("/")
            of = [] if star == "*" and room in rooms else [kind]
            # a kind standing in may name its room: "corridor/wardrobe", the hall closet, and
            # its part: "kitchen_cabinet:lower", the cupboard under the sink; a list is one
            # rank (a hall closet or the living room's closet under the stairs: the same store)
            groups = tuple(tuple(map(str, k)) if isinstance(k, list) else (str(k),)
                           for k in ranks)
            others = [k for g in groups for k in g]
            bare = [k.rpartition("/")[2].partition(":")[0] for k in others]
            bad = [k for k in (*of, *bare) if k not in kinds]
            bad += [k for k in others if "/" in k and k.rpartition("/")[0] not in rooms]
            bad += [k for k in others if ":" in k and k.rpartition(":")[2] not in set(
                self.part_words.get(k.rpartition("/")[2].partition(":")[0], {}).values())]
            if bad or kind in others:
                raise ValueError(f"receptacle_stands_in {kind!r}: unknown or own kind "
                                 f"{(bad or [kind])[0]!r}")
            if generic & set(bare):
                raise ValueError(f"receptacle_stands_in {kind!r}: generic kind "
                                 f"{sorted(generic & set(bare))[0]!r}")
            self.kind_stands_in[kind] = groups
        outdoors = data.get("outdoors") or {}
        bad = [r for r in outdoors.get("rooms") or () if r not in rooms]
        bad += [k for k in outdoors.get("kinds") or () if k not in kinds]
        if bad:
            raise ValueError(f"outdoors: unknown room or kind {bad[0]!r}")
        # rooms outside the house (a garden shed, a patio) and the kinds at home there
        self.outdoor_rooms = frozenset(outdoors.get("rooms") or ())
        self.outdoor_kinds = frozenset(outdoors.get("kinds") or ())
        bad = [k for k in data.get("single_purpose") or () if k not in kinds]
        if bad:
            raise ValueError(f"single_purpose: unknown kind {bad[0]!r}")
        # stores kept for one kind of thing: a room standing in does not lend them for a shelf
        self.single_purpose = frozenset(data.get("single_purpose") or ())
        for room, marks in (data.get("room_furnished_as") or {}).items():
            # the kinds that furnish a room: two of them in another room make it serve as one
            bad = [k for k in marks if k not in kinds]
            if room not in rooms or bad:
                raise ValueError(f"room_furnished_as {room!r}: unknown room or kind "
                                 f"{(bad or [room])[0]!r}")
            self.furnished_as[room] = frozenset(marks)
        for kind, others in (data.get("related") or {}).items():
            # kinds of one family the table does not relate (a toy box is a box for toys)
            bad = [k for k in (kind, *others) if k not in kinds]
            if bad:
                raise ValueError(f"related {kind!r}: unknown kind {bad[0]!r}")
            self.kin |= {frozenset((kind, k)) for k in others}
        for spelling, by_room in (data.get("receptacles_by_room") or {}).items():
            for room, kind in by_room.items():
                if room not in rooms or kind not in kinds:
                    raise ValueError(f"receptacles_by_room {spelling!r}: unknown {room}/{kind}")
            self.rec_by_room[_snake(spelling)] = dict(by_room)
        self.not_receptacles = self.not_receptacles | frozenset(data.get("not_receptacles") or ())
        self.strip_prefixes = tuple(data.get("strip_prefixes") or ())
        self._refine_places(data, kinds)
        for name, kind in (data.get("senses") or {}).items():
            # a name the table gives to one entry that means another (a dishrag washes the
            # dishes at the sink; the table files it with the tea towels): re-pointed here
            if name not in self.names or kind not in self.entries:
                raise ValueError(f"senses {name!r}: not a table name, or unknown entry {kind!r}")
            self.names[name] = kind
            self.flat[name.replace("_", "")] = kind
        for f in sorted(vocab_dir.glob("*.yaml")) if vocab_dir is not None else ():
            vocab = load_yaml_file(f) or {}
            self.vocabularies[f.stem] = vocab
            for name, kind in (vocab.get("objects") or {}).items():
                if kind not in self.entries:
                    raise ValueError(f"{f.name}: {name!r} names unknown entry {kind!r}")
                self.vocab_names.setdefault(self.clean(name), kind)
            for name, kind in (vocab.get("spelled") or {}).items():
                # the vocabulary's own spelling means what the vocabulary means by it (AI2-THOR's
                # ScrubBrush is its bathrooms' toilet brush), read before the words' meaning
                if kind not in self.entries:
                    raise ValueError(f"{f.name}: spelled {name!r} names unknown entry {kind!r}")
                self.spelled.setdefault(str(name), kind)
            for name, kind in (vocab.get("receptacles") or {}).items():
                if kind not in kinds:
                    raise ValueError(f"{f.name}: {name!r} names unknown receptacle {kind!r}")
                self.vocab_recs.setdefault(self.clean(name), kind)


    def _refine_places(self, data: dict, kinds: set[str]) -> None:
        """Matcher 3's refinements of the table's places, by class of entry: ``place_parts``
        (``room/kind:part: [entries]``: the entries' ``room/kind`` place names that part: the
        small stores of a kitchen's odds-and-ends drawer), ``kept_first`` (``room/kind:
        [entries]``: a place put before the entries' own, of a kind matcher 3 tells apart:
        ``receptacle_kinds``) and ``also_kept`` (the same, appended after them, for a house
        without their rooms: a ``fallback`` place, no credit where the house has one of the
        entry's own rooms, or a room furnished as one). An unknown entry, part or place, or an
        entry without the place it refines, is a table error, found at load."""
        for place, names in (data.get("place_parts") or {}).items():
            room, full = _place(place)
            kind, _, part = full.partition(":")
            if part not in set(self.part_words.get(kind, {}).values()):
                raise ValueError(f"place_parts {place!r}: {kind!r} has no part {part!r}")
            for name in names:
                entry = self.entries.get(name)
                if entry is None or (room, kind) not in entry.places:
                    raise ValueError(f"place_parts {place!r}: {name!r} has no place {room}/{kind}")
                self.entries[name] = replace(entry, places=tuple(
                    (room, full) if p == (room, kind) else p for p in entry.places))
        for section in ("kept_first", "also_kept"):
            for place, names in (data.get(section) or {}).items():
                room, kind = _place(place)
                if room not in {*self.rooms, "*"} or _base(kind) not in kinds:
                    raise ValueError(f"{section}: unknown place {place!r}")
                for name in names:
                    entry = self.entries.get(name)
                    if entry is None or (room, kind) in entry.places:
                        raise ValueError(f"{section} {place!r}: unknown entry or its own place "
                                         f"{name!r}")
                    if section == "kept_first":
                        entry = replace(entry, places=((room, kind), *entry.places))
                    else:
                        entry = replace(entry, places=(*entry.places, (room, kind)),
                                        fallback=entry.fallback | {(room, kind)})
                    self.entries[name] = entry

    @staticmethod
    def _rule(r: dict) -> Rule:
        return Rule(
            family=tuple(_place(p) for p in r["family"]),
            drop=frozenset(r.get("drop", ())),
            first=tuple(_place(p) for p in r.get("first", ())),
            last=tuple(_place(p) for p in r.get("last", ())),
            containers=dict(r.get("containers") or {}),
            replace=r.get("replace"),
            keep=bool(r.get("keep", False)),
        )

    def _check_modifiers(self, kinds: set[str]) -> None:
        """A modifier naming an unknown room, kind or entry is a table error, found at load."""
        rooms = {*self.rooms, "*"}
        for name, rules in self.modifiers.items():
            for rule in rules:
                for room, kind in (*rule.first, *rule.last):
                    if room not in rooms or _base(kind) not in kinds:
                        raise ValueError(f"modifier {name!r}: unknown place {room}/{kind}")
                for kind in rule.drop:
                    if kind not in kinds:
                        raise ValueError(f"modifier {name!r}: unknown kind {kind!r} in drop")
                for target in (*rule.containers.values(), *filter(None, [rule.replace])):
                    if target not in self.entries:
                        raise ValueError(f"modifier {name!r}: unknown entry {target!r}")

    def _qualifier_index(self, stop: set[str]) -> dict[str, str]:
        """Distinctive qualifier words: in the spellings of exactly one kind, not a generic
        head, not a word of a room name nor a one-word room synonym, not a stop word."""
        roomish = {w for r in self.rooms for w in r.split("_")}
        roomish |= {r for r in self.room_synonyms if "_" not in r}
        kinds: dict[str, set[str]] = {}
        for spelling, kind in self.rec_kind.items():
            for w in spelling.split("_"):
                kinds.setdefault(w, set()).add(kind)
        return {
            w: next(iter(ks))
            for w, ks in kinds.items()
            if len(ks) == 1 and w not in self.generic_heads and w not in roomish and w not in stop
        }

    # ------------------------------------------------------------------ embeddings
