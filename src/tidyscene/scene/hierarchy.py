"""Object -> area -> room hierarchy: areas by spectral clustering of each room's objects.

Following Li, Yu, She et al. (2024): in every room, objects are joined when their boxes come
closer than 2 m (adjacency 1, else 0); the number of areas is the position of the largest gap
between consecutive eigenvalues of the normalised Laplacian (sorted ascending, the gap after
the k-th eigenvalue votes for k areas); objects are grouped by k-means on the first k
eigenvectors (rows normalised, as in Ng, Jordan & Weiss 2001).

Choices the paper leaves open, fixed here so results are reproducible:

* the number of areas is never below the number of connected components of the adjacency
  graph: two groups with no link between them are two areas even when the eigengap is flat
  (e.g. two isolated objects, eigenvalues [0, 0]);
* ties in the eigengap go to the smaller k; k-means uses a fixed seed and several starts;
* areas are numbered by their first member in the room's object order, so the same graph
  always gives the same ids (``kitchen_0/area_0``, ``kitchen_0/area_1``, ...);
* objects without a box or a room take no part (no geometry to cluster by).

Big rooms (a warehouse, a scan of a hall: more than :data:`DENSE_MAX` objects) are bounded so
they cannot cost n^2 memory or n^3 time: adjacency comes from the k-d-tree pair search as a
sparse matrix (never an all-pairs distance matrix), each connected component is clustered on
its own (components are areas of their own anyway, see above), and a component above
``DENSE_MAX`` gets only its :data:`MAX_K` + 1 smallest eigenpairs (sparse shift-invert Lanczos),
so it splits into at most ``MAX_K`` areas. Rooms up to ``DENSE_MAX`` objects are clustered
exactly as described first, with the same results as before.

Rooms up to ``DENSE_MAX`` objects (every room of a Housekeep house) need nothing but numpy: a
dense adjacency, numpy's symmetric eigensolver and a breadth-first search for the components.
SciPy (its sparse matrices, graph routines and Lanczos solver) is imported only for a bigger
room: importing it costs about half a second, more than clustering a whole house, and every
process that tidies a scene (each benchmark worker's first episode) would pay it. numpy's
solver (LAPACK ``syevd``) and SciPy's (``syevr``) agree to rounding; k-means only falls
otherwise where the exact embedding ties (objects the graph cannot tell apart, a repeated
eigenvalue), and then either grouping is as good (docs/history.md: what was compared).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import numpy as np

from tidyscene.blas import one_blas_thread
from tidyscene.scene.model import Area, SceneGraph, SceneObject
from tidyscene.scene.relations import BoxArrays, near_pairs

ADJACENCY_DISTANCE = 2.0
#: Rooms (and, in bigger rooms, components) up to this size use the exact dense eigensolver.
DENSE_MAX = 400
#: The most areas a component larger than DENSE_MAX is split into.
MAX_K = 32


def _is_sparse(adj: Any) -> bool:
    """A SciPy sparse matrix (only a big room's adjacency is one; see the module's text)."""
    return not isinstance(adj, np.ndarray) and hasattr(adj, "toarray")


def _dense(adj) -> np.ndarray:
    return adj.toarray() if _is_sparse(adj) else np.asarray(adj, dtype=float)


def connected_components(adj: np.ndarray) -> tuple[int, np.ndarray]:
    """Components of the undirected graph ``adj != 0`` (dense): their number and each node's
    component, numbered in the order of their first node (as SciPy's ``connected_components``
    numbers them). A breadth-first search, one matrix row test per step: rooms have tens of
    objects, at most ``DENSE_MAX``."""
    linked = np.asarray(adj) != 0
    linked = linked | linked.T
    n = len(linked)
    comp = np.full(n, -1, dtype=np.int32)
    count = 0
    for start in range(n):
        if comp[start] >= 0:
            continue
        seen = np.zeros(n, dtype=bool)
        seen[start] = True
        frontier = seen.copy()
        while frontier.any():
            frontier = linked[frontier].any(0) & ~seen
            seen |= frontier
        comp[seen] = count
        count += 1
    return count, comp


def normalised_laplacian(adj):
    """I - D^-1/2 A D^-1/2; isolated nodes get a 0 row so each component adds a 0 eigenvalue.

    Sparse in, sparse out (CSR); dense in, dense out.
    """
    if _is_sparse(adj):
        from scipy import sparse

        a = sparse.csr_matrix(adj, dtype=float)
        deg = np.asarray(a.sum(1)).ravel()
        inv = np.where(deg > 0, 1.0 / np.sqrt(np.where(deg > 0, deg, 1.0)), 0.0)
        d = sparse.diags(inv)
        return (sparse.diags((deg > 0).astype(float)) - d @ a @ d).tocsr()
    deg = adj.sum(1)
    inv = np.where(deg > 0, 1.0 / np.sqrt(np.where(deg > 0, deg, 1.0)), 0.0)
    lap = -inv[:, None] * adj * inv[None, :]
    lap[np.diag_indices_from(lap)] += (deg > 0).astype(float)
    return lap


def eigengap_count(adj) -> int:
    """Number of clusters: argmax eigengap of the normalised Laplacian, >= #components."""
    n = adj.shape[0]
    if n <= 1:
        return n
    if n > DENSE_MAX:
        return int(_sparse_labels(adj, k=None, seed=0).max()) + 1
    adj = _dense(adj)
    vals = np.sort(np.linalg.eigvalsh(normalised_laplacian(adj)))
    gaps = np.diff(vals)
    k = int(np.argmax(gaps)) + 1  # gap after the k-th eigenvalue
    ncomp, _ = connected_components(adj > 0)
    return max(k, int(ncomp))


def _first_appearance(raw) -> np.ndarray:
    mapping: dict[int, int] = {}
    for lab in np.asarray(raw).tolist():
        mapping.setdefault(lab, len(mapping))
    return np.array([mapping[lab] for lab in np.asarray(raw).tolist()], dtype=int)


#: k-means restarts (best inertia kept) and Lloyd iterations per restart
N_INIT = 10
KMEANS_ITER = 100


def _kmeans(emb: np.ndarray, k: int, seed: int) -> np.ndarray:
    """k-means on the row-normalised embedding: k-means++ starts, the lowest inertia wins.

    A few lines of numpy rather than scikit-learn's KMeans (the same algorithm): its fixed
    per-call cost, paid once per room, was most of a 10k-object house's time; rooms have
    tens of objects, where these loops take microseconds.
    """
    x = _unit_rows(emb)
    rng = np.random.default_rng(seed)
    state = rng.bit_generator.state
    seeds = _plusplus_starts(x, k, rng, N_INIT)
    if seeds is None:  # a start ran out of distinct points: each start on its own, as before
        rng.bit_generator.state = state
    return _lowest_inertia(_lloyd(x, seeds[s] if seeds is not None else _plusplus(x, k, rng))
                           for s in range(N_INIT))


def _lowest_inertia(starts: Iterable[tuple[np.ndarray, float]]) -> np.ndarray:
    """The labels of the start with the lowest inertia, the first among near-equals: a later
    start must be lower by more than 1e-12, so rounding never picks. ``starts`` is consumed
    in order (a generator keeps :func:`_kmeans`'s random draws in their order)."""
    best, best_inertia = None, np.inf
    for lab, inertia in starts:
        if inertia < best_inertia - 1e-12:
            best, best_inertia = lab, inertia
    return best


def _sq_dist(x: np.ndarray, c: np.ndarray, xx: np.ndarray | None = None) -> np.ndarray:
    """Squared distances of the rows of ``x`` to the centres ``c`` (``xx``: the rows' squared
    norms, when the caller has them)."""
    xx = (x * x).sum(1) if xx is None else xx
    return np.maximum(xx[:, None] - 2 * x @ c.T + (c * c).sum(1)[None, :], 0.0)


def _plusplus(x: np.ndarray, k: int, rng: np.random.Generator) -> np.ndarray:
    """k-means++ seeding (Arthur & Vassilvitskii 2007).

    The draw is ``rng.choice(len(x), p=d / d.sum())`` done as numpy does it (cumulative sum,
    normalised, one uniform, ``searchsorted`` right): the same index from the same stream,
    without the argument checks that cost more than the draw, k times per start."""
    xx = (x * x).sum(1)
    centres = [x[rng.integers(len(x))]]
    d = _sq_dist(x, centres[0][None, :], xx)[:, 0]
    for _ in range(1, k):
        total = d.sum()
        if total > 0:
            cdf = np.cumsum(d / total)
            cdf /= cdf[-1]
            i = int(cdf.searchsorted(rng.random(), side="right"))
        else:
            i = rng.integers(len(x))
        centres.append(x[i])
        d = np.minimum(d, _sq_dist(x, x[i][None, :], xx)[:, 0])
    return np.array(centres)


def _plusplus_starts(x: np.ndarray, k: int, rng: np.random.Generator,
                     starts: int) -> np.ndarray | None:
    """The k-means++ seeds of ``starts`` starts at once: what ``starts`` calls of
    :func:`_plusplus` in a row give, or None where one of them would draw differently (all
    the points' distance to the centres 0: it draws an index instead of a uniform).

    A room's starts were the most of a big house's clustering time (167 rooms, 10 starts, up
    to 59 centres each: 100,000 small numpy calls). The draws do not depend on the points,
    so they are taken first in the same order (each start's first index, then its k - 1
    uniforms); the starts then step together, each point's distance to a centre is computed
    once per room (the same expression as :func:`_plusplus`'s) and each row's sum, cumulative
    sum and ``searchsorted`` are those of its start alone."""
    n = len(x)
    first = np.empty(starts, dtype=int)
    u = np.empty((starts, max(k - 1, 0)))
    for s in range(starts):
        first[s] = rng.integers(n)
        u[s] = rng.random(k - 1)
    xx = (x * x).sum(1)
    cols: dict[int, np.ndarray] = {}

    def col(i: int) -> np.ndarray:
        if i not in cols:
            cols[i] = _sq_dist(x, x[i][None, :], xx)[:, 0]
        return cols[i]

    idx = np.empty((starts, k), dtype=int)
    idx[:, 0] = first
    d = np.stack([col(int(i)) for i in first])
    for t in range(1, k):
        total = d.sum(1)
        if not (total > 0).all():
            return None
        cdf = np.cumsum(d / total[:, None], axis=1)
        cdf /= cdf[:, -1:]
        # searchsorted(side="right") in each (non-decreasing) row: the values <= the uniform
        got = (cdf <= u[:, t - 1][:, None]).sum(1)
        idx[:, t] = got
        d = np.minimum(d, np.stack([col(int(i)) for i in got]))
    return x[idx]


def _lloyd(x: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, float]:
    lab = None
    xx = (x * x).sum(1)
    for _ in range(KMEANS_ITER):
        new = _sq_dist(x, c, xx).argmin(1)
        if lab is not None and np.array_equal(new, lab):
            break
        lab = new
        # every cluster's mean at once: np.add.at adds the rows in order, as x[lab == j]
        # .mean(0) does, so the centres are bit-identical to the per-cluster loop's
        sums = np.zeros_like(c)
        np.add.at(sums, lab, x)
        count = np.bincount(lab, minlength=len(c))
        kept = count > 0  # an empty cluster keeps its centre
        c[kept] = sums[kept] / count[kept][:, None]
    return lab, float(_sq_dist(x, c, xx)[np.arange(len(x)), lab].sum())


def _unit_rows(emb: np.ndarray) -> np.ndarray:
    """The rows of ``emb`` at unit length (zero rows kept): what :func:`_kmeans` clusters."""
    norm = np.linalg.norm(emb, axis=1, keepdims=True)
    return emb / np.where(norm > 0, norm, 1.0)


def _kmeans_many(problems: list[tuple[np.ndarray, int]], seed: int) -> list[np.ndarray]:
    """:func:`_kmeans` of every ``(embedding, k)``, the rooms of a house run together.

    A house's k-means was most of its clustering time: 167 rooms, ten starts each, up to 59
    centres, every step a handful of numpy calls on a 60-row array. Here the rooms of similar
    k step together, padded to one shape (:func:`_kmeans_group`). Their distances come from
    batched products, summed in another order than :func:`_kmeans`'s expression, so they may
    differ from its in the last bits; each decision taken from them (a k-means++ draw, a
    point's nearest centre) is kept only when its margin is wider than that difference can
    be, and a room with any closer call runs :func:`_kmeans` itself. The centres are the same
    sums in the same order and the inertia that picks a start the same expression, so every
    room gets exactly :func:`_kmeans`'s labels.
    """
    out: list[np.ndarray | None] = [None] * len(problems)
    groups: dict[int, list[int]] = {}
    for i, (_, k) in enumerate(problems):  # k up to 4, 8, 16, ...: little padding
        groups.setdefault((k - 1).bit_length(), []).append(i)
    for members in groups.values():
        got = _kmeans_group([problems[i] for i in members], seed)
        for i, lab in zip(members, got, strict=True):
            out[i] = lab if lab is not None else _kmeans(*problems[i], seed)
    return out  # type: ignore[return-value]


#: float64 rounding; the distances of unit rows are within (dim + 12) of it from the true
#: value in any summation order, so two orders differ by less than _margin(dim)
_EPS = float(np.finfo(float).eps)


def _margin(dim: int) -> float:
    return 64 * (dim + 8) * _EPS


def _kmeans_group(problems: list[tuple[np.ndarray, int]], seed: int) -> list[np.ndarray | None]:
    """:func:`_kmeans_many` for rooms padded to one shape: each room's labels, or None where a
    decision was too close to call from the batched arithmetic."""
    xs = [_unit_rows(emb) for emb, _ in problems]
    ns = np.array([len(x) for x in xs])
    ks = np.array([k for _, k in problems])
    dim = max(x.shape[1] for x in xs)
    x_all = np.zeros((len(xs), int(ns.max()), dim))
    for r, x in enumerate(xs):
        x_all[r, :len(x), :x.shape[1]] = x
    real = np.arange(x_all.shape[1])[None, :] < ns[:, None]  # (rooms, points): not padding
    ok = np.ones(len(xs), dtype=bool)
    idx = _plusplus_group(x_all, real, ns, ks, seed, ok)
    lab, centres = _lloyd_group(xs, x_all, real, ks, idx, ok)
    out: list[np.ndarray | None] = []
    for r, x in enumerate(xs):
        if not ok[r]:
            out.append(None)
            continue
        n, k = len(x), int(ks[r])
        xx = (x * x).sum(1)
        starts = []
        for s in range(N_INIT):  # the inertia as _lloyd computes it, from the same centres
            c = np.ascontiguousarray(centres[r, s, :k, :x.shape[1]])
            starts.append((lab[r, s, :n], float(_sq_dist(x, c, xx)[np.arange(n),
                                                                     lab[r, s, :n]].sum())))
        out.append(_lowest_inertia(starts).copy())
    return out


def _plusplus_group(x: np.ndarray, real: np.ndarray, ns: np.ndarray, ks: np.ndarray, seed: int,
                    ok: np.ndarray) -> np.ndarray:
    """The k-means++ seeds (point indices, rooms x starts x k) of :func:`_plusplus_starts`
    for padded rooms at once; ``ok`` is cleared for a room whose draw was too close to call
    (or whose points all coincide with their centres, where :func:`_kmeans` seeds start by
    start)."""
    rooms, n_max, dim = x.shape
    k_max = int(ks.max())
    first = np.zeros((rooms, N_INIT), dtype=int)
    u = np.ones((rooms, N_INIT, max(k_max - 1, 1)))
    for r in range(rooms):  # the same draws in the same order as _plusplus_starts
        rng = np.random.default_rng(seed)
        for s in range(N_INIT):
            first[r, s] = rng.integers(ns[r])
            u[r, s, :ks[r] - 1] = rng.random(ks[r] - 1)
    xx = (x * x).sum(-1)
    d_all = np.maximum(xx[:, :, None] - 2 * x @ x.transpose(0, 2, 1) + xx[:, None, :], 0.0)
    d_all[~real] = 0.0  # padding: no weight in any draw
    rr = np.arange(rooms)[:, None]
    idx = np.zeros((rooms, N_INIT, k_max), dtype=int)
    idx[:, :, 0] = first
    d = d_all[rr, :, first]  # (rooms, starts, points): distance to the nearest centre
    margin = _margin(dim)
    for t in range(1, k_max):
        live = ok & (ks > t)
        total = d.sum(-1)
        ok &= ~(live[:, None] & ~(total > 1e-6)).any(1)
        live &= ok
        with np.errstate(divide="ignore", invalid="ignore"):
            cdf = np.cumsum(d / total[..., None], axis=-1)
            cdf /= cdf[..., -1:]
            ut = u[:, :, t - 1][..., None]
            got = (cdf <= ut).sum(-1)
            close = np.where(real[:, None, :], np.abs(cdf - ut), np.inf).min(-1)
            # the cumulative sums' error from distances off by `margin` and their own rounding
            tol = 8 * ns[:, None] * (margin / total + _EPS)
            ok &= ~(live[:, None] & ~(close > tol)).any(1)
        got = np.minimum(got, n_max - 1)
        idx[:, :, t] = got
        d = np.minimum(d, d_all[rr, :, got])
    return idx


def _lloyd_group(xs: list[np.ndarray], x: np.ndarray, real: np.ndarray, ks: np.ndarray,
                 idx: np.ndarray, ok: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_lloyd` of every (room, start) of the padded rooms ``x`` (``xs``: as they are)
    from the seeds ``idx`` (rooms where ``ok``): the labels and the centres (rooms x starts x
    k x dim). The centres are bit for bit _lloyd's (the same sums in the same order), so a
    start where a point's two nearest centres are too close to tell apart from the batched
    distances takes that step's labels from _lloyd's own expression."""
    rooms, n_max, dim = x.shape
    k_max = idx.shape[2]
    centres = x[np.arange(rooms)[:, None, None], idx]  # (rooms, starts, k, dim)
    padded = np.arange(k_max)[None, :] >= ks[:, None]  # (rooms, k): no such centre
    xx = (x * x).sum(-1)
    lab = np.zeros((rooms, N_INIT, n_max), dtype=int)
    active = np.repeat(ok[:, None], N_INIT, axis=1)
    margin = _margin(dim)
    for it in range(KMEANS_ITER):
        active &= ok[:, None]
        if not active.any():
            break
        r_a, s_a = np.nonzero(active)
        c = centres[r_a, s_a]
        dist = np.maximum(xx[r_a][:, :, None] - 2 * x[r_a] @ c.transpose(0, 2, 1)
                          + (c * c).sum(-1)[:, None, :], 0.0)
        dist[np.broadcast_to(padded[r_a][:, None, :], dist.shape)] = np.inf
        new = dist.argmin(-1)
        two = np.partition(dist, 1, axis=-1)
        unsure = real[r_a] & ~(two[..., 1] - two[..., 0] > 2 * margin)
        for j in np.flatnonzero(unsure.any(1)):
            r, xr = r_a[j], xs[r_a[j]]
            c = np.ascontiguousarray(centres[r, s_a[j], :ks[r], :xr.shape[1]])
            new[j, :len(xr)] = _sq_dist(xr, c).argmin(1)
        moved = np.ones(len(r_a), dtype=bool)
        if it > 0:  # converged: the labels did not change (on the room's own points)
            moved &= ((new != lab[r_a, s_a]) & real[r_a]).any(1)
        active[r_a, s_a] = moved
        r_u, s_u, new = r_a[moved], s_a[moved], new[moved]
        lab[r_u, s_u] = new
        # every moved start's cluster means: np.add.at adds the rows in order, bucket by
        # bucket as _lloyd's does, so the sums are the same bit for bit
        rows, pts = np.nonzero(real[r_u])
        bucket = (rows * k_max + new[rows, pts])
        sums = np.zeros((len(r_u) * k_max, dim))
        np.add.at(sums, bucket, x[r_u[rows], pts])
        count = np.bincount(bucket, minlength=len(r_u) * k_max)
        c = centres[r_u, s_u].reshape(len(r_u) * k_max, dim)
        kept = count > 0  # an empty cluster keeps its centre
        c[kept] = sums[kept] / count[kept][:, None]
        centres[r_u, s_u] = c.reshape(len(r_u), k_max, dim)
    return lab, centres


def _dense_problem(adj, k: int | None) -> np.ndarray | tuple[np.ndarray, int]:
    """A room of up to ``DENSE_MAX`` objects: its labels, or the k-means that gives them
    (the embedding and k), so that a house's rooms run their k-means together
    (:func:`_kmeans_many`).

    k areas are the connected components themselves when there are exactly k of them: then
    the first k eigenvectors span the components' indicators, so k-means could only return
    the components; reading them off is exact and costs nothing.
    """
    n = adj.shape[0]
    adj = _dense(adj)
    if k is None:
        k = eigengap_count(adj)
    if k <= 1:
        return np.zeros(n, dtype=int)
    if k >= n:
        return np.arange(n)
    _, vecs = np.linalg.eigh(normalised_laplacian(adj))
    ncomp, comp = connected_components(adj > 0)
    if ncomp == k:
        return comp
    return vecs[:, :k], k


def spectral_labels(adj, k: int | None = None, seed: int = 0) -> np.ndarray:
    """Cluster labels 0..k-1, numbered by first appearance (dense or sparse adjacency)."""
    n = adj.shape[0]
    if n == 0:
        return np.zeros(0, dtype=int)
    if n > DENSE_MAX:
        return _sparse_labels(adj, k, seed)
    got = _dense_problem(adj, k)
    return _first_appearance(_kmeans_many([got], seed)[0] if isinstance(got, tuple) else got)


def _sparse_labels(adj, k: int | None, seed: int) -> np.ndarray:
    """Big rooms: each connected component on its own, bounded eigenproblems (module doc)."""
    from scipy import sparse
    from scipy.sparse.csgraph import connected_components as sparse_components

    a = sparse.csr_matrix(adj, dtype=float)
    a.setdiag(0)
    a.eliminate_zeros()
    ncomp, comp = sparse_components(a, directed=False)
    labels = np.zeros(a.shape[0], dtype=int)
    next_label = 0
    for c in range(ncomp):
        idx = np.flatnonzero(comp == c)
        sub = a[idx][:, idx]
        if len(idx) <= DENSE_MAX:
            got = spectral_labels(sub, None, seed)
        else:
            got = _big_component(sub, seed)
        labels[idx] = got + next_label
        next_label += int(got.max()) + 1
    return _first_appearance(labels)


def _big_component(a, seed: int) -> np.ndarray:
    """One connected component above DENSE_MAX: eigengap among its MAX_K + 1 smallest."""
    from scipy.sparse.linalg import eigsh

    n = a.shape[0]
    lap = normalised_laplacian(a)
    m = min(n - 1, MAX_K + 1)
    # shift-invert just below 0 finds the smallest eigenvalues in a few Lanczos steps
    vals, vecs = eigsh(lap, k=m, sigma=-1e-3, which="LM", v0=np.ones(n) / np.sqrt(n))
    order = np.argsort(vals)
    vals, vecs = vals[order], vecs[:, order]
    k = int(np.argmax(np.diff(vals))) + 1
    if k <= 1:
        return np.zeros(n, dtype=int)
    return _first_appearance(_kmeans(vecs[:, :k], k, seed))


def adjacency(objects: list[SceneObject], distance: float = ADJACENCY_DISTANCE):
    """1 where two boxes come closer than ``distance``, from the pair search: a dense array up
    to ``DENSE_MAX`` objects, sparse (SciPy CSR) above, where n^2 would not do."""
    b = BoxArrays.from_objects(objects)
    n = len(b)
    i, j = near_pairs(b, distance) if n > 1 else (np.zeros(0, int), np.zeros(0, int))
    rows, cols = np.concatenate([i, j]), np.concatenate([j, i])
    if n <= DENSE_MAX:
        a = np.zeros((n, n))
        a[rows, cols] = 1.0
        return a
    from scipy import sparse

    return sparse.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))


@one_blas_thread
def build_areas(g: SceneGraph, distance: float = ADJACENCY_DISTANCE, seed: int = 0) -> SceneGraph:
    """A copy of ``g`` whose ``areas`` are recomputed per room (previous areas are replaced).

    The rooms' k-means run together (:func:`_kmeans_many`), each room's labels the ones
    :func:`spectral_labels` gives it alone."""
    by_room: dict[str, list[SceneObject]] = {}
    for o in g.objects:
        if o.room is not None and o.box is not None:
            by_room.setdefault(o.room, []).append(o)
    rooms = [(room.id, by_room[room.id]) for room in g.rooms if by_room.get(room.id)]
    labels: list[np.ndarray | None] = []
    pending: dict[int, tuple[np.ndarray, int]] = {}  # room -> the k-means it needs
    for i, (_, members) in enumerate(rooms):
        adj = adjacency(members, distance)
        got = (spectral_labels(adj, seed=seed) if len(members) > DENSE_MAX
               else _dense_problem(adj, None))
        if isinstance(got, tuple):
            pending[i] = got
        labels.append(None if isinstance(got, tuple) else got)
    for i, lab in zip(pending, _kmeans_many(list(pending.values()), seed), strict=True):
        labels[i] = lab
    areas: list[Area] = []
    for (rid, members), raw in zip(rooms, labels, strict=True):
        lab = _first_appearance(raw).tolist()
        groups: dict[int, list[str]] = {}
        for o, a in zip(members, lab, strict=True):
            groups.setdefault(a, []).append(o.id)
        for a in range(max(lab) + 1):
            areas.append(Area(id=f"{rid}/area_{a}", room=rid, members=groups[a]))
    return g.model_copy(update={"areas": areas})
