"""Free-space packing: where on a receptacle's surface an object fits, best spots first.

The planner (:mod:`tidyscene.sim.planning`) asks :func:`free_spots` for candidate centres on a
target's top (or a container's floor) and keeps the first one the arm can reach. The raster's
resolution and the gaps it keeps are :class:`~tidyscene.sim.params.SimParams` fields.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tidyscene.sim.params import PARAMS, SimParams
from tidyscene.sim.world import Placed


def _cells(length: float, res: float) -> int:
    """How many raster cells of size ``res`` cover ``length`` (rounding error aside)."""
    return int(math.ceil(length / res - 1e-3))


def free_spots(target: Placed, half: np.ndarray,
               occupied: list[tuple[np.ndarray, np.ndarray, float]],
               limit: int | None = None, headroom: float = 0.0,
               overhang: bool = False, params: SimParams = PARAMS
               ) -> list[tuple[np.ndarray, float]]:
    """Where on ``target`` an object of footprint half sizes ``half`` fits, best first:
    (centre xy, yaw relative to the target: 0 or pi/2).

    The surface (a top, or a container's floor inside its panels; ``edge_gap`` is kept from an
    open top's edges, ``panel_gap`` from a container's sides) is rasterised at ``pack_res``;
    every footprint in ``occupied`` (rotated rectangles, grown by ``pack_gap``) blocks its
    cells. A centre is free for one of
    the two orientations square to the target when the object's whole rectangle covers free
    cells only (summed-area table). Free centres are ranked by how much of the rectangle's
    rim touches something -- an edge, a panel or a neighbour -- so objects pack against one
    another and leave the open area in one piece (the classic touching-perimeter rule of
    rectangle packing), then by nearness to the middle; near-duplicates within 5 cm are
    dropped, so the list spreads over the surface. Parts of the surface under a lower ceiling
    (``target.low``: under a shelf board) are blocked when they have less than ``headroom``
    above the surface (the object and the hand over it).

    ``overhang`` (open tops only: a shelf shallower than the object): the object may stick out
    over an edge by up to ``params.overhang`` of its own length along that axis, so at least
    half of it stands on the top and its centre is well inside; no edge gap is kept then.
    """
    res, hang = params.pack_res, params.overhang
    limit = params.pack_spots if limit is None else limit
    overhang = overhang and target.opening is None
    r = _raster(target, half, occupied, headroom, overhang, params)
    if r is None:
        return []
    nu, nv, pad, e = r.nu, r.nv, r.pad, r.edge
    found = []  # (score, distance from the middle, u, v, turn)
    for turn, (eu, ev) in ((0.0, (half[0], half[1])), (math.pi / 2, (half[1], half[0]))):
        ku, kv = _cells(2 * eu, res), _cells(2 * ev, res)
        if ku > nu or kv > nv:
            continue
        # how far past the edges this orientation may stick out (cells; 0 without overhang)
        ou = pad - int(hang * 2 * eu / res) if overhang else 0
        ov = pad - int(hang * 2 * ev / res) if overhang else 0
        ou, ov = max(ou, 0), max(ov, 0)
        r0, c0 = np.meshgrid(np.arange(1 + ov, nv - kv + 2 - ov),
                             np.arange(1 + ou, nu - ku + 2 - ou), indexing="ij")
        r0, c0 = r0.ravel(), c0.ravel()
        free = _window(r.table, r0, c0, kv, ku) == 0
        if overhang:  # the ones wholly on the surface (edge gap kept) were offered before
            inside = ((c0 - 1 >= pad + e) & (c0 - 1 + ku <= nu - pad - e)
                      & (r0 - 1 >= pad + e) & (r0 - 1 + kv <= nv - pad - e))
            free &= ~inside
        r0, c0 = r0[free], c0[free]
        if len(r0) == 0:
            continue
        rim = _window(r.table, r0 - 1, c0 - 1, kv + 2, ku + 2) / (2 * (ku + kv) + 4)
        u = r.u0 + (c0 - 1 + ku / 2) * res
        v = r.v0 + (r0 - 1 + kv / 2) * res
        mid = np.hypot(u - r.mid[0], v - r.mid[1])
        found.append(np.stack([rim, mid, u, v, np.full(len(u), turn)], -1))
    if not found:
        return []
    c, s = math.cos(target.yaw), math.sin(target.yaw)
    rot = np.array([[c, -s], [s, c]])
    return [(target.center[:2] + rot @ k[2:4], float(k[4]))
            for k in _spread(np.concatenate(found), limit)]


@dataclass(frozen=True)
class _Raster:
    """The surface's free-space raster: ``table`` is the summed-area table of its blocked
    cells (padded by one blocked cell all round), ``u0``/``v0`` its corner in the target's
    frame, ``nu``/``nv`` its size in cells, ``pad`` the cells it reaches past the edges (for
    overhang), ``edge`` the edge or panel gap in cells and ``mid`` the surface's middle."""

    table: np.ndarray
    u0: float
    v0: float
    nu: int
    nv: int
    pad: int
    edge: int
    mid: tuple[float, float]


def _raster(target: Placed, half: np.ndarray,
            occupied: list[tuple[np.ndarray, np.ndarray, float]], headroom: float,
            overhang: bool, params: SimParams) -> _Raster | None:
    """Rasterise ``target``'s surface and block what :func:`free_spots` keeps clear."""
    res, gap = params.pack_res, params.pack_gap
    u0, u1, v0, v1 = target.inner
    nu, nv = int((u1 - u0) / res + 1e-3), int((v1 - v0) / res + 1e-3)
    if nu < 1 or nv < 1:
        return None
    mid = ((u0 + u1) / 2, (v0 + v1) / 2)
    # overhang: the raster reaches past the edges by the most any orientation may stick out
    pad = int(params.overhang * 2 * float(max(half[0], half[1])) / res) if overhang else 0
    u0, v0, nu, nv = u0 - pad * res, v0 - pad * res, nu + 2 * pad, nv + 2 * pad
    us = u0 + (np.arange(nu) + 0.5) * res
    vs = v0 + (np.arange(nv) + 0.5) * res
    uu, vv = np.meshgrid(us, vs)  # (nv, nu)
    blocked = np.zeros((nv, nu), bool)
    # an open top's edges, a container's panels (not its open front)
    e = _cells(params.edge_gap if target.opening is None else params.panel_gap, res)
    c, s = math.cos(target.yaw), math.sin(target.yaw)
    sides = {"-v": blocked[:e], "+v": blocked[-e:], "-u": blocked[:, :e], "+u": blocked[:, -e:]}
    if target.opening is not None:
        fu = c * target.opening[0] + s * target.opening[1]
        fv = -s * target.opening[0] + c * target.opening[1]
        sides.pop(("+" if (fu if abs(fu) > abs(fv) else fv) > 0 else "-")
                  + ("u" if abs(fu) > abs(fv) else "v"))
    if not overhang:
        for side in sides.values():
            side[...] = True
    for (a0, a1, b0, b1), ceiling in target.low:
        if ceiling - target.put_z < headroom:
            blocked |= (uu > a0 - res) & (uu < a1 + res) & (vv > b0 - res) \
                & (vv < b1 + res)
    for oc, oh, oyaw in occupied:
        d = np.asarray(oc, float)[:2] - target.center[:2]
        lu, lv = c * d[0] + s * d[1], -s * d[0] + c * d[1]
        cr, sr = math.cos(oyaw - target.yaw), math.sin(oyaw - target.yaw)
        du, dv = uu - lu, vv - lv
        blocked |= ((np.abs(du * cr + dv * sr) <= oh[0] + gap + res / 2)
                    & (np.abs(-du * sr + dv * cr) <= oh[1] + gap + res / 2))
    padded = np.pad(blocked, 1, constant_values=True).astype(np.int32)
    table = np.pad(padded.cumsum(0).cumsum(1), ((1, 0), (1, 0)))
    return _Raster(table, u0, v0, nu, nv, pad, e, mid)


def _window(table: np.ndarray, r0: np.ndarray, c0: np.ndarray, h: int, w: int) -> np.ndarray:
    """How many blocked cells each ``h`` x ``w`` window at (``r0``, ``c0``) covers."""
    return table[r0 + h, c0 + w] - table[r0, c0 + w] - table[r0 + h, c0] + table[r0, c0]


def _spread(cand: np.ndarray, limit: int) -> list[np.ndarray]:
    """Candidates (rim score, distance from the middle, u, v, turn) best first, at most
    ``limit``, each 5 cm or more from a better one of the same turn."""
    cand = cand[np.lexsort((cand[:, 1], -np.round(cand[:, 0], 3)))]
    kept: list[np.ndarray] = []
    while len(cand) and len(kept) < limit:  # the best left, then drop its near-duplicates
        best = cand[0]
        kept.append(best)
        near = (np.hypot(cand[:, 2] - best[2], cand[:, 3] - best[3]) < 0.05) \
            & (cand[:, 4] == best[4])
        cand = cand[~near]
    return kept
