"""Settling boxes that touch: measured boxes of a mug and the table under it interpenetrate.

Depth noise (1 mm quantisation of a PNG at best, ~1 cm for consumer sensors at 2 m) puts the
top of a fused table box a little above the fused bottom of the mug standing on it. The
paper's contact rule asks for a 3D IoU of exactly 0, so unresolved noise would delete every
"on" edge of a real scan. Things that rest on each other cannot interpenetrate, so a vertical
overlap of at most ``tol`` between an upper box and a lower box whose footprints overlap is
noise: both faces move to the middle of the overlap. Deeper overlaps (a book inside a shelf)
are real and left alone, for the containment rule.
"""

from __future__ import annotations

import numpy as np

from tidyscene.scene.model import Box, SceneObject
from tidyscene.scene.relations import BoxArrays, footprint_intersection


def settle(objects: list[SceneObject], tol: float) -> tuple[list[SceneObject], int]:
    """Objects with touching boxes separated; returns them and the number of contacts fixed."""
    b = BoxArrays.from_objects(objects)
    n = len(b)
    if n < 2 or tol <= 0:
        return objects, 0
    i, j = np.triu_indices(n, 1)
    inter = footprint_intersection(b, i, j)
    keep = inter > 0
    i, j = i[keep], j[keep]
    bottom, top = b.bottom.copy(), b.top.copy()
    fixed = 0
    # Lowest supports first, so a stack settles from the floor up.
    pairs = []
    for a, c in zip(i.tolist(), j.tolist(), strict=True):
        up, lo = (a, c) if b.center[a, 2] > b.center[c, 2] else (c, a)
        pairs.append((bottom[lo], up, lo))
    for _, up, lo in sorted(pairs):
        overlap = top[lo] - bottom[up]
        if 0 < overlap <= tol and top[up] > top[lo] and bottom[up] > bottom[lo]:
            mid = (top[lo] + bottom[up]) / 2
            top[lo] = bottom[up] = mid
            fixed += 1
    if not fixed:
        return objects, 0
    row = {oid: k for k, oid in enumerate(b.ids)}
    out = []
    for o in objects:
        k = row.get(o.id)
        if k is None or (bottom[k] == b.bottom[k] and top[k] == b.top[k]):
            out.append(o)
            continue
        cx, cy, _ = o.box.center
        ex, ey, _ = o.box.extent
        box = Box(center=(cx, cy, float((bottom[k] + top[k]) / 2)),
                  extent=(ex, ey, float(top[k] - bottom[k])), yaw=o.box.yaw,
                  source=o.box.source)
        out.append(o.model_copy(update={"box": box}))
    return out, fixed
