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
# exp(-x^2) P(x) / Q(x), and on x >= 8 exp(-x^2) R(x) / S(x) (U, Q, S: leading 1 implied)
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
_R = (5.64189583547755073984e-1, 1.27536670759978104416e0, 5.01905042251180477414e0,
      6.16021097993053585195e0, 7.40974269950448939160e0, 2.97886665372100240670e0)
_S = (2.26052863220117276590e0, 9.39603524938001434673e0, 1.20489539808096656605e1,
      1.70814450747565897222e1, 9.60896809063285878198e0, 3.36907645100081516050e0)
#: Cephes' MAXLOG: exp(-x^2) underflows below -MAXLOG and erfc is 0
_MAXLOG = 7.09782712893383996843e2


def _polevl(x: np.ndarray, coef: tuple[float, ...]) -> np.ndarray:
    out = np.full_like(x, coef[0])
    for c in coef[1:]:
        out = out * x + c
    return out


def _p1evl(x: np.ndarray, coef: tuple[float, ...]) -> np.ndarray:
    out = x + coef[0]
    for c in coef[1:]:
        out = out * x + c
    return out


def erf(x) -> np.ndarray:
    """``scipy.special.erf(x)``: computed in float64, returned in ``x``'s float type (float32
    stays float32, as scipy's ``f->f`` loop returns it)."""
    arr = np.asarray(x)
    dtype = arr.dtype if arr.dtype in (np.float32, np.float16) else np.float64
    x64 = arr.astype(np.float64)
    a = np.abs(x64)
    out = np.empty_like(x64)
    inner = a <= 1.0
    z = a[inner]
    zz = z * z
    out[inner] = z * _polevl(zz, _T) / _p1evl(zz, _U)
    outer = ~inner & ~np.isnan(a)
    b = a[outer]
    with np.errstate(over="ignore", invalid="ignore"):
        e = np.exp(-b * b)
        mid = b < 8.0
        y = (e * np.where(mid, _polevl(b, _P), _polevl(b, _R))
             / np.where(mid, _p1evl(b, _Q), _p1evl(b, _S)))
    y[-b * b < -_MAXLOG] = 0.0
    out[outer] = 1.0 - y
    out[np.isnan(a)] = np.nan
    return np.copysign(out, x64).astype(dtype, copy=False)
