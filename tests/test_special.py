"""tidyscene.special.erf gives scipy.special.erf's values to the bit: the prior's and MiniLM's
GELU use it in place of scipy's, and their numbers must not move."""

import numpy as np
import pytest
from scipy.special import erf as scipy_erf

from tidyscene.special import erf


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return (a.dtype == b.dtype and np.array_equal(a, b, equal_nan=True)
            and np.array_equal(np.signbit(a), np.signbit(b)))


@pytest.mark.parametrize("dist", ["wide", "normal", "inner", "float32"])
def test_erf_is_scipys_to_the_bit(dist):
    rng = np.random.default_rng(7)
    x = {"wide": lambda: rng.uniform(-30, 30, 500_000),
         "normal": lambda: rng.normal(0, 2, (500, 1000)),
         "inner": lambda: rng.uniform(-1.01, 1.01, 500_000),
         "float32": lambda: rng.normal(0, 3, 500_000).astype(np.float32)}[dist]()
    assert _same(erf(x), scipy_erf(x))


def test_erf_edges_are_scipys():
    x = np.array([0.0, -0.0, 1.0, -1.0, np.nextafter(1.0, 2.0), np.nextafter(1.0, 0.0), 8.0,
                  np.nextafter(8.0, 0.0), 26.6, 27.3, -27.3, 1e-300, 5e-324, np.inf, -np.inf,
                  np.nan])
    assert _same(erf(x), scipy_erf(x))
