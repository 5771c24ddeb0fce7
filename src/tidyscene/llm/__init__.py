"""Model backends on one base class, the ``--llm`` spec table, the reply cache and accounting.

Entry point: :func:`resolve` turns a spec into a ready model (built from the row of
:data:`BACKENDS` for its kind), wrapped with the cache and the usage counters. Heavy libraries
(llama_cpp, openai, sentence_transformers) are imported only when a backend that needs them is
resolved.
"""

from __future__ import annotations

import os
from pathlib import Path

from tidyscene.errors import InputError
from tidyscene.llm.base import LanguageModel, Message, Reply, Scored, Usage
from tidyscene.llm.spec import BACKENDS, Backend, Spec, parse_spec, split_combination

__all__ = [
    "BACKENDS",
    "Backend",
    "LanguageModel",
    "Message",
    "Reply",
    "Scored",
    "Spec",
    "Usage",
    "backend_of",
    "parse_spec",
    "resolve",
    "split_combination",
]


def backend_of(
    spec: str | Spec,
    *,
    base_url: str | None = None,
    api_key: str | None = None,
    concurrency: int = 4,
    timeout: float = 60.0,
) -> LanguageModel:
    """The bare backend for one spec, without cache or accounting (built from the table)."""
    s = parse_spec(spec) if isinstance(spec, str) else spec
    if s.backend.judge_only:
        raise InputError(
            f"--llm {s} is a judge, not a language model; it is resolved by the method layer "
            "(tidyscene.aeg.profiles)"
        )
    options = {"base_url": base_url, "api_key": api_key}
    options.update(concurrency=concurrency, timeout=timeout)
    return s.backend.build(s.arg, **options)


def default_timeout() -> float:
    """Seconds per server request: ``$TIDYSCENE_TIMEOUT`` or 60.

    An environment default (not only ``llm check --timeout``) so every command that talks to a
    slow or remote server -- a loaded box, a cold vLLM -- can be given more time at once.
    """
    raw = os.environ.get("TIDYSCENE_TIMEOUT", "").strip()
    if not raw:
        return 60.0
    try:
        value = float(raw)
    except ValueError:
        raise InputError(f"TIDYSCENE_TIMEOUT={raw!r}: expected seconds, e.g. 120") from None
    return check_timeout(value, f"TIDYSCENE_TIMEOUT={raw!r}")


#: A day: longer than any single model request should take; beyond it a number is a mistake.
MAX_TIMEOUT = 86_400.0


def check_timeout(value: float, what: str = "--timeout") -> float:
    """Seconds per request must be finite, > 0 and at most a day (``inf`` would hang forever)."""
    import math

    if not math.isfinite(value) or not value > 0 or value > MAX_TIMEOUT:
        raise InputError(f"{what}: seconds per request must be > 0 and <= {MAX_TIMEOUT:g}")
    return value


def resolve(
    spec: str = "embedded",
    *,
    base_url: str | None = None,
    api_key: str | None = None,
    concurrency: int = 4,
    timeout: float | None = None,
    cache: bool | str | Path = True,
    usage: Usage | None = None,
):
    """A ready model for ``spec``: the backend wrapped with the reply cache and accounting.

    ``timeout`` None = :func:`default_timeout`.

    ``cache``: True = the default file (``paths.cache_dir()/replies.sqlite``), a path = that
    file, False = no cache (accounting still counts); a kind the table marks not cacheable is
    never cached. Pass one ``usage`` to several resolves to count a whole command.
    """
    from tidyscene.llm.cache import CachedModel, ReplyCache

    s = parse_spec(spec)
    inner = backend_of(
        s,
        base_url=base_url,
        api_key=api_key,
        concurrency=concurrency,
        timeout=default_timeout() if timeout is None else timeout,
    )
    store = None
    if cache is not False and s.backend.cacheable:
        store = ReplyCache(None if cache is True else Path(cache))
    return CachedModel(inner, store, usage)
