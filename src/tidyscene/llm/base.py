"""The one small protocol every model backend implements, and what a call returns.

Two verbs, as in lm-evaluation-harness: ``generate`` a reply to chat messages, and ``score``
candidate continuations of a prompt by the model's log-likelihood. Caching and accounting are
wrappers around any backend (see ``cache.py``), not code inside each one.

Backends that cannot write text (``embedding``, ``random``, ``prior``) set
``can_generate = False``; they are judges only, used through :mod:`tidyscene.aeg.scoring`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable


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


@runtime_checkable
class LanguageModel(Protocol):
    backend: str  # "embedded", "openai", "llamacpp", "embedding", "random", "prior"
    model: str  # model name or file
    can_generate: bool
    supports_images: bool
    supports_scoring: bool  # False e.g. for an OpenAI server that returns no logprobs

    def generate(
        self,
        messages: list[Message],
        *,
        max_tokens: int = 256,
        temperature: float = 0.0,
        stop: list[str] | None = None,
    ) -> Reply: ...

    def score(self, messages: list[Message], candidates: list[str]) -> list[float]:
        """Log-likelihood of each candidate as the beginning of the assistant's reply.

        Implementations evaluate the shared prompt once and each candidate as a short suffix
        (prefix KV reuse) where they can.
        """
        ...
