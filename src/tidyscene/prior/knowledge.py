"""Household knowledge as a term of the placement prior: where obvious things go.

Housekeep's annotations are permissive (a place is correct when 6 of 10 annotators accept it;
``kitchen|top_cabinet`` is correct for 118 of 269 objects), so a prior learned from them alone
puts most everyday things in the kitchen top cabinet. ``data/household_knowledge.yaml`` says,
for about a thousand everyday object kinds, which places are *the* places, best first
("room/receptacle_kind", ``*`` = any room), and which things are rubbish. This module turns it
into a number per (object, room, receptacle) that the prior adds to its blended score
(docs/history.md records how the term was chosen).

Matching an object category (``herring_fillets``, ``dirty_socks``) to an entry, strongest
first:

1. exact kind or alias (also with a plural ``s``/``es`` dropped): strength 1;
2. a *state modifier* (the table's ``modifiers:``; ``dirty``, ``spare``, ``frozen``,
   ``empty`` ...) taken out, the rest matched by 1, 3 or 4 at that strength, and the entry's
   places rewritten by the modifier's first rule whose family fits (below);
3. the longest contiguous sub-phrase that is a kind or alias (``mustard`` of ``mustard_bottle``;
   ties broken by MiniLM cosine to the whole phrase): strength ``0.6 + 0.4 * covered words``;
4. MiniLM cosine of the phrase to every kind/alias: strength ``(cos - 0.6) / 0.4`` clipped to
   [0, 1] (below 0.6 nothing matches).

Matcher version 2 (a weights file names its version; files that name none, the default among
them, use 1, so they judge as they were trained). Found by auditing :meth:`Knowledge.match` over
Housekeep's train object names only; it reads ``data/household_knowledge_additions.yaml`` too
(nine plain names the audit found matched wrongly, and the packaging words) and changes three
steps:

- 1 also compares the phrases with their underscores taken out, so a closed compound matches its
  open spelling (``coffeemaker`` is ``coffee_maker``, ``frypan`` ``fry_pan``);
- 3 takes only a sub-phrase that ends at the phrase's head (its last word: ``socks`` of
  ``striped_socks``) or is followed only by packaging words (``packaging_heads``: ``chocolate``
  of ``chocolate_box``, ``tea`` of ``tea_can_pack``). A modifier is not the thing: a knife block
  is no knife, a spoon rest no spoon (version 1 matched both to the modifier's entry at 0.8);
- 4 counts at most ``WEAK`` when the nearest name's head word differs from the phrase's
  (``peppermint`` is near ``bell_pepper``, ``condiment`` near ``egg_cup``, but neither is one).
  Heads agree when the last words are equal (a plural dropped) or one ends with the other
  (``racquetball`` and ``ball``).

Matcher version 3 (``docs/names.md``; ``graph categories --check`` reads a scene with the
default file's version) is version 2 plus what real scene graphs'
names and houses need, all data: ``data/household_names.yaml`` and one file per public
vocabulary in ``data/vocabularies/`` (AI2-THOR, ScanNet200, LVIS, Objects365, HSSD,
ReplicaCAD, Housekeep train names; each file's header names its source):

- a name is *cleaned* first: a parenthesised sense dropped (LVIS ``stapler_(stapling_machine)``),
  a leading item number (YCB ``002_master_chef_can``), trailing instance numbers and a dataset
  prefix (ReplicaCAD ``frl_apartment_``); Objects365's ``pen/pencil`` is its whole name as a
  vocabulary spells it, else its strongest alternative;
- after an exact kind or alias, a vocabulary's alias of an entry matches at strength 1
  (``how == "alias"``; the gate reads it as a name), before a plural is dropped (LVIS's
  ``grits`` is a food, not ``grit``);
- a receptacle spelling may mean another kind in a room (``receptacles_by_room``: a side table
  in a bedroom is a nightstand, a ``bottom_cabinet`` in a bathroom a bathroom cabinet), then a
  vocabulary's receptacle aliases, then version 2's steps;
- a room may serve as others (``room_serves``: a child's room is a bedroom too): their places
  credit it at ``ROOM_ALSO``; so does a room furnished as a room the house lacks
  (``room_furnished_as``, two of its kinds: an open-plan kitchen with the sofa and the coffee
  table is the sitting room, a utility room with the coat rack and the shoe rack the entry),
  read from the house's receptacles (the requests' ``house_places``): the house then has that
  room, and the room stands in where it would;
- kinds of one family the table does not relate (``related`` in the names file: a toy box and
  a storage box) are related for matcher 3's names (the rule ``kin``);
- a place of a room the house lacks (nor one serving as it) credits its kind in the rooms that
  stand in for that room (``room_stands_in``: a bedroom for a home office) at ``STAND_IN``, a
  rank later per later stand-in -- a generic kind (a shelf, a cabinet) only when the house has
  none of the entry's rooms, so a suitcase's closet shelf does not make a bedroom shelf the
  equal of the bedroom's wardrobe; where no stand-in is in the house, the entry's first place
  credits its kind in any room at ``ABSENT_ROOM`` (``ABSENT_PLACES``) -- any kind when the house
  has none of the entry's rooms, a specific one (a desk, not a shelf) when only the usual room
  is missing: the object goes to its usual kind of receptacle wherever that stands. The usual
  kind (the entry's first place of a specific kind: a laundry room's washer after its shelf)
  also counts beyond the rooms standing in, a rank after the first of them (a bedroom shoe rack
  in a house without a hallway, whose living room stands in; a kitchen washer before the
  bathroom cabinet standing in for the laundry room's). A kind the house may lack
  has kinds standing in for it (``receptacle_stands_in``: a wardrobe for a shoe rack, a side
  table for a hall table, the hall closet -- ``corridor/wardrobe``, a kind in one room -- for a
  cleaning cupboard, a living room's closet at the same rank: ``[corridor/wardrobe,
  living_room/wardrobe]``; a kind's part: ``kitchen_cabinet:lower``, the cupboard under the
  sink; ``closet/*``, a wardrobe for a walk-in closet's places), read for a
  place of a room the house lacks or of any room at ``KIND_STAND_IN``, one rank later each;
  never a generic kind, and a related kind (a shelf for a garage shelf) gets no credit outside
  the place's room and the rooms serving or standing in for it: the object does not go to
  whatever shelf scores high elsewhere. The house is the requests' ``house_rooms``; without
  them (training, a place asked about alone) this rule is off;
- a room outside the house (``outdoors``: a garden shed, a patio) keeps only its own things:
  a place of any room (``*``: a cleaning cupboard) counts there only for a kind at home
  outdoors (garden storage, the bins), so the vacuum cleaner is no garden shed's;
- a receptacle of a kind with parts whose part is not known (a kitchen ``Cabinet``) gets
  ``PART_UNKNOWN`` of a place naming a part (a fork's drawer), no longer full credit;
- the table's places refined by class of entry (``household_names.yaml``): ``place_parts`` (a
  kitchen's small stores -- batteries, a torch, tape, scissors -- in its drawer),
  ``kept_first`` / ``also_kept`` (a place before or after an entry's own: an iron in the
  bedroom's wardrobe in a house without a laundry or utility room), ``receptacle_kinds`` (a
  kind the table folds into another: a toilet-roll holder is no toilet), ``senses`` (a name
  the table files under another entry: a dishrag washes the dishes, it is no tea towel); and a
  vocabulary's own spelling read as the vocabulary means it (``spelled``: AI2-THOR's
  ``ScrubBrush`` is a toilet brush, a scrub brush in words a dish brush).

Modifiers. The *family* of an entry is read from its own places: a rule's ``family`` is a list
of ``room/kind`` patterns (``*`` = any) and fits when one of the entry's places matches one of
them (clothes and linen are the entries with a ``laundry_basket`` place, dishes and cookware
those with a dishwasher, dish rack, stove, oven, utensil holder or knife block place, food
those with a fridge, freezer, bread bin or pantry place). A fitting rule then, in this order,
drops the places of its ``drop`` kinds (a spare toilet roll is not kept on the toilet), puts its
``first`` places in front (dirty clothes: laundry basket, washer), appends its ``last`` places,
and may replace the entry: ``containers`` maps a word of the rest (``bottle``, ``can``, ``jar``)
to a rubbish entry (``empty_bottle``), ``replace`` names one unconditionally; ``keep: true``
leaves the entry as it is (an empty mug is a mug). A modifier whose rules do not fit changes
nothing; the modifier word never stops the rest from matching (``dirty_socks`` is ``socks``).

A receptacle category maps to a canonical kind through the table's spellings (also with a
plural dropped); then the longest sub-phrase, rightmost (the English head) first, except that
a *generic head* (the table's ``generic_heads``: ``cupboard``, ``shelf``, ``rack``, ``unit``
...) yields to a *distinctive qualifier* among the other words (a word that occurs in the
spellings of exactly one kind and is no room name or stop word: ``media`` of ``media_shelf``
is the TV/media kind, ``broom`` of ``broom_cupboard`` the cleaning cupboard) and otherwise falls
back to its own generic kind (``hall_cupboard`` is a ``cabinet``, not a kitchen cabinet); then a
distinctive qualifier alone when a generic head word is among its words; then the MiniLM-nearest
spelling at cosine >= 0.7. A category whose whole name or head is one of the table's
``not_receptacles`` (mirror, picture, wall-mounted TV, floor lamp: nothing is put away there) has
no kind, so no credit. A room maps
through its phrase with instance suffixes dropped (``kitchen_0``), then the table's
``room_synonyms`` (``ensuite`` -> bathroom, ``workshop`` -> garage), then its rightmost
sub-phrase that is a room or synonym (``upstairs_bathroom``), then the MiniLM-nearest room at
cosine >= 0.7.

The place credit (parts of a kind, the credit of each place, its constants) is described in
:mod:`tidyscene.prior.places`.

MiniLM vectors of the table's object names and receptacle spellings are computed once and
kept on disk (:func:`tidyscene.llm.embeddings.kept_on_disk`, keyed by the table's sha256), so a
judge loads them in milliseconds.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import replace
from functools import lru_cache
from pathlib import Path

import numpy as np

from tidyscene.datafiles import load_yaml
from tidyscene.prior.entries import (
    Entry,
    Match,
    Rule,
    TableLoading,
    _base,
    _place,
    _singulars,
    _snake,
    _with_singulars,
)
from tidyscene.prior.places import DECAY, GENERIC_KINDS, OTHER_ROOM, STAR, PlaceCredit
from tidyscene.prior.texts import phrase

#: The names other modules and tests import from here. The entries live in
#: :mod:`tidyscene.prior.entries`, the place-credit constants in :mod:`tidyscene.prior.places`:
#: the credit reads them there, so a study that changes one (``ABSENT_ROOM``, ...) sets it there.
__all__ = [
    "ADDITIONS_FILE", "DECAY", "KNOWLEDGE_FILE", "MATCHERS", "NAMES_FILE", "OTHER_ROOM", "STAR",
    "VOCABULARY_DIR", "WEAK", "Entry", "Knowledge", "Match", "Rule", "is_rubbish", "knowledge",
    "phrase",
]

KNOWLEDGE_FILE = Path(__file__).resolve().parent / "data" / "household_knowledge.yaml"
#: Names and packaging words read by matcher version 2 only (module docstring).
ADDITIONS_FILE = KNOWLEDGE_FILE.with_name("household_knowledge_additions.yaml")
#: Matcher 3: how room context changes a receptacle's kind, rooms that serve as others, and
#: entries the public vocabularies needed (module docstring, "Matcher version 3").
NAMES_FILE = KNOWLEDGE_FILE.with_name("household_names.yaml")
#: Matcher 3: one file per public vocabulary: its names, as published, and its aliases.
VOCABULARY_DIR = KNOWLEDGE_FILE.with_name("vocabularies")
#: Matcher versions: 1 (prior-v8's), 2 (head-aware, with the additions file), 3 (2 with
#: the public vocabularies' aliases, rooms and room-aware receptacle kinds).
MATCHERS = (1, 2, 3)

#: Matcher 2: the most an embedding match counts when the nearest name's head is another word.
WEAK = 0.25
#: MiniLM cosine where a fuzzy object match starts to count, and where it is full.
OBJ_COS_FLOOR = 0.6
#: MiniLM cosine needed for a fuzzy receptacle-kind or room match.
NEAR_COS = 0.7


class Knowledge(TableLoading, PlaceCredit):
    """The table, indexed for matching; one instance per process (:func:`knowledge`)."""

    def __init__(
        self,
        path: str | Path = KNOWLEDGE_FILE,
        additions: str | Path | None = None,
        names: str | Path | None = None,
        vocabularies: str | Path | None = None,
    ):
        """``additions``: a file of added names (``ADDITIONS_FILE``); given, this is matcher
        version 2 (module docstring), else version 1. ``names`` and ``vocabularies``
        (``NAMES_FILE``, ``VOCABULARY_DIR``), given with ``additions``: version 3."""
        raw = Path(path).read_bytes()
        extra_raw = Path(additions).read_bytes() if additions is not None else b""
        self.matcher = 2 if additions is not None else 1
        if additions is not None and names is not None:
            self.matcher = 3
        self.sha = hashlib.sha256(raw + extra_raw).hexdigest()
        # every process that judges reads the table: its parsed form is kept (datafiles)
        data = load_yaml(raw)
        extra = (load_yaml(extra_raw) if additions is not None else None) or {}
        self.rooms: list[str] = list(data["rooms"])
        self.room_synonyms: dict[str, str] = dict(data.get("room_synonyms") or {})
        self.rec_kind: dict[str, str] = {
            s: kind for kind, spellings in data["receptacles"].items() for s in spellings
        }
        self.generic_heads: dict[str, str] = dict(data.get("generic_heads") or {})
        self.related: set[frozenset[str]] = {
            frozenset((a, b)) for a, bs in (data.get("related") or {}).items() for b in bs
        }
        self.qualifiers = self._qualifier_index(set(data.get("qualifier_stopwords") or ()))
        self.not_receptacles: frozenset[str] = frozenset(data.get("not_receptacles") or ())
        parts = data.get("receptacle_parts") or {}
        self.part_spelling: dict[str, str] = {
            sp: part
            for kind in parts.values()
            for part, sps in kind["spellings"].items()
            for sp in sps
        }
        self.part_words: dict[str, dict[str, str]] = {
            k: {w: part for part, ws in v["words"].items() for w in ws} for k, v in parts.items()
        }
        self.packaging: frozenset[str] = frozenset(extra.get("packaging_heads") or ())
        self.entries: dict[str, Entry] = {}
        self.names: dict[str, str] = {}  # kind or alias -> kind
        for kind, e in data["objects"].items():
            places = tuple(_place(p) for p in e["places"])
            self.entries[kind] = Entry(kind, places, bool(e.get("rubbish", False)))
            for n in (kind, *e.get("aliases", [])):
                self.names.setdefault(n, kind)
        self._add_names(extra, set(data["receptacles"]))
        self.flat: dict[str, str] = {}  # matcher 2: kind or alias without underscores -> kind
        if self.matcher >= 2:
            for n, kind in self.names.items():
                self.flat.setdefault(n.replace("_", ""), kind)
        self.modifiers: dict[str, tuple[Rule, ...]] = {}
        self.modifier_of: dict[tuple[str, ...], str] = {}  # word tokens -> modifier name
        for name, spec in (data.get("modifiers") or {}).items():
            self.modifiers[name] = tuple(self._rule(r) for r in spec["rules"])
            for w in spec["words"]:
                self.modifier_of[tuple(str(w).split("_"))] = name
        self._check_modifiers(set(data["receptacles"]))
        # the embedded names and spellings are matcher 2's in matcher 3 too (the vocabularies'
        # aliases are whole names, matched before any embedding), so both share one vector cache
        self._name_list = sorted(self.names)
        self._spellings = sorted(self.rec_kind)
        self.vocab_names: dict[str, str] = {}  # matcher 3: a vocabulary's name -> entry kind
        self.vocab_recs: dict[str, str] = {}  # matcher 3: a vocabulary's receptacle -> kind
        self.spelled: dict[str, str] = {}  # matcher 3: a vocabulary's own spelling -> entry kind
        self.rec_by_room: dict[str, dict[str, str]] = {}  # spelling -> {room: kind}
        # matcher 3: a room told apart from the room the table files it under (a guest room)
        self.told_apart: dict[str, str] = {}
        self.serves: dict[str, tuple[str, ...]] = {}  # room -> the rooms it also serves as
        self.stands_in: dict[str, tuple[str, ...]] = {}  # room -> rooms taking its things
        # kind -> the kinds taking its things, by rank (a rank may hold several)
        self.kind_stands_in: dict[str, tuple[tuple[str, ...], ...]] = {}
        self.furnished_as: dict[str, frozenset[str]] = {}  # room -> the kinds furnishing it
        self.kin: set[frozenset[str]] = set()  # matcher 3: kinds related beyond the table's
        self.outdoor_rooms: frozenset[str] = frozenset()  # matcher 3: rooms outside the house
        self.outdoor_kinds: frozenset[str] = frozenset()  # matcher 3: kinds at home outdoors
        # matcher 3: stores kept for one kind of thing (a bookcase), lent for no generic place
        self.single_purpose: frozenset[str] = frozenset()
        self.strip_prefixes: tuple[str, ...] = ()
        self.vocabularies: dict[str, dict] = {}  # name -> the file's data (coverage, headers)
        if self.matcher >= 3:
            self._load_names(Path(names), Path(vocabularies) if vocabularies else None,
                             set(data["receptacles"]), GENERIC_KINDS)
        self._vecs: np.ndarray | None = None
        self._rec_vecs: np.ndarray | None = None
        self._memo: dict[str, Match] = {}

    def clean(self, category: str) -> str:
        """The snake phrase of a category as a vocabulary spells it; matcher 3 also drops a
        parenthesised sense (LVIS ``stapler_(stapling_machine)``), a leading item number
        (YCB ``002_master_chef_can``), instance numbers and a dataset prefix
        (ReplicaCAD ``frl_apartment_``)."""
        text = str(category)
        if self.matcher >= 3:
            text = re.sub(r"\([^)]*\)", " ", text)
            text = re.sub(r"^\s*\d+(-[a-z])?[_\s]", "", text)
        snake = _snake(text)
        if self.matcher >= 3:
            for p in self.strip_prefixes:
                if snake.startswith(p) and len(snake) > len(p):
                    snake = snake[len(p):]
            snake = re.sub(r"(_\d+)+$", "", snake)
        return snake

    def _name_vectors(self) -> np.ndarray:
        if self._vecs is None:
            self._vecs = self._cached_vectors("", self._name_list)
        return self._vecs

    def _spelling_vectors(self) -> np.ndarray:
        if self._rec_vecs is None:
            self._rec_vecs = self._cached_vectors("-receptacles", self._spellings)
        return self._rec_vecs

    def _cached_vectors(self, tag: str, names: list[str]) -> np.ndarray:
        """MiniLM vectors of ``names``, kept on disk under the table's sha."""
        from tidyscene.llm.embeddings import embed_kept

        return embed_kept(f"knowledge-{self.sha[:16]}{tag}", [phrase(n) for n in names])

    # ------------------------------------------------------------------ matching
    def _exact(self, snake: str) -> str | None:
        if snake in self.names:
            return self.names[snake]
        for cand in _with_singulars(snake)[1:]:
            if cand in self.names:
                return self.names[cand]
        flat = snake.replace("_", "")
        for cand in (flat, *_singulars(flat)):
            if cand in self.flat:
                return self.flat[cand]
        return None

    def match(self, category: str) -> Match:
        """The entry an object category matches, and how strongly (module docstring)."""
        if self.matcher >= 3 and str(category) in self.spelled:
            return Match(self.entries[self.spelled[str(category)]], 1.0, "alias")
        if self.matcher >= 3 and "/" in str(category):
            return self._alternatives(str(category))
        snake = self.clean(category)
        if snake in self._memo:
            return self._memo[snake]
        m = self._match(snake)
        self._memo[snake] = m
        return m

    def _alternatives(self, category: str) -> Match:
        """Matcher 3: ``pen/pencil`` (Objects365's alternatives): the whole name as a
        vocabulary spells it, else the strongest alternative (the first among equals)."""
        # the vocabularies' names are kept as cleaned, their slash included
        for whole in (self.clean(category), self.clean(category.replace("/", "_"))):
            if whole in self.vocab_names:
                return Match(self.entries[self.vocab_names[whole]], 1.0, "alias")
        best = Match(None, 0.0, "none")
        for part in filter(None, (p.strip() for p in category.split("/"))):
            m = self.match(part)
            if m.entry is not None and m.strength > best.strength:
                best = m
        return best

    def _split_modifiers(self, words: list[str]) -> tuple[list[str], list[str]]:
        """(modifier names in order, the remaining words); longest modifier phrase first."""
        mods: list[str] = []
        rest: list[str] = []
        i = 0
        longest = max((len(k) for k in self.modifier_of), default=0)
        while i < len(words):
            for size in range(min(longest, len(words) - i), 0, -1):
                name = self.modifier_of.get(tuple(words[i : i + size]))
                if name is not None:
                    mods.append(name)
                    i += size
                    break
            else:
                rest.append(words[i])
                i += 1
        return mods, rest

    def _match(self, snake: str) -> Match:
        if not snake:
            return Match(None, 0.0, "none")
        # a vocabulary's alias of the name as spelled comes before a guess at its singular
        # (LVIS's `grits` is a food, not `grit` for icy paths)
        if snake not in self.names and snake in self.vocab_names:
            return Match(self.entries[self.vocab_names[snake]], 1.0, "alias")
        kind = self._exact(snake)
        if kind is not None:
            return Match(self.entries[kind], 1.0, "exact")
        words = snake.split("_")
        mods, rest = self._split_modifiers(words)
        if mods and rest:
            base = self._match("_".join(rest))
            if base.entry is None:
                return base
            entry = base.entry
            for name in mods:
                entry = self._modify(name, entry, rest)
            return Match(entry, base.strength, base.how, tuple(mods))
        n = len(words)
        for size in range(n - 1, 0, -1):
            cands = {
                k
                for i in range(n - size + 1)
                if (self.matcher == 1 or all(w in self.packaging for w in words[i + size :]))
                and (k := self._exact("_".join(words[i : i + size]))) is not None
            }
            if cands:
                strength = 0.6 + 0.4 * size / n
                if len(cands) == 1:
                    return Match(self.entries[cands.pop()], strength, "sub-phrase")
                from tidyscene.llm.embeddings import embed

                q = embed([phrase(snake)])[0]
                ks = sorted(cands)
                sims = embed([phrase(k) for k in ks]) @ q
                return Match(self.entries[ks[int(np.argmax(sims))]], strength, "sub-phrase")
        from tidyscene.llm.embeddings import embed

        sims = self._name_vectors() @ embed([phrase(snake)])[0]
        j = int(np.argmax(sims))
        s = float(np.clip((sims[j] - OBJ_COS_FLOOR) / (1.0 - OBJ_COS_FLOOR), 0.0, 1.0))
        if s <= 0.0:
            return Match(None, 0.0, "none")
        if self.matcher >= 2 and not _same_head(snake, self._name_list[j]):
            s = min(s, WEAK)
        return Match(self.entries[self.names[self._name_list[j]]], s, "embedding")

    def _modify(self, name: str, entry: Entry, rest: list[str]) -> Entry:
        """The entry as the state modifier ``name`` changes it (module docstring)."""
        for rule in self.modifiers[name]:
            if not rule.fits(entry):
                continue
            if rule.keep:
                return entry
            if rule.containers:
                word = next((w for w in reversed(rest) if w in rule.containers), None)
                if word is None:
                    continue
                return self.entries[rule.containers[word]]
            if rule.replace is not None:
                return self.entries[rule.replace]
            kept = [p for p in entry.places if _base(p[1]) not in rule.drop]
            places = [*rule.first, *(p for p in kept if p not in rule.first)]
            places += [p for p in rule.last if p not in places]
            return replace(entry, places=tuple(places)) if places else entry
        return entry

    def receptacle_kind(self, category: str, room: str | None = None) -> str | None:
        """Canonical receptacle kind of a scene receptacle category (None: no kind). Matcher 3
        reads ``room`` (a table room): a spelling may mean another kind there (a side table in
        a bedroom is a nightstand), and a vocabulary's own spellings come next."""
        return self.receptacle_match(category, room)[0]

    @lru_cache(maxsize=4096)  # noqa: B019 - one instance per process
    def receptacle_match(self, category: str, room: str | None = None) -> tuple[str | None, str]:
        """``(kind, how)``: :meth:`receptacle_kind` and which step found it -- ``"exact"`` (a
        table spelling), ``"alias"`` (a spelling in this room, or a vocabulary's), ``"sub-phrase"``
        (a head or qualifier), ``"embedding"``, ``"not a receptacle"`` or ``"none"``."""
        snake = self.clean(category)
        if not snake:
            return None, "none"
        words = snake.split("_")
        if self.matcher >= 3:
            # a room told apart (a guest room) reads the spellings as its room (a bedroom)
            at = (room, self.told_apart[room]) if room in self.told_apart else (room,)
            for cand in _with_singulars(snake):
                by_room = self.rec_by_room.get(cand) or {}
                if (r := next((r for r in at if r in by_room), None)) is not None:
                    return by_room[r], "alias"
            if snake in self.vocab_recs:
                return self.vocab_recs[snake], "alias"
        if (kind := self._spelled_kind(snake)) is not None:
            return kind, "exact"
        if self._not_a_receptacle(words):
            return None, "not a receptacle"
        for i, size, sub in _head_sub_phrases(words):
            if sub in self.rec_kind:
                if sub in self.generic_heads:
                    other = words[:i] + words[i + size :]
                    return self._qualified(other) or self.generic_heads[sub], "sub-phrase"
                return self.rec_kind[sub], "sub-phrase"
        if any(w in self.generic_heads for w in words) and (k := self._qualified(words)):
            return k, "sub-phrase"  # a qualifier names the kind only beside a receptacle word
        from tidyscene.llm.embeddings import embed

        sims = self._spelling_vectors() @ embed([phrase(snake)])[0]
        j = int(np.argmax(sims))
        if sims[j] >= NEAR_COS:
            return self.rec_kind[self._spellings[j]], "embedding"
        return None, "none"

    def exact_receptacle(self, category: str) -> str | None:
        """The receptacle kind of one of the table's spellings of ``category`` (or of its
        singular), else None: :meth:`receptacle_match`'s ``"exact"`` step alone, with no
        embedding, so telling which names a table spells costs no vectors. For matcher 1 it
        is not None exactly where :meth:`receptacle_match` says ``"exact"``."""
        snake = self.clean(category)
        return self._spelled_kind(snake) if snake else None

    def _spelled_kind(self, snake: str) -> str | None:
        for cand in _with_singulars(snake):
            if cand in self.rec_kind:
                return self.rec_kind[cand]
        return None

    def full_name(self, category: str) -> str | None:
        """What the table knows ``category`` as at full strength without any embedding: the
        object entry of an exact name or alias, else the receptacle kind of a spelling (any
        room), else None. The coverage of a vocabulary counts these (docs/names.md)."""
        if self.matcher >= 3 and str(category) in self.spelled:
            return self.spelled[str(category)]
        if self.matcher >= 3 and "/" in str(category):
            if self.clean(category) in self.vocab_names:
                return self.vocab_names[self.clean(category)]
            alts = [str(category).replace("/", "_"), *str(category).split("/")]
            return next((k for a in alts if a.strip() and (k := self.full_name(a.strip()))), None)
        snake = self.clean(category)
        if not snake:
            return None
        kind = (self.names.get(snake) or self.vocab_names.get(snake) or self._exact(snake))
        if kind is not None:
            return kind
        for cand in _with_singulars(snake):
            if cand in self.vocab_recs:
                return self.vocab_recs[cand]
            if cand in self.rec_kind:
                return self.rec_kind[cand]
            if cand in self.rec_by_room:
                return next(iter(self.rec_by_room[cand].values()))
        return None

    def _not_a_receptacle(self, words: list[str]) -> bool:
        """The category, or its last one or two words (its head: ``bathroom_mirror``,
        ``wall_mounted_tv``), is one of the table's ``not_receptacles``."""
        tails = {"_".join(words), "_".join(words[-2:]), words[-1]}
        return any(
            t in self.not_receptacles or any(s in self.not_receptacles for s in _singulars(t))
            for t in tails
        )

    def _qualified(self, words: list[str]) -> str | None:
        """The kind a distinctive qualifier among ``words`` names, rightmost first."""
        for w in reversed(words):
            for cand in (w, *_singulars(w)):
                if cand in self.qualifiers:
                    return self.qualifiers[cand]
        return None

    @lru_cache(maxsize=1024)  # noqa: B019 - one instance per process
    def room(self, category: str) -> str | None:
        """The table's room name for a scene room (``kitchen_0`` -> ``kitchen``)."""
        snake = _snake(category)
        if not snake:
            return None
        known = self._room_exact(snake)
        if known is not None:
            return known
        for _, _, sub in _head_sub_phrases(snake.split("_")):
            known = self._room_exact(sub)
            if known is not None:
                return known
        from tidyscene.llm.embeddings import embed

        sims = embed([phrase(r) for r in self.rooms]) @ embed([phrase(snake)])[0]
        j = int(np.argmax(sims))
        return self.rooms[j] if sims[j] >= NEAR_COS else None

    def _room_exact(self, snake: str) -> str | None:
        if snake in self.rooms:
            return snake
        if snake in self.room_synonyms:
            return self.room_synonyms[snake]
        flat = snake.replace("_", "")
        for r in (*self.rooms, *self.room_synonyms):
            if r.replace("_", "") == flat:
                return self.room_synonyms.get(r, r)
        return None

    def in_house(self, house: tuple[str, ...] = ()) -> Knowledge:
        """The reading of a house's names: one matcher reads every house alike (reading 4's
        :meth:`tidyscene.prior.reading.Reading.in_house` depends on the house's rooms)."""
        return self

    # ------------------------------------------------------------------ the term

    def named(self, category: str) -> bool:
        """Whether the table knows ``category`` by name (an exact kind or alias): the
        knowledge gate of a file whose ``open`` is 1 opens for such objects however close a
        train object is. Matcher 3: a public vocabulary's alias is a name too."""
        return self.match(category).how in ("exact", "alias")

    def opens(self, category: str, strength: float) -> bool:
        """Whether the table matches ``category`` at least ``strength`` strongly: the prior's
        knowledge gate opens for it (:attr:`tidyscene.prior.model.PriorModel.knowledge_open`).
        Strength 1 means :meth:`named`, an exact name or alias (no other match reaches 1 over
        the 536 names checked in docs/history.md); 0 never opens."""
        if strength >= 1.0:
            return self.named(category)
        m = self.match(category)
        return strength > 0 and m.entry is not None and m.strength >= strength - 1e-9

    def is_rubbish(self, category: str, min_strength: float = 0.8) -> bool | None:
        """True/False when the category matches an entry at least ``min_strength``; None when
        the table does not know it."""
        m = self.match(category)
        if m.entry is None or m.strength < min_strength:
            return None
        return m.entry.rubbish



def _head_sub_phrases(words: list[str]):
    """``(start, size, phrase)`` of every proper contiguous sub-phrase, longest first and, within
    one length, rightmost (the English head) first."""
    n = len(words)
    for size in range(n - 1, 0, -1):
        for i in range(n - size, -1, -1):
            yield i, size, "_".join(words[i : i + size])


def _same_head(a: str, b: str) -> bool:
    """Whether two snake phrases have the same head word (the last; a plural dropped), or one
    head ends with the other (a closed compound: ``racquetball`` and ``ball``)."""
    ha = {h := a.rpartition("_")[2], *_singulars(h)}
    hb = {h := b.rpartition("_")[2], *_singulars(h)}
    return bool(ha & hb) or any(x.endswith(y) or y.endswith(x) for x in ha for y in hb)



def knowledge(matcher: int = 1) -> Knowledge:
    """The table as matcher version ``matcher`` reads it (module docstring), one per process
    (:func:`tidyscene.prior.reading.table` also gives reading 4)."""
    if matcher not in MATCHERS:
        raise ValueError(f"unknown knowledge matcher version {matcher!r}")
    return _knowledge(matcher)


@lru_cache(maxsize=len(MATCHERS))
def _knowledge(matcher: int) -> Knowledge:
    if matcher >= 3:
        return Knowledge(additions=ADDITIONS_FILE, names=NAMES_FILE, vocabularies=VOCABULARY_DIR)
    return Knowledge(additions=ADDITIONS_FILE if matcher >= 2 else None)


def is_rubbish(category: str) -> bool | None:
    """Whether the knowledge table calls an object category rubbish (None: it does not know)."""
    return knowledge().is_rubbish(category)
