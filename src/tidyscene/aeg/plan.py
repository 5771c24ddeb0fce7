"""Rearrangement planning: for each misplaced carriable, where should it go?

The method: a scorer with placement wording rates every receptacle of the scene; the top-k go
into one decision prompt with their affordances and the model picks one with a short analysis.
The chosen receptacle must be one of the candidates: a loose answer is repaired by matching
names (:func:`tidyscene.aeg.replies.parse_choice`) and otherwise the model is asked again.
A backend that cannot write text takes the top-scored candidate. The 8 best receptacles are
kept as a ranking (chosen first) for NDCG.

``retrieval`` is the paper's study of the candidate step: ``score`` (the judge given),
``similarity`` (MiniLM cosine) or ``random`` (seeded).
"""

from __future__ import annotations

from collections.abc import Sequence

from tidyscene.aeg import replies
from tidyscene.aeg.judging import Judge
from tidyscene.aeg.progress import track
from tidyscene.aeg.requests import Context
from tidyscene.aeg.results import Candidate, Misplacement, Move
from tidyscene.llm.base import LanguageModel
from tidyscene.prompts import templates
from tidyscene.scene.model import Provenance, SceneGraph

RETRIEVALS = ("score", "similarity", "random")
RANKING_SIZE = 8
#: analysis of a move whose decision reply named no candidate even after the re-ask
UNREADABLE_DECISION = "(the decision reply named no candidate; top-scored candidate taken)"


def retrieval_judge(retrieval: str, judge: Judge, seed: int = 0) -> Judge:
    from tidyscene.aeg.scoring import EmbeddingJudge, RandomJudge

    if retrieval == "score":
        return judge
    if retrieval == "similarity":
        return EmbeddingJudge()
    if retrieval == "random":
        return RandomJudge(seed)
    raise ValueError(f"retrieval must be one of {RETRIEVALS}, got {retrieval!r}")


def plan(
    aeg: SceneGraph,
    judgements: Sequence[Misplacement],
    judge: Judge,
    lm: LanguageModel,
    top_k: int = 3,
    retrieval: str = "score",
    *,
    task: str = "tidy the house",
    progress: bool = True,
    seed: int = 0,
) -> list[Move]:
    """One Move per misplaced carriable, worst-placed first; decisions are recorded in
    ``aeg.provenance`` (the AEG is updated in place with the decision replies)."""
    if top_k < 1:
        raise ValueError("top_k must be >= 1")
    scorer = retrieval_judge(retrieval, judge, seed)
    ctx = Context(aeg, task)
    receptacles = aeg.receptacles
    labels = {r.id: r.name for r in receptacles}
    todo = sorted((j for j in judgements if j.misplaced), key=lambda m: (m.score, m.object))
    moves: list[Move] = []
    for m in track(todo, total=len(todo), desc="plan", enabled=progress):
        subject = ctx.index[m.object]
        places = [r for r in receptacles if r.id != m.receptacle]
        if not places:
            continue
        rated = scorer.rate([ctx.request("place", subject, r) for r in places])
        scores = {r.id: round(j.score, 2) for r, j in zip(places, rated, strict=True)}
        order = sorted(scores, key=lambda rid: (-scores[rid], rid))
        cands = order[:top_k]
        chosen, analysis = _decide(aeg, ctx, lm, subject, cands, labels, scores, task)
        ranking = [chosen] + [r for r in order if r != chosen]
        moves.append(
            Move(
                object=m.object,
                from_=m.receptacle,
                to=chosen,
                ranking=ranking[:RANKING_SIZE],
                candidates=[Candidate(receptacle=c, score=scores[c]) for c in cands],
                scores=scores,
                analysis=analysis,
            )
        )
    return moves


def decision_messages(ctx: Context, subject, cands: list[str], task: str):
    lines = []
    for i, cid in enumerate(cands, 1):
        o = ctx.index[cid]
        room = ctx.room_category(o).replace("_", " ")
        lines.append(f"{i}. {cid} (the {o.name} in the {room}): {ctx.text(cid)}")
    return templates.render(
        "decide",
        task=task,
        subject_name=subject.name,
        subject_id=subject.id,
        subject_text=ctx.text(subject.id),
        candidates="\n".join(lines),
        example_id=cands[min(1, len(cands) - 1)],
    )


def _decide(aeg, ctx, lm, subject, cands, labels, scores, task, max_tokens: int = 120):
    """The decision among the top-k; the fast mode calls it with a shorter cap."""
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
