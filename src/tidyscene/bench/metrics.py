"""The benchmarks' metrics, kept apart from the tasks that produce the predictions.

Every function here is pure and takes plain Python values, so the same code scores an
unsharded run, the merged parts of a sharded run, and the hand-computed cases in the tests.

NDCG gain (the paper reports NDCG@1..8 of the planner's 8-best list): a receptacle's *gain* is
1 when at least 6 of the 10 Housekeep annotators voted its room|receptacle a correct place for
the object and 0 otherwise (``gain="binary"``: Housekeep's own notion of a correct place, the
same rule as the misplacement truth; the benchmark's default), or the number of annotators who
did (``gain="votes"``, graded relevance). With graded votes a random ranking already scores
about 0.41 at NDCG@1 on the bundled houses, because most receptacles have a vote or two; with
the binary gain random scores 0.19, near the paper's random baseline (0.181). Linear gain with the
usual ``1 / log2(rank + 1)`` discount; the ideal ordering is over *all* the scene's receptacles,
so a method is not rewarded for a short list.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

CORRECT_VOTES = 6  # Housekeep: a place is correct when >= 6 of 10 annotators ranked it positive
KS: tuple[int, ...] = tuple(range(1, 9))


def gain_of(positive_votes: int, gain: str = "votes") -> float:
    """Relevance of a place from its number of positive annotator votes (see module doc)."""
    if gain == "votes":
        return float(positive_votes)
    if gain == "binary":
        return 1.0 if positive_votes >= CORRECT_VOTES else 0.0
    raise ValueError(f"unknown gain {gain!r} (use 'votes' or 'binary')")


def dcg(gains: Sequence[float], k: int) -> float:
    return sum(g / math.log2(i + 2) for i, g in enumerate(gains[:k]))


def ndcg_at_k(ranking: Sequence[str], relevance: Mapping[str, float], k: int) -> float | None:
    """NDCG@k of ``ranking`` (ids, best first) against graded ``relevance`` of every candidate.

    Ids missing from ``relevance`` have gain 0. Returns None when no candidate is relevant at
    all (the ideal DCG is 0): such objects carry no information and are left out of means.
    Repeated ids in ``ranking`` count once (the first time).
    """
    if k < 1:
        raise ValueError("k must be >= 1")
    seen: set[str] = set()
    gains: list[float] = []
    for rid in ranking:
        if rid in seen:
            continue
        seen.add(rid)
        gains.append(float(relevance.get(rid, 0.0)))
    ideal = sorted((float(v) for v in relevance.values()), reverse=True)
    idcg = dcg(ideal, k)
    if idcg <= 0:
        return None
    return dcg(gains, k) / idcg


def ndcg_curve(
    ranking: Sequence[str], relevance: Mapping[str, float], ks: Iterable[int] = KS
) -> dict[int, float] | None:
    """NDCG@k for every k in ``ks``; None when nothing is relevant."""
    out: dict[int, float] = {}
    for k in ks:
        v = ndcg_at_k(ranking, relevance, k)
        if v is None:
            return None
        out[k] = v
    return out


def mean_ndcg(
    curves: Iterable[Mapping[int, float] | None], ks: Iterable[int] = KS
) -> dict[str, float]:
    """Mean NDCG@k over objects (objects without relevant places skipped); keys are strings."""
    ks = tuple(ks)
    rows = [c for c in curves if c is not None]
    if not rows:
        return {str(k): float("nan") for k in ks}
    return {str(k): sum(float(c[k]) for c in rows) / len(rows) for k in ks}


@dataclass
class Confusion:
    """Misplacement detection counts; positive = misplaced."""

    tp: int = 0
    fp: int = 0
    tn: int = 0
    fn: int = 0

    def add(self, truth_misplaced: bool, predicted_misplaced: bool) -> None:
        if truth_misplaced and predicted_misplaced:
            self.tp += 1
        elif truth_misplaced:
            self.fn += 1
        elif predicted_misplaced:
            self.fp += 1
        else:
            self.tn += 1

    def __add__(self, other: Confusion) -> Confusion:
        return Confusion(
            self.tp + other.tp, self.fp + other.fp, self.tn + other.tn, self.fn + other.fn
        )

    @property
    def n(self) -> int:
        return self.tp + self.fp + self.tn + self.fn

    def as_dict(self) -> dict[str, int]:
        return {"tp": self.tp, "fp": self.fp, "tn": self.tn, "fn": self.fn}


def _ratio(a: int, b: int) -> float:
    return a / b if b else 0.0


def misplacement_scores(c: Confusion) -> dict[str, float]:
    """Accuracy, recall, precision, F1 with misplaced as the positive class.

    Undefined ratios (no positives predicted, or none present) are 0, as scikit-learn's
    ``zero_division=0``; the counts travel with the scores in reports so nothing is hidden.
    """
    recall = _ratio(c.tp, c.tp + c.fn)
    precision = _ratio(c.tp, c.tp + c.fp)
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    return {
        "accuracy": _ratio(c.tp + c.tn, c.n),
        "recall": recall,
        "precision": precision,
        "f1": f1,
    }


def confusion_of(pairs: Iterable[tuple[bool, bool]]) -> Confusion:
    """Counts from (truth_misplaced, predicted_misplaced) pairs."""
    c = Confusion()
    for t, p in pairs:
        c.add(bool(t), bool(p))
    return c


@dataclass(frozen=True)
class ScenarioOutcome:
    """One TidyBot scenario's result: how many unseen objects were put in the right place."""

    correct: int
    total: int
    tags: tuple[str, ...]


def tidybot_accuracy(outcomes: Sequence[ScenarioOutcome]) -> dict[str, object]:
    """TidyBot accuracy as the two papers report it.

    Overall: the exact-receptacle-match accuracy of each scenario, averaged over scenarios.
    Per criterion (tag): success pooled over the scenarios with that tag, i.e. weighted by their
    object counts. A scenario with several tags counts under each.
    """
    scored = [o for o in outcomes if o.total > 0]
    overall = sum(o.correct / o.total for o in scored) / len(scored) if scored else float("nan")
    by_tag: dict[str, list[int]] = {}
    for o in scored:
        for t in o.tags:
            acc = by_tag.setdefault(t, [0, 0])
            acc[0] += o.correct
            acc[1] += o.total
    return {
        "accuracy": overall,
        "by_criterion": {t: c / n for t, (c, n) in sorted(by_tag.items())},
        "scenarios": len(scored),
        "objects": sum(o.total for o in scored),
    }
