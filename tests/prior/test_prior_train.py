"""Retraining reproduces the shipped weights; training sees only train-split objects.

Tolerance: 1e-5 absolute on every weight (the prior-v3 ensemble: 5 cross-validation folds and
the final ensemble, about a minute on one thread). On the machine that trained them the rerun is
bit-for-bit (one thread, seeded, full batch); the slack covers float32 round-off differences
of MiniLM or torch kernels on another x86-64 CPU, far below anything that moves a ranking.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tidyscene.errors import InputError
from tidyscene.prior.data import load_prior_data, sha256
from tidyscene.prior.model import DEFAULT_WEIGHTS, LEGACY_OTHER_ROOM, load_model
from tidyscene.prior.train import TrainConfig, check_data, recipe, train

#: The training records of the priors that no longer ship (docs/history.md).
RECORDS = Path(__file__).resolve().parents[2] / "docs" / "history" / "records"


def older(version: int) -> dict:
    return json.loads((RECORDS / f"prior-v{version}.json").read_text())

pytestmark = pytest.mark.model


@pytest.fixture(scope="module")
def data():
    return load_prior_data()


@pytest.fixture(scope="module")
def shipped_record():
    return json.loads(DEFAULT_WEIGHTS.with_suffix(".json").read_text())


@pytest.mark.slow
def test_retraining_reproduces_shipped_weights(data, shipped_record):
    cfg_fields = {
        k: v for k, v in shipped_record["model"].items() if k in TrainConfig.__annotations__
    }
    result = train(data, TrainConfig(**cfg_fields))
    shipped = load_model(DEFAULT_WEIGHTS)
    assert set(result.arrays) == set(shipped.arrays)
    for k, v in result.arrays.items():
        np.testing.assert_allclose(v, shipped.arrays[k], rtol=0, atol=1e-5, err_msg=k)
    assert result.record["blend"] == shipped_record["blend"]
    assert result.record["knowledge"] == shipped_record["knowledge"]
    for split in ("train", "val", "test", "train_out_of_fold"):
        assert result.record["orr_map"][split] == pytest.approx(
            shipped_record["orr_map"][split], abs=1e-4
        )


def test_record_names_the_data_it_was_trained_on(data, shipped_record):
    from tidyscene.bench.annotations import ANNOTATIONS_FILE, SPLITS_FILE
    from tidyscene.prior.knowledge import KNOWLEDGE_FILE
    from tidyscene.prior.train import hashes

    matcher = shipped_record["model"].get("knowledge_matcher", 1)
    assert shipped_record["data"]["sha256"] == hashes(data, matcher)
    assert data.hashes == {
        "annotations.json": sha256(ANNOTATIONS_FILE),
        "annotation_splits.yaml": sha256(SPLITS_FILE),
        "household_knowledge.yaml": sha256(KNOWLEDGE_FILE),
    }


def test_training_never_sees_val_or_test_votes(data):
    """Scrambling every val/test vote (the optimiser's targets *and* the annotation ranks that
    the calibration reads) cannot change a single trained or calibrated number."""
    from dataclasses import replace

    from tidyscene.bench.annotations import Annotations

    cfg = TrainConfig(epochs=5, members=1, folds=2)
    base = train(data, cfg)
    rng = np.random.default_rng(1)
    held = np.r_[data.split_rows["val"], data.split_rows["test"]]
    votes = data.vote_frac.copy()
    votes[held] = rng.random((held.size, votes.shape[1]))
    ranks = data.ann.ranks.copy()
    ranks[held] = rng.integers(-5, 6, size=ranks[held].shape)
    ann = Annotations(objects=data.ann.objects, places=data.ann.places, ranks=ranks)
    other = train(replace(data, vote_frac=votes.astype(np.float32), ann=ann), cfg)
    assert set(base.arrays) == set(other.arrays)
    for k in base.arrays:
        np.testing.assert_array_equal(base.arrays[k], other.arrays[k], err_msg=k)
    assert base.record["blend"] == other.record["blend"]
    assert base.record["calibration"] == other.record["calibration"]
    assert base.record["orr_map"]["train"] == other.record["orr_map"]["train"]


def test_cv_folds_keep_head_nouns_apart(data):
    from tidyscene.prior.train import head_noun, object_folds

    objs = data.split_objects["train"]
    for a, b in object_folds(objs, 5):
        assert not {head_noun(objs[i]) for i in a} & {head_noun(objs[i]) for i in b}
        assert not set(a) & set(b)


def test_splits_are_disjoint_in_training_data(data):
    tr, va, te = (set(data.split_rows[k].tolist()) for k in ("train", "val", "test"))
    assert not (tr & va) and not (tr & te) and not (va & te)


def test_platt_converges_when_scores_span_many_logits():
    """Scores spread over 20+ logits (a heavy knowledge term) still give a finite, well-fitting
    map: an undamped Newton step from (1, 0) overshot to a = 9e12, a step function."""
    from tidyscene.prior.train import platt

    rng = np.random.default_rng(0)
    x = np.concatenate(
        [rng.normal(0, 1, 4000), rng.normal(1, 1, 1000) + 12.0 * (rng.random(1000) < 0.5)]
    )
    y = np.concatenate([np.zeros(4000), np.ones(1000)]).astype(bool)
    y[:300] = True  # not separable
    a, b = platt(x, y)
    assert 0.01 < a < 10 and abs(b) < 20
    p = 1 / (1 + np.exp(-(a * x + b)))
    assert p[y].mean() > p[~y].mean()


def test_a_matcher_2_file_names_its_matcher_and_additions(data):
    """Training with the head-aware knowledge matcher stores it (a sixth knowledge number) and
    the additions file's sha; the default (matcher 1) stores neither."""
    from tidyscene.prior.knowledge import ADDITIONS_FILE
    from tidyscene.prior.model import KNOWLEDGE, PriorModel

    result = train(data, TrainConfig(epochs=2, members=1, folds=2, knowledge_matcher=2))
    assert result.arrays[KNOWLEDGE].tolist()[5] == 2.0
    assert result.record["knowledge"]["matcher"] == 2
    assert result.record["data"]["sha256"][ADDITIONS_FILE.name] == sha256(ADDITIONS_FILE)
    model = PriorModel({k: v.astype(np.float64) for k, v in result.arrays.items()}, {})
    assert model.knowledge_matcher == 2


def test_the_shipped_record_is_the_default_recipe(shipped_record):
    """``prior train`` and ``prior train --recipe`` the shipped record train the same file."""
    assert recipe(shipped_record) == TrainConfig()


def test_an_older_record_gets_the_settings_it_was_trained_with(data):
    """A record names only the settings that existed when it was written; the rest take the
    values they had then, so the recipe retrains that file and not today's default."""
    v7, v6, v3 = recipe(older(7)), recipe(older(6)), recipe(older(3))
    assert (v7.knowledge_weight, v7.knowledge_open, v7.knowledge_other_room) == (12.0, 1.0, 0.0)
    assert (v6.knowledge_weight, v6.knowledge_open) == (6.0, 1.0)
    assert v6.knowledge_other_room == LEGACY_OTHER_ROOM
    assert not v3.knowledge_exact and (v3.knowledge_gate_lo, v3.knowledge_gate_hi) == (0.5, 0.8)
    assert v7.knowledge_matcher == v6.knowledge_matcher == 1
    check_data(older(7), data)  # trained on the data bundled now
    check_data(older(5), data)


def test_a_record_this_trainer_cannot_reproduce_is_refused(data):
    with pytest.raises(InputError, match=r"\$\.model\.arch: trained as 'two-tower-mlp',"):
        recipe(older(1), "prior-v1.json")
    with pytest.raises(InputError, match=r"another household_knowledge\.yaml"):
        check_data(older(3), data, "prior-v3.json")  # an earlier knowledge table
    with pytest.raises(InputError, match=r"names no 'hidden'"):
        recipe({"model": {"arch": older(7)["model"]["arch"]}})


def test_prior_train_with_a_bad_recipe_is_one_line_exit_2(tmp_path):
    import subprocess
    import sys

    bad = tmp_path / "bad.json"
    bad.write_text("{")
    for arg, said in ((bad, "bad.json"), (RECORDS / "prior-v1.json", "model.arch")):
        p = subprocess.run(
            [sys.executable, "-m", "tidyscene", "prior", "train", "--recipe", str(arg),
             "--out", str(tmp_path / "x.npz")],
            capture_output=True,
            text=True,
        )
        assert p.returncode == 2, p.stderr
        assert said in p.stderr and "Traceback" not in p.stderr
        assert len(p.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "x.npz").exists()
