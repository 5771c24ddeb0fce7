"""Many model calls at once, bounded by what the backend can take.

A server backend (``openai:``) gets a thread pool as wide as its ``concurrency``; in-process
backends (``concurrency == 1``: one KV cache) run sequentially, which is also fastest for them.
Results keep the input order. On the first failure the calls not yet started are cancelled and
the error is raised; replies already obtained are in the cache (the wrapper commits each one),
so a rerun resumes where the failure struck.
"""

from __future__ import annotations

import contextvars
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_EXCEPTION, Future, ThreadPoolExecutor, wait
from typing import Any, TypeVar

from tidyscene.llm.base import LanguageModel, Message, Reply, Scored

T = TypeVar("T")
R = TypeVar("R")


def concurrency_of(lm: LanguageModel) -> int:
    return max(1, int(lm.concurrency or 1))


def run_all(
    fn: Callable[[T], R],
    items: Sequence[T],
    *,
    concurrency: int = 1,
    desc: str = "model calls",
    progress: bool | None = None,
) -> list[R]:
    """``[fn(x) for x in items]`` on up to ``concurrency`` threads, with a progress bar on stderr.

    The bar is drawn only when stderr is a terminal (and ``progress`` is not False): in a pipe
    or a log it would only be noise around the lines that matter.
    """
    from tqdm import tqdm

    from tidyscene.bars import bar_options

    disable = progress is False or not sys.stderr.isatty()
    bar = tqdm(total=len(items), desc=desc, **bar_options(disable=disable))
    try:
        if concurrency <= 1 or len(items) <= 1:
            out = []
            for x in items:
                out.append(fn(x))
                bar.update(1)
            return out
        results: list[Any] = [None] * len(items)
        with ThreadPoolExecutor(max_workers=concurrency, thread_name_prefix="tidyscene-llm") as ex:
            futures: dict[Future, int] = {}
            for i, x in enumerate(items):
                ctx = contextvars.copy_context()  # keeps accounting stages in worker threads
                futures[ex.submit(ctx.run, fn, x)] = i
            pending = set(futures)
            while pending:
                done, pending = wait(pending, return_when=FIRST_EXCEPTION)
                for f in done:
                    err = f.exception()
                    if err is not None:
                        for p in pending:
                            p.cancel()
                        raise err
                    results[futures[f]] = f.result()
                    bar.update(1)
        return results
    finally:
        bar.close()


def generate_all(
    lm: LanguageModel,
    prompts: Sequence[list[Message]],
    *,
    max_tokens: int = 256,
    temperature: float = 0.0,
    stop: list[str] | None = None,
    desc: str = "generating",
    progress: bool | None = None,
) -> list[Reply]:
    """One reply per message list, in order."""
    return run_all(
        lambda msgs: lm.generate(msgs, max_tokens=max_tokens, temperature=temperature, stop=stop),
        prompts,
        concurrency=concurrency_of(lm),
        desc=desc,
        progress=progress,
    )


def score_all(
    lm: LanguageModel,
    requests: Sequence[tuple[list[Message], list[str]]],
    *,
    next_token: bool = False,
    desc: str = "scoring",
    progress: bool | None = None,
) -> list[Scored]:
    """Scores for many (messages, candidates) pairs; ``next_token=True`` uses the one-decode
    helper for single-token options. Returns :class:`Scored` (values + cache key for provenance).
    """
    from tidyscene.llm.cache import detailed

    verb = "next_token_logprobs" if next_token else "score"
    return run_all(
        lambda req: detailed(lm, verb, req[0], req[1]),
        requests,
        concurrency=concurrency_of(lm),
        desc=desc,
        progress=progress,
    )
