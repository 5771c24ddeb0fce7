"""The embedded backend with the real SmolLM2 GGUF: small prompts, exact likelihoods."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tidyscene.llm import Message, resolve
from tidyscene.llm.llamacpp import LlamaCppModel, embedded_model_path

pytestmark = pytest.mark.model

Q = [Message("system", "Be brief."), Message("user", "Is a pan kept in a kitchen? Yes or no?")]


@pytest.fixture(scope="module")
def lm():
    return LlamaCppModel()


def test_loaded_once_per_process(lm):
    assert LlamaCppModel()._llm is lm._llm
    assert resolve("embedded", cache=False).inner._llm is lm._llm
    assert resolve(f"llamacpp:{embedded_model_path()}", cache=False).backend == "llamacpp"


def test_greedy_generation_is_deterministic(lm):
    a = lm.generate(Q, max_tokens=4)
    b = lm.generate(Q, max_tokens=4)
    assert a.text and a.text == b.text
    assert 0 < a.completion_tokens <= 4 and a.prompt_tokens > 10
    assert lm.prompt_text(Q).endswith("<|im_start|>assistant\n")


def test_score_equals_a_full_logits_reference(lm):
    from llama_cpp import Llama

    cands = ["Yes", "No, in a cupboard."]
    got = lm.score(Q, cands)
    ref = Llama(model_path=str(lm.path), n_ctx=1024, logits_all=True, verbose=False)
    prompt = lm.prompt_text(Q)
    ptoks = lm._tokens(prompt)
    for cand, value in zip(cands, got, strict=True):
        ctoks = lm._continuation(prompt, ptoks, cand)
        ref.reset()
        ref.eval(ptoks + ctoks)
        total = 0.0
        for j, tok in enumerate(ctoks):
            row = ref.scores[len(ptoks) + j - 1].astype(np.float64)
            total += row[tok] - (row.max() + math.log(np.exp(row - row.max()).sum()))
        assert value == pytest.approx(total, abs=1e-3)
    del ref


def test_prefix_reuse_changes_cost_not_values(lm):
    cands = ["Yes", "Maybe not"]
    reused = lm.score_detailed(Q, cands)
    fresh = lm.score_detailed(Q, cands, reuse_prefix=False)
    assert reused.values == pytest.approx(fresh.values, abs=1e-4)
    assert reused.prompt_tokens < fresh.prompt_tokens


def test_scores_survive_interleaved_prompts(lm):
    other = [Message("user", "Name a fruit.")]
    first = lm.score(Q, ["Yes", "No"])
    lm.generate(other, max_tokens=3)
    lm.score(other, ["Apple"])
    assert lm.score(Q, ["Yes", "No"]) == pytest.approx(first, abs=1e-4)


def test_next_token_logprobs_matches_score_for_single_tokens(lm):
    opts = ["Yes", "No", "0", "7"]
    fast = lm.next_token_logprobs(Q, opts)
    slow = lm.score(Q, opts)
    assert list(fast.values()) == pytest.approx(slow, abs=1e-4)
    assert all(v < 0 for v in fast.values())
    assert sum(math.exp(v) for v in fast.values()) <= 1.0
    # a multi-token option is still exact (falls back to candidate scoring)
    mixed = lm.next_token_logprobs(Q, ["Yes", "Absolutely certainly"])
    assert mixed["Yes"] == pytest.approx(fast["Yes"], abs=1e-4)


def test_too_long_prompt_is_one_clear_error(lm):
    from tidyscene.errors import InputError

    with pytest.raises(InputError, match="does not fit"):
        lm.generate([Message("user", "word " * 5000)], max_tokens=2)
