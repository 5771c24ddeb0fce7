"""The cache wrapper's guarantees, with a deterministic counting backend (cache logic only)."""

from __future__ import annotations

import multiprocessing
import sqlite3
import subprocess
import sys
import threading

import pytest

from tidyscene.llm import LanguageModel, Message, Reply, Scored, Usage
from tidyscene.llm.batch import generate_all, run_all
from tidyscene.llm.cache import CachedModel, ReplyCache, key_of, request_of, stage


class Echo(LanguageModel):
    """Replies with the last message reversed; counts calls."""

    backend = "echo"
    model = "echo-1"
    can_generate = True
    supports_images = True
    supports_scoring = True
    concurrency = 4

    def __init__(self):
        self.calls = 0
        self._lock = threading.Lock()

    def generate(self, messages, *, max_tokens=256, temperature=0.0, stop=None):
        with self._lock:
            self.calls += 1
        text = messages[-1].content[::-1][:max_tokens]
        return Reply(
            text,
            self.backend,
            self.model,
            prompt_tokens=len(messages[-1].content),
            completion_tokens=len(text),
            seconds=0.01,
        )

    def score_detailed(self, messages, candidates):
        with self._lock:
            self.calls += 1
        return Scored(tuple(-float(len(c)) for c in candidates), self.backend, self.model)


def msgs(text, images=()):
    return [Message("system", "be brief"), Message("user", text, tuple(images))]


def test_rerun_makes_zero_model_calls_and_counts_hits(cache_file):
    inner = Echo()
    usage = Usage()
    lm = CachedModel(inner, ReplyCache(cache_file), usage)
    prompts = [msgs(f"prompt {i}") for i in range(6)]
    first = generate_all(lm, prompts, max_tokens=50)
    assert inner.calls == 6 and usage.calls == 6 and usage.cache_hits == 0
    assert usage.prompt_tokens == sum(len(p[-1].content) for p in prompts)

    # a new process would open a new wrapper and store: same file, zero calls
    inner2, usage2 = Echo(), Usage()
    lm2 = CachedModel(inner2, ReplyCache(cache_file), usage2)
    again = generate_all(lm2, prompts, max_tokens=50)
    assert inner2.calls == 0
    assert usage2.calls == 0 and usage2.cache_hits == 6
    assert [r.text for r in again] == [r.text for r in first]
    assert all(r.cached for r in again) and not any(r.cached for r in first)
    assert [r.cache_key for r in again] == [r.cache_key for r in first]
    # tokens and latency are kept with each entry
    assert again[0].prompt_tokens == first[0].prompt_tokens
    assert again[0].seconds == pytest.approx(first[0].seconds)


def test_key_covers_params_images_and_candidates(tmp_path):
    img_a, img_b = tmp_path / "a.png", tmp_path / "b.png"
    img_a.write_bytes(b"one")
    img_b.write_bytes(b"two")
    base = request_of("generate", "echo", "m", msgs("x"), max_tokens=5)
    variants = [
        request_of("generate", "echo", "m", msgs("x"), max_tokens=6),
        request_of("generate", "echo", "m2", msgs("x"), max_tokens=5),
        request_of("generate", "other", "m", msgs("x"), max_tokens=5),
        request_of("generate", "echo", "m", msgs("y"), max_tokens=5),
        request_of("generate", "echo", "m", msgs("x", [str(img_a)]), max_tokens=5),
        request_of("score", "echo", "m", msgs("x"), candidates=["a"]),
    ]
    keys = {key_of(base)} | {key_of(v) for v in variants}
    assert len(keys) == 1 + len(variants)
    # images are keyed by content, not by path
    img_c = tmp_path / "c.png"
    img_c.write_bytes(b"one")
    assert key_of(request_of("g", "e", "m", msgs("x", [str(img_a)]))) == key_of(
        request_of("g", "e", "m", msgs("x", [str(img_c)]))
    )
    assert key_of(request_of("g", "e", "m", msgs("x", [str(img_a)]))) != key_of(
        request_of("g", "e", "m", msgs("x", [str(img_b)]))
    )


def test_scores_are_cached_with_their_candidates(cache_file):
    inner = Echo()
    lm = CachedModel(inner, ReplyCache(cache_file))
    a = lm.score_detailed(msgs("q"), ["a", "bb"])
    b = lm.score_detailed(msgs("q"), ["a", "bb"])
    c = lm.score_detailed(msgs("q"), ["a", "ccc"])
    assert inner.calls == 2
    assert a.values == b.values == (-1.0, -2.0) and c.values == (-1.0, -3.0)
    assert b.cached and b.cache_key == a.cache_key != c.cache_key
    # the wrapper's one-decode helper falls back to score() for plain backends
    assert lm.next_token_logprobs(msgs("q"), ["a", "bb"]) == {"a": -1.0, "bb": -2.0}


def test_no_cache_still_accounts(cache_file):
    inner, usage = Echo(), Usage()
    lm = CachedModel(inner, None, usage)
    lm.generate(msgs("a"))
    lm.generate(msgs("a"))
    assert inner.calls == 2 and usage.calls == 2 and usage.cache_hits == 0
    assert not cache_file.exists()


def test_stages_attribute_usage_across_threads(cache_file):
    usage = Usage()
    lm = CachedModel(Echo(), ReplyCache(cache_file), usage)
    with stage("enhance"):
        generate_all(lm, [msgs(str(i)) for i in range(5)])
    with stage("detect"):
        generate_all(lm, [msgs(str(i)) for i in range(3)])
    assert usage.by_stage["enhance"]["calls"] == 5
    assert usage.by_stage["detect"]["cache_hits"] == 3
    assert usage.as_dict()["calls"] == 5 and usage.as_dict()["cache_hits"] == 3


def test_identical_concurrent_calls_reach_the_model_once(cache_file):
    inner = Echo()
    lm = CachedModel(inner, ReplyCache(cache_file))
    replies = generate_all(lm, [msgs("same")] * 8)
    assert inner.calls == 1
    assert len({r.text for r in replies}) == 1


def _writer(path: str, worker: int, n: int) -> None:
    store = ReplyCache(path)
    for i in range(n):
        req = request_of("generate", "echo", "m", msgs(f"{worker}-{i}"))
        store.put(
            key_of(req), req, {"text": str(i)}, prompt_tokens=1, completion_tokens=1, seconds=0.0
        )


def test_concurrent_writer_processes_and_threads_lose_nothing(cache_file):
    ctx = multiprocessing.get_context("spawn")
    procs = [ctx.Process(target=_writer, args=(str(cache_file), w, 40)) for w in range(3)]
    for p in procs:
        p.start()
    threads = [
        threading.Thread(target=_writer, args=(str(cache_file), 10 + w, 40)) for w in range(3)
    ]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for p in procs:
        p.join(timeout=60)
        assert p.exitcode == 0
    assert ReplyCache(cache_file).stats()["entries"] == 6 * 40
    mode = sqlite3.connect(cache_file).execute("PRAGMA journal_mode").fetchone()[0]
    assert mode == "wal"


CRASH = """
import os, sys
from tidyscene.llm import Message, Reply
from tidyscene.llm.cache import CachedModel, ReplyCache

class Dies:
    backend, model, can_generate = "echo", "echo-1", True
    supports_images = supports_scoring = False
    n = 0
    def generate(self, messages, **kw):
        Dies.n += 1
        if Dies.n == 4:
            os._exit(9)  # a hard crash mid-run: no cleanup, no commit hooks
        return Reply("ok", "echo", "echo-1", 1, 1, 0.0)

lm = CachedModel(Dies(), ReplyCache(sys.argv[1]))
for i in range(10):
    lm.generate([Message("user", str(i))])
"""


def test_a_crash_loses_only_the_call_in_flight(cache_file, tmp_path):
    script = tmp_path / "crash.py"
    script.write_text(CRASH)
    rc = subprocess.run([sys.executable, str(script), str(cache_file)], timeout=120).returncode
    assert rc == 9
    assert ReplyCache(cache_file).stats()["entries"] == 3


def test_run_all_keeps_order_and_raises_the_first_error():
    assert run_all(lambda x: x * x, list(range(20)), concurrency=4) == [x * x for x in range(20)]

    def boom(x):
        if x == 3:
            raise ValueError("three")
        return x

    with pytest.raises(ValueError, match="three"):
        run_all(boom, list(range(10)), concurrency=3)
    with pytest.raises(ValueError, match="three"):
        run_all(boom, list(range(10)), concurrency=1)


def test_cache_stats_and_clear(cache_file):
    lm = CachedModel(Echo(), ReplyCache(cache_file))
    lm.generate(msgs("a"))
    lm.score(msgs("a"), ["x"])
    st = ReplyCache(cache_file).stats()
    assert st["entries"] == 2
    assert {r["verb"] for r in st["by_model"]} == {"generate", "score"}
    assert ReplyCache(cache_file).clear() == 2
    assert ReplyCache(cache_file).stats()["entries"] == 0


def test_unusable_cache_path_is_an_input_error(tmp_path):
    from tidyscene.errors import InputError

    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(InputError, match="cannot open the reply cache"):
        ReplyCache(blocker / "sub" / "replies.sqlite")


def test_rows_of_another_hosts_file_answer_here(tmp_path):
    """A Ray worker on another host writes its own file; its new rows, added to the driver's
    file, answer the same calls here with no model call."""
    import time

    worker = CachedModel(Echo(), ReplyCache(tmp_path / "worker.sqlite"))
    worker.generate([Message("user", "old")])
    t0 = time.time()
    worker.generate([Message("user", "hello")])
    rows = worker.cache.rows_since(t0)
    assert len(rows) == 1
    here = ReplyCache(tmp_path / "driver.sqlite")
    assert here.add_rows(rows) == 1 and here.add_rows(rows) == 0  # a key already here is kept
    lm = Echo()
    reply = CachedModel(lm, here).generate([Message("user", "hello")])
    assert reply.cached and reply.text == "olleh" and lm.calls == 0
