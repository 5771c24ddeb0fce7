"""The numpy forward pass is the torch model's, and weight files fail loudly."""

from __future__ import annotations

import numpy as np
import pytest

from tidyscene.errors import InputError
from tidyscene.prior.model import load_model, save_model
from tidyscene.prior.train import TrainConfig, _export, _towers


def test_numpy_forward_equals_torch():
    import torch

    torch.manual_seed(3)
    cfg = TrainConfig(hidden=16, dim=8)
    obj, place = _towers(cfg)
    obj.eval()
    place.eval()
    rng = np.random.default_rng(0)
    eo = rng.standard_normal((5, 384)).astype(np.float32)
    er = rng.standard_normal((7, 384)).astype(np.float32)
    ec = rng.standard_normal((7, 384)).astype(np.float32)
    with torch.no_grad():
        want = (obj(torch.from_numpy(eo)) @ place(torch.from_numpy(np.c_[er, ec])).T).numpy()
    from tidyscene.prior.model import PriorModel

    arrays = {k: v.astype(np.float64) for k, v in _export(obj, place).items()}
    got = PriorModel(arrays, {}).logit_matrix(eo, er, ec)
    np.testing.assert_allclose(got, want, rtol=1e-4, atol=1e-5)


def test_save_load_round_trip(tmp_path):
    rng = np.random.default_rng(0)
    arrays = {
        f"{t}.{n}": rng.standard_normal(s).astype(np.float32)
        for t, n_in in (("obj", 384), ("place", 768))
        for n, s in (("w1", (4, n_in)), ("b1", (4,)), ("w2", (2, 4)), ("b2", (2,)))
    }
    f = tmp_path / "p.npz"
    save_model(f, arrays, {"arch": "x"})
    m = load_model(f)
    assert m.config == {"arch": "x"}
    for k, v in arrays.items():
        np.testing.assert_array_equal(m.arrays[k], v)


def test_weights_are_stored_not_deflated(tmp_path):
    """Every process that loads the prior would inflate a deflated file again."""
    import zipfile

    from tidyscene.prior.model import DEFAULT_WEIGHTS

    f = tmp_path / "p.npz"
    save_model(f, {"obj.w1": np.ones((2, 3), dtype=np.float32)}, {"arch": "x"})
    for path in (f, DEFAULT_WEIGHTS):
        with zipfile.ZipFile(path) as z:
            assert {i.compress_type for i in z.infolist()} == {zipfile.ZIP_STORED}, path


def test_bad_weights_files(tmp_path):
    with pytest.raises(InputError, match="no such prior weights"):
        load_model(tmp_path / "missing.npz")
    junk = tmp_path / "junk.npz"
    junk.write_bytes(b"not a zip")
    with pytest.raises(InputError, match="not a prior weights file"):
        load_model(junk)
