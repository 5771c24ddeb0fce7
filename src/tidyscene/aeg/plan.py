"""Rearrangement planning: for each misplaced carriable, where should it go?

The method: a scorer with placement wording rates every receptacle of the scene; the top-k go
into one decision prompt with their affordances and the model picks one with a short analysis.
The chosen receptacle must be one of the candidates: a loose answer is repaired by matching
names (:func:`tidyscene.aeg.replies.parse_choice`) and otherwise the model is asked again.
A backend that cannot write text takes the top-scored candidate. The 8 best receptacles are
kept as a ranking (chosen first) for NDCG.

``retrieval`` is the candidate step: ``score`` (the judge given), ``similarity`` (MiniLM
cosine) and ``random`` (seeded) are the paper's study of it; ``hierarchical`` scores the rooms
first and then only the receptacles of the best rooms (at least ``min_scored`` of them, so the
8-best ranking is made of scored receptacles), the rest following in room order, unscored. It
needs a judge that can rate a room as a whole: the compact likelihood judge.

Every misplaced object is retrieved first, then decided. With ``lazy`` caps (the ``lazy``
context of the fast preset) the nodes the decision prompts read -- the object and its top-k --
are analysed between the two (:func:`tidyscene.aeg.enhance.analyse_lazily`).

Safe moves (:mod:`tidyscene.aeg.safety`) sit between retrieval and decision: the current place
is scored with placement wording too, and only clearly better places that the run would not
flag stay candidates; an object left with none is *unsure* and stays. The decision then goes to
the writer only among candidates within the decision margin of the best -- so a model that
cannot tell a cupboard from a bookshelf never overrules a clear lead of the judge -- and each
move records who decided (``decided_by``) and its current place's score (``from_score``).
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass, field

import numpy as np

from tidyscene.aeg import replies
from tidyscene.aeg.enhance import analyse_lazily
from tidyscene.aeg.profiles import Models, unpack
from tidyscene.aeg.progress import track
from tidyscene.aeg.requests import Context
from tidyscene.aeg.results import (
    RANKING_SIZE,
    Candidate,
    Misplacement,
    Move,
    PassedOver,
    Unsure,
)
from tidyscene.aeg.safety import (
    RUBBISH_THRESHOLD,
    decision_set,
    eligible_places,
    is_disposal,
    lead_cut,
    reports_parts,
    rubbish_score,
    towers_know,
)
from tidyscene.aeg.scoring import EmbeddingJudge, LMJudge, RandomJudge
from tidyscene.aeg.settings import DECIDE_TOKENS, RETRIEVALS, Settings
from tidyscene.blas import one_blas_thread
from tidyscene.errors import ModelReplyError
from tidyscene.judging import (
    Judge,
    Judgement,
    PlaceScores,
    RatesPlacesAtOnce,
    ReportsPartsAtOnce,
)
from tidyscene.llm.base import LanguageModel
from tidyscene.llm.cache import stage
from tidyscene.prefs.judge import pins
from tidyscene.prompts import templates
from tidyscene.scene.model import NO_ROOM, Provenance, SceneGraph, SceneObject
from tidyscene.scene.text import in_words, room_words

#: places of the judge's order the safe-move rules read first (the prefix grows 4x while it
#: holds fewer than top_k accepted places; :meth:`_Planning._eligible`)
FIRST_PREFIX = 32
#: analysis of a move whose decision reply named no candidate even after the re-ask
UNREADABLE_DECISION = "(the decision reply named no candidate; top-scored candidate taken)"


def retrieval_judge(retrieval: str, judge: Judge, seed: int = 0) -> Judge:
    """The judge that scores the candidates for ``retrieval``."""
    if retrieval in ("score", "hierarchical"):
        if retrieval == "hierarchical" and not rates_rooms(judge):
            raise ValueError(
                f"hierarchical retrieval rates rooms, which only the compact likelihood judge "
                f"does (the judge is {judge.name})"
            )
        return judge
    if retrieval == "similarity":
        return EmbeddingJudge()
    if retrieval == "random":
        return RandomJudge(seed)
    raise ValueError(f"retrieval must be one of {RETRIEVALS}, got {retrieval!r}")


def rates_rooms(judge: Judge) -> bool:
    return isinstance(judge, LMJudge) and judge.prompting == "compact"


@dataclass
class Retrieved:
    scores: dict[str, float]  # receptacle id -> score, the scored ones
    #: every place, best first (scored ones, then the rest by room score); from a PlaceTable
    #: without all_scores only the best ones the plan reads (see PlaceTable.retrieve)
    order: list[str]
    #: from a PlaceTable: each place of ``order``'s position in the table
    at: np.ndarray | None = None
    #: from a PlaceTable given ``head``: how long a prefix of the order the safe-move rules
    #: read (None: it could not be told from the arrays)
    cut: int | None = None


class PlaceTable:
    """Every receptacle's score for a subject in one vectorised call, for judges that offer
    it (:class:`~tidyscene.judging.RatesPlacesAtOnce`: the learned prior, also under the
    household's preferences). Planning rates every receptacle of the house for every
    misplaced object; one request object per pair made that quadratic in Python (a
    10k-object house spent most of its time there). Same numbers, same order."""

    def __init__(self, fn: PlaceScores, receptacles: Sequence[SceneObject], keep: int):
        self.fn = fn
        self.ids = [r.id for r in receptacles]
        self.rank = np.argsort(np.argsort(np.array(self.ids, dtype=object), kind="stable"))
        self.pos = {rid: i for i, rid in enumerate(self.ids)}
        self.keep = keep  # places kept per subject (ranking and candidates); 0: all
        self._by_key: dict[Hashable, tuple[np.ndarray, np.ndarray]] = {}

    def _sorted(self, subject: SceneObject) -> tuple[np.ndarray, np.ndarray]:
        """Every place's score for a subject (unrounded) and the places best first (score
        descending, then id): once per key of the table (the prior's: the category, which
        houses repeat)."""
        key = self.fn.key(subject.id, subject.category)
        if key not in self._by_key:
            vals = np.asarray(self.fn(subject.id, subject.category), dtype=float)
            # score descending, then id (lexsort: the last key is the primary one)
            self._by_key[key] = (vals, np.lexsort((self.rank, -vals)))
        return self._by_key[key]

    @classmethod
    def of(cls, judge: Judge, ctx: Context, receptacles: Sequence[SceneObject], keep: int):
        if not isinstance(judge, RatesPlacesAtOnce):
            return None
        fn = judge.place_table([(r.id, ctx.room_category(r), r.category) for r in receptacles],
                               ctx.house_rooms, house_places=ctx.house_places)
        return cls(fn, receptacles, keep) if fn is not None else None

    def retrieve(self, subject: SceneObject, exclude: str | None,
                 eligible: Callable[[np.ndarray], np.ndarray] | None = None, need: int = 0,
                 skip: np.ndarray | None = None, at_least: float | None = None,
                 head: Callable[[np.ndarray], int | None] | None = None) -> Retrieved:
        """The ``keep`` best places for ``subject``, best first; with ``eligible`` (which
        scores the safe-move rules can still accept -- a threshold, so the eligible places
        are a prefix of the order) also the eligible places up to the ``need``-th one not
        marked in ``skip`` (disposal receptacles, which only rubbish may take), and every
        place scoring at least ``at_least`` (the lead rule's rivals). The rules then find the
        same first ``need`` places as in the whole order, without a house of thousands of
        receptacles handing every eligible one to them per object.

        ``head``, given those places' positions in the table, says how long a prefix of them
        the caller reads (``Retrieved.cut``; None: all): only the ``keep`` best and that prefix
        get a score and id in ``Retrieved`` (an unsure object of a big house has hundreds of
        eligible places, of which the rules read a few)."""
        vals, order = self._sorted(subject)
        if exclude in self.pos:
            order = order[order != self.pos[exclude]]
        n = self.keep
        if n and eligible is not None:
            at = np.flatnonzero(eligible(vals[order]))  # positions in the order
            if len(at):
                counted = (np.cumsum(~skip[order[at]]) if skip is not None
                           else np.arange(1, len(at) + 1))
                j = min(int(np.searchsorted(counted, need)), len(at) - 1)
                n = max(n, int(at[j]) + 1)
        if n and at_least is not None:
            n = max(n, int((vals[order] >= at_least).sum()))
        idx = order[:n] if n else order
        cut = head(idx) if head is not None else None
        if n and cut is not None:
            idx = idx[:max(self.keep, cut)]
        ids = [self.ids[i] for i in idx.tolist()]  # (plain ints and floats: no numpy scalars)
        return Retrieved(dict(zip(ids, vals[idx].tolist(), strict=True)), ids, at=idx, cut=cut)


def retrieve(
    ctx: Context,
    judge: Judge,
    subject: SceneObject,
    places: Sequence[SceneObject],
    *,
    hierarchical: bool = False,
    rooms: int = 2,
    min_scored: int = RANKING_SIZE,
) -> Retrieved:
    """Scores and order of ``places`` for ``subject``: all of them, or rooms first."""

    def score(ps) -> dict[str, float]:
        rated = judge.rate([ctx.request("place", subject, p) for p in ps])
        return {p.id: j.score for p, j in zip(ps, rated, strict=True)}

    if not hierarchical:
        s = score(list(places))
        return Retrieved(s, sorted(s, key=lambda r: (-s[r], r)))
    by_room: dict[str, list] = {}
    for p in places:
        by_room.setdefault(p.room or NO_ROOM, []).append(p)
    room_ids = sorted(by_room)
    rated = judge.rate([ctx.room_request(subject, rid) for rid in room_ids])
    rs = {rid: j.score for rid, j in zip(room_ids, rated, strict=True)}
    room_order = sorted(room_ids, key=lambda r: (-rs[r], r))
    kept: list = []
    n_rooms = 0
    for rid in room_order:
        if n_rooms >= rooms and len(kept) >= min_scored:
            break
        kept.extend(by_room[rid])
        n_rooms += 1
    s = score(kept)
    order = sorted(s, key=lambda r: (-s[r], r))
    for rid in room_order[n_rooms:]:
        order.extend(sorted(p.id for p in by_room[rid]))
    return Retrieved(s, order)


@dataclass
class Planned:
    """What :func:`plan` returns: the moves, worst-placed object first, and the flagged
    objects it did not move."""

    moves: list[Move]
    #: objects the safe-move rules left in place (no eligible place), with the reason
    unsure: list[Unsure] = field(default_factory=list)
    #: with ``skip_failed``: objects whose scoring or decision failed (ModelReplyError)
    failed: list[str] = field(default_factory=list)


@one_blas_thread
def plan(
    aeg: SceneGraph,
    judgements: Sequence[Misplacement],
    models: Models,
    settings: Settings | None = None,
    *,
    progress: bool = True,
    skip_failed: bool = False,
) -> Planned:
    """One Move per misplaced carriable of ``judgements``, worst-placed first; decisions are
    recorded in ``aeg.provenance`` (the AEG is updated in place with the decision replies).

    ``models``: the writer and the judge (a Profile or an ``(lm, judge)`` pair). What the
    plan does is ``settings`` (:class:`~tidyscene.aeg.settings.Settings`): ``retrieval``,
    ``top_k``, the ``lazy`` context (analyse the nodes the decisions read first), the
    safe-move rules (``settings.safety``: move only to a clearly better, unflagged place,
    disposal receptacles only for rubbish; an object with none is *unsure* and stays; None:
    every flagged object moves) and the ``decision_margin`` (the writer chooses only among the
    candidates this close to the best score; otherwise the judge's best is the decision,
    ``Move.decided_by``).

    A move stores the scores of its ranking and candidates; ``all_scores`` stores every
    receptacle's (a plan then grows with moves x receptacles: 57 MB for a 10k-object house).

    ``skip_failed``: an object whose scoring or decision fails (ModelReplyError) is listed in
    ``failed`` and skipped instead of stopping the plan -- the benchmarks count it as a
    failure and go on.
    """
    s = settings or Settings()
    if s.top_k < 1:
        raise ValueError("top_k must be >= 1")
    lm, judge = unpack(models)
    run = _Planning(aeg, retrieval_judge(s.retrieval, judge, s.seed), lm, s, progress,
                    skip_failed)
    todo = sorted((j for j in judgements if j.misplaced), key=lambda m: (m.score, m.object))
    todo = [m for m in todo if any(r.id != m.receptacle for r in run.receptacles)]
    found = run.retrieve_all(todo)
    if s.context == "lazy" and lm.can_generate:
        needed = [x for m, r, _, cands in found if len(cands) > 1 for x in (m.object, *cands)]
        with stage("enhance"):
            analyse_lazily(aeg, lm, needed, max_tokens=s.lazy_tokens, progress=progress)
        run.ctx = Context(aeg, s.task)  # the new affordances are what the decisions read
    moves = run.decide_all(found)
    return Planned(moves, run.unsure, run.failed)


Found = tuple[Misplacement, Retrieved, float, list[str]]


class _Planning:
    """One :func:`plan` run: what its two phases (retrieve every object, then decide every
    object) share."""

    def __init__(self, aeg: SceneGraph, scorer: Judge, lm: LanguageModel, s: Settings,
                 progress: bool, skip_failed: bool):
        self.aeg, self.scorer, self.lm, self.s = aeg, scorer, lm, s
        self.progress, self.skip_failed = progress, skip_failed
        self.rules = s.safety
        self.ctx = Context(aeg, s.task)
        self.receptacles = aeg.receptacles
        self.labels = {r.id: r.name for r in self.receptacles}
        #: the ranking and the candidates, whatever is chosen
        self.kept = max(RANKING_SIZE, s.top_k) + 1
        self.categories = {p.id: p.category for p in self.receptacles}
        self.room_of = {p.id: self.ctx.room_category(p) for p in self.receptacles}
        self.unsure: list[Unsure] = []
        self.failed: list[str] = []
        #: object -> places the rules took out, and why
        self.passed: dict[str, dict[str, str]] = {}
        self._records: dict[tuple[str, float, str], PassedOver] = {}
        #: object -> the receptacle the person said it belongs on (the rules obey it)
        self.pins = pins(aeg) if aeg.preferences.examples else {}

    def _here_request(self, m: Misplacement):
        ctx = self.ctx
        return ctx.request("place", ctx.index[m.object],
                           ctx.index.get(m.receptacle) if m.receptacle else None)

    def retrieve_all(self, todo: list[Misplacement]) -> list[Found]:
        """Every object's scored places and decision candidates (the safe-move rules applied;
        an object they leave without a place goes to ``unsure``)."""
        s, rules, scorer = self.s, self.rules, self.scorer
        table = None
        if s.retrieval != "hierarchical" and todo:
            table = PlaceTable.of(scorer, self.ctx, self.receptacles,
                                  0 if s.all_scores else self.kept)
        self.table = table
        self.skip = (np.array([is_disposal(p.category) for p in self.receptacles], dtype=bool)
                     if rules is not None else None)
        self.read_parts = rules is not None and rules.reads_parts and reports_parts(scorer)
        # the parts of every accepted place, per subject category at once (the prior), as
        # rate() would report them for the pair's request
        self.part_table = (
            scorer.place_parts([(r.id, self.ctx.room_category(r), r.category)
                                for r in self.receptacles], self.ctx.house_rooms,
                               house_places=self.ctx.house_places)
            if table is not None and self.read_parts and isinstance(scorer, ReportsPartsAtOnce)
            else None)
        self.room_array = np.array([self.room_of[r.id] for r in self.receptacles], dtype=object)
        self.need = (len(self.receptacles) if rules is not None and rules.exhaustive
                     else s.top_k)
        # the current place with placement wording: what a target must beat. A judge with a
        # place table (the prior: vectorised, no model replies to fail) is asked once for all
        self.heres = (dict(zip((m.object for m in todo),
                               scorer.rate([self._here_request(m) for m in todo]), strict=True))
                      if table is not None else {})
        found: list[Found] = []
        for m in track(todo, total=len(todo), desc="plan: retrieve", enabled=self.progress):
            try:
                here_j, got = self._retrieve(m)
            except ModelReplyError:
                if not self.skip_failed:
                    raise
                self.failed.append(m.object)
                continue
            order = got.order
            if rules is not None:
                order = self._eligible(m, here_j, got)
                if order is None:
                    continue
            cands = decision_set(order, got.scores, s.top_k, s.decision_margin)
            found.append((m, got, here_j.score, cands))
        return found

    def _retrieve(self, m: Misplacement) -> tuple[Judgement, Retrieved]:
        s, rules, ctx = self.s, self.rules, self.ctx
        subject = ctx.index[m.object]
        here_j = (self.heres[m.object] if m.object in self.heres
                  else self.scorer.rate([self._here_request(m)])[0])
        here = here_j.score
        if self.table is not None:
            return here_j, self.table.retrieve(
                subject, m.receptacle,
                eligible=None if rules is None else (
                    lambda v, h=here: rules.accepts(v, h, s.threshold)),
                need=self.need, skip=self.skip,
                at_least=(lead_cut(rules, here)
                          if rules is not None and rules.lead > 0 else None),
                head=None if rules is None else (
                    lambda at, m=m, here_j=here_j: self._cut(m, here_j, at)))
        return here_j, retrieve(
            ctx,
            self.scorer,
            subject,
            [r for r in self.receptacles if r.id != m.receptacle],
            hierarchical=s.retrieval == "hierarchical",
            rooms=s.rooms,
            min_scored=s.min_scored,
        )

    def _eligible(self, m: Misplacement, here_j: Judgement, got: Retrieved) -> list[str] | None:
        """The places the safe-move rules accept, best first; None (and an Unsure) if none."""
        s, rules, ctx, scorer = self.s, self.rules, self.ctx, self.scorer
        assert rules is not None
        subject = ctx.index[m.object]
        here_obj = ctx.index.get(m.receptacle) if m.receptacle else None
        here = here_j.score
        rubbish: list[bool] = []  # asked at most once, however many prefixes are tried

        def is_rubbish() -> bool:
            if not rubbish:
                rubbish.append(rubbish_score(scorer, subject.category,
                                             ctx.room_category(subject), s.task)
                               > RUBBISH_THRESHOLD)
            return rubbish[0]

        # The rules filter place by place, in the judge's order, so the first top_k places
        # they accept (all a move reads: its candidates, and the passed-over places ranked
        # above its target) are found in a prefix of the order; a house of thousands of
        # receptacles accepts hundreds per object. With the place table's arrays the prefix
        # is known at once (_cut); otherwise it grows until it holds top_k accepted places or
        # is the whole order. The lead rule compares with every scored place, so with a lead
        # the whole order is read at once.
        order = got.order
        cut = got.cut  # (_cut's, from the place table: retrieve's head)
        if cut is not None:  # the prefix is known at once
            el = self._eligible_among(m, order[:cut], here_j, got, here_obj, is_rubbish)
            return self._keep(m, here, got, el)
        n = len(order) if rules.lead > 0 else min(len(order), max(FIRST_PREFIX, 4 * s.top_k))
        while True:
            el = self._eligible_among(m, order[:n], here_j, got, here_obj, is_rubbish)
            if n >= len(order) or len(el.places) >= s.top_k:
                break
            n = min(len(order), 4 * n)
        return self._keep(m, here, got, el)

    def _keep(self, m: Misplacement, here: float, got: Retrieved, el) -> list[str] | None:
        """The eligible places, or None and an Unsure with the rules' reason."""
        if el.places:
            self.passed[m.object] = el.passed
            return el.places
        best = next((x for x in got.order if x in got.scores), None)
        self.unsure.append(Unsure(object=m.object, receptacle=m.receptacle, score=here,
                                  best=best, best_score=got.scores.get(best) if best else None,
                                  reason=el.reason or "no eligible place"))
        return None

    def _cut(self, m: Misplacement, here_j: Judgement, at: np.ndarray) -> int | None:
        """How long a prefix of the order the rules must read, from the place table's arrays
        (``at``: the order's positions in the table), or None where it cannot be told at once
        (no parts table, the lead rule).

        Each rule of :func:`eligible_places` keeps or drops a place by its own numbers, so
        their masks over the order say where the top_k-th accepted place is (the prefix up to
        it gives the same candidates and passed-over places as the whole order), or that no
        place is accepted: then the prefix up to the first place each rule kept gives the same
        reason, which names those places. An object with no eligible place read the whole
        order (thousands of places, a pass of Python each) many times over."""
        s, rules, ctx = self.s, self.rules, self.ctx
        if (self.table is None or rules is None or rules.lead > 0 or not len(at)
                or (self.read_parts and self.part_table is None)):
            return None
        subject = ctx.index[m.object]
        here = here_j.score
        v = self.table._sorted(subject)[0][at]
        ok = v >= here + rules.margin
        stages = [ok]
        ok = ok & (v > s.threshold)
        stages.append(ok)
        ok = ok & (v >= rules.target_bar)
        stages.append(ok)
        if rules.room_margin > 0:
            need = here + rules.margin + rules.room_margin
            ok = ok & ((self.room_array[at] == ctx.room_category(subject)) | (v >= need))
            stages.append(ok)
        if self.read_parts:
            here_parts = here_j.extra
            p = self.part_table(subject.id, subject.category)
            none = np.zeros(len(at))
            credit = p["credit"][at] if "credit" in p else none
            if rules.second != "off":
                t = p["towers"][at]
                agree = (t >= here_parts["towers"] + rules.agree) & (t >= rules.agree_bar)
                if rules.second == "knowledge":
                    gate = p["gate"][at] if "gate" in p else none
                    agree = agree | ~((gate > 0) & (credit > 0))
                if "trained" in p:  # no opinion where the towers never saw votes
                    agree = agree | ~(p["trained"][at] > 0)
                if not towers_know(here_parts):
                    agree = np.ones(len(at), dtype=bool)
                ok = ok & agree
                stages.append(ok)
            if rules.known and here_parts.get("named", 0.0) > 0:
                ok = ok & (credit > 0)
                stages.append(ok)
        hits = np.flatnonzero(ok & ~self.skip[at])
        if len(hits) >= s.top_k:  # (a disposal place the rubbish question admits is before)
            return int(hits[s.top_k - 1]) + 1
        if ok.any():  # fewer: every place the rules may accept, disposal ones too
            return int(np.flatnonzero(ok)[-1]) + 1
        return max((int(np.argmax(st)) for st in stages if st.any()), default=0) + 1

    def _eligible_among(self, m: Misplacement, order: list[str], here_j: Judgement,
                        got: Retrieved, here_obj: SceneObject | None,
                        is_rubbish: Callable[[], bool]):
        """:func:`eligible_places` over ``order`` (a prefix of ``got.order``)."""
        s, rules, ctx, scorer = self.s, self.rules, self.ctx, self.scorer
        assert rules is not None
        subject = ctx.index[m.object]
        here = here_j.score
        parts = here_parts = None
        if self.read_parts:  # the judge's parts of its current place and every accepted place
            ok = [x for x in order if x in got.scores
                  and rules.accepts(got.scores[x], here, s.threshold)]
            here_parts = here_j.extra
            if self.part_table is not None:
                table, at = self.part_table(subject.id, subject.category), self.table.pos
                rows = np.fromiter((at[x] for x in ok), dtype=np.intp, count=len(ok))
                cols = [v[rows].tolist() for v in table.values()]
                parts = {x: dict(zip(table, vals, strict=True))
                         for x, vals in zip(ok, zip(*cols, strict=True), strict=True)}
            else:
                js = scorer.rate([ctx.request("place", subject, ctx.index[x]) for x in ok])
                parts = {x: j.extra for x, j in zip(ok, js, strict=True)}
        return eligible_places(
            order,
            got.scores,
            here,
            self.categories,
            is_rubbish,
            rules,
            threshold=s.threshold,
            here_name=f"the {in_words(here_obj.category)}" if here_obj else "the floor",
            room=self.room_of,
            here_room=ctx.room_category(subject),
            parts=parts,
            here_parts=here_parts,
            pinned=self.pins.get(m.object),
        )

    def _passed_over(self, place: str, score: float, rule: str) -> PassedOver:
        """The record of a place the rules took out; one per (place, score, reason) in a plan:
        objects of one category in one room pass over the same places for the same reasons
        (the 10k-object house: 157,000 records in the moves, 14,000 different ones), and
        nothing changes a record once made."""
        key = (place, score, rule)
        rec = self._records.get(key)
        if rec is None:
            rec = self._records[key] = PassedOver(receptacle=place, score=score, rule=rule)
        return rec

    def decide_all(self, found: list[Found]) -> list[Move]:
        """The decision among each object's candidates, as Moves."""
        s, lm, ctx = self.s, self.lm, self.ctx
        moves: list[Move] = []
        for m, r, here, cands in track(found, total=len(found), desc="plan: decide",
                                       enabled=self.progress):
            scores = {c: r.scores.get(c, 0.0) for c in cands}
            try:
                chosen, analysis = _decide(self.aeg, ctx, lm, ctx.index[m.object], cands,
                                           self.labels, scores, s.task, s.decide_tokens)
            except ModelReplyError:
                if not self.skip_failed:
                    raise
                self.failed.append(m.object)
                continue
            ranking = [chosen] + [x for x in r.order[: self.kept + len(cands)] if x != chosen]
            rules_out = self.passed.get(m.object, {})
            above = []
            for x in r.order:  # the judge's order: every place it ranked above the target
                if x == chosen:
                    break
                if x in rules_out and x in r.scores:
                    above.append(self._passed_over(x, r.scores[x], rules_out[x]))
            stored = r.scores if s.all_scores else {
                x: r.scores[x] for x in dict.fromkeys([*ranking[:RANKING_SIZE], *cands])
                if x in r.scores
            }
            moves.append(
                Move(
                    object=m.object,
                    from_=m.receptacle,
                    to=chosen,
                    ranking=ranking[:RANKING_SIZE],
                    candidates=[Candidate(receptacle=c, score=scores[c]) for c in cands],
                    scores=stored,
                    analysis=analysis,
                    from_score=here,
                    passed_over=above,
                    decided_by=(
                        "fallback"
                        if analysis == UNREADABLE_DECISION
                        else "writer" if len(cands) > 1 and lm.can_generate else "judge"
                    ),
                )
            )
        return moves


def decision_messages(ctx: Context, subject, cands: list[str], task: str):
    """The decision prompt; the household's preferences (if any) are in it: what the person
    keeps on each candidate, and their rules (:mod:`tidyscene.prefs.prompting`)."""
    from tidyscene.prefs.prompting import kept_here, kept_sentence, rules_block

    kept = kept_here(ctx.g)
    lines = []
    for i, cid in enumerate(cands, 1):
        o = ctx.index[cid]
        room = room_words(ctx.room_category(o))
        extra = (" " + kept_sentence(kept[cid])) if cid in kept else ""
        lines.append(f"{i}. {cid} (the {in_words(o.category)} in the {room}): "
                     f"{ctx.text(cid)}{extra}")
    subject_text = ctx.text(subject.id)
    if ctx.g.preferences.rules:
        subject_text += "\n\n" + rules_block(ctx.g.preferences.rules)
    return templates.render(
        "decide",
        task=task,
        subject_name=in_words(subject.category),
        subject_id=subject.id,
        subject_text=subject_text,
        candidates="\n".join(lines),
        example_id=cands[min(1, len(cands) - 1)],
    )


def _decide(aeg, ctx, lm, subject, cands, labels, scores, task, max_tokens: int = DECIDE_TOKENS):
    """The decision among the top-k candidates (best-scored first)."""
    if len(cands) == 1 or not lm.can_generate:
        why = None if lm.can_generate else f"highest placement score ({scores[cands[0]]:.0f})"
        return cands[0], why
    pid, msgs = decision_messages(ctx, subject, cands, task)
    cand_labels = {c: labels[c] for c in cands}
    [(value, reply)] = replies.ask_many(
        lm,
        [msgs],
        lambda t: replies.parse_choice(t, cands, cand_labels),
        [pid],
        max_tokens=max_tokens,
        desc="decide",
        progress=False,
        fallback=lambda _t: None,
    )
    if value is None:
        # named no candidate, twice: the retrieval's best is the honest default; marked
        chosen, analysis = cands[0], UNREADABLE_DECISION
    else:
        chosen, analysis = value
    aeg.provenance.append(
        Provenance(**replies.provenance_of("plan.decide", subject.id, pid, reply))
    )
    return chosen, analysis
