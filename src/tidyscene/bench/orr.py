"""Within-room object-room-receptacle (ORR) mAP, computed the way Housekeep computes it.

For each object and each room, the room's annotated receptacles are ranked by a scorer; the
average precision of that ranking against the correct places (>= 6 positive votes) is taken,
and the mean runs over the object-room pairs with at least one correct place. Average precision
is scikit-learn's (step-wise, ties between equal scores counted as one threshold), which is what
Housekeep's ``evaluate_scores.py`` calls; :func:`average_precision` reproduces it in numpy so
model selection can evaluate thousands of rankings quickly.

Housekeep's evaluator drops ``guitar`` from every split list (the object is listed in the splits
but had no usable scores in their tensors); :data:`HOUSEKEEP_EXCLUDED` keeps that choice so our
numbers are comparable with theirs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tidyscene.bench.annotations import MIN_VOTES, Annotations, norm_name

HOUSEKEEP_EXCLUDED = ("guitar",)


def average_precision(truth: np.ndarray, scores: np.ndarray) -> float:
    """scikit-learn's average precision of one ranking; NaN when there is no positive.

    Tied scores form one threshold: all of them enter the ranking together.
    """
    truth = np.asarray(truth, dtype=bool)
    scores = np.asarray(scores, dtype=np.float64)
    n_pos = int(truth.sum())
    if n_pos == 0:
        return float("nan")
    order = np.argsort(-scores, kind="mergesort")
    s, t = scores[order], truth[order]
    # last index of each run of equal scores = one threshold
    last = np.r_[np.nonzero(np.diff(s))[0], len(s) - 1]
    tp = np.cumsum(t)[last]
    fp = (last + 1) - tp
    precision = tp / (tp + fp)
    recall = tp / n_pos
    d_recall = np.diff(np.r_[0.0, recall])
    return float(np.sum(d_recall * precision))


@dataclass(frozen=True)
class OrrResult:
    map: float  # mean AP over the object-room pairs with >= 1 correct receptacle
    n_pairs: int
    n_objects: int
    per_pair: dict[tuple[str, str], float]  # (object, room) -> AP


def split_objects(
    objects: list[str] | tuple[str, ...], exclude: tuple[str, ...] = HOUSEKEEP_EXCLUDED
) -> list[str]:
    """A split's object list as Housekeep evaluates it (normalised, ``exclude`` removed)."""
    drop = {norm_name(x) for x in exclude}
    return [norm_name(o) for o in objects if norm_name(o) not in drop]


def orr_map(
    ann: Annotations,
    objects: list[str] | tuple[str, ...],
    scores: np.ndarray,
    min_votes: int = MIN_VOTES,
    rooms: list[str] | tuple[str, ...] | None = None,
) -> OrrResult:
    """Within-room ORR mAP of ``scores`` (len(objects), len(ann.places)) against ``ann``.

    ``rooms`` restricts the rooms evaluated (default: all annotated rooms). NaN scores (a name a
    baseline tensor lacks) are an error: silently ranking on them would flatter nobody honestly.
    """
    scores = np.asarray(scores, dtype=np.float64)
    if scores.shape != (len(objects), len(ann.places)):
        raise ValueError(f"scores shape {scores.shape} != ({len(objects)}, {len(ann.places)})")
    rows = ann.rows(objects)
    truth = ann.correct(min_votes)[rows]
    place_rooms = np.asarray(ann.place_rooms)
    use_rooms = ann.rooms if rooms is None else tuple(norm_name(r) for r in rooms)
    per_pair: dict[tuple[str, str], float] = {}
    for room in use_rooms:
        cols = np.nonzero(place_rooms == room)[0]
        if cols.size == 0:
            continue
        for a, obj in enumerate(objects):
            t = truth[a, cols]
            if not t.any():
                continue
            s = scores[a, cols]
            if np.isnan(s).any():
                raise ValueError(f"no score for {obj!r} in room {room!r}")
            per_pair[(norm_name(obj), room)] = average_precision(t, s)
    vals = np.fromiter(per_pair.values(), dtype=np.float64)
    return OrrResult(
        map=float(vals.mean()) if vals.size else float("nan"),
        n_pairs=int(vals.size),
        n_objects=len({o for o, _ in per_pair}),
        per_pair=per_pair,
    )
