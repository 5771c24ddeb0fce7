"""ORR mAP as Housekeep computes it, checked against their published numbers."""

from __future__ import annotations

import numpy as np
import pytest
from sklearn.metrics import average_precision_score

from tidyscene.bench.annotations import load_annotations, load_baseline, load_splits
from tidyscene.bench.orr import average_precision, orr_map, split_objects


def test_average_precision_matches_sklearn_including_ties():
    rng = np.random.default_rng(0)
    for _ in range(500):
        n = int(rng.integers(2, 17))
        t = rng.random(n) < 0.3
        t[int(rng.integers(n))] = True
        s = rng.integers(0, 4, n).astype(float)  # many ties
        assert average_precision(t, s) == pytest.approx(average_precision_score(t, s), abs=1e-12)


def test_average_precision_hand_cases():
    assert average_precision(np.array([1, 0, 0]), np.array([3.0, 2, 1])) == 1.0
    assert average_precision(np.array([0, 0, 1]), np.array([3.0, 2, 1])) == pytest.approx(1 / 3)
    # all tied: precision at the single threshold = positives / n
    assert average_precision(np.array([1, 0, 0, 0]), np.zeros(4)) == pytest.approx(0.25)
    assert np.isnan(average_precision(np.array([0, 0]), np.array([1.0, 2.0])))


@pytest.fixture(scope="module")
def test_setup():
    ann = load_annotations()
    objs = split_objects(load_splits().objects["test"])
    return ann, objs


@pytest.mark.parametrize(("name", "published"), [("roberta-cm", 0.81), ("glove-cm", 0.76)])
def test_housekeep_baselines_reproduce_published_test_map(test_setup, name, published):
    ann, objs = test_setup
    res = orr_map(ann, objs, load_baseline(name).for_places(ann, objs))
    assert res.map == pytest.approx(published, abs=0.006)
    assert res.n_objects == len(objs) == 131


def test_oracle_and_reversed_scores(test_setup):
    ann, objs = test_setup
    votes = ann.positive_votes[ann.rows(objs)].astype(float)
    assert orr_map(ann, objs, votes).map == pytest.approx(1.0)
    assert orr_map(ann, objs, -votes).map < 0.4


def test_nan_scores_are_refused(test_setup):
    ann, objs = test_setup
    s = np.full((len(objs), len(ann.places)), np.nan)
    with pytest.raises(ValueError, match="no score"):
        orr_map(ann, objs, s)
