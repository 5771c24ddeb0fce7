"""Merging fragments that are one physical object.

A simulator's semantic sensor gives one id per object, but real pipelines do not: a segmenter
labels each frame on its own, and trackers split an object when it leaves and re-enters the
view. Two fragments are taken to be one object when they carry the same label and overlap in
3D -- either many of the smaller one's points fall in voxels the other also occupies (at twice
the fusion voxel, so views of one surface from different places agree), or the smaller one's
bounding box lies mostly inside the other's (one view saw only the front, another the top).

Known limit: same-label objects stacked or packed tightly (a pile of books) can merge.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tidyscene.perception.fusion import Fragment, voxel_keys


@dataclass(frozen=True)
class MergeRule:
    point_overlap: float = 0.3   # share of the smaller fragment's cells the other also has
    box_overlap: float = 0.6     # share of the smaller (padded) box inside the other box


class Footprint:
    """What overlap tests need of a fragment: coarse cells and a padded axis-aligned box."""

    def __init__(self, pts: np.ndarray, voxel: float):
        self.cells = np.unique(voxel_keys(pts, 2 * voxel))
        pad = voxel / 2
        self.lo = pts.min(axis=0) - pad if len(pts) else np.zeros(3)
        self.hi = pts.max(axis=0) + pad if len(pts) else np.zeros(3)

    @property
    def volume(self) -> float:
        return float(np.prod(np.maximum(self.hi - self.lo, 0)))


def same_object(a: Footprint, b: Footprint, rule: MergeRule) -> bool:
    inter = np.maximum(np.minimum(a.hi, b.hi) - np.maximum(a.lo, b.lo), 0)
    vi = float(np.prod(inter))
    if vi <= 0:
        return False
    if vi / max(min(a.volume, b.volume), 1e-12) >= rule.box_overlap:
        return True
    small, big = (a, b) if len(a.cells) <= len(b.cells) else (b, a)
    if len(small.cells) == 0:
        return False
    shared = np.isin(small.cells, big.cells, assume_unique=True).sum()
    return shared / len(small.cells) >= rule.point_overlap


def merge_fragments(frags: list[Fragment],
                    rule: MergeRule = MergeRule()) -> tuple[list[Fragment], int]:
    """Union fragments that are one object; returns the survivors and the number of merges.

    Repeats until nothing changes, because a merge grows a fragment's box and cells and can
    make it overlap a third fragment it missed before. Deterministic: fragments are visited
    in input order and the earlier one absorbs the later.
    """
    alive = list(frags)
    merges = 0
    changed = True
    while changed:
        changed = False
        by_label: dict[str, list[int]] = {}
        for i, f in enumerate(alive):
            by_label.setdefault(f.label, []).append(i)
        dead: set[int] = set()
        for idx in by_label.values():
            if len(idx) < 2:
                continue
            fps = {i: Footprint(alive[i].points(), alive[i].voxel) for i in idx}
            for x, i in enumerate(idx):
                if i in dead:
                    continue
                for j in idx[x + 1:]:
                    if j in dead:
                        continue
                    if same_object(fps[i], fps[j], rule):
                        alive[i].absorb(alive[j])
                        fps[i] = Footprint(alive[i].points(), alive[i].voxel)
                        dead.add(j)
                        merges += 1
                        changed = True
        alive = [f for i, f in enumerate(alive) if i not in dead]
    return alive, merges


class Associator:
    """Online association of per-frame fragments (segmenter masks) to objects seen so far.

    Per-frame ids carry no identity, so each new mask is matched against the objects of its
    label built up to now; the final :func:`merge_fragments` pass catches objects that only
    met after both had grown.
    """

    def __init__(self, rule: MergeRule = MergeRule()):
        self.rule = rule
        self.objects: list[Fragment] = []
        self._fp: list[Footprint | None] = []
        self.merges = 0

    def add(self, frag: Fragment) -> None:
        fp = Footprint(frag.points(), frag.voxel)
        best = None
        for i, o in enumerate(self.objects):
            if o.label != frag.label:
                continue
            ofp = self._fp[i]
            if ofp is None:
                ofp = self._fp[i] = Footprint(o.points(), o.voxel)
            if same_object(fp, ofp, self.rule):
                best = i
                break
        if best is None:
            self.objects.append(frag)
            self._fp.append(fp)
        else:
            self.objects[best].absorb(frag)
            self._fp[best] = None
            self.merges += 1
