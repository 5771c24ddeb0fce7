"""Household knowledge as a term of the placement prior: where obvious things go.

Housekeep's annotations are permissive (a place is correct when 6 of 10 annotators accept it;
``kitchen|top_cabinet`` is correct for 118 of 269 objects), so a prior learned from them alone
puts most everyday things in the kitchen top cabinet. ``data/household_knowledge.yaml`` says,
for 675 everyday object kinds, which places are *the* places, best first ("room/receptacle_kind",
``*`` = any room), and which things are rubbish. This module turns it into a number per
(object, room, receptacle) that the prior adds to its blended score (``weights/prior-v3.md``).

Matching an object category (``herring_fillets``, ``mustard_bottle``) to an entry, strongest
first:

1. exact kind or alias (also with a plural ``s``/``es`` dropped): strength 1;
2. the longest contiguous sub-phrase that is a kind or alias (``mustard`` of ``mustard_bottle``;
   ties broken by MiniLM cosine to the whole phrase): strength ``0.6 + 0.4 * covered words``;
3. MiniLM cosine of the phrase to every kind/alias: strength ``(cos - 0.6) / 0.4`` clipped to
   [0, 1] (below 0.6 nothing matches).

A receptacle category maps to a canonical kind through the table's spellings (then its longest
sub-phrase, then the MiniLM-nearest spelling at cosine >= 0.7); a room through its phrase with
instance suffixes dropped (``kitchen_0``), then a few synonyms, then the MiniLM-nearest room at
cosine >= 0.7.

The place credit: the entry's places are tried best first, place ``i`` worth ``DECAY ** i``
times 1 (room and kind match), ``STAR`` (``*/kind``), ``OTHER_ROOM`` (kind matches, another
room) or ``GENERIC`` (the scene's receptacle is a generic ``cabinet``/``shelf`` and the place is
a specific one of that family, or the reverse; times ``OTHER_ROOM`` in another room); the best
is taken and multiplied by the match strength. These constants were fixed before any
measurement; only the term's weight and gate are chosen by cross-validation.

MiniLM vectors of the table's names are computed once per process and cached on disk
(``paths.cache_dir()``, keyed by the table's sha256), so a judge loads them in milliseconds.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from tidyscene.prior.texts import phrase

KNOWLEDGE_FILE = Path(__file__).resolve().parent / "data" / "household_knowledge.yaml"

DECAY = 0.75
STAR = 0.75
OTHER_ROOM = 0.5
GENERIC = 0.5
#: MiniLM cosine where a fuzzy object match starts to count, and where it is full.
OBJ_COS_FLOOR = 0.6
#: MiniLM cosine needed for a fuzzy receptacle-kind or room match.
NEAR_COS = 0.7
#: Generic receptacle kinds and the family word a specific kind must contain to be "of" them.
GENERIC_FAMILY = {"cabinet": "cabinet", "shelf": "shelf"}
ROOM_SYNONYMS = {
    "office": "home_office",
    "study": "home_office",
    "tv_room": "television_room",
    "den": "television_room",
    "hallway": "corridor",
    "hall": "corridor",
    "entryway": "lobby",
    "entrance": "lobby",
    "foyer": "lobby",
    "laundry": "laundry_room",
    "pantry": "pantry_room",
    "kids_room": "childs_room",
    "child_room": "childs_room",
    "nursery": "childs_room",
    "lounge": "living_room",
    "family_room": "living_room",
    "gym": "exercise_room",
    "storage": "storage_room",
    "utility": "utility_room",
    "bath": "bathroom",
    "washroom": "bathroom",
    "master_bedroom": "bedroom",
    "guest_bedroom": "bedroom",
    "walk_in_closet": "closet",
}


@dataclass(frozen=True)
class Entry:
    kind: str
    places: tuple[tuple[str, str], ...]  # (room or "*", receptacle kind), best first
    rubbish: bool


@dataclass(frozen=True)
class Match:
    entry: Entry | None
    strength: float
    how: str  # "exact", "sub-phrase", "embedding" or "none"


def _snake(category: str) -> str:
    return phrase(category).replace(" ", "_")


def _singulars(word: str) -> list[str]:
    out = []
    if word.endswith("es") and len(word) > 4:
        out.append(word[:-2])
    if word.endswith("s") and len(word) > 3:
        out.append(word[:-1])
    return out


class Knowledge:
    """The table, indexed for matching; one instance per process (:func:`knowledge`)."""

    def __init__(self, path: str | Path = KNOWLEDGE_FILE):
        raw = Path(path).read_bytes()
        self.sha = hashlib.sha256(raw).hexdigest()
        data = yaml.safe_load(raw)
        self.rooms: list[str] = list(data["rooms"])
        self.rec_kind: dict[str, str] = {
            s: kind for kind, spellings in data["receptacles"].items() for s in spellings
        }
        self.entries: dict[str, Entry] = {}
        self.names: dict[str, str] = {}  # kind or alias -> kind
        for kind, e in data["objects"].items():
            places = []
            for p in e["places"]:
                room, _, rec = str(p).partition("/")
                places.append((room, rec))
            self.entries[kind] = Entry(kind, tuple(places), bool(e.get("rubbish", False)))
            for n in (kind, *e.get("aliases", [])):
                self.names.setdefault(n, kind)
        self._name_list = sorted(self.names)
        self._vecs: np.ndarray | None = None
        self._memo: dict[str, Match] = {}

    # ------------------------------------------------------------------ embeddings
    def _name_vectors(self) -> np.ndarray:
        if self._vecs is None:
            from tidyscene.llm.embeddings import embed
            from tidyscene.paths import cache_dir

            file = cache_dir() / f"knowledge-{self.sha[:16]}.npy"
            vecs = None
            if file.exists():
                try:
                    vecs = np.load(file)
                    if vecs.shape[0] != len(self._name_list):
                        vecs = None
                except (OSError, ValueError):
                    vecs = None
            if vecs is None:
                vecs = embed([phrase(n) for n in self._name_list])
                try:
                    file.parent.mkdir(parents=True, exist_ok=True)
                    tmp = file.with_name(file.name + ".tmp.npy")
                    np.save(tmp, vecs)
                    tmp.replace(file)
                except OSError:
                    pass  # read-only home: keep it in memory
            self._vecs = vecs
        return self._vecs

    # ------------------------------------------------------------------ matching
    def _exact(self, snake: str) -> str | None:
        if snake in self.names:
            return self.names[snake]
        words = snake.split("_")
        for s in _singulars(words[-1]):
            cand = "_".join([*words[:-1], s])
            if cand in self.names:
                return self.names[cand]
        return None

    def match(self, category: str) -> Match:
        """The entry an object category matches, and how strongly (module docstring)."""
        snake = _snake(category)
        if snake in self._memo:
            return self._memo[snake]
        m = self._match(snake)
        self._memo[snake] = m
        return m

    def _match(self, snake: str) -> Match:
        if not snake:
            return Match(None, 0.0, "none")
        kind = self._exact(snake)
        if kind is not None:
            return Match(self.entries[kind], 1.0, "exact")
        words = snake.split("_")
        n = len(words)
        for size in range(n - 1, 0, -1):
            cands = {
                k
                for i in range(n - size + 1)
                if (k := self._exact("_".join(words[i : i + size]))) is not None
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
        return Match(self.entries[self.names[self._name_list[j]]], s, "embedding")

    @lru_cache(maxsize=4096)  # noqa: B019 - one instance per process
    def receptacle_kind(self, category: str) -> str | None:
        """Canonical receptacle kind of a scene receptacle category (None: no kind)."""
        snake = _snake(category)
        if snake in self.rec_kind:
            return self.rec_kind[snake]
        words = snake.split("_")
        n = len(words)
        for size in range(n - 1, 0, -1):
            for i in range(n - size, -1, -1):  # rightmost (head) sub-phrase first
                sub = "_".join(words[i : i + size])
                if sub in self.rec_kind:
                    return self.rec_kind[sub]
        if not snake:
            return None
        from tidyscene.llm.embeddings import embed

        spellings = sorted(self.rec_kind)
        sims = embed([phrase(s) for s in spellings]) @ embed([phrase(snake)])[0]
        j = int(np.argmax(sims))
        return self.rec_kind[spellings[j]] if sims[j] >= NEAR_COS else None

    @lru_cache(maxsize=1024)  # noqa: B019 - one instance per process
    def room(self, category: str) -> str | None:
        """The table's room name for a scene room (``kitchen_0`` -> ``kitchen``)."""
        snake = _snake(category)
        if snake in self.rooms:
            return snake
        if snake in ROOM_SYNONYMS:
            return ROOM_SYNONYMS[snake]
        if snake.replace("_", "") in {r.replace("_", "") for r in self.rooms}:
            return next(r for r in self.rooms if r.replace("_", "") == snake.replace("_", ""))
        if not snake:
            return None
        from tidyscene.llm.embeddings import embed

        sims = embed([phrase(r) for r in self.rooms]) @ embed([phrase(snake)])[0]
        j = int(np.argmax(sims))
        return self.rooms[j] if sims[j] >= NEAR_COS else None

    # ------------------------------------------------------------------ the term
    def place_credit(self, entry: Entry, room: str | None, kind: str | None) -> float:
        """How well (room, kind) matches the entry's places, 0..1 (module docstring)."""
        if kind is None:
            return 0.0
        best = 0.0
        for i, (p_room, p_kind) in enumerate(entry.places):
            if p_kind == kind:
                c = 1.0 if p_room == room else STAR if p_room == "*" else OTHER_ROOM
            elif _same_family(p_kind, kind):
                c = GENERIC * (1.0 if p_room in (room, "*") else OTHER_ROOM)
            else:
                continue
            best = max(best, c * DECAY**i)
        return best

    def term(self, obj: str, room: str, receptacle: str) -> float:
        """Match strength times place credit for one (object, room, receptacle)."""
        m = self.match(obj)
        if m.entry is None:
            return 0.0
        return m.strength * self.place_credit(
            m.entry, self.room(room), self.receptacle_kind(receptacle)
        )

    def terms(self, triples: list[tuple[str, str, str]]) -> np.ndarray:
        return np.array([self.term(o, r, c) for o, r, c in triples], dtype=np.float64)

    def is_rubbish(self, category: str, min_strength: float = 0.8) -> bool | None:
        """True/False when the category matches an entry at least ``min_strength``; None when
        the table does not know it."""
        m = self.match(category)
        if m.entry is None or m.strength < min_strength:
            return None
        return m.entry.rubbish


def _same_family(a: str, b: str) -> bool:
    """A generic kind (``cabinet``, ``shelf``) and a specific kind of its family."""
    for g, word in GENERIC_FAMILY.items():
        if (a == g and b != g and word in b) or (b == g and a != g and word in a):
            return True
    return False


@lru_cache(maxsize=1)
def knowledge() -> Knowledge:
    return Knowledge()


def is_rubbish(category: str) -> bool | None:
    """Whether the knowledge table calls an object category rubbish (None: it does not know)."""
    return knowledge().is_rubbish(category)
