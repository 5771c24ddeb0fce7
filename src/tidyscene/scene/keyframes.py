"""Room labels and key frames from an object x frame visible-pixel matrix.

Perception renders or segments every frame and counts, per object, the pixels where it is
visible: ``visible[o, f]`` (shape objects x frames, non-negative). From that matrix alone:

* an object's room is the room label of the frame where it is most visible
  (:func:`room_labels`);
* its key frame (the image a vision-language model is shown) maximises the pixels of the object
  **and its graph neighbours**, so the picture shows the object in its context
  (:func:`keyframes`, strategy ``"context"``, as in Li, Yu, She et al. 2024); the paper's
  ablations are ``"max_self"`` (the object alone), ``"random"`` (any frame with at least
  ``min_pixels`` of it, seeded) and ``"centering"`` (the frame where it sits closest to the
  image centre, given per-frame centroid offsets);
* an area's key frame maximises the summed pixels of its members (:func:`area_keyframes`).

All functions are pure: numpy arrays in, frame indices out (-1 where an object is never
visible). Ties go to the earliest frame. A key frame must show the object itself: for
``"context"`` and ``"centering"`` only frames where it has at least one pixel count (a frame
full of its neighbours but without it would be a wrong picture).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import numpy as np

from tidyscene.scene.model import SceneGraph

Strategy = Literal["context", "max_self", "random", "centering"]
STRATEGIES: tuple[str, ...] = ("context", "max_self", "random", "centering")


def _matrix(visible: np.ndarray) -> np.ndarray:
    v = np.asarray(visible, dtype=float)
    if v.ndim != 2:
        raise ValueError(f"visible must be a 2-D objects x frames matrix, got shape {v.shape}")
    if not np.isfinite(v).all() or (v < 0).any():
        raise ValueError("visible pixel counts must be finite and >= 0")
    return v


def room_labels(visible: np.ndarray, frame_rooms: Sequence[str | None]) -> list[str | None]:
    """Per object, the room label of the frame where it is most visible (None if never seen)."""
    v = _matrix(visible)
    if len(frame_rooms) != v.shape[1]:
        raise ValueError(f"{len(frame_rooms)} frame labels for {v.shape[1]} frames")
    best = v.argmax(axis=1) if v.shape[1] else np.zeros(v.shape[0], dtype=int)
    return [frame_rooms[int(f)] if v.shape[1] and v[o, f] > 0 else None
            for o, f in enumerate(best)]


def _argmax_masked(score: np.ndarray, allowed: np.ndarray) -> np.ndarray:
    s = np.where(allowed, score, -np.inf)
    idx = s.argmax(axis=1) if s.shape[1] else np.zeros(s.shape[0], dtype=int)
    ok = allowed.any(axis=1)
    return np.where(ok, idx, -1).astype(int)


def keyframes(
    visible: np.ndarray,
    neighbours: Sequence[Sequence[int]] | None = None,
    strategy: Strategy = "context",
    *,
    offsets: np.ndarray | None = None,
    min_pixels: float = 100,
    seed: int = 0,
) -> np.ndarray:
    """Key frame index per object (-1 if it is never visible).

    ``neighbours[o]``: row indices of ``o``'s graph neighbours (for ``"context"``).
    ``offsets[o, f]``: distance of ``o``'s mask centroid from the image centre in frame ``f``
    (any unit, e.g. pixels or a fraction of the diagonal), for ``"centering"``; entries of
    frames where it is not visible are ignored.
    ``"random"`` draws uniformly from frames with ``>= min_pixels`` of the object (all frames
    where it is visible when none reaches that), with ``numpy.random.default_rng(seed)``.
    """
    v = _matrix(visible)
    n, _ = v.shape
    seen = v > 0
    if strategy == "max_self":
        return _argmax_masked(v, seen)
    if strategy == "context":
        if neighbours is None:
            raise ValueError("strategy 'context' needs the neighbours of each object")
        if len(neighbours) != n:
            raise ValueError(f"{len(neighbours)} neighbour lists for {n} objects")
        score = v.copy()
        for o, nb in enumerate(neighbours):
            idx = [int(k) for k in nb if int(k) != o]
            if idx:
                score[o] += v[idx].sum(axis=0)
        return _argmax_masked(score, seen)
    if strategy == "centering":
        if offsets is None:
            raise ValueError("strategy 'centering' needs per-frame centroid offsets")
        off = np.asarray(offsets, dtype=float)
        if off.shape != v.shape:
            raise ValueError(f"offsets have shape {off.shape}, visible has {v.shape}")
        return _argmax_masked(-off, seen & np.isfinite(off))
    if strategy == "random":
        rng = np.random.default_rng(seed)
        out = np.full(n, -1, dtype=int)
        for o in range(n):
            frames = np.flatnonzero(v[o] >= min_pixels)
            if not len(frames):
                frames = np.flatnonzero(seen[o])
            if len(frames):
                out[o] = int(rng.choice(frames))
        return out
    raise ValueError(f"unknown strategy {strategy!r}; use one of {', '.join(STRATEGIES)}")


def area_keyframes(visible: np.ndarray, members: Sequence[Sequence[int]]) -> np.ndarray:
    """Per area (list of object row indices), the frame with the most member pixels."""
    v = _matrix(visible)
    out = np.full(len(members), -1, dtype=int)
    for a, idx in enumerate(members):
        idx = [int(k) for k in idx]
        if not idx or not v.shape[1]:
            continue
        s = v[idx].sum(axis=0)
        if s.max() > 0:
            out[a] = int(s.argmax())
    return out


def neighbours_from_graph(g: SceneGraph, ids: Sequence[str],
                          kinds: Sequence[str] = ("near", "on", "support")) -> list[list[int]]:
    """Row indices of each id's neighbours (edges of ``kinds``, either direction)."""
    row = {oid: i for i, oid in enumerate(ids)}
    nb: list[set[int]] = [set() for _ in ids]
    for r in g.relations:
        if r.kind in kinds and r.source in row and r.target in row:
            nb[row[r.source]].add(row[r.target])
            nb[row[r.target]].add(row[r.source])
    return [sorted(s) for s in nb]
