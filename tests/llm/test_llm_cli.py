"""``tidyscene llm check`` and ``tidyscene cache stats|clear`` as a user runs them."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tidyscene.llm import LanguageModel, Scored


def run(*args, env=None):
    return subprocess.run(
        [sys.executable, "-m", "tidyscene", *args],
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
    )


@pytest.mark.model
def test_llm_check_embedded_json_offline(tmp_path, monkeypatch):
    import os

    env = dict(os.environ, HF_HUB_OFFLINE="1", TIDYSCENE_CACHE_DIR=str(tmp_path))
    p = run("llm", "check", "--llm", "embedded", "--json", env=env)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert list(out) == ["backend", "model", "reply", "seconds"]
    assert out["backend"] == "embedded" and out["reply"].strip()
    assert out["model"].startswith("SmolLM2-135M")


@pytest.mark.parametrize(
    ("spec", "code", "words"),
    [("gpt9", 2, "unknown --llm spec"), ("llamacpp:/no/such.gguf", 3, "GGUF file not found")],
)
def test_llm_check_bad_spec_is_one_line(spec, code, words):
    p = run("llm", "check", "--llm", spec)
    assert p.returncode == code
    assert words in p.stderr and p.stderr.count("\n") == 1


def test_llm_check_judge_only_backend():
    p = run("llm", "check", "--llm", "random:3", "--json")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert out["backend"] == "random" and out["model"] == "random:3"
    assert out["reply"].startswith("score(")


class Lengths(LanguageModel):
    """Scores a candidate by minus its length (cache bookkeeping only)."""

    backend, model = "lengths", "l1"

    def generate(self, messages, **kw):
        raise AssertionError("not asked to write")

    def score_detailed(self, messages, candidates):
        return Scored(tuple(-float(len(c)) for c in candidates), self.backend, self.model)


def test_cache_stats_and_clear(tmp_path):
    from tidyscene.llm import Message
    from tidyscene.llm.cache import CachedModel, ReplyCache

    path = tmp_path / "c.sqlite"
    lm = CachedModel(Lengths(), ReplyCache(path))
    lm.score([Message("user", "q")], ["a", "b"])
    st = json.loads(run("cache", "stats", "--cache", str(path), "--json").stdout)
    assert st["entries"] == 1 and st["by_model"][0]["backend"] == "lengths"
    cl = json.loads(run("cache", "clear", "--cache", str(path), "--json").stdout)
    assert cl["removed"] == 1
    assert json.loads(run("cache", "stats", "--cache", str(path), "--json").stdout)["entries"] == 0
    p = run("cache", "stats", "--cache", str(tmp_path / "missing.sqlite"))
    assert p.returncode == 2 and "no such cache file" in p.stderr
