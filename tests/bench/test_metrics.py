import math

import pytest

from tidyscene.bench.metrics import (
    Confusion,
    ScenarioOutcome,
    confusion_of,
    gain_of,
    mean_ndcg,
    misplacement_scores,
    ndcg_at_k,
    ndcg_curve,
    tidybot_accuracy,
)

REL = {"a": 0.0, "b": 10.0, "c": 6.0, "d": 8.0}


def test_ndcg_hand_computed():
    r = ["a", "b", "c"]
    assert ndcg_at_k(r, REL, 1) == 0.0
    # DCG@2 = 10/log2(3); IDCG@2 = 10 + 8/log2(3)
    assert ndcg_at_k(r, REL, 2) == pytest.approx((10 / math.log2(3)) / (10 + 8 / math.log2(3)))
    # DCG@3 = 10/log2(3) + 6/2 ; IDCG@3 = 10 + 8/log2(3) + 6/2
    want = (10 / math.log2(3) + 3) / (10 + 8 / math.log2(3) + 3)
    assert ndcg_at_k(r, REL, 3) == pytest.approx(want)
    assert want == pytest.approx(0.51583, abs=1e-5)


def test_ndcg_perfect_and_short_list():
    assert ndcg_at_k(["b", "d", "c"], REL, 3) == pytest.approx(1.0)
    # a short list is not rewarded: the ideal uses all candidates
    assert ndcg_at_k(["b"], REL, 2) == pytest.approx(10 / (10 + 8 / math.log2(3)))
    # repeats count once; unknown ids have gain 0
    assert ndcg_at_k(["b", "b", "zz", "d"], REL, 2) == ndcg_at_k(["b", "zz"], REL, 2)


def test_ndcg_nothing_relevant_is_none_and_skipped():
    assert ndcg_at_k(["a"], {"a": 0.0}, 1) is None
    assert ndcg_curve(["a"], {"a": 0.0}) is None
    m = mean_ndcg([None, {k: 1.0 for k in range(1, 9)}, {k: 0.0 for k in range(1, 9)}])
    assert m["1"] == 0.5 and m["8"] == 0.5 and list(m) == [str(k) for k in range(1, 9)]


def test_gain_modes():
    assert gain_of(7) == 7.0
    assert gain_of(6, "binary") == 1.0 and gain_of(5, "binary") == 0.0
    with pytest.raises(ValueError):
        gain_of(1, "cubic")


def test_misplacement_scores_hand_computed():
    # truth, predicted: 3 TP, 1 FN, 2 FP, 4 TN
    pairs = [(True, True)] * 3 + [(True, False)] + [(False, True)] * 2 + [(False, False)] * 4
    c = confusion_of(pairs)
    assert c == Confusion(tp=3, fp=2, tn=4, fn=1)
    s = misplacement_scores(c)
    assert s["accuracy"] == pytest.approx(0.7)
    assert s["recall"] == pytest.approx(0.75)
    assert s["precision"] == pytest.approx(0.6)
    assert s["f1"] == pytest.approx(2 * 0.6 * 0.75 / 1.35)
    assert misplacement_scores(Confusion(tn=5)) == {
        "accuracy": 1.0,
        "recall": 0.0,
        "precision": 0.0,
        "f1": 0.0,
    }
    assert (c + c).tp == 6


def test_tidybot_accuracy_per_scenario_mean_and_weighted_criteria():
    outs = [
        ScenarioOutcome(correct=4, total=4, tags=("category",)),
        ScenarioOutcome(correct=1, total=2, tags=("category", "attribute")),
        ScenarioOutcome(correct=0, total=6, tags=("attribute",)),
    ]
    r = tidybot_accuracy(outs)
    assert r["accuracy"] == pytest.approx((1 + 0.5 + 0) / 3)
    assert r["by_criterion"]["category"] == pytest.approx(5 / 6)  # pooled, not (1+0.5)/2
    assert r["by_criterion"]["attribute"] == pytest.approx(1 / 8)
    assert r["objects"] == 12
