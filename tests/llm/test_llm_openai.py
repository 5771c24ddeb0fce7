"""The openai: backend against a real OpenAI-compatible server on 127.0.0.1."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time

import pytest

from tidyscene.errors import ModelUnavailable
from tidyscene.llm import Message, Usage, resolve
from tidyscene.llm.batch import generate_all
from tidyscene.llm.cache import ReplyCache
from tidyscene.llm.testing import flaky_front, free_port, local_server

pytestmark = [pytest.mark.model, pytest.mark.slow]


def ask(i: int) -> list[Message]:
    return [Message("system", "Be brief."), Message("user", f"Say the number {i}.")]


def connect(server, cache=False, usage=None, **kw):
    return resolve(
        f"openai:{server.model}", base_url=server.base_url, cache=cache, usage=usage, **kw
    )


def test_generation_and_usage(llama_server):
    usage = Usage()
    lm = connect(llama_server, usage=usage)
    r = lm.generate(ask(1), max_tokens=4)
    assert r.text and r.backend == "openai" and r.model == llama_server.model
    assert r.prompt_tokens > 5 and 0 < r.completion_tokens <= 4
    assert usage.calls == 1 and usage.generated_tokens == r.completion_tokens


def test_concurrent_batch_keeps_order_and_matches_sequential(llama_server, cache_file):
    prompts = [ask(i) for i in range(4)]
    seq = [connect(llama_server, concurrency=1).generate(p, max_tokens=3) for p in prompts]
    usage = Usage()
    lm = connect(llama_server, cache=cache_file, usage=usage, concurrency=3)
    par = generate_all(lm, prompts, max_tokens=3)
    assert [r.text for r in par] == [r.text for r in seq]
    assert usage.calls == 4
    # a rerun of the same work: zero calls
    usage2 = Usage()
    again = generate_all(
        connect(llama_server, cache=cache_file, usage=usage2, concurrency=3), prompts, max_tokens=3
    )
    assert usage2.calls == 0 and usage2.cache_hits == 4
    assert [r.text for r in again] == [r.text for r in par]


def test_logprob_scoring(llama_server):
    lm = connect(llama_server)
    assert lm.supports_scoring
    q = [Message("user", "Is a pan kept in a kitchen? Answer Yes or No.")]
    lp = lm.next_token_logprobs(q, ["Yes", "No", "zebra"])
    assert all(v <= 0 for v in lp.values())
    assert lp["zebra"] < min(lp["Yes"], lp["No"])
    assert lm.score(q, ["Yes", "No"]) == [lp["Yes"], lp["No"]]


def test_server_without_logprobs_cannot_score():
    with local_server(logits_all=False) as server:
        lm = connect(server)
        assert lm.generate(ask(2), max_tokens=2).text
        assert lm.supports_scoring is False
        with pytest.raises(ModelUnavailable, match="no logprobs"):
            lm.score([Message("user", "Yes or no?")], ["Yes", "No"])


def test_retries_on_500_then_succeeds(llama_server):
    with flaky_front(llama_server.base_url, failures=2, status=500) as front:
        lm = resolve(f"openai:{llama_server.model}", base_url=front.base_url, cache=False)
        r = lm.generate(ask(3), max_tokens=2)
        assert r.text
        assert front.seen == [500, 500, 200]


def test_retries_on_429_are_bounded(llama_server):
    with flaky_front(llama_server.base_url, failures=10, status=429) as front:
        lm = resolve(
            f"openai:{llama_server.model}", base_url=front.base_url, cache=False, timeout=20
        )
        with pytest.raises(ModelUnavailable, match=r"4 attempt\(s\).*HTTP 429"):
            lm.generate(ask(3), max_tokens=2)
        assert front.seen == [429] * 4


def test_wrong_base_url_fails_within_the_timeout():
    lm = resolve("openai:m", base_url=f"http://127.0.0.1:{free_port()}/v1", cache=False, timeout=5)
    t0 = time.monotonic()
    with pytest.raises(ModelUnavailable, match="cannot connect") as e:
        lm.generate(ask(0))
    assert time.monotonic() - t0 < 5 + 1
    assert "\n" not in str(e.value)


def test_unknown_model_name_is_one_line(llama_server):
    # llama-cpp-python's server answers any model name; a wrong path gives 404
    lm = resolve("openai:m", base_url=llama_server.base_url.replace("/v1", "/nope"), cache=False)
    with pytest.raises(ModelUnavailable, match="404"):
        lm.generate(ask(0), max_tokens=2)


def test_server_dying_mid_run_keeps_finished_replies(cache_file):
    prompts = [ask(i) for i in range(12)]
    with local_server() as server:
        usage = Usage()
        lm = connect(server, cache=cache_file, usage=usage, concurrency=1, timeout=60)
        store = ReplyCache(cache_file)
        killed = threading.Event()
        stop = threading.Event()

        def killer():
            while not stop.is_set():
                if store.stats()["entries"] >= 2:
                    server.kill()
                    killed.set()
                    return
                time.sleep(0.05)

        t = threading.Thread(target=killer, daemon=True)
        t.start()
        try:
            with pytest.raises(ModelUnavailable, match="cannot connect") as e:
                generate_all(lm, prompts, max_tokens=3)
        finally:
            stop.set()
            t.join(timeout=10)
        assert killed.is_set()
        assert str(e.value).startswith(server.base_url) and "\n" not in str(e.value)
    kept = ReplyCache(cache_file).stats()["entries"]
    assert 2 <= kept < len(prompts) and kept == usage.calls
    # with the server gone, the finished work is still answered, from the cache only
    usage2 = Usage()
    lm2 = connect(server, cache=cache_file, usage=usage2, timeout=5)
    again = generate_all(lm2, prompts[:kept], max_tokens=3)
    assert usage2.calls == 0 and usage2.cache_hits == kept and all(r.cached for r in again)


def run_cli(*args, timeout=120):
    return subprocess.run(
        [sys.executable, "-m", "tidyscene", *args], capture_output=True, text=True, timeout=timeout
    )


def test_cli_llm_check_json_against_the_server(llama_server):
    p = run_cli(
        "llm",
        "check",
        "--llm",
        f"openai:{llama_server.model}",
        "--base-url",
        llama_server.base_url,
        "--json",
    )
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert set(out) == {"backend", "model", "reply", "seconds"}
    assert out["backend"] == "openai" and out["reply"]


def test_cli_bad_base_url_is_one_line_and_exit_3():
    p = run_cli(
        "llm",
        "check",
        "--llm",
        "openai:m",
        "--base-url",
        f"http://127.0.0.1:{free_port()}/v1",
        "--timeout",
        "5",
    )
    assert p.returncode == 3
    assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr
    assert p.stderr.startswith("tidyscene: error: http://127.0.0.1:")
