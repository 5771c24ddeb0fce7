"""Backends that cannot write text: ``embedding`` (the paper's similarity-based retrieval) and
``random`` (its Random baseline). Both score candidates through the same protocol as the
language models, so the pipeline can swap them in without knowing.
"""

from __future__ import annotations

import hashlib
import math
import time

from tidyscene.errors import ModelUnavailable
from tidyscene.llm.base import Message, Scored


def _query_text(messages: list[Message]) -> str:
    users = [m.content for m in messages if m.role == "user"]
    if not users:
        raise ModelUnavailable("the embedding backend needs a user message to compare with")
    return users[-1]


class EmbeddingModel:
    """Cosine similarity between the last user message and each candidate (MiniLM).

    ``score`` values are cosines in [-1, 1], not log-likelihoods; higher is still better.
    """

    backend = "embedding"
    can_generate = False
    supports_images = False
    supports_scoring = True
    concurrency = 1

    def __init__(self) -> None:
        from tidyscene.llm.embeddings import MODEL_NAME, model_dir

        model_dir()  # fail now, with one line, if the package is missing
        self.model = MODEL_NAME

    def generate(self, messages, *, max_tokens=256, temperature=0.0, stop=None):
        raise ModelUnavailable("--llm embedding is a similarity scorer and cannot write text")

    def score_detailed(self, messages: list[Message], candidates: list[str]) -> Scored:
        from tidyscene.llm.embeddings import embed

        t0 = time.perf_counter()
        vecs = embed([_query_text(messages), *candidates])
        vals = tuple(float(vecs[0] @ v) for v in vecs[1:])
        return Scored(vals, self.backend, self.model, seconds=time.perf_counter() - t0)

    def score(self, messages: list[Message], candidates: list[str]) -> list[float]:
        return list(self.score_detailed(messages, candidates).values)

    next_token_logprobs_detailed = score_detailed

    def next_token_logprobs(self, messages: list[Message], options: list[str]) -> dict[str, float]:
        return dict(zip(options, self.score(messages, options), strict=True))


class RandomModel:
    """Seeded scores that depend only on (seed, prompt, candidate): order- and run-independent.

    ``score`` gives log(u) with u uniform in (0, 1]; ``next_token_logprobs`` a random
    distribution over the options (log-probabilities summing to 1 in probability).
    """

    backend = "random"
    can_generate = False
    supports_images = False
    supports_scoring = True
    concurrency = 1

    def __init__(self, seed: int = 0) -> None:
        self.seed = int(seed)
        self.model = f"seed{self.seed}"

    def uniform(self, *parts: str) -> float:
        h = hashlib.sha256("\x1f".join((str(self.seed), *parts)).encode("utf-8")).digest()
        return (int.from_bytes(h[:8], "big") + 1) / 2**64

    def generate(self, messages, *, max_tokens=256, temperature=0.0, stop=None):
        raise ModelUnavailable("--llm random is a random scorer and cannot write text")

    def _prompt(self, messages: list[Message]) -> str:
        return "\x1e".join(f"{m.role}:{m.content}" for m in messages)

    def score_detailed(self, messages: list[Message], candidates: list[str]) -> Scored:
        p = self._prompt(messages)
        vals = tuple(math.log(self.uniform(p, c)) for c in candidates)
        return Scored(vals, self.backend, self.model)

    def score(self, messages: list[Message], candidates: list[str]) -> list[float]:
        return list(self.score_detailed(messages, candidates).values)

    def next_token_logprobs_detailed(self, messages: list[Message], options: list[str]) -> Scored:
        p = self._prompt(messages)
        w = [self.uniform(p, o) for o in options]
        total = sum(w)
        return Scored(tuple(math.log(x / total) for x in w), self.backend, self.model)

    def next_token_logprobs(self, messages: list[Message], options: list[str]) -> dict[str, float]:
        vals = self.next_token_logprobs_detailed(messages, options).values
        return dict(zip(options, vals, strict=True))
