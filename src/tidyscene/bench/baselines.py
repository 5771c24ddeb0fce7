"""Housekeep's own rankers as judges, so the benchmark scores them with the same code as ours.

Housekeep (Kant et al., 2022) ships object x room x receptacle score tensors from its
language-model rankers (RoBERTa + contrastive matching, GloVe + CM, zero-shot masked LM); its
planner looks up ``scores[object][room][receptacle]``. The tensors are softmaxes over the
receptacles of each room, so a score is only meaningful relative to the object's best one:
as a judge, ``ratio = score / best score of the object`` (in [0, 1]) is mapped to 0-100 by
``100 * ratio ** gamma`` with ``gamma = log(1/2) / log(TAU)``, so ``ratio = TAU`` sits at the
detection threshold 50 and only the object's best place reaches 100. The map is strictly
increasing and never saturates, so ranking by the 0-100 score is ranking by the raw tensor score.
(An earlier linear map, ``min(100, 50 * ratio / TAU)``, tied every place above ``2 * TAU`` at
100 and so destroyed the ranking the tensors make; detection is the same under both maps.)
``TAU`` per tensor was chosen on the *train* scenes' episodes (every 20th of each bundled train
file) as the ratio threshold with the best misplacement F1: roberta-cm 0.2 (F1 0.890), glove-cm
0.02 (0.874), zs-mlm 0.5 (0.624); rankings do not depend on it. A name the tensor lacks (a room
the annotations never saw, "house" for objects outside every room) scores 0.
"""

from __future__ import annotations

import math

from tidyscene.bench.annotations import (
    BASELINE_NAMES,
    BaselineScores,
    load_annotations,
    load_baseline,
    norm_name,
)
from tidyscene.judging import Judgement, JudgeRequest

HOUSEKEEP_METHODS = tuple(f"housekeep-{n}" for n in BASELINE_NAMES)
TAU = {"roberta-cm": 0.2, "glove-cm": 0.02, "zs-mlm": 0.5}


class HousekeepJudge:
    def __init__(self, scores: BaselineScores, tau: float | None = None):
        self.tau = tau if tau is not None else TAU.get(scores.name, 0.1)
        if not 0.0 < self.tau < 1.0:
            raise ValueError(f"tau must be in (0, 1), not {self.tau}")
        self.gamma = math.log(0.5) / math.log(self.tau)
        self.name = f"housekeep/{scores.name}"
        self.t = scores
        self._o = {o: i for i, o in enumerate(scores.objects)}
        self._r = {r: i for i, r in enumerate(scores.rooms)}
        self._c = {c: i for i, c in enumerate(scores.receptacles)}
        self._best = scores.scores.reshape(len(scores.objects), -1).max(axis=1)

    @classmethod
    def named(cls, method: str) -> HousekeepJudge:
        """``housekeep-roberta-cm`` -> the judge of ``baselines/roberta-cm.npz``."""
        return cls(load_baseline(method.removeprefix("housekeep-")))

    def raw(self, obj: str, room: str, receptacle: str) -> float | None:
        i = self._o.get(norm_name(obj))
        r = self._r.get(norm_name(room))
        c = self._c.get(norm_name(receptacle))
        if i is None or r is None or c is None:
            return None
        return float(self.t.scores[i, r, c])

    def scale(self, ratio: float) -> float:
        """``100 * ratio ** gamma``: 50 at ``ratio = tau``, 100 only at the best place, strictly
        increasing in between (rank-preserving)."""
        r = min(max(ratio, 0.0), 1.0)
        return 100.0 * r**self.gamma

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        out = []
        for q in requests:
            v = self.raw(q.subject_category, q.room_category, q.place_category)
            i = self._o.get(norm_name(q.subject_category))
            best = float(self._best[i]) if i is not None else 0.0
            ratio = v / best if v is not None and best > 0 else 0.0
            score = self.scale(ratio)
            out.append(Judgement(score=score, extra={"raw": v if v is not None else -1.0}))
        return out


def orr_check(split: str = "test") -> dict[str, float]:
    """Within-room ORR mAP (>= 6 votes) of Housekeep's three tensors on one object split.

    A check that the shared data is read right: Housekeep reports about 0.81 (RoBERTa+CM) and
    0.76 (GloVe+CM) on the test objects. Computed by ``bench.orr``.
    """
    from tidyscene.bench.annotations import load_splits
    from tidyscene.bench.orr import orr_map, split_objects

    ann = load_annotations()
    objects = split_objects(load_splits().objects[split])
    out = {}
    for name in BASELINE_NAMES:
        b = load_baseline(name)
        out[name] = orr_map(ann, objects, b.for_places(ann, objects)).map
    return out
