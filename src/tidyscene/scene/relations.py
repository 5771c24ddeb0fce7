"""Geometric relations (near / on / support) inferred from oriented boxes.

The rules follow Li, Yu, She et al. (2024), "LLM-enhanced Scene Graph Learning for Household
Rearrangement", with one reading made explicit:

* **on / support by contact.** B is on A (A supports B) when the footprints overlap by more than
  ``on_overlap`` (0.8), the boxes do not interpenetrate (3D IoU == 0) and the gap between A's top
  and B's bottom is below ``on_gap`` (0.2 m). The paper calls the footprint test "2D IoU > 0.8";
  taken literally a mug could never be on a table (a tiny footprint over a big one has an IoU
  near 0). We therefore measure the overlap **relative to the smaller footprint**
  (intersection / min(area A, area B)): a mug wholly over a table scores 1, a tray laid across
  a stool scores 1, two side-by-side shelves barely touching score ~0. For two footprints of the
  same size this equals the paper's IoU ordering (both are 1 for identical footprints).
* **support by containment.** A also supports B when A's box holds more than ``contain`` (0.8)
  of B's volume and A is the larger box (so two equal boxes never hold each other).
* **near.** The closest distance between the two boxes is below ``near_threshold``. Pairs
  already linked by on/support are not also marked near: the prompt sentence would say the same
  thing twice.
* **reduction.** Stacks and nests would otherwise produce shortcut edges (the top book of a
  stack is also within 0.2 m of the table; a box in a drawer in a cabinet is also in the
  cabinet). An edge B-on-A is dropped when B is on some C that is itself on A, so each object
  points at the surface or container it actually touches.

Everything is exact for yaw-only boxes (the model's convention): a box is a prism over its
rotated footprint rectangle, so intersection volume = footprint intersection area x vertical
overlap, and box distance = sqrt(footprint distance^2 + vertical gap^2). Footprint intersections
are computed exactly by collecting clipped vertices (corners inside the other rectangle and
edge/edge crossings) and taking the convex hull's area; all of it is vectorised over candidate
pairs found by a k-d tree broad phase, so 2,000 objects take well under a second
(``benchmarks/bench_relations.py``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tidyscene.scene.model import Relation, SceneGraph, SceneObject

#: metres between two boxes below which they are ``near`` (every importer and command)
NEAR_DISTANCE = 1.0

_EPS = 1e-9
#: How far boxes may interpenetrate vertically (metres) and still count as touching. Only
#: absorbs floating-point noise; real interpenetration breaks the paper's "3D IoU == 0".
TOUCH_TOL = 1e-6


@dataclass(frozen=True)
class BoxArrays:
    """Boxes of ``ids`` as arrays: centers (N, 3), extents (N, 3), yaw (N,)."""

    ids: list[str]
    center: np.ndarray
    extent: np.ndarray
    yaw: np.ndarray

    @classmethod
    def from_objects(cls, objects: Sequence[SceneObject]) -> BoxArrays:
        """Objects without a box are left out: no geometry, no geometric relations."""
        with_box = [o for o in objects if o.box is not None]
        n = len(with_box)
        center = np.zeros((n, 3))
        extent = np.zeros((n, 3))
        yaw = np.zeros(n)
        for i, o in enumerate(with_box):
            center[i] = o.box.center
            extent[i] = o.box.extent
            yaw[i] = o.box.yaw
        return cls([o.id for o in with_box], center, extent, yaw)

    def __len__(self) -> int:
        return len(self.ids)

    @property
    def bottom(self) -> np.ndarray:
        return self.center[:, 2] - self.extent[:, 2] / 2

    @property
    def top(self) -> np.ndarray:
        return self.center[:, 2] + self.extent[:, 2] / 2

    @property
    def area(self) -> np.ndarray:
        return self.extent[:, 0] * self.extent[:, 1]

    @property
    def volume(self) -> np.ndarray:
        return self.extent[:, 0] * self.extent[:, 1] * self.extent[:, 2]

    def corners(self) -> np.ndarray:
        """Footprint corners (N, 4, 2), counter-clockwise."""
        hx = self.extent[:, 0] / 2
        hy = self.extent[:, 1] / 2
        local = np.stack(
            [np.stack([hx, hy], -1), np.stack([-hx, hy], -1),
             np.stack([-hx, -hy], -1), np.stack([hx, -hy], -1)], axis=1)
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        rot = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], axis=1)  # (N, 2, 2)
        return np.einsum("nij,nkj->nki", rot, local) + self.center[:, None, :2]


# ---- pairwise geometry on index arrays i, j (vectorised over pairs) -------------------------


def _axes(yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([c, s], -1), np.stack([-s, c], -1)


def _inside(
    points: np.ndarray, center: np.ndarray, yaw: np.ndarray, half: np.ndarray
) -> np.ndarray:
    """points (M, K, 2) inside the rectangles (M,) -- with a small tolerance for shared edges."""
    u, v = _axes(yaw)
    d = points - center[:, None, :]
    lu = np.abs(np.einsum("mkd,md->mk", d, u))
    lv = np.abs(np.einsum("mkd,md->mk", d, v))
    tol = 1e-9
    return (lu <= half[:, None, 0] + tol) & (lv <= half[:, None, 1] + tol)


def footprint_intersection(b: BoxArrays, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Exact area of footprint(i) ∩ footprint(j) for each pair.

    The intersection of two convex polygons is the convex polygon whose vertices are the corners
    of each inside the other plus the edge/edge crossings. We gather those (at most 24) points
    per pair with a validity mask, sort valid ones by angle about their mean and apply the
    shoelace formula; invalid slots are filled with the first valid point so they add no area.
    """
    m = len(i)
    if m == 0:
        return np.zeros(0)
    corners = b.corners()
    ci, cj = corners[i], corners[j]  # (M, 4, 2)
    half = b.extent[:, :2] / 2
    in_i = _inside(cj, b.center[i, :2], b.yaw[i], half[i])  # corners of j inside i
    in_j = _inside(ci, b.center[j, :2], b.yaw[j], half[j])
    # edge/edge crossings: edges p + t r (of i) and q + u s (of j)
    p = ci[:, :, None, :]
    r = (np.roll(ci, -1, axis=1) - ci)[:, :, None, :]
    q = cj[:, None, :, :]
    s = (np.roll(cj, -1, axis=1) - cj)[:, None, :, :]
    rxs = r[..., 0] * s[..., 1] - r[..., 1] * s[..., 0]
    qp = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qp[..., 0] * s[..., 1] - qp[..., 1] * s[..., 0]) / rxs
        uu = (qp[..., 0] * r[..., 1] - qp[..., 1] * r[..., 0]) / rxs
    ok = (np.abs(rxs) > 1e-12) & (t >= -1e-9) & (t <= 1 + 1e-9) & (uu >= -1e-9) & (uu <= 1 + 1e-9)
    t = np.where(ok, t, 0.0)
    cross = (p + t[..., None] * r).reshape(m, 16, 2)
    ok = ok.reshape(m, 16)
    pts = np.concatenate([ci, cj, cross], axis=1)  # (M, 24, 2)
    valid = np.concatenate([in_j, in_i, ok], axis=1)
    count = valid.sum(1)
    mean = np.where(valid[..., None], pts, 0.0).sum(1) / np.maximum(count, 1)[:, None]
    ang = np.arctan2(pts[..., 1] - mean[:, None, 1], pts[..., 0] - mean[:, None, 0])
    ang = np.where(valid, ang, np.inf)
    order = np.argsort(ang, axis=1, kind="stable")
    sp = np.take_along_axis(pts, order[..., None], axis=1)
    sv = np.take_along_axis(valid, order, axis=1)
    sp = np.where(sv[..., None], sp, sp[:, :1, :])
    nxt = np.roll(sp, -1, axis=1)
    area = 0.5 * np.abs((sp[..., 0] * nxt[..., 1] - nxt[..., 0] * sp[..., 1]).sum(1))
    return np.where(count >= 3, area, 0.0)


def _point_segment_dist(pts: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """pts (M, 4, 2) against segments a->b (M, 4, 2): (M, 4 points, 4 segments) distances."""
    ab = (b - a)[:, None, :, :]
    ap = pts[:, :, None, :] - a[:, None, :, :]
    den = (ab ** 2).sum(-1)
    t = np.where(den > 0, (ap * ab).sum(-1) / np.where(den > 0, den, 1), 0.0)
    t = np.clip(t, 0, 1)
    d = ap - t[..., None] * ab
    return np.sqrt((d ** 2).sum(-1))


def footprint_distance(b: BoxArrays, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Closest distance between footprints (0 when they overlap or touch)."""
    if len(i) == 0:
        return np.zeros(0)
    half = b.extent[:, :2] / 2
    ui, vi = _axes(b.yaw[i])
    uj, vj = _axes(b.yaw[j])
    d = b.center[j, :2] - b.center[i, :2]
    hi, hj = half[i], half[j]
    separated = np.zeros(len(i), dtype=bool)
    for n in (ui, vi, uj, vj):  # separating-axis test
        ri = hi[:, 0] * np.abs((ui * n).sum(1)) + hi[:, 1] * np.abs((vi * n).sum(1))
        rj = hj[:, 0] * np.abs((uj * n).sum(1)) + hj[:, 1] * np.abs((vj * n).sum(1))
        separated |= np.abs((d * n).sum(1)) > ri + rj
    corners = b.corners()
    ci, cj = corners[i], corners[j]
    di = _point_segment_dist(ci, cj, np.roll(cj, -1, axis=1)).min(axis=(1, 2))
    dj = _point_segment_dist(cj, ci, np.roll(ci, -1, axis=1)).min(axis=(1, 2))
    return np.where(separated, np.minimum(di, dj), 0.0)


def vertical_gap(b: BoxArrays, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Distance between the z intervals (0 when they overlap)."""
    return np.maximum(0.0, np.maximum(b.bottom[i] - b.top[j], b.bottom[j] - b.top[i]))


def box_distance(b: BoxArrays, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Exact closest distance between yaw-only boxes: prisms, so the distance splits by axis."""
    return np.hypot(footprint_distance(b, i, j), vertical_gap(b, i, j))


def distance_matrix(b: BoxArrays) -> np.ndarray:
    """All-pairs box distances (N, N); for small sets such as one room's objects."""
    n = len(b)
    out = np.zeros((n, n))
    if n < 2:
        return out
    i, j = np.triu_indices(n, 1)
    d = box_distance(b, i, j)
    out[i, j] = d
    out[j, i] = d
    return out


def _radius(b: BoxArrays) -> np.ndarray:
    """Radius of each footprint's bounding circle."""
    return np.hypot(b.extent[:, 0], b.extent[:, 1]) / 2


#: up to this many boxes the broad phase compares every pair at once in numpy (an n x n array of
#: 8 MB at most), which is quicker than importing scipy.spatial (about 0.1-0.2 s, more than a
#: Housekeep house's whole broad phase); larger houses use the k-d tree
DENSE_MAX = 1024


def _candidates(b: BoxArrays, reach: float) -> tuple[np.ndarray, np.ndarray]:
    """Pairs (i < j) whose footprint bounding circles come within ``reach`` of each other,
    sorted by (i, j).

    Each box asks for centres within its own radius plus the largest radius plus ``reach``,
    which is never less than the pair's true bound, so no pair that could touch or be near is
    missed; every caller then tests the survivors exactly, so which extra pairs the search lets
    through never changes a result. Small sets compare all pairs (:data:`DENSE_MAX`), larger
    ones use a k-d tree over footprint centres.
    """
    n = len(b)
    if n < 2:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty
    radius = _radius(b)
    xy = b.center[:, :2]
    bound = radius + radius.max() + reach + 1e-9
    if n <= DENSE_MAX:
        d = np.hypot(xy[:, None, 0] - xy[None, :, 0], xy[:, None, 1] - xy[None, :, 1])
        # row-major order: already sorted by (i, j)
        i, j = np.nonzero(np.triu(d <= bound[:, None], 1))
        return i.astype(np.int64), j.astype(np.int64)
    from scipy.spatial import cKDTree

    hits = cKDTree(xy).query_ball_point(xy, r=bound, return_sorted=False)
    lens = np.fromiter((len(h) for h in hits), dtype=np.int64, count=n)
    i = np.repeat(np.arange(n, dtype=np.int64), lens)
    j = np.fromiter((k for h in hits for k in h), dtype=np.int64, count=int(lens.sum()))
    keep = i < j
    i, j = i[keep], j[keep]
    order = np.lexsort((j, i))
    return i[order], j[order]


def near_pairs(b: BoxArrays, threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """Unordered pairs (i < j) whose boxes are closer than ``threshold``.

    Broad phase: footprint bounding circles and z intervals must come within the threshold;
    exact distances are computed only for the survivors.
    """
    i, j = _candidates(b, threshold)
    if len(i) == 0:
        return i, j
    radius = _radius(b)
    cd = np.hypot(*(b.center[j, :2] - b.center[i, :2]).T)
    keep = (cd - radius[i] - radius[j] < threshold) & (vertical_gap(b, i, j) < threshold)
    i, j = i[keep], j[keep]
    d = box_distance(b, i, j)
    keep = d < threshold
    return i[keep], j[keep]


def support_pairs(
    b: BoxArrays, on_overlap: float = 0.8, on_gap: float = 0.2, contain: float = 0.8
) -> list[tuple[int, int]]:
    """Ordered pairs (upper, lower): ``upper`` is on/in ``lower``; reduced (see module doc)."""
    i, j = _candidates(b, 0.0)
    if len(i) == 0:
        return []
    # broad phase: footprint axis-aligned bounding boxes overlap
    c, s = np.abs(np.cos(b.yaw)), np.abs(np.sin(b.yaw))
    ax = (c * b.extent[:, 0] + s * b.extent[:, 1]) / 2
    ay = (s * b.extent[:, 0] + c * b.extent[:, 1]) / 2
    dx = np.abs(b.center[i, 0] - b.center[j, 0])
    dy = np.abs(b.center[i, 1] - b.center[j, 1])
    keep = (dx < ax[i] + ax[j]) & (dy < ay[i] + ay[j])
    i, j = i[keep], j[keep]
    inter = footprint_intersection(b, i, j)
    keep = inter > _EPS
    i, j, inter = i[keep], j[keep], inter[keep]
    area, vol, top, bot = b.area, b.volume, b.top, b.bottom
    zover = np.minimum(top[i], top[j]) - np.maximum(bot[i], bot[j])
    inter3 = inter * np.maximum(zover, 0.0)
    ratio = inter / np.maximum(np.minimum(area[i], area[j]), _EPS)
    edges: set[tuple[int, int]] = set()
    # contact: for each orientation (upper u on lower l)
    for u, lo in ((j, i), (i, j)):
        gap = bot[u] - top[lo]
        hit = (ratio > on_overlap) & (zover <= TOUCH_TOL) & (gap >= -TOUCH_TOL) & (gap < on_gap)
        hit &= b.center[u, 2] > b.center[lo, 2]
        edges.update(zip(u[hit].tolist(), lo[hit].tolist(), strict=True))
        # containment: lower-index role here means "holder" = lo, "held" = u
        held = np.where(vol[u] > 0, inter3 / np.where(vol[u] > 0, vol[u], 1), 0.0)
        hit = (held > contain) & (vol[lo] > vol[u])
        edges.update(zip(u[hit].tolist(), lo[hit].tolist(), strict=True))
    return _reduce(edges)


def _reduce(edges: set[tuple[int, int]]) -> list[tuple[int, int]]:
    """Drop b-on-a when b is on some c that is on a (one-step transitive reduction)."""
    below: dict[int, set[int]] = {}
    for u, lo in edges:
        below.setdefault(u, set()).add(lo)
    out = []
    for u, lo in edges:
        if any(lo in below.get(c, ()) for c in below[u] if c != lo):
            continue
        out.append((u, lo))
    return sorted(out)


def infer_relations(
    objects: Sequence[SceneObject],
    near_threshold: float = NEAR_DISTANCE,
    *,
    on_overlap: float = 0.8,
    on_gap: float = 0.2,
    contain: float = 0.8,
) -> list[Relation]:
    """near / on / support relations from the objects' boxes, both halves of each pair.

    Order is deterministic: on/support pairs by (upper, lower) input order, then near pairs.
    """
    b = BoxArrays.from_objects(objects)
    ids = b.ids
    rels: list[Relation] = []
    linked: set[tuple[int, int]] = set()
    for u, lo in support_pairs(b, on_overlap=on_overlap, on_gap=on_gap, contain=contain):
        rels.append(Relation(kind="on", source=ids[u], target=ids[lo]))
        rels.append(Relation(kind="support", source=ids[lo], target=ids[u]))
        linked.add((min(u, lo), max(u, lo)))
    ni, nj = near_pairs(b, near_threshold)
    for a, c in zip(ni.tolist(), nj.tolist(), strict=True):
        if (a, c) in linked:
            continue
        rels.append(Relation(kind="near", source=ids[a], target=ids[c]))
        rels.append(Relation(kind="near", source=ids[c], target=ids[a]))
    return rels


def relate(g: SceneGraph, near_threshold: float = NEAR_DISTANCE) -> SceneGraph:
    """``g`` with its near / on / support relations derived from the boxes.

    The geometric relations between objects that both have a box are replaced by the inferred
    ones; relations touching an object without a box (nothing to infer from) and every
    ``semantic`` edge are kept as they were.
    """
    boxed = {o.id for o in g.objects if o.box is not None}
    kept = [
        r
        for r in g.relations
        if r.kind == "semantic" or not (r.source in boxed and r.target in boxed)
    ]
    inferred = infer_relations(g.objects, near_threshold)
    have = {(r.kind, r.source, r.target) for r in kept}
    new = [r for r in inferred if (r.kind, r.source, r.target) not in have]
    return g.model_copy(update={"relations": [*kept, *new]})
