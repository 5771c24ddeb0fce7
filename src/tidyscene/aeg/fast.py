"""The fast mode: the method's flow (detect -> retrieve top-k -> decide among them with
affordances), with model tokens spent only where they change the answer.

What the paper-faithful run spends, and what this mode does instead (issue 9):

* **Scoring** (detection and retrieval): the paper generates a score and an analysis for every
  (carriable, receptacle) pair, reading long affordance paragraphs. Here a :class:`CompactJudge`
  reads the model's probabilities over the score digits (one forward pass, nothing generated)
  from a short prompt laid out as ``task + calibration + answer format + subject`` (the shared
  prefix, kept in the in-process backend's KV cache) followed by the place as a ~15-token
  suffix. The prompt holds categories and rooms only, no scene ids and no per-scene texts, so
  identical questions across messy scenes, episodes and benchmark methods hit the reply cache.
* **Hierarchical retrieval** (option; off by default, as it measured a worse NDCG): the rooms
  are scored first, then only the receptacles of the best rooms (at least ``min_scored``
  receptacles, so the 8-best ranking is made of scored receptacles); the rest follow in room
  order, unscored.
* **Lazy enhancement**: the affordance paragraphs are read only by the decision prompts, so the
  local analysis runs only for the nodes those prompts read -- the carriables being moved and
  their top-k candidates -- with short generation caps and no re-ask (a reply cut at the cap is
  kept as raw words). "Other" objects, areas, semantic edges and the affordance update are
  skipped: nothing downstream reads them in this mode.
* **Short decisions**: the decision prompt is the method's, capped at ``decide_tokens``.

A judge that is not a language model (``prior``, ``embedding``, ``random``) is used as it is:
``--fast --llm prior+embedded`` is then a *different judge*, not cheaper LM use, and reports
say which one ran (``plan.settings["judge"]``).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

from tidyscene.aeg import replies
from tidyscene.aeg.judging import Judge, Judgement, JudgeRequest
from tidyscene.aeg.plan import RANKING_SIZE, UNREADABLE_DECISION
from tidyscene.aeg.plan import _decide as plan_decide
from tidyscene.aeg.progress import track
from tidyscene.aeg.requests import Context
from tidyscene.aeg.results import Candidate, Misplacement, Move, Plan
from tidyscene.aeg.scoring import SCORE_CANDIDATES, LMJudge, expected_score
from tidyscene.llm.base import LanguageModel, Message
from tidyscene.prompts import templates
from tidyscene.scene.model import Affordance, Provenance, SceneGraph

#: the digit answer of the compact prompt (same 0-9 -> 0-100 mapping as the likelihood mode)
FAST_ANSWER = "Answer with one digit, 0 to 9 (0 stands for 0, 9 for 100, 4 or 5 for 50)."
FAST_SYSTEM = (
    "You are a careful household assistant who judges where things belong in a home. "
    "The task is: {task}."
)
PROMPT_ID = "fast_judge"
ROOM_PLACE = "room"  # place_category of a room-level request (hierarchical retrieval)


@dataclass
class FastOptions:
    """Knobs of the fast mode; the defaults are the measured choice (see docs/fast.md)."""

    hierarchical: bool = False  # option: rooms first (fewer calls, worse NDCG with SmolLM2)
    rooms: int = 2  # best rooms whose receptacles are scored ...
    min_scored: int = RANKING_SIZE  # ... and more rooms until this many receptacles are scored
    carriable_tokens: int = 48  # generation caps of the lazy local analysis
    receptacle_tokens: int = 64
    decide_tokens: int = 32


def _name(cat: str) -> str:
    return cat.replace("_", " ").strip()


# ---------------------------------------------------------------------------- the judge
class CompactJudge:
    """A language model's expected digit score on a short, id-free, prefix-first prompt."""

    def __init__(self, lm: LanguageModel, *, progress: bool = True, desc: str = "scoring"):
        self.lm = lm
        self.progress = progress
        self.desc = desc
        self.name = f"{lm.backend}/fast-likelihood"
        self._memo: dict[tuple[str, ...], Judgement] = {}

    @staticmethod
    def messages(req: JudgeRequest) -> list[Message]:
        calibration = templates.parts()["calibration"][req.wording]
        if req.wording == "activity":
            subject = f"Activity: {req.subject_category}."
            place = f"Object: the {_name(req.place_category)} in the {_name(req.room_category)}."
        else:
            subject = f"Object: {_name(req.subject_category)}."
            where = "Its current place" if req.wording == "detect" else "Place"
            if req.place_category == ROOM_PLACE:
                place = f"{where}: somewhere in the {_name(req.room_category)}."
            else:
                place = (
                    f"{where}: the {_name(req.place_category)} in the {_name(req.room_category)}."
                )
        user = f"{calibration}\n{FAST_ANSWER}\n\n{subject}\n{place}"
        return [Message("system", FAST_SYSTEM.format(task=req.task)), Message("user", user)]

    @staticmethod
    def _key(req: JudgeRequest) -> tuple[str, ...]:
        return (req.wording, req.task, req.subject_category, req.place_category, req.room_category)

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        from tidyscene.aeg.scoring import _score_all

        todo: dict[tuple[str, ...], JudgeRequest] = {}
        for r in requests:
            k = self._key(r)
            if k not in self._memo and k not in todo:
                todo[k] = r
        if todo:
            # subject-major order: consecutive prompts share the longest prefix in the KV cache
            keys = sorted(todo, key=lambda k: (k[0], k[1], k[2]))
            scored = _score_all(
                self.lm,
                [(self.messages(todo[k]), list(SCORE_CANDIDATES)) for k in keys],
                self.desc,
                self.progress and len(keys) > 1,
            )
            digest = templates.parts_digest()
            for k, sc in zip(keys, scored, strict=True):
                values = list(getattr(sc, "values", sc))
                self._memo[k] = Judgement(
                    score=expected_score(values),
                    prompt_id=f"{PROMPT_ID}/{k[0]}@{digest}",
                    cache_key=getattr(sc, "cache_key", None) or None,
                )
        out = []
        for r in requests:
            j = self._memo[self._key(r)]
            out.append(Judgement(j.score, j.analysis, j.prompt_id, j.cache_key, dict(j.extra)))
        return out


def fast_judge(judge: Judge, *, progress: bool = True) -> Judge:
    """The judge of the fast mode: a language-model judge becomes a :class:`CompactJudge` on
    the same model; any other judge (prior, embedding, random, Housekeep tensors) is kept."""
    if isinstance(judge, LMJudge):
        return CompactJudge(judge.lm, progress=progress)
    return judge


# ---------------------------------------------------------------------------- retrieval
@dataclass
class Retrieved:
    scores: dict[str, float]  # receptacle id -> score, the scored ones only
    order: list[str]  # every place, best first (scored ones, then the rest by room score)
    room_scores: dict[str, float] = field(default_factory=dict)


def _room_key(o) -> str:
    return o.room or "house"


def retrieve(
    ctx: Context,
    judge: Judge,
    subject,
    places: Sequence,
    opts: FastOptions,
) -> Retrieved:
    """Scores and order of ``places`` for ``subject``: flat, or rooms first (hierarchical).

    Hierarchical retrieval needs a judge that can rate a room (:class:`CompactJudge`); other
    judges are cheap enough to score every receptacle, so they always go flat.
    """

    def score(ps) -> dict[str, float]:
        rated = judge.rate([ctx.request("place", subject, p) for p in ps])
        return {p.id: round(j.score, 2) for p, j in zip(ps, rated, strict=True)}

    if not opts.hierarchical or not isinstance(judge, CompactJudge):
        s = score(list(places))
        return Retrieved(s, sorted(s, key=lambda r: (-s[r], r)))
    by_room: dict[str, list] = {}
    for p in places:
        by_room.setdefault(_room_key(p), []).append(p)
    room_ids = sorted(by_room)
    reqs = []
    for rid in room_ids:
        room = ctx.rooms.get(rid)
        cat = room.category if room else rid
        reqs.append(
            JudgeRequest(
                wording="place",
                subject_id=subject.id,
                subject_category=subject.category,
                subject_text="",
                place_id=rid,
                place_category=ROOM_PLACE,
                room_category=cat,
                place_text="",
                task=ctx.task,
            )
        )
    rated = judge.rate(reqs)
    rs = {rid: round(j.score, 2) for rid, j in zip(room_ids, rated, strict=True)}
    room_order = sorted(room_ids, key=lambda r: (-rs[r], r))
    kept: list = []
    n_rooms = 0
    for rid in room_order:
        if n_rooms >= opts.rooms and len(kept) >= opts.min_scored:
            break
        kept.extend(by_room[rid])
        n_rooms += 1
    s = score(kept)
    order = sorted(s, key=lambda r: (-s[r], r))
    for rid in room_order[n_rooms:]:
        order.extend(sorted(p.id for p in by_room[rid]))
    return Retrieved(s, order, rs)


# ---------------------------------------------------------------------------- lazy enhance
def _lenient(names: Sequence[str]):
    """Parse the numbered fields; a reply cut at the cap is kept whole, never re-asked."""

    def parse(text: str):
        try:
            return replies.fields(text, names)
        except replies.ParseProblem:
            return None

    return parse


def lazy_enhance(
    g: SceneGraph,
    lm: LanguageModel,
    ids: Sequence[str],
    opts: FastOptions | None = None,
    *,
    progress: bool = True,
) -> list[str]:
    """Local analysis of the nodes in ``ids`` that have no affordance yet, in place.

    Returns the ids analysed now (in order). The prompts are the method's local-analysis
    prompts (templated neighbourhood sentence); ``meta["aeg"]["lazy"]`` lists every node
    analysed so far, so a reader of the AEG knows which affordances exist and why.
    """
    from tidyscene.aeg.enhance import CARRIABLE_FIELDS, LOCAL_FIELDS
    from tidyscene.scene.text import node_sentence

    opts = opts or FastOptions()
    index = g.index()
    todo = []
    for oid in dict.fromkeys(ids):
        o = index[oid]
        if o.affordance is None or not o.affordance.text():
            todo.append(o)
    meta = dict(g.meta.get("aeg") or {})
    meta.setdefault("context", "lazy")
    meta.setdefault("backend", lm.backend)
    meta.setdefault("model", lm.model)
    done = list(meta.get("lazy", []))
    if todo and lm.can_generate:
        for kind, names, cap in (
            ("carriable", CARRIABLE_FIELDS, opts.carriable_tokens),
            ("other", LOCAL_FIELDS, opts.receptacle_tokens),
        ):
            group = [o for o in todo if (o.type == "carriable") == (kind == "carriable")]
            if not group:
                continue
            prompts = []
            for o in group:
                name = "local_carriable" if kind == "carriable" else "local_receptacle"
                pid, msgs = templates.render(
                    name, sentence=node_sentence(g, o.id), name=o.name, image_note=""
                )
                prompts.append((pid, msgs))
            answers = replies.ask_many(
                lm,
                [m for _, m in prompts],
                _lenient(names),
                [pid for pid, _ in prompts],
                max_tokens=cap,
                desc=f"enhance (lazy): {kind}",
                progress=progress,
            )
            for o, (pid, _), (vals, reply) in zip(group, prompts, answers, strict=True):
                if vals is None:
                    raw = " ".join(reply.text.split())[:600] or "(no answer)"
                    o.affordance = Affordance(geometry=raw, fine_category=o.name)
                elif kind == "carriable":
                    o.affordance = Affordance(geometry=vals[0], fine_category=vals[1])
                else:
                    o.affordance = Affordance(
                        geometry=vals[0],
                        relationship=vals[1],
                        usage=vals[2],
                        fine_category=vals[3],
                    )
                g.provenance.append(
                    Provenance(**replies.provenance_of("enhance.local", o.id, pid, reply))
                )
                done.append(o.id)
    elif todo:
        for o in todo:  # no text model: the templated sentence, marked as such in meta
            o.affordance = Affordance(geometry=node_sentence(g, o.id), fine_category=o.name)
            done.append(o.id)
        meta["affordances"] = f"templates only ({lm.backend} cannot generate text)"
    meta["lazy"] = done
    meta.setdefault(
        "affordances", "lazy local analysis of the nodes the decision prompts read (fast mode)"
    )
    g.meta["aeg"] = meta
    return [o.id for o in todo]


# ---------------------------------------------------------------------------- stages
def fast_enhance(
    g: SceneGraph, lm: LanguageModel, opts: FastOptions | None = None, *, progress: bool = True
) -> SceneGraph:
    """``enhance --fast``: capped local analysis of carriables and receptacles only (the nodes
    a fast plan can read); no 'other' objects, areas, semantic edges or update."""
    g = g.model_copy(deep=True)
    ids = [o.id for o in g.objects if o.type in ("carriable", "receptacle")]
    lazy_enhance(g, lm, ids, opts, progress=progress)
    return g


def fast_plan(
    aeg: SceneGraph,
    judgements: Sequence[Misplacement],
    judge: Judge,
    lm: LanguageModel,
    top_k: int = 3,
    *,
    opts: FastOptions | None = None,
    task: str = "tidy the house",
    progress: bool = True,
    stage=None,
) -> list[Move]:
    """One Move per misplaced carriable (worst first), like :func:`tidyscene.aeg.plan.plan`;
    the AEG gains affordances (lazily) for the nodes the decision prompts read."""
    import contextlib

    opts = opts or FastOptions()
    stage = stage or (lambda _name: contextlib.nullcontext())
    if top_k < 1:
        raise ValueError("top_k must be >= 1")
    receptacles = aeg.receptacles
    labels = {r.id: r.name for r in receptacles}
    todo = sorted((j for j in judgements if j.misplaced), key=lambda m: (m.score, m.object))
    ctx = Context(aeg, task)
    found: list[tuple[Misplacement, Retrieved]] = []
    with stage("plan"):
        for m in track(todo, total=len(todo), desc="plan: retrieve", enabled=progress):
            subject = ctx.index[m.object]
            places = [r for r in receptacles if r.id != m.receptacle]
            if places:
                found.append((m, retrieve(ctx, judge, subject, places, opts)))
    deciding = [(m, r) for m, r in found if len(r.order[:top_k]) > 1]
    if lm.can_generate:
        needed = [x for m, r in deciding for x in (m.object, *r.order[:top_k])]
        with stage("enhance"):
            lazy_enhance(aeg, lm, needed, opts, progress=progress)
    ctx = Context(aeg, task)  # the new affordances are what the decisions read
    moves: list[Move] = []
    with stage("plan"):
        for m, r in track(found, total=len(found), desc="plan: decide", enabled=progress):
            cands = r.order[:top_k]
            chosen, analysis = _decide(aeg, ctx, lm, ctx.index[m.object], cands, labels, r, opts)
            ranking = [chosen] + [x for x in r.order if x != chosen]
            moves.append(
                Move(
                    object=m.object,
                    from_=m.receptacle,
                    to=chosen,
                    ranking=ranking[:RANKING_SIZE],
                    candidates=[Candidate(receptacle=c, score=r.scores.get(c, 0.0)) for c in cands],
                    scores=r.scores,
                    analysis=analysis,
                )
            )
    return moves


def _decide(aeg, ctx, lm, subject, cands, labels, r: Retrieved, opts: FastOptions):
    scores = {c: r.scores.get(c, 0.0) for c in cands}
    return plan_decide(
        aeg, ctx, lm, subject, cands, labels, scores, ctx.task, max_tokens=opts.decide_tokens
    )


def tidy_fast(
    scene: SceneGraph,
    lm: LanguageModel,
    judge: Judge,
    settings: Any = None,
    *,
    opts: FastOptions | None = None,
    usage: Any = None,
    progress: bool = True,
    plan_for: Sequence[Misplacement] | None = None,
) -> Plan:
    """The fast tidy: detect with the fast judge, retrieve, lazily enhance, decide.

    ``plan_for`` plans these misplacements instead of the detected ones (the cost benchmark
    plans the truly misplaced objects so both modes are ranked on the same objects).
    """
    from tidyscene.aeg.detect import detect
    from tidyscene.aeg.pipeline import Settings, stage, usage_dict

    s = settings or Settings()
    s.check()
    opts = opts or FastOptions()
    fj = fast_judge(judge, progress=progress)
    aeg = scene.model_copy(deep=True)
    if not aeg.meta.get("aeg"):
        aeg.meta["aeg"] = {"context": "lazy", "backend": lm.backend, "model": lm.model}
    wall: dict[str, float] = {}
    t0 = time.perf_counter()
    with stage("detect"):
        judgements = detect(aeg, fj, s.threshold, task=s.task)
    wall["detect"] = time.perf_counter() - t0
    t1 = time.perf_counter()
    moves = fast_plan(
        aeg,
        judgements if plan_for is None else plan_for,
        fj,
        lm,
        top_k=s.top_k,
        opts=opts,
        task=s.task,
        progress=progress,
        stage=stage,
    )
    wall["plan"] = time.perf_counter() - t1
    wall["total"] = time.perf_counter() - t0
    settings_d = {
        **asdict(s),
        "fast": asdict(opts),
        "judge": getattr(fj, "name", type(fj).__name__),
        "writer": f"{lm.backend}:{lm.model}",
    }
    used = usage_dict(usage, wall)
    undecided = sum(1 for m in moves if m.analysis == UNREADABLE_DECISION)
    if undecided:
        used["unreadable_decisions"] = undecided
    return Plan(aeg=aeg, judgements=judgements, moves=moves, settings=settings_d, usage=used)
