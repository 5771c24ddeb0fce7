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
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import eigh
from scipy.sparse.csgraph import connected_components

from tidyscene.scene.model import Area, SceneGraph, SceneObject
from tidyscene.scene.relations import BoxArrays, distance_matrix

ADJACENCY_DISTANCE = 2.0


def normalised_laplacian(adj: np.ndarray) -> np.ndarray:
    """I - D^-1/2 A D^-1/2; isolated nodes get a 0 row so each component adds a 0 eigenvalue."""
    deg = adj.sum(1)
    inv = np.where(deg > 0, 1.0 / np.sqrt(np.where(deg > 0, deg, 1.0)), 0.0)
    lap = -inv[:, None] * adj * inv[None, :]
    lap[np.diag_indices_from(lap)] += (deg > 0).astype(float)
    return lap


def eigengap_count(adj: np.ndarray) -> int:
    """Number of clusters: argmax eigengap of the normalised Laplacian, >= #components."""
    n = len(adj)
    if n <= 1:
        return n
    vals = np.sort(eigh(normalised_laplacian(adj), eigvals_only=True))
    gaps = np.diff(vals)
    k = int(np.argmax(gaps)) + 1  # gap after the k-th eigenvalue
    ncomp, _ = connected_components(adj > 0, directed=False)
    return max(k, int(ncomp))


def spectral_labels(adj: np.ndarray, k: int | None = None, seed: int = 0) -> np.ndarray:
    """Cluster labels 0..k-1, numbered by first appearance."""
    n = len(adj)
    if n == 0:
        return np.zeros(0, dtype=int)
    if k is None:
        k = eigengap_count(adj)
    if k <= 1:
        return np.zeros(n, dtype=int)
    if k >= n:
        return np.arange(n)
    _, vecs = eigh(normalised_laplacian(adj))
    emb = vecs[:, :k]
    norm = np.linalg.norm(emb, axis=1, keepdims=True)
    emb = emb / np.where(norm > 0, norm, 1.0)
    from sklearn.cluster import KMeans

    raw = KMeans(n_clusters=k, n_init=10, random_state=seed).fit_predict(emb)
    # renumber by first appearance for stable ids
    mapping: dict[int, int] = {}
    for lab in raw.tolist():
        mapping.setdefault(lab, len(mapping))
    return np.array([mapping[lab] for lab in raw.tolist()])


def adjacency(objects: list[SceneObject], distance: float = ADJACENCY_DISTANCE) -> np.ndarray:
    d = distance_matrix(BoxArrays.from_objects(objects))
    adj = (d < distance).astype(float)
    np.fill_diagonal(adj, 0.0)
    return adj


def build_areas(g: SceneGraph, distance: float = ADJACENCY_DISTANCE, seed: int = 0) -> SceneGraph:
    """A copy of ``g`` whose ``areas`` are recomputed per room (previous areas are replaced)."""
    areas: list[Area] = []
    for room in g.rooms:
        members = [o for o in g.objects if o.room == room.id and o.box is not None]
        if not members:
            continue
        labels = spectral_labels(adjacency(members, distance), seed=seed)
        for a in range(int(labels.max()) + 1 if len(labels) else 0):
            ids = [o.id for o, lab in zip(members, labels.tolist(), strict=True) if lab == a]
            areas.append(Area(id=f"{room.id}/area_{a}", room=room.id, members=ids))
    return g.model_copy(update={"areas": areas})
