"""The learned placement prior as a Judge: fast, offline, no language model.

"detect" and "place" ask the same question of the prior (how likely would people call this
receptacle in this room a correct place for this object?), so both return
``100 * P(correct)``; 50 sits near 5 of 10 annotator votes, the method's "hard to judge".
The v1 model reads ``subject_category``, ``room_category`` and ``place_category`` only: the
Housekeep annotations have no receptacle context to learn ``place_holds``, ``area_name`` or
``place_text`` from, and an untrained weight on them would be a guess, so they are ignored.

"activity" (how relevant is object X to "make coffee"?) is not what the prior was trained on;
it falls back to MiniLM cosine between the activity text and the object's phrase (plus its
description when given), ``score = 100 * max(cos, 0)``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tidyscene.aeg.judging import Judgement, JudgeRequest
from tidyscene.prior.model import DEFAULT_WEIGHTS, PriorModel, load_model
from tidyscene.prior.texts import phrase


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * x))


class PriorJudge:
    """Vectorised over requests; tower outputs memoised per phrase and per (room, receptacle)."""

    name = "prior"

    def __init__(self, weights: str | Path | PriorModel = DEFAULT_WEIGHTS):
        self.model = weights if isinstance(weights, PriorModel) else load_model(weights)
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

    def probabilities(self, requests: list[JudgeRequest]) -> np.ndarray:
        """P(correct place) for placement requests, in order."""
        if not requests:
            return np.zeros(0)
        o = self._object_vectors([phrase(r.subject_category) for r in requests])
        p = self._place_vectors(
            [(phrase(r.room_category), phrase(r.place_category)) for r in requests]
        )
        return _sigmoid(np.einsum("nd,nd->n", o, p))

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        out: list[Judgement | None] = [None] * len(requests)
        placing = [i for i, r in enumerate(requests) if r.wording != "activity"]
        activity = [i for i, r in enumerate(requests) if r.wording == "activity"]
        if placing:
            probs = self.probabilities([requests[i] for i in placing])
            for i, pr in zip(placing, probs, strict=True):
                out[i] = Judgement(score=float(100.0 * pr), extra={"p_correct": float(pr)})
        if activity:
            from tidyscene.llm.embeddings import embed

            reqs = [requests[i] for i in activity]
            a = embed([r.subject_category.strip() for r in reqs])
            b = embed([_object_text(r) for r in reqs])
            cos = np.einsum("nd,nd->n", a, b)
            for i, c in zip(activity, cos, strict=True):
                out[i] = Judgement(score=float(100.0 * max(c, 0.0)), extra={"cosine": float(c)})
        return [j for j in out if j is not None]


def _object_text(r: JudgeRequest) -> str:
    name = phrase(r.place_category)
    text = r.place_text.strip()
    return f"{name}: {text}" if text else name
