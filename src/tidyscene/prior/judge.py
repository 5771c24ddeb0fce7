"""The learned placement prior as a Judge: fast, offline, no language model.

"detect" and "place" ask the same question of the prior (how likely would people call this
receptacle in this room a correct place for this object?), so both return
``100 * P(correct)`` with ``P = sigmoid(a * score + b)``: the blended score of the towers'
ensemble and the zero-shot term (:mod:`tidyscene.prior.model`) through the Platt map stored in
the weights file (fitted on out-of-fold scores of train-split objects only, both classes weighted
equally, so 50 is where a correct and a wrong place are equally likely for an object the towers
have not seen). docs/history.md records how the design was chosen.

Detection stays pointwise (the current place's own probability): deciding relative to the
object's best places in the house (the gap to the best other place, its softmax share, its rank)
was measured by cross-validation on train objects in train houses and did not beat it (F1 0.884
vs 0.885), so :func:`tidyscene.aeg.detect.detect` is unchanged.

Receptacle context (``place_holds``, measured with a single pair of towers):
:class:`ContextTerm` adds ``weight * (max cosine(subject, held category) - offset)`` to the
logit. It is **off by default** (``CONTEXT = None``): the best setting chosen on even TidyBot
scenarios and gated so the Housekeep *train* scenes lose nothing (16, 0.4, >= 2 held, boosts
only) raised TidyBot from 0.319 to 0.527 on the odd scenarios but cut Housekeep *val* NDCG@1
from 0.537 to 0.463; ungated (32, 0.4) it reached 0.772 on odd TidyBot and hurt Housekeep
everywhere. ``area_name`` and ``place_text`` stay unused: nothing in the annotations teaches
them.

Knowledge: the household knowledge table's credit for the place is added to the blended
score, gated off for objects like the train objects unless the table matches the object at
least as strongly as the weights file says (0.7 for the default file: exact names, aliases and
sub-phrases such as ``stick_of_butter`` -> butter; :mod:`tidyscene.prior.model`); the default
file gives the right receptacle kind in another room no credit. The safe-move rule's
question "is this object rubbish?" (an activity request, :data:`tidyscene.aeg.safety.RUBBISH`)
is answered from the table's ``rubbish`` flags where the table knows the object.

Other "activity" questions (how relevant is object X to "make coffee"?) are not what the prior
was trained on;
it falls back to MiniLM cosine between the activity text and the object's phrase (plus its
description when given), ``score = 100 * max(cos, 0)``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from tidyscene.judging import Judgement, JudgeRequest, Place
from tidyscene.prior.model import DEFAULT_WEIGHTS, PriorModel, load_model
from tidyscene.prior.texts import answer, phrase, query


@dataclass(frozen=True)
class ContextTerm:
    """``weight * (max cosine(subject, held category) - offset)`` added to the logit when the
    place holds at least ``min_holds`` carriables; ``boost_only`` clips the term at 0."""

    weight: float
    offset: float
    min_holds: int = 1
    boost_only: bool = False


#: Measured best gated setting (module docstring); not the default because it hurt Housekeep val.
GATED_CONTEXT = ContextTerm(weight=16.0, offset=0.4, min_holds=2, boost_only=True)
CONTEXT: ContextTerm | None = None


#: Calibrated logit above which P(correct) leaves the logistic curve for a slower tail.
TAIL = 20.0
#: ``1 - sigmoid(TAIL)`` as :func:`_sigmoid` computes it (exact: ``sigmoid(TAIL)`` >= 0.5).
_GAP = 1.0 - 0.5 * (1.0 + float(np.tanh(0.5 * TAIL)))


def _sigmoid(x: np.ndarray) -> np.ndarray:
    """P(correct) of a calibrated logit: the logistic function up to :data:`TAIL`, then
    ``1 - (1 - sigmoid(TAIL)) * TAIL / x``, continuous there and still rising.

    Why: ``100 * sigmoid(x)`` reaches 100.0 exactly in float64 from x = 37 (and stops telling
    places apart well before), so a steep calibration tied the places the knowledge table
    credits and the ranking fell to place ids. Above x = 20 the logistic curve is within 2e-7
    points of 100, so the tail changes no calibrated score by more than that, and every score
    a ranking or ``rank --json`` reads stays strictly in the blended score's order (to logit
    steps of 1e-3 up to x = 200; the shipped priors stay below x = 30)."""
    x = np.asarray(x, dtype=np.float64)
    p = 0.5 * (1.0 + np.tanh(0.5 * np.minimum(x, TAIL)))
    with np.errstate(divide="ignore", invalid="ignore"):
        tail = 1.0 - _GAP * (TAIL / x)
    return np.where(x > TAIL, tail, p)


@dataclass(frozen=True)
class TablePlaces:
    """The knowledge table's entry for an object category: its kind, whether the category is
    that kind's own name or alias (else the nearest kind it knows), its places, best first."""

    kind: str
    exact: bool
    places: tuple[tuple[str, str], ...]  # (room or "*", receptacle kind[:part])


class _CategoryTable:
    """The prior's place table: its scores depend on the subject's category alone (and on the
    house's room categories, which every request carries)."""

    def __init__(self, judge: PriorJudge, places: list[tuple[str, str]],
                 house_rooms: tuple[str, ...],
                 house_places: frozenset[tuple[str, str]] = frozenset()):
        self.judge = judge
        self.uniq = list(dict.fromkeys(places))
        # the graph's rooms, as the requests of ``rate`` carry them: not the rooms of the
        # places, which miss a room without receptacles and add the placeholder room of a
        # place outside every room, and so may read the house otherwise
        self.house = tuple(house_rooms)
        self.house_places = frozenset(house_places)
        pos = {k: i for i, k in enumerate(self.uniq)}
        self.idx = np.array([pos[k] for k in places], dtype=np.int64)
        self.memo: dict[str, np.ndarray] = {}  # houses repeat categories: one row per category

    def key(self, subject_id: str, subject_category: str) -> str:
        return subject_category

    def __call__(self, subject_id: str, subject_category: str) -> np.ndarray:
        if subject_category not in self.memo:
            reqs = [
                JudgeRequest(
                    wording="place",
                    subject_id="",
                    subject_category=subject_category,
                    subject_text="",
                    place_id="",
                    place_category=cat,
                    room_category=room,
                    place_text="",
                    house_rooms=self.house,
                    house_places=self.house_places,
                )
                for room, cat in self.uniq
            ]
            self.memo[subject_category] = (
                (100.0 * self.judge.probabilities(reqs))[self.idx] if reqs else np.zeros(0)
            )
        return self.memo[subject_category]


class _CategoryParts:
    """The prior's parts table: like :class:`_CategoryTable`, the parts of each place."""

    def __init__(self, judge: PriorJudge, places: list[tuple[str, str]],
                 house_rooms: tuple[str, ...],
                 house_places: frozenset[tuple[str, str]] = frozenset()):
        self.judge = judge
        self.uniq = list(dict.fromkeys(places))
        self.house = tuple(house_rooms)
        self.house_places = frozenset(house_places)
        pos = {k: i for i, k in enumerate(self.uniq)}
        self.idx = np.array([pos[k] for k in places], dtype=np.int64)
        self.memo: dict[str, dict[str, np.ndarray]] = {}

    def key(self, subject_id: str, subject_category: str) -> str:
        return subject_category

    def __call__(self, subject_id: str, subject_category: str) -> dict[str, np.ndarray]:
        if subject_category not in self.memo:
            reqs = [
                JudgeRequest(wording="place", subject_id="", subject_category=subject_category,
                             subject_text="", place_id="", place_category=cat,
                             room_category=room, place_text="", house_rooms=self.house,
                             house_places=self.house_places)
                for room, cat in self.uniq
            ]
            got: dict = {}
            if reqs:
                self.judge.probabilities(reqs, got)
            self.memo[subject_category] = {
                k: v[self.idx] for k, v in _part_arrays(got, self.judge).items()}
        return self.memo[subject_category]


class PriorJudge:
    """Vectorised over requests; tower outputs memoised per phrase and per (room, receptacle)."""

    name = "prior"
    #: the parts each placement judgement reports in ``extra`` (:func:`_parts`); the safe-move
    #: rules' second opinion reads them (:func:`tidyscene.aeg.safety.reports_parts`)
    parts = ("towers", "credit", "gate", "named", "trained")

    def __init__(
        self,
        weights: str | Path | PriorModel = DEFAULT_WEIGHTS,
        context: ContextTerm | None = CONTEXT,
    ):
        self.model = weights if isinstance(weights, PriorModel) else load_model(weights)
        self.context = context
        self._obj: dict[str, np.ndarray] = {}
        self._place: dict[tuple[str, str], np.ndarray] = {}

    def _object_vectors(self, texts: list[str]) -> np.ndarray:
        from tidyscene.llm.embeddings import embed

        new = [t for t in dict.fromkeys(texts) if t not in self._obj]
        if new:
            for t, v in zip(new, self.model.object_vectors(embed(new)), strict=True):
                self._obj[t] = v
        return np.stack([self._obj[t] for t in texts])

    def _place_vectors(self, pairs: list[tuple[str, str]]) -> np.ndarray:
        from tidyscene.llm.embeddings import embed

        new = [p for p in dict.fromkeys(pairs) if p not in self._place]
        if new:
            rooms = embed([r for r, _ in new])
            recs = embed([c for _, c in new])
            for p, v in zip(new, self.model.place_vectors(rooms, recs), strict=True):
                self._place[p] = v
        return np.stack([self._place[p] for p in pairs])

    def place_texts(self, places: Sequence[Place]) -> list[str]:
        """What :meth:`prior_logits` embeds for any subject at ``places``: the room and
        receptacle phrases of the place tower and, with the zero-shot term, the answer naming
        the place (:class:`~tidyscene.judging.EmbedsPlaces`)."""
        out = [t for _, room, cat in places for t in (phrase(room), phrase(cat))]
        if self.model.uses_zeroshot:
            out += [answer(room, cat) for _, room, cat in places]
        return out

    def prior_logits(self, requests: list[JudgeRequest], parts: dict | None = None) -> np.ndarray:
        """The prior's blended scores (towers, the zero-shot term and, when the file has one,
        the gated knowledge term; before calibration). ``parts``, when given, receives the score
        without the knowledge term (``"blend"``) and, when the model has one, the table's
        credit ``K`` (``"credit"``) and the gate (``"gate"``): the safe-move rules' second
        opinion (:mod:`tidyscene.aeg.safety`)."""
        if not requests:
            return np.zeros(0)
        o = self._object_vectors([phrase(r.subject_category) for r in requests])
        p = self._place_vectors(
            [(phrase(r.room_category), phrase(r.place_category)) for r in requests]
        )
        tower = np.einsum("nd,nd->n", o, p)
        cos = None
        if self.model.uses_zeroshot:
            from tidyscene.llm.embeddings import embed

            q = embed([query(r.subject_category) for r in requests])
            a = embed([answer(r.room_category, r.place_category) for r in requests])
            cos = np.einsum("nd,nd->n", q, a)
        out = self.model.blend(tower, cos)
        if parts is not None:
            parts["blend"] = out
            seen = trained_places()
            if seen is not None:
                parts["trained"] = np.array(
                    [(phrase(r.room_category), phrase(r.place_category)) in seen
                     for r in requests], dtype=bool)
        if self.model.uses_knowledge:
            from tidyscene.llm.embeddings import embed
            from tidyscene.prior.reading import table

            kn = table(self.model.knowledge_reading)
            k = kn.terms(
                [(r.subject_category, r.room_category, r.place_category, r.house_rooms,
                  r.house_places) for r in requests],
                self.model.knowledge_other_room,
            )
            # whether the table names the subject, and the gate, are the subject's (in its
            # house): computed once per subject, not per request (a place table asks for one
            # subject at thousands of places)
            keys = [(r.subject_category, r.house_rooms) for r in requests]
            subjects = list(dict.fromkeys(keys))
            row = {k: i for i, k in enumerate(subjects)}
            at = [row[k] for k in keys]
            named = np.array([kn.in_house(h).named(c) for c, h in subjects], dtype=bool)[at]
            opens = None
            if self.model.knowledge_exact:
                s = self.model.knowledge_open
                opens = np.array([kn.in_house(h).opens(c, s) for c, h in subjects])
            g = self.model.knowledge_gate(
                embed([phrase(c) for c, _ in subjects]), opens
            )[at]
            out = self.model.add_knowledge(out, k, g)
            if parts is not None:
                parts["credit"], parts["gate"] = np.asarray(k, dtype=float), g
                parts["named"] = named
        return out

    def context_similarity(self, requests: list[JudgeRequest]) -> np.ndarray:
        """Max MiniLM cosine of the subject vs each category the place holds; NaN if empty."""
        from tidyscene.llm.embeddings import embed

        out = np.full(len(requests), np.nan)
        rows = [i for i, r in enumerate(requests) if r.place_holds]
        if not rows:
            return out
        texts = {phrase(r.subject_category) for r in requests}
        texts |= {phrase(h) for i in rows for h in requests[i].place_holds}
        vec = dict(zip(sorted(texts), embed(sorted(texts)), strict=True))
        for i in rows:
            r = requests[i]
            s = vec[phrase(r.subject_category)]
            out[i] = max(float(vec[phrase(h)] @ s) for h in r.place_holds)
        return out

    def logits(self, requests: list[JudgeRequest], parts: dict | None = None) -> np.ndarray:
        """Calibrated prior logit plus the context term where it applies."""
        z = self.model.calibrate(self.prior_logits(requests, parts))
        c = self.context
        if c is not None and c.weight and requests:
            sim = self.context_similarity(requests)
            n = np.array([len(r.place_holds) for r in requests])
            on = (n >= c.min_holds) & ~np.isnan(sim)
            t = np.nan_to_num(sim) - c.offset
            if c.boost_only:
                t = np.maximum(t, 0.0)
            z = z + np.where(on, c.weight * t, 0.0)
        return z

    def probabilities(self, requests: list[JudgeRequest], parts: dict | None = None) -> np.ndarray:
        """P(correct place) for placement requests, in order."""
        return _sigmoid(self.logits(requests, parts))

    def place_table(self, places: Sequence[Place], house_rooms: tuple[str, ...],
                    house_places: frozenset[tuple[str, str]] = frozenset(),
                    ) -> _CategoryTable | None:
        """``(subject id, category) -> 100 * P(correct)`` over many places (id, room
        category, receptacle category) of a house with these room categories and (room,
        receptacle) categories (what the requests carry:
        :attr:`~tidyscene.judging.JudgeRequest.house_rooms`, ``house_places``): the
        :class:`~tidyscene.judging.RatesPlacesAtOnce` ability.

        Planning rates every receptacle of the house for every misplaced object, and one
        request per (object, receptacle) pair made a 10k-object house spend most of its time
        building requests. The prior reads only the categories, so each distinct place is
        asked once per subject category -- through :meth:`probabilities`, the very computation
        :meth:`rate` does -- and the answers are spread over the places. None when the context
        term is on (it reads what each place holds, so places are no longer interchangeable).
        """
        if self.context is not None and self.context.weight:
            return None
        return _CategoryTable(self, [(room, cat) for _, room, cat in places], house_rooms,
                              house_places)

    def place_parts(self, places: Sequence[Place], house_rooms: tuple[str, ...],
                    house_places: frozenset[tuple[str, str]] = frozenset(),
                    ) -> _CategoryParts | None:
        """``(subject id, category) -> {part: array over places}``: the parts :meth:`rate`
        reports for each placement (:func:`_parts`: towers, credit, gate, named) over many
        places (id, room category, receptacle category) at once, ``house_rooms`` being what
        the requests carry: the :class:`~tidyscene.judging.ReportsPartsAtOnce` ability.

        The safe-move rules' second opinion reads the parts of every place they accept, and
        one request per (object, place) pair made that quadratic in Python: a 10k-object
        house spent 90 % of its time there. The prior reads only the categories and the
        house's rooms, so each distinct place is asked once per subject category through
        :meth:`probabilities`, as :meth:`rate` asks. None when the context term is on."""
        if self.context is not None and self.context.weight:
            return None
        return _CategoryParts(self, [(room, cat) for _, room, cat in places], house_rooms,
                              house_places)

    def placement_scores(self, requests: list[JudgeRequest]) -> np.ndarray:
        """``100 * P(correct)`` of placement requests: the scores :meth:`rate` gives them,
        without the parts and a Judgement per request (explanations rate the vocabulary's
        thousands of categories against every place of the house, in every run)."""
        return 100.0 * self.probabilities(requests) if requests else np.zeros(0)

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        out: list[Judgement | None] = [None] * len(requests)
        placing = [i for i, r in enumerate(requests) if r.wording != "activity"]
        activity = [i for i, r in enumerate(requests) if r.wording == "activity"]
        if placing:
            parts: dict = {}
            probs = self.probabilities([requests[i] for i in placing], parts)
            for n, (i, pr) in enumerate(zip(placing, probs, strict=True)):
                out[i] = Judgement(score=float(100.0 * pr),
                                   extra={"p_correct": float(pr), **_parts(parts, n, self)})
        activity = self._rate_rubbish(requests, activity, out)
        if activity:
            from tidyscene.llm.embeddings import embed

            reqs = [requests[i] for i in activity]
            a = embed([r.subject_category.strip() for r in reqs])
            b = embed([_object_text(r) for r in reqs])
            cos = np.einsum("nd,nd->n", a, b)
            for i, c in zip(activity, cos, strict=True):
                out[i] = Judgement(score=float(100.0 * max(c, 0.0)), extra={"cosine": float(c)})
        return [j for j in out if j is not None]

    def table_places(self, category: str,
                     house_rooms: tuple[str, ...] = ()) -> TablePlaces | None:
        """What the household knowledge table says of ``category`` (in a house with these room
        categories: their spelling may decide how the name is read) where it speaks for the
        judge -- the match opens the knowledge gate (:attr:`PriorModel.knowledge_open`, as
        :meth:`prior_logits` reads it) -- else None (no term, a weaker match the gate need not
        open for, or a file whose gate no match opens). Explanations quote it
        (:mod:`tidyscene.aeg.explain`)."""
        if not self.model.uses_knowledge:
            return None
        from tidyscene.prior.reading import table

        kn = table(self.model.knowledge_reading).in_house(tuple(house_rooms))
        m = kn.match(category)
        if m.entry is None or not kn.opens(category, self.model.knowledge_open):
            return None
        return TablePlaces(kind=m.entry.kind, exact=m.how == "exact", places=m.entry.places)

    def name_reading(self, category: str,
                     house_rooms: tuple[str, ...] = ()) -> dict[str, float] | None:
        """How the knowledge table reads an object's name in a house with these room
        categories: ``reading`` (the match's strength, 0 when none) and ``novel`` (1 when the
        house's names are read by the wide matcher, not as the train houses'); None without a
        table. The question rule reads it (:func:`tidyscene.ask.questions.name_reading`)."""
        if not self.model.uses_knowledge:
            return None
        from tidyscene.prior.reading import table

        kn = table(self.model.knowledge_reading)
        mine = kn.in_house(tuple(house_rooms))
        m = mine.match(category)
        wide = getattr(kn, "wide", None)
        return {"reading": float(m.strength if m.entry is not None else 0.0),
                "novel": float(wide is not None and mine is wide)}

    def table_credit(self, category: str, room_category: str, receptacle_category: str,
                     house_rooms: tuple[str, ...] = (),
                     house_places: frozenset[tuple[str, str]] = frozenset()) -> float:
        """The table's credit (0-1, match strength included) for one place, as the judge's
        knowledge term reads it (``house_rooms``: the house's room categories, as the
        placement requests carry them)."""
        if not self.model.uses_knowledge:
            return 0.0
        from tidyscene.prior.reading import table

        return table(self.model.knowledge_reading).term(
            category, room_category, receptacle_category, self.model.knowledge_other_room,
            house=tuple(house_rooms), places=frozenset(house_places))

    def table_match(self, category: str, room_category: str, receptacle_category: str,
                    house_rooms: tuple[str, ...] = (),
                    house_places: frozenset[tuple[str, str]] = frozenset(),
                    ) -> tuple[int, str] | None:
        """Which of the table's places for ``category`` credits this place, and how
        (:meth:`tidyscene.prior.knowledge.Knowledge.place_match`): ``(index into
        table_places(category).places, how)``, or None where the table gives it no credit."""
        if (self.model.uses_knowledge is False
                or self.table_places(category, house_rooms) is None):
            return None
        from tidyscene.prior.reading import table

        return table(self.model.knowledge_reading).term_match(
            category, room_category, receptacle_category, self.model.knowledge_other_room,
            house=tuple(house_rooms), places=frozenset(house_places))

    def _rate_rubbish(
        self, requests: list[JudgeRequest], rows: list[int], out: list[Judgement | None]
    ) -> list[int]:
        """The safe-move question "is this object rubbish?" answered from the knowledge table
        where it knows the object (matched at strength >= 0.8): 100 for a rubbish entry, 0
        otherwise. Returns the rows left for the cosine fallback."""
        from tidyscene.aeg.safety import RUBBISH
        from tidyscene.prior.reading import table

        kn = table(self.model.knowledge_reading)
        left = []
        for i in rows:
            r = requests[i]
            verdict = None
            if r.subject_category.strip() == RUBBISH:
                verdict = kn.in_house(r.house_rooms).is_rubbish(r.place_category)
            if verdict is None:
                left.append(i)
                continue
            kind = kn.in_house(r.house_rooms).match(r.place_category).entry
            out[i] = Judgement(
                score=100.0 if verdict else 0.0,
                extra={"knowledge": kind.kind if kind else "", "rubbish": verdict},
            )
        return left


@lru_cache(maxsize=1)
def trained_places() -> frozenset[tuple[str, str]] | None:
    """The (room, receptacle) phrases the towers were trained on: the places of Housekeep's
    annotations, whose votes the shipped recipe trains the towers with
    (:mod:`tidyscene.prior.data`); None when the annotations file is missing.

    Why the judge reports it (the ``trained`` part): the towers learned from votes over
    these 128 places only. At another place (a ``desk``, a ``nightstand``, a ``LivingRoom``'s
    ``TVStand``) their score is the embedding's extrapolation, not the annotators' opinion,
    so the safe-move rules' second opinion has nothing to say there
    (:mod:`tidyscene.aeg.safety`)."""
    from tidyscene.scene.taxonomy import housekeep_annotations, housekeep_arrays

    arrays = housekeep_arrays()  # the shipped arrays: no 2 MB of JSON parsed per process
    if arrays is not None:
        places = arrays[1]
    else:
        data = housekeep_annotations()
        if not isinstance(data, dict):
            return None
        places = data.get("room_receptacles") or ()
    pairs = (str(p).split("|", 1) for p in places)
    return frozenset((phrase(p[0]), phrase(p[-1])) for p in pairs)


def _parts(parts: dict, n: int, judge: PriorJudge) -> dict[str, float]:
    """Row ``n`` of the prior's parts as a judgement reports them: ``towers``, the score the
    prior gives without the knowledge term (towers and zero-shot, the same calibration, 0-100;
    the context term is not in it), and with a knowledge term its ``credit`` (0-1) and
    ``gate`` (0-1; the term adds ``weight * gate * credit`` before calibration), and ``named``
    (1.0 when the table knows the object by name: the safe-move rule ``known`` reads it), and
    ``trained`` (1.0 when the towers were trained on votes for this place:
    :func:`trained_places`)."""
    out = {"towers": float(100.0 * _sigmoid(judge.model.calibrate(parts["blend"][n])))}
    if "trained" in parts:
        out["trained"] = float(parts["trained"][n])
    if "credit" in parts:
        out["credit"] = float(parts["credit"][n])
        out["gate"] = float(np.broadcast_to(parts["gate"], parts["credit"].shape)[n])
        out["named"] = float(parts["named"][n])
    return out


def _part_arrays(parts: dict, judge: PriorJudge) -> dict[str, np.ndarray]:
    """:func:`_parts` for every row at once (the same arithmetic, element by element)."""
    if "blend" not in parts:
        return {}
    out = {"towers": 100.0 * _sigmoid(judge.model.calibrate(parts["blend"]))}
    if "trained" in parts:
        out["trained"] = np.asarray(parts["trained"], dtype=float)
    if "credit" in parts:
        shape = parts["credit"].shape
        out["credit"] = np.asarray(parts["credit"], dtype=float)
        out["gate"] = np.asarray(np.broadcast_to(parts["gate"], shape), dtype=float)
        out["named"] = np.asarray(parts["named"], dtype=float)
    return out


def _object_text(r: JudgeRequest) -> str:
    name = phrase(r.place_category)
    text = r.place_text.strip()
    return f"{name}: {text}" if text else name
