import pytest
from aeg_fakes import FakeLM

from tidyscene.aeg.scoring import (
    PROMPTINGS,
    SCORE_CANDIDATES,
    EmbeddingJudge,
    LMJudge,
    RandomJudge,
    expected_score,
    judge_messages,
)
from tidyscene.errors import ModelReplyError, ModelUnavailable
from tidyscene.judging import JudgeRequest


def req(subject="plate", place="shelf", room="kitchen", wording="detect", pid="shelf_1"):
    return JudgeRequest(
        wording=wording,
        subject_id=f"{subject}_1",
        subject_category=subject,
        subject_text=f"A {subject}.",
        place_id=pid,
        place_category=place,
        room_category=room,
        place_text=f"A {place}.",
        place_holds=("cup",),
    )


def test_expected_score_is_the_probability_weighted_value():
    assert expected_score([0.0, -1e9], [0, 100]) == pytest.approx(0)
    assert expected_score([0.0, 0.0], [0, 100]) == pytest.approx(50)
    assert expected_score([-1e9] * 9 + [0.0]) == pytest.approx(100)


def test_likelihood_options_are_single_characters_no_prefix_of_another():
    assert all(len(c) == 1 for c in SCORE_CANDIDATES) and len(set(SCORE_CANDIDATES)) == 10


def test_prompt_puts_the_shared_prefix_before_the_place():
    _, a = judge_messages(req(place="shelf", pid="s1"), "likelihood")
    _, b = judge_messages(req(place="sink", pid="s2"), "likelihood")
    ua, ub = a[-1].content, b[-1].content
    common = next(i for i, (x, y) in enumerate(zip(ua, ub, strict=False)) if x != y)
    assert "Object: plate" in ua[:common]  # task, calibration and subject are shared
    assert "must move" in ua[:common]


@pytest.mark.parametrize("prompting", PROMPTINGS)
def test_prompting_ablations_change_the_prompt_as_documented(prompting):
    lm = FakeLM()
    mode = "likelihood" if prompting == "compact" else "generate"
    pid, msgs = LMJudge(lm, mode, prompting, progress=False).messages(req())
    text = msgs[-1].content
    assert ("must move" in text) == (prompting != "uncalibrated")
    assert ("Example:" in text) == prompting.endswith("example")
    assert prompting in pid
    if prompting == "compact":  # categories and rooms only: no ids, no descriptions
        assert "shelf_1" not in text and "A plate." not in text and "Answer with one digit" in text


def test_generate_judge_parses_score_and_analysis_and_reasks_garbage():
    lm = FakeLM(garble={"judge"})
    out = LMJudge(lm, "generate", progress=False).rate([req(), req(place="sink", pid="k")])
    assert all(0 <= j.score <= 100 and j.analysis == "fake reasoning." for j in out)
    assert lm.calls.count("judge:retry") == 2
    assert all(j.prompt_id.startswith("judge@") and j.cache_key for j in out)


def test_generate_judge_falls_back_to_likelihood_when_the_score_stays_unreadable():
    lm = FakeLM(garble_always={"judge"})
    judge = LMJudge(lm, "generate", progress=False)
    out = judge.rate([req(), req(place="sink", pid="k")])
    assert judge.fallbacks == 2 and lm.calls.count("score") == 2
    assert all(j.extra["fallback_from_generate"] == 1.0 and 0 <= j.score <= 100 for j in out)
    with pytest.raises(ModelReplyError, match="judge@"):
        LMJudge(
            FakeLM(garble_always={"judge"}, supports_scoring=False), "generate", progress=False
        ).rate([req()])


def test_likelihood_judge_reads_probabilities_and_generates_nothing():
    lm = FakeLM()
    out = LMJudge(lm, "likelihood", progress=False).rate([req(), req(place="sink", pid="k")])
    assert "judge" not in lm.calls
    assert all(0 <= j.score <= 100 for j in out)
    assert sum(out[0].extra.values()) == pytest.approx(1, abs=1e-3)


def test_likelihood_without_logprobs_says_so():
    with pytest.raises(ModelUnavailable, match="log-probabilities.*--mode generate"):
        LMJudge(FakeLM(supports_scoring=False), "likelihood")


def test_random_judge_is_seeded_per_question_not_per_batch():
    a, b = req(place="shelf", pid="s1"), req(place="sink", pid="s2")
    r = RandomJudge(7)
    assert [j.score for j in r.rate([a, b])] == [j.score for j in r.rate([b, a])][::-1]
    assert r.rate([a])[0].score != RandomJudge(8).rate([a])[0].score


@pytest.mark.model
def test_embedding_judge_prefers_sensible_places():
    j = EmbeddingJudge()
    good, bad = j.rate([req("frying_pan", "stove", "kitchen"), req("frying_pan", "bed", "bedroom")])
    assert good.score > bad.score
    assert 0 <= bad.score <= 100
