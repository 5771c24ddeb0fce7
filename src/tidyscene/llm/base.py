"""The one base class every model backend derives from, and what a call returns.

Two verbs, as in lm-evaluation-harness: ``generate`` a reply to chat messages, and score
candidate continuations of a prompt by the model's log-likelihood (``score_detailed``).
``score`` and ``next_token_logprobs`` are derived from it; a backend with a cheaper way to read
single-token options (one decode, or a server's top logprobs) overrides
``next_token_logprobs_detailed``. Caching and accounting are a wrapper around any backend
(``cache.CachedModel``), not code inside each one.

Which backends exist, and how a ``--llm`` spec builds one, is the table in :mod:`.spec`.
Judge-only kinds there (``embedding``, ``random``, ``prior``) are not language models at all:
they are judges (:mod:`tidyscene.judging`), and a profile without a text model writes
nothing (:class:`tidyscene.aeg.profiles.NoTextModel`).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Message:
    role: str  # "system" | "user" | "assistant"
    content: str
    # file paths or data URLs; only sent where the backend takes images
    images: tuple[str, ...] = ()


@dataclass(frozen=True)
class Reply:
    text: str
    backend: str
    model: str
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0
    cached: bool = False
    cache_key: str = ""


@dataclass(frozen=True)
class Scored:
    """Scores of candidates for one prompt, with the accounting and provenance a Reply carries.

    ``values`` are log-likelihoods for language-model backends, cosine similarities for
    ``embedding`` and seeded draws for ``random``: higher is always better.
    """

    values: tuple[float, ...]
    backend: str
    model: str
    prompt_tokens: int = 0
    seconds: float = 0.0
    cached: bool = False
    cache_key: str = ""


@dataclass
class Usage:
    """Accounting shown at the end of every command that uses a model and under ``"usage"``."""

    calls: int = 0  # calls that reached the model (cache misses)
    cache_hits: int = 0
    prompt_tokens: int = 0
    generated_tokens: int = 0
    seconds: float = 0.0  # model time of the calls that reached the model
    by_stage: dict[str, dict[str, float]] = field(default_factory=dict)

    def as_dict(self) -> dict[str, object]:
        return {
            "calls": self.calls,
            "cache_hits": self.cache_hits,
            "prompt_tokens": self.prompt_tokens,
            "generated_tokens": self.generated_tokens,
            "seconds": round(self.seconds, 3),
        }


class LanguageModel(ABC):
    """A chat model: ``generate`` text and score continuations by log-likelihood."""

    backend: str  # "embedded", "openai", "llamacpp", ...
    model: str  # model name or file
    can_generate: bool = True
    supports_images: bool = False
    supports_scoring: bool = True  # False e.g. for an OpenAI server that returns no logprobs
    concurrency: int = 1  # calls worth running at once (a server); 1 = one KV cache

    @classmethod
    def from_spec(cls, arg: str | None, **options: Any) -> LanguageModel:
        """The backend for a ``--llm KIND[:ARG]`` spec (see :data:`tidyscene.llm.spec.BACKENDS`);
        ``options`` are the server options (base_url, api_key, concurrency, timeout) a backend
        may use."""
        return cls(arg) if arg else cls()

    @abstractmethod
    def generate(
        self,
        messages: list[Message],
        *,
        max_tokens: int = 256,
        temperature: float = 0.0,
        stop: list[str] | None = None,
    ) -> Reply: ...

    @abstractmethod
    def score_detailed(self, messages: list[Message], candidates: list[str]) -> Scored:
        """Log-likelihood of each candidate as the beginning of the assistant's reply.

        Implementations evaluate the shared prompt once and each candidate as a short suffix
        (prefix KV reuse) where they can.
        """

    def score(self, messages: list[Message], candidates: list[str]) -> list[float]:
        return list(self.score_detailed(messages, candidates).values)

    def next_token_logprobs_detailed(self, messages: list[Message], options: list[str]) -> Scored:
        """Log-probability of each option as the reply's first token: for single-token options
        the same numbers as :meth:`score_detailed`, which is what this default returns."""
        return self.score_detailed(messages, options)

    def next_token_logprobs(self, messages: list[Message], options: list[str]) -> dict[str, float]:
        vals = self.next_token_logprobs_detailed(messages, options).values
        return dict(zip(options, vals, strict=True))
