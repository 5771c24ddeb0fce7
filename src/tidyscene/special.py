"""The error function in numpy, computed as ``scipy.special.erf`` computes it.

The prior's towers and the numpy MiniLM use the exact (erf) GELU. Importing ``scipy.special``
for it cost a quarter of a second of every run's start-up, more than the towers' arithmetic.
This is the same algorithm, term for term: Cephes' ``erf`` (``ndtr.c``, which scipy's erf is
for real arguments), a rational approximation on ``|x| <= 1`` and ``1 - erfc(x)`` above it,
with Cephes' coefficients and its Horner order (``polevl``, ``p1evl``), so the values are
scipy's to the bit (``tests/test_special.py`` compares them on millions of arguments).
"""

from __future__ import annotations

import numpy as np

# Cephes ndtr.c: erf on |x| <= 1 is x T(x^2) / U(x^2); erfc on 1 <= x < 8 is
# exp(-x^2) P(x) / Q(x) (U, Q: leading 1 implied)
_T = (9.60497373987051638749e0, 9.00260197203842689217e1, 2.23200534594684319226e3,
      7.00332514112805075473e3, 5.55923013010394962768e4)
_U = (3.35617141647503099647e1, 5.21357949780152679795e2, 4.59432382970980127987e3,
      2.26290000613890934246e4, 4.92673942608635921086e4)
_P = (2.46196981473530512524e-10, 5.64189564831068821977e-1, 7.46321056442269912687e0,
      4.86371970985681366614e1, 1.96520832956077098242e2, 5.26445194995477358631e2,
      9.34528527171957607540e2, 1.02755188689515710272e3, 5.57535335369399327526e2)
_Q = (1.32281951154744992508e1, 8.67072140885989742329e1, 3.54937778887819891062e2,
      9.75708501743205489753e2, 1.82390916687909736289e3, 2.24633760818710981792e3,
      1.65666309194161350182e3, 5.57535340817727675546e2)


def _polevl(x: np.ndarray, coef: tuple[float, ...]) -> np.ndarray:
    """Cephes' ``polevl``: Horner's rule from the leading coefficient (in place, the same
    roundings)."""
    out = x * coef[0]
    out += coef[1]
    for c in coef[2:]:
        out *= x
        out += c
    return out


def _p1evl(x: np.ndarray, coef: tuple[float, ...]) -> np.ndarray:
    """Cephes' ``p1evl``: :func:`_polevl` with a leading coefficient of 1 left out."""
    out = x + coef[0]
    for c in coef[1:]:
        out *= x
        out += c
    return out


#: arguments evaluated at a time: the dozen float64 temporaries of a block stay in the CPU's
#: cache (over a whole activation matrix of a MiniLM layer they did not, and the passes were
#: bound by memory)
BLOCK = 1 << 15


def erf(x) -> np.ndarray:
    """``scipy.special.erf(x)``: computed in float64, returned in ``x``'s float type (float32
    stays float32, as scipy's ``f->f`` loop returns it).

    Both of Cephes' branches are computed for every argument and the right one is kept
    (cheaper in numpy than selecting first). Above 8, where Cephes computes ``1 - erfc(x)``
    with its third approximation, erfc is below 1e-28, far under half an ulp of 1, so the
    difference is exactly 1."""
    arr = np.asarray(x)
    dtype = arr.dtype if arr.dtype in (np.float32, np.float16) else np.float64
    flat = arr.reshape(-1)
    out = np.empty(flat.shape, dtype=dtype)
    for i in range(0, len(flat), BLOCK):
        out[i:i + BLOCK] = _erf64(flat[i:i + BLOCK])
    return out.reshape(arr.shape)


def _erf64(x: np.ndarray) -> np.ndarray:
    a = np.abs(x, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        zz = a * a
        inner = a * _polevl(zz, _T)
        inner /= _p1evl(zz, _U)
        np.negative(zz, out=zz)
        outer = np.exp(zz, out=zz)  # exp(-x^2), as Cephes' erfc
        outer *= _polevl(a, _P)
        outer /= _p1evl(a, _Q)
        np.subtract(1.0, outer, out=outer)
    out = np.where(a <= 1.0, inner, np.where(a < 8.0, outer, 1.0))
    nan = np.isnan(a)
    if nan.any():
        out[nan] = np.nan
    return np.copysign(out, x, dtype=np.float64)
