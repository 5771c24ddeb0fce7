"""Key-frame pictures: the frame that shows an object best, with its box drawn on it.

Models that take images get the object in context; drawing the 3D box (projected with the
frame's pose) tells them *which* thing in the picture is meant. Frames without a pose fall back
to the 2D bounding rectangle of the object's mask.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tidyscene.perception.boxes import box_corners
from tidyscene.perception.frames import Intrinsics
from tidyscene.perception.geometry import to_camera
from tidyscene.scene.model import Box

EDGES = ((0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4),
         (0, 4), (1, 5), (2, 6), (3, 7))
COLOURS = ((255, 230, 0), (40, 200, 255), (255, 40, 40), (120, 255, 80), (255, 80, 255))
NEAR = 0.05


def _segments(box: Box, intr: Intrinsics, pose: np.ndarray) -> list[tuple[float, ...]]:
    """Box edges in pixels, clipped at the near plane so edges behind the camera vanish."""
    cam = to_camera(box_corners(box), pose)
    out = []
    for a, b in EDGES:
        p, q = cam[a], cam[b]
        if p[2] < NEAR and q[2] < NEAR:
            continue
        if p[2] < NEAR or q[2] < NEAR:  # move the point behind onto the near plane
            t = (NEAR - p[2]) / (q[2] - p[2])
            r = p + t * (q - p)
            p, q = (r, q) if p[2] < NEAR else (p, r)
        seg = []
        for x in (p, q):
            seg += [intr.fx * x[0] / x[2] + intr.cx, intr.fy * x[1] / x[2] + intr.cy]
        if all(abs(v) < 1e5 for v in seg):
            out.append(tuple(seg))
    return out


def _to_depth_size(rgb: np.ndarray, intr: Intrinsics):
    from PIL import Image

    im = Image.fromarray(rgb)
    if im.size != (intr.width, intr.height):
        im = im.resize((intr.width, intr.height), Image.BILINEAR)
    return im


def draw_keyframe(rgb: np.ndarray, intr: Intrinsics, pose: np.ndarray | None,
                  boxes: list[Box], masks: list[np.ndarray] | None, out: Path) -> Path:
    """Write ``rgb`` with each box (or, without a pose, each mask's rectangle) drawn."""
    from PIL import ImageDraw

    im = _to_depth_size(rgb, intr).convert("RGB")
    d = ImageDraw.Draw(im)
    width = max(1, round(intr.width / 320))
    for k, box in enumerate(boxes):
        colour = COLOURS[k % len(COLOURS)]
        if pose is not None:
            for seg in _segments(box, intr, pose):
                d.line(seg, fill=colour, width=width)
        elif masks is not None and masks[k].any():
            ys, xs = np.nonzero(masks[k])
            d.rectangle([int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())],
                        outline=colour, width=width)
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix.lower() in (".jpg", ".jpeg"):
        im.save(out, quality=90)
    else:
        im.save(out)
    return out
