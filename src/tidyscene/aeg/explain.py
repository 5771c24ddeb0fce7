"""True explanations: checking the texts shown to people, and grounded templates instead.

A small writer model echoes its prompt ("what this particular basket is used for here."), copies
one analysis to the next object, names receptacles that do not exist, states tautologies ("The
best receptacle for the coffeemaker is the trash can.") and stops mid-sentence. None of that may
reach a person as if it were an explanation. Every analysis of a move and every affordance text
is therefore checked here:

* **no prompt echo** (:mod:`tidyscene.aeg.echo`): most of its words are not runs copied from
  our prompt templates (the instruction wording, with this node's name filled in), and no long
  run is;
* **every id it names exists** in the scene;
* **it names this object** (and for an analysis, the target receptacle): the category's phrase
  or its head noun;
* **it ends at a sentence end** (fine-grained categories are phrases: exempt);
* an analysis also **gives a reason**: some words beyond the two names (as spelled and in
  words) and the words of choosing ("best", "place", "put", ...);
* and **says the target holds only what is on it**: a thing of the scene it says the target
  supports or holds rests there.

A text that fails is replaced by a grounded template: sentences built only from the graph and
the judge -- the scores, the rooms, what the receptacle holds and is near, and what the judge
rates as the receptacle's typical objects. Everything here is pure: the callers (the tidy
composition) decide where the results go and count the replacements in ``usage``.
"""

from __future__ import annotations

import re
import weakref
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from tidyscene.aeg.echo import echoes_prompt, words
from tidyscene.blas import one_blas_thread
from tidyscene.judging import AsksAModel, Judge, JudgeRequest, KnowsPlaces, ScoresPlacements
from tidyscene.scene.model import NO_ROOM, Affordance, SceneGraph, SceneObject
from tidyscene.scene.text import in_words, room_words
from tidyscene.scene.text import reads_plural as _plural

#: a scene id: words joined by underscores (a word may have a hyphen: ``set-top_box_1``), a
#: number last
_ID = re.compile(r"(?<![\w-])[A-Za-z][A-Za-z0-9-]*(?:_[A-Za-z0-9-]+)*_\d+\b")
_FILLER = {"no", "top", "with", "of", "the", "and", "a", "an", "for", "in", "on"}
#: words of choosing that carry no reason ("the best place for the mug is the cupboard")
_CHOOSING = {
    "the", "a", "an", "is", "are", "be", "it", "its", "this", "that", "for", "to", "of", "in",
    "on", "at", "and", "or", "so", "best", "better", "good", "place", "places", "receptacle",
    "receptacles", "candidate", "candidates", "option", "choice", "put", "go", "goes", "should",
    "would", "belong", "belongs", "most", "suitable", "appropriate", "ideal", "right", "there",
    "here", "one", "number", "answer", "object", "i", "choose", "chose", "pick", "picked",
}


def spaced(category: str) -> str:
    return category.replace("_", " ").strip()


def _head_nouns(category: str) -> set[str]:
    ws = [w for w in category.lower().replace("-", "_").split("_") if w and not w.isdigit()]
    content = [w for w in ws if w not in _FILLER]
    heads = set(content[-1:]) if content else set(ws[-1:])
    return heads | {h + "s" for h in heads} | {h + "es" for h in heads}


def names(text: str, category: str) -> bool:
    """Does ``text`` name a thing of ``category``: its phrase as spelled or in words
    (:func:`~tidyscene.scene.text.in_words`: ``SideTable`` is the side table), or its head noun
    (plural too)?"""
    low = " ".join(words(text))
    for phrase in dict.fromkeys(" ".join(words(c)) for c in (spaced(category),
                                                              in_words(category))):
        if phrase and f" {phrase} " in f" {low} ":
            return True
    heads = _head_nouns(category) | _head_nouns(in_words(category).replace(" ", "_"))
    return bool(heads & set(low.split()))


def ends_sentence(text: str) -> bool:
    t = text.rstrip().rstrip("\"')]*")
    return t.endswith((".", "!", "?"))


def named_ids(text: str) -> list[str]:
    """Tokens written like scene ids (``shelf_58_0``, ``lamp_1``)."""
    return list(dict.fromkeys(_ID.findall(text)))


# ---------------------------------------------------------------------------- checks
def check_text(
    text: str | None,
    *,
    scene_ids: set[str] | frozenset[str],
    must_name: Sequence[str] = (),
    fills: dict[str, str] | None = None,
    sentence: bool = True,
    reason: bool = False,
) -> list[str]:
    """The problems of ``text`` (empty list: it may be shown). ``must_name``: categories the
    text must name; ``fills``: template fields to fill when looking for echoes."""
    if text is None or not text.strip():
        return ["empty"]
    problems = []
    if echoes_prompt(text, fills) or any(echoes_prompt(text, f) for f in _worded(fills)):
        problems.append("echoes the prompt")
    ghosts = [i for i in named_ids(text) if i not in scene_ids]
    if ghosts:
        problems.append("names ids not in the scene: " + ", ".join(ghosts[:3]))
    for cat in must_name:
        if not names(text, cat):
            problems.append(f"does not name the {spaced(cat)}")
    if sentence and not ends_sentence(text):
        problems.append("stops mid-sentence")
    if reason:
        named = set()
        for cat in must_name:  # as spelled and in words: "RemoteControl" is "remote control"
            named |= (set(words(spaced(cat))) | _head_nouns(cat) | set(words(in_words(cat)))
                      | _head_nouns(in_words(cat).replace(" ", "_")))
        rest = [w for w in words(text) if w not in _CHOOSING and w not in named
                and not w.isdigit()]
        if len(rest) < 3:
            problems.append("gives no reason")
    return problems


#: the template fields that carry a node's name
_NAME_FIELDS = ("name", "subject_name")


def _worded(fills: dict[str, str] | None) -> list[dict[str, str]]:
    """``fills`` with the names in words, where that differs: the enhancement's and the
    decision's prompts name a node in words (``SideTable`` -> side table), the scorer's as
    spelled, so an echo of either is found."""
    if not fills:
        return []
    alt = {k: in_words(v) if k in _NAME_FIELDS else v for k, v in fills.items()}
    return [alt] if alt != fills else []


def check_analysis(text: str | None, g: SceneGraph, obj: SceneObject, target: SceneObject,
                   ids: set[str] | None = None) -> list[str]:
    """Problems of a move's analysis: it must name the object and the target and say why."""
    if ids is None:
        ids = {o.id for o in g.objects} | {r.id for r in g.rooms} | {a.id for a in g.areas}
    problems = check_text(
        text,
        scene_ids=ids,
        must_name=(obj.category, target.category),
        fills={"subject_name": obj.name, "name": obj.name, "subject_id": obj.id},
        reason=True,
    )
    return problems + (_false_holds(text, g, target) if problems != ["empty"] else [])


#: a claim of what a receptacle holds, to the sentence's end ("It supports the potato.")
_HOLDS_CLAIM = re.compile(r"\b(?:supports|support|holds|hold)\b([^.]*)")


def _false_holds(text: str, g: SceneGraph, target: SceneObject) -> list[str]:
    """Things of the scene a text says the target holds that are not on it (a small writer
    says "It supports the garden hose" of a closet that holds none)."""
    claims = _HOLDS_CLAIM.findall(text or "")
    if not claims:
        return []
    on = {r.source for r in g.relations if r.kind == "on" and r.target == target.id}
    held = {in_words(o.category) for o in g.objects if o.id in on}
    named = {in_words(o.category) for o in g.objects if o.type == "carriable"}
    false = [n for n in sorted(named - held) for c in claims
             # the whole item of a list: "the paper" is not "the paper towels"
             if re.search(rf"\bthe {re.escape(n)}(?=\s*(?:,|\band\b|\bwhich\b|$))", c)]
    return [f"says the {in_words(target.category)} holds the {n}; it does not"
            for n in dict.fromkeys(false)]


AFFORDANCE_FIELDS = ("geometry", "relationship", "usage", "fine_category", "updated")


def check_affordance(a: Affordance, o: SceneObject, ids: set[str]) -> list[str]:
    """Problems of a node's affordance: each field clean, and the whole names the node."""
    problems = []
    fills = {"name": o.name}
    for f in AFFORDANCE_FIELDS:
        v = getattr(a, f)
        if v is None:
            continue
        for p in check_text(v, scene_ids=ids, fills=fills, sentence=f != "fine_category"):
            problems.append(f"{f}: {p}")
    whole = " ".join(v for f in AFFORDANCE_FIELDS if (v := getattr(a, f)))
    if whole and not names(whole, o.category):
        problems.append(f"does not name the {o.name}")
    return problems


# ---------------------------------------------------------------------------- grounding

def said(o: SceneObject) -> str:
    """How every text here names a node: its category in words (``SideTable`` -> side table;
    :func:`~tidyscene.scene.text.in_words`, the one rule of every text shown)."""
    return in_words(o.category)


def _verb(name: str, singular: str, plural: str) -> str:
    return plural if _plural(name) else singular


def _list(items: Sequence[str], limit: int = 3, the: bool = True) -> str:
    """``the a, the b, and 2 more`` (``the=False``: the items as they are)."""
    items = list(dict.fromkeys(items))
    shown = [f"the {x}" if the else x for x in items[:limit]]
    if len(items) > limit:
        shown.append(f"{len(items) - limit} more")
    if len(shown) <= 2:
        return " and ".join(shown)
    return ", ".join(shown[:-1]) + ", and " + shown[-1]


@dataclass
class Grounding:
    """What the templates may say about a scene, from the graph and the judge only."""

    g: SceneGraph
    judge: Judge
    task: str = "tidy the house"
    #: categories the judge's typical objects are drawn from, and how the text names them
    vocabulary: tuple[str, ...] = ()
    vocabulary_words: str = "the known object categories"
    # caches, filled on first use: the judge's best places per (room, kind), the house's
    # (room, kind) keys, the knowledge-table note per move
    _best: dict[tuple[str, str], list[tuple[float, str]]] | None = field(
        default=None, init=False, repr=False)
    _keys: list[tuple[str, str]] | None = field(default=None, init=False, repr=False)
    _places: frozenset[tuple[str, str]] | None = field(default=None, init=False, repr=False)
    _notes: dict[tuple, str | None] = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        self.index = self.g.index()
        self.rooms = self.g.room_index()
        # what a text may name: objects, rooms and areas
        self.ids = set(self.index) | set(self.rooms) | {a.id for a in self.g.areas}
        self.holds: dict[str, list[str]] = {}
        self.near: dict[str, list[str]] = {}
        for r in self.g.relations:
            if r.kind == "on" and r.source in self.index and r.target in self.index:
                self.holds.setdefault(r.target, []).append(r.source)
            elif r.kind == "near" and r.source in self.index and r.target in self.index:
                self.near.setdefault(r.source, []).append(r.target)

    def room(self, o: SceneObject | None) -> str:
        if o is None or o.room is None:
            return NO_ROOM
        r = self.rooms.get(o.room)
        return room_words(r.category if r else o.room)

    def place(self, o: SceneObject | None) -> str:
        if o is None:
            return "the floor"
        return f"the {said(o)} in the {self.room(o)}"

    def _place_key(self, o: SceneObject) -> tuple[str, str]:
        rcat = self.rooms[o.room].category if o.room in self.rooms else (o.room or NO_ROOM)
        return rcat, o.category

    def _best_places(self) -> dict[tuple[str, str], list[tuple[float, str]]]:
        """Per (room, receptacle) category pair of the scene: the vocabulary categories whose
        best place in this house, by the judge, is that pair, with their scores. Raw scores
        would crown the categories the judge rates well everywhere; "its best place is here"
        is what typical means."""
        if self._best is None:
            import numpy as np

            places = sorted({self._place_key(r) for r in self.g.receptacles})
            vocab = list(self.vocabulary)
            house = tuple(sorted({r.category for r in self.g.rooms}))
            from tidyscene.llm.embeddings import disk_key, kept_on_disk

            # one judge rates the same house's places alike in every plan of a process (200
            # episodes of one house share them): asked once per judge and place set
            key = (tuple(places), tuple(vocab), house, self.task)
            memo = _TYPICAL.setdefault(self.judge, {}) if _weakable(self.judge) else {}
            if key not in memo:
                reqs = [
                    JudgeRequest(
                        wording="place", subject_id=c, subject_category=c, subject_text="",
                        place_id=f"{room}|{cat}", place_category=cat, room_category=room,
                        place_text="", task=self.task, house_rooms=house,
                        house_places=self._house_places(),
                    )
                    for room, cat in places
                    for c in vocab
                ]
                # the vocabulary's texts are the same for every house: an embedding judge
                # (the prior) would otherwise run MiniLM over all of them in every process
                # a judge that scores placements without a Judgement each (the prior) is
                # asked for the scores alone: the same numbers
                with kept_on_disk(f"vocabulary-{disk_key(self.judge.name, *vocab)}"):
                    rated = ((self.judge.placement_scores(reqs)
                              if isinstance(self.judge, ScoresPlacements)
                              else [j.score for j in self.judge.rate(reqs)]) if reqs else [])
                memo[key] = np.asarray(rated, dtype=float).reshape(len(places), len(vocab))
            m = memo[key]
            self._best = {pl: [] for pl in places}
            if len(places):
                top2 = np.sort(m, axis=0)[-2:] if len(places) > 1 else None
                for k, i in enumerate(m.argmax(axis=0)):
                    if top2 is not None and top2[1, k] <= top2[0, k]:
                        continue  # no single best place: not typical anywhere
                    self._best[places[int(i)]].append((float(m[i, k]), vocab[k]))
                for v in self._best.values():
                    v.sort(key=lambda sc: (-sc[0], sc[1]))
        return self._best

    def typical(self, receptacle: SceneObject, k: int = 3) -> list[str]:
        """Up to ``k`` vocabulary categories whose best place in this house is this kind of
        receptacle in this room, best-scored first (empty without a vocabulary)."""
        if not self.vocabulary:
            return []
        return [c for _, c in self._best_places().get(self._place_key(receptacle), [])[:k]]

    def facts(self, rec: SceneObject, skip: Iterable[str] = ()) -> dict[str, str]:
        """Sentences about a receptacle: what it ``holds``, what it is ``near`` (furniture and
        fixtures) and what the judge rates as ``typical`` for it (when it has a vocabulary)."""
        skip = set(skip)
        held = [said(self.index[h]) for h in self.holds.get(rec.id, []) if h not in skip]
        near = [said(self.index[n]) for n in self.near.get(rec.id, [])
                if self.index[n].type != "carriable" and n not in skip]
        out = {}
        name = said(rec)
        if rec.type == "receptacle":
            holds = _verb(name, "holds", "hold")
            out["holds"] = (f"The {name} {holds} {_list(held)}." if held
                            else f"The {name} {holds} nothing else yet.")
        if near:
            out["near"] = f"{_verb(name, 'It is', 'They are')} near {_list(near)}."
        typical = self.typical(rec) if rec.type == "receptacle" else []
        if typical:
            out["typical"] = (
                f"Of {self.vocabulary_words}, the judge puts "
                f"{_list([spaced(c) for c in typical])} best on {_a(name)} in "
                f"{_a(self.room(rec))}."
            )
        return out

    def move_analysis(self, obj: SceneObject, src: SceneObject | None, dst: SceneObject,
                      src_score: float | None, dst_score: float, decided_by: str | None,
                      margin: float | None = None, passed_over: Sequence = (),
                      preference: str | None = None) -> str:
        """The grounded analysis of a move: the real reason for the target (the judge's best;
        the best that passed the safe-move rules, and why the better ones did not; the
        writer's choice; or the household's preference), the scores and rooms, what the
        judge's knowledge table says, what the target holds and is near, and what the judge
        rates as typical for it. ``passed_over``: the plan's :class:`PassedOver` records;
        ``preference``: the preference judge's reason for the target, where it leads."""
        here = f" (score {src_score:.0f})" if src_score is not None else ""
        if preference:
            how = f"where the household's preferences put it: {preference}"
        elif decided_by == "writer" and margin is not None:
            how = (f"the writer's choice among the places within {margin:g} points of the "
                   "judge's best")
        elif decided_by == "writer":
            how = "the writer's choice among the judge's best places"
        elif decided_by == "fallback":
            how = "the judge's best place for it (the writer's reply named no candidate)"
        elif passed_over:
            shown = []
            for p in list(passed_over)[:2]:
                o = self.index.get(p.receptacle)
                where = self.place(o) if o is not None else p.receptacle
                shown.append(f"{where} (score {p.score:.0f}): {p.rule}")
            more = len(passed_over) - len(shown)
            how = ("the best place that passed the safe-move rules; the judge ranked higher "
                   + "; and ".join(shown) + (f"; and {more} more" if more > 0 else ""))
        else:
            how = f"the judge's best place for {_verb(said(obj), 'it', 'them')}"
        goes = _verb(said(obj), "goes", "go")
        first = (f"The {said(obj)} {goes} from {self.place(src)}{here} to {self.place(dst)} "
                 f"(score {dst_score:.0f}), {how}.")
        table = self.table_note(obj, dst)
        return " ".join([first, *([table] if table else []),
                         *self.facts(dst, skip=[obj.id]).values()])

    def _place_keys(self) -> list[tuple[str, str]]:
        """The scene's distinct (room, receptacle) category pairs, in receptacle order: what
        a categorical judge tells apart (a 10k-object house has thousands of receptacles and
        a few dozen pairs; asking per receptacle per move was quadratic)."""
        if self._keys is None:
            self._keys = list(dict.fromkeys(self._place_key(r) for r in self.g.receptacles))
        return self._keys

    def _house(self) -> tuple[str, ...]:
        return tuple(sorted({r.category for r in self.g.rooms}))

    def _house_places(self) -> frozenset[tuple[str, str]]:
        """The house's (room, receptacle) categories, as the plan's requests carry them."""
        if self._places is None:
            self._places = frozenset(self._place_key(r) for r in self.g.receptacles)
        return self._places

    def table_note(self, obj: SceneObject, dst: SceneObject) -> str | None:
        """What the judge's household knowledge table says of this move, where the judge has
        one and it knows the object (:class:`~tidyscene.judging.KnowsPlaces`, an optional
        ability of a judge): it *agrees* only when the target is one of its places (its
        room and kind, or its kind in any room); otherwise it says how the target relates to
        its places (the same kind in a room that serves as theirs, or in a house without their
        rooms; a related kind) or that this house has none of them. A person can weigh a move
        by it. None when the table does not speak, or credits another place over the target."""
        if not isinstance(self.judge, KnowsPlaces):
            return None
        # what it says depends on the object's and the target's names and kinds and the
        # target's room kind: a big house's moves repeat them (2,478 moves, a few hundred notes)
        key = (obj.category, obj.name, dst.category, dst.name, *self._place_key(dst),
               self.room(dst))
        if key not in self._notes:
            self._notes[key] = self._table_note(obj, dst)
        return self._notes[key]

    def _table_note(self, obj: SceneObject, dst: SceneObject) -> str | None:
        places_of = self.judge.table_places
        house, spots = self._house(), self._house_places()

        def credit(room: str, cat: str) -> float:
            """The table's credit for the object in ``room``'s ``cat``, in this house."""
            return self.judge.table_credit(obj.category, room, cat, house, spots)

        t = places_of(obj.category, house)
        if t is None or not t.places:
            return None
        whose = (f"the {said(obj)}" if t.exact
                 else f'the {said(obj)} (read as "{spaced(t.kind)}", the nearest kind it '
                      "knows)")
        listed = _list([_table_place(room, kind) for room, kind in t.places], limit=3,
                       the=False)
        room, cat = self._place_key(dst)
        fit = self.judge.table_match(obj.category, room, cat, house, spots)
        if fit is None and credit(room, cat) > 0:
            fit = (None, "place")  # a judge without table_match: credited, fit unknown
        if fit is not None:
            i, how = fit
            agrees = "The household knowledge table agrees"
            if how in ("place", "any room"):
                # a target the table knows under another name says so ("the cabinet in the
                # kitchen is read as a kitchen cabinet", "the coat rack in the hallway is
                # read as a coat rack in a corridor")
                read = "" if i is None else self._read_as(dst, *t.places[i])
                if i is None or i < 3:
                    return f"{agrees}: its places for {whose} are {listed}{read}."
                before = _list([_table_place(*p) for p in t.places[:i]], 3, the=False)
                return (f"{agrees}: {_table_place(*t.places[i])} is one of its places for "
                        f"{whose} (number {i + 1}, after {before}){read}.")
            p_room, p_kind = t.places[i]
            kind = _table_kind(p_kind)
            where = self.place(dst)
            is_kind = _is_kind(dst, p_kind)
            base, _, part = p_kind.partition(":")
            rel = {
                "part": (f"{where} {_is_kind(dst, base)}, though perhaps not "
                         f"{_part_words(part)}"),
                "serves": (f"{where} {is_kind} in a room that serves as "
                           f"{_a(room_words(p_room))}"),
                "absent room": (f"this house has none of their rooms, so {kind} counts "
                                f"wherever it stands: {where} {is_kind}"),
                "usual room absent": (f"this house has no {room_words(p_room)}, the usual "
                                      f"room, so {kind} counts wherever it stands: "
                                      f"{where} {is_kind}"),
                "stands in": (f"this house has no {room_words(p_room)}, and {where} "
                              f"{is_kind} in a room that takes its things"),
                "kind stands in": f"{where} is a kind the table lets stand in for {kind}",
                "related": f"{where} is a kind related to {kind}",
                "other room": f"{where} {is_kind}, in another room than its place's",
            }[how]
            return f"The household knowledge table's places for {whose} are {listed}; {rel}."
        if not any(credit(room, cat) > 0
                   for room, cat in self._place_keys()):
            return (f"The household knowledge table's places for {whose} are {listed}; this "
                    "house has none of them, so the table had no say in this choice.")
        return None

    def _read_as(self, dst: SceneObject, p_room: str, p_kind: str) -> str:
        """``; the X in the Y is read as a K in a R`` where the table's place (``p_room``,
        ``p_kind``) that matched ``dst`` is not what the scene calls it and its room; empty
        where it is."""
        same_room = p_room == "*" or room_words(p_room) == self.room(dst)
        if _named_as(dst, p_kind) and same_room:
            return ""
        room = "" if same_room else f" in {_a(room_words(p_room))}"
        return (f"; {self.place(dst)} {_verb(said(dst), 'is', 'are')} read as "
                f"{_table_kind(p_kind)}{room}")

    def affordance(self, o: SceneObject) -> Affordance:
        """A grounded affordance for ``o``: where it is, what it holds and is near, and (for a
        receptacle) what the judge rates as its typical objects."""
        if o.type == "carriable":
            on = [t for t in self.g.targets(o.id, "on") if t in self.index]
            where = self.place(self.index[on[0]]) if on else f"the floor of the {self.room(o)}"
            return Affordance(
                geometry=(f"The {said(o)} is a carriable object, now on {where}." if not
                          _plural(said(o)) else f"The {said(o)} are carriable, now on {where}."),
                fine_category=said(o),
            )
        f = self.facts(o)
        rel = " ".join(x for x in (f.get("holds"), f.get("near")) if x)
        return Affordance(
            geometry=f"The {said(o)} {_verb(said(o), 'stands', 'stand')} in the {self.room(o)}.",
            relationship=rel or None,
            usage=f.get("typical"),
            fine_category=said(o),
        )


#: judge -> the vocabulary's scores per place set (:meth:`Grounding._best_places`)
_TYPICAL: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _weakable(judge) -> bool:
    try:
        weakref.ref(judge)
    except TypeError:
        return False
    return True


#: word starts spelled with a vowel but said with a "y" or "w" sound ("a utility room", "a
#: utensil holder", "a one-drawer cabinet"), and the other way ("an hour")
_CONSONANT_SOUNDS = ("uni", "use", "usu", "ute", "uti", "uro", "ure", "eu", "one", "once")
_VOWEL_SOUNDS = ("hour", "honest", "honour", "heir")


def _a(phrase: str) -> str:
    """``phrase`` with its indefinite article; a plural name takes none ("shelves")."""
    low = phrase.lower()
    if _plural(phrase):
        return phrase
    vowel = low.startswith(_VOWEL_SOUNDS) or (low[:1] in "aeiou"
                                              and not low.startswith(_CONSONANT_SOUNDS))
    return ("an " if vowel else "a ") + phrase


#: a table kind's part that reads before the kind ("a lower kitchen cabinet"); any other part
#: reads after it ("a kitchen cabinet drawer")
_BEFORE_PARTS = ("lower", "upper", "top", "bottom")


def _table_kind(kind: str) -> str:
    """A table receptacle kind in words: ``kitchen_cabinet:drawer`` -> "a kitchen cabinet
    drawer", ``kitchen_cabinet:lower`` -> "a lower kitchen cabinet"."""
    base, _, part = kind.partition(":")
    if not part:
        return _a(spaced(base))
    return _a(f"{spaced(part)} {spaced(base)}" if part in _BEFORE_PARTS
              else f"{spaced(base)} {spaced(part)}")


def _part_words(part: str) -> str:
    """The part a kind names, for "though perhaps not ...": "the lower one", "its drawer"."""
    return f"the {spaced(part)} one" if part in _BEFORE_PARTS else f"its {spaced(part)}"


def _named_as(o: SceneObject, kind: str) -> bool:
    """Does the scene call ``o`` by the table's ``kind`` (its part aside)?"""
    return said(o).lower() == spaced(kind.partition(":")[0]).lower()


def _is_kind(o: SceneObject, kind: str) -> str:
    """"is a shelf" when the scene calls the receptacle so; "is read as a nightstand" when the
    table's kind is not its name (a ``SideTable`` in a bedroom): the text never passes a kind
    of the table off as the scene's own name. "are" for a plural name (``shelves``)."""
    return (f"{_verb(said(o), 'is', 'are')} "
            f"{'' if _named_as(o, kind) else 'read as '}{_table_kind(kind)}")


def _table_place(room: str, kind: str) -> str:
    """A table place in words: ``kitchen/kitchen_cabinet:drawer`` -> "a kitchen cabinet
    (drawer) in a kitchen"; a ``*`` room is any room."""
    return _table_kind(kind) + (" in any room" if room == "*" else f" in {_a(room_words(room))}")


@dataclass
class Checked:
    """What :func:`check_affordances` replaced: node id -> the problems found."""

    replaced: dict[str, list[str]] = field(default_factory=dict)


def check_affordances(g: SceneGraph, grounding: Grounding) -> Checked:
    """Replace, in place, every affordance of ``g`` that fails :func:`check_affordance` by the
    grounded one; returns what was replaced and why."""
    ids = set(grounding.ids)
    out = Checked()
    # the check reads the texts, the node's name and category only: a big house's template
    # affordances repeat (the same kind of node in the same kind of room), checked once each
    seen: dict[tuple, list[str]] = {}
    for o in g.objects:
        if o.affordance is None:
            continue
        key = (*(getattr(o.affordance, f) for f in AFFORDANCE_FIELDS), o.name, o.category)
        if key not in seen:
            seen[key] = check_affordance(o.affordance, o, ids)
        problems = list(seen[key])
        if problems:
            o.affordance = grounding.affordance(o)
            out.replaced[o.id] = problems
    return out


def vocabulary_for(judge: Judge) -> tuple[tuple[str, ...], str]:
    """The categories the grounded texts draw "typical objects" from, and how they say so.

    A judge that is cheap to ask (the prior, similarity, tensors) rates the published carriable
    vocabulary; a language-model judge (it has an ``lm``) would spend one call per category
    and receptacle, so none is asked and the texts leave typical objects out."""
    if isinstance(judge, AsksAModel) and judge.lm is not None:
        return (), ""
    from tidyscene.scene.taxonomy import known_categories

    return known_categories()["carriable"], "the known object categories"


@one_blas_thread
def explain_plan(plan, judge: Judge, *, task: str = "tidy the house",
                 decision_margin: float | None = None) -> dict[str, int]:
    """Check every text of ``plan`` shown to people and ground the ones that fail, in place.

    Move analyses must name the object and the target, name only ids of the scene, end at a
    sentence end and give a reason; detection analyses must name the object; affordances are
    checked field by field (:func:`check_affordance`). A move with no analysis from a model
    (the judge decided) gets the grounded one. Returns the counts ``usage["texts"]`` keeps;
    ``plan.aeg.meta["aeg"]["replaced_texts"]`` says per node and move what was wrong."""
    g = plan.aeg
    vocab, vocab_words = vocabulary_for(judge)
    grounding = Grounding(g, judge, task=task, vocabulary=vocab, vocabulary_words=vocab_words)
    idx, ids = grounding.index, grounding.ids
    why: dict[str, list[str]] = {}
    n = {"analyses": len(plan.moves), "analyses_replaced": 0, "analyses_grounded": 0,
         "detections_replaced": 0, "detections_grounded": 0}
    # a preference judge (prefs.judge) says where the household's preferences led a move
    reason_for = getattr(judge, "reason_for", None)
    for m in plan.moves:
        obj, dst = idx[m.object], idx[m.to]
        from_model = m.decided_by == "writer" and m.analysis is not None
        problems = check_analysis(m.analysis, g, obj, dst, ids) if from_model else []
        if from_model and not problems:
            continue
        if from_model:
            n["analyses_replaced"] += 1
            why[f"move:{m.object}"] = problems
        else:
            n["analyses_grounded"] += 1
        pref = reason_for(obj.id, obj.category, dst.id) if reason_for is not None else None
        m.analysis = grounding.move_analysis(
            obj, idx.get(m.from_) if m.from_ else None, dst, m.from_score, m.scores[m.to],
            m.decided_by, decision_margin, passed_over=m.passed_over, preference=pref)
    for j in plan.judgements:
        obj = idx[j.object]
        problems = (check_text(j.analysis, scene_ids=ids, must_name=(obj.category,),
                               fills={"subject_name": obj.name})
                    if j.analysis is not None else [])
        if j.analysis is None or problems:
            if problems:
                n["detections_replaced"] += 1
                why[f"detect:{j.object}"] = problems
            else:  # the judge gave no words (the prior): the grounded sentence, not a blank
                n["detections_grounded"] += 1
            place = grounding.place(idx.get(j.receptacle) if j.receptacle else None)
            verdict = "flagged as misplaced" if j.misplaced else "it may stay"
            scores = _verb(said(obj), "scores", "score")
            j.analysis = f"The {said(obj)} {scores} {j.score:.0f} on {place}: {verdict}."
    checked = check_affordances(g, grounding)
    n["affordances"] = sum(1 for o in g.objects if o.affordance is not None)
    n["affordances_replaced"] = len(checked.replaced)
    why.update(checked.replaced)
    meta = dict(g.meta.get("aeg") or {})
    meta["replaced_texts"] = why
    g.meta["aeg"] = meta
    return n
