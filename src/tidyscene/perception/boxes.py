"""Oriented boxes from fused points: yaw from the footprint, height from the z range.

Household furniture and the things on it stand upright, so a box needs only a yaw about z.
The yaw is the orientation of the minimum-area rectangle around the footprint's convex hull
(exact for box-like furniture, unlike PCA, which is undetermined for square tables); the
extents are then robust percentiles along the box axes, so a few stray points (sensor noise,
a mask that bled onto the wall) do not stretch the box.
"""

from __future__ import annotations

import math

import numpy as np

from tidyscene.scene.model import Box


def min_area_yaw(xy: np.ndarray) -> float:
    """Yaw in [-pi/4, pi/4) of the minimum-area rectangle around ``xy`` (rotating calipers)."""
    if len(xy) < 3:
        return 0.0
    from scipy.spatial import ConvexHull, QhullError

    try:
        hull = xy[ConvexHull(xy).vertices]
    except (QhullError, ValueError):  # collinear or duplicate points: any yaw fits
        d = xy - xy.mean(axis=0)
        _, vecs = np.linalg.eigh(d.T @ d)
        return _fold(math.atan2(vecs[1, 1], vecs[0, 1]))
    edges = np.roll(hull, -1, axis=0) - hull
    angles = np.unique(np.mod(np.arctan2(edges[:, 1], edges[:, 0]), np.pi / 2))
    c, s = np.cos(angles), np.sin(angles)
    # Project the hull on each candidate frame: (angles, points).
    u = hull[:, 0][None, :] * c[:, None] + hull[:, 1][None, :] * s[:, None]
    v = -hull[:, 0][None, :] * s[:, None] + hull[:, 1][None, :] * c[:, None]
    area = (u.max(1) - u.min(1)) * (v.max(1) - v.min(1))
    return _fold(float(angles[int(np.argmin(area))]))


def _fold(a: float) -> float:
    """A rectangle is the same every quarter turn: fold the yaw into [-pi/4, pi/4)."""
    return (a + math.pi / 4) % (math.pi / 2) - math.pi / 4


def fit_box(points: np.ndarray, trim: float = 1.0) -> Box:
    """Oriented box of ``points`` (N, 3), ignoring ``trim`` percent of points on each side."""
    if len(points) == 0:
        raise ValueError("no points")
    lo_q, hi_q = trim, 100 - trim
    z = points[:, 2]
    zlo, zhi = np.percentile(z, [lo_q, hi_q])
    xy = points[:, :2]
    # Orientation from the bulk of the footprint: drop the outer trim in a first, axis-aligned
    # pass so an outlier cannot tilt the rectangle.
    q = np.percentile(xy, [lo_q, hi_q], axis=0)
    core = xy[np.all((xy >= q[0]) & (xy <= q[1]), axis=1)]
    yaw = min_area_yaw(core if len(core) >= 3 else xy)
    c, s = math.cos(yaw), math.sin(yaw)
    u = xy[:, 0] * c + xy[:, 1] * s
    v = -xy[:, 0] * s + xy[:, 1] * c
    (ulo, vlo), (uhi, vhi) = np.percentile(np.stack([u, v], 1), [lo_q, hi_q], axis=0)
    uc, vc = (ulo + uhi) / 2, (vlo + vhi) / 2
    center = (uc * c - vc * s, uc * s + vc * c, (zlo + zhi) / 2)
    extent = (uhi - ulo, vhi - vlo, zhi - zlo)
    return Box(center=tuple(float(x) for x in center),
               extent=tuple(max(float(x), 0.0) for x in extent),
               yaw=float(yaw), source="measured")


def box_corners(box: Box) -> np.ndarray:
    """The 8 corners (8, 3): bottom four counter-clockwise, then the top four."""
    cx, cy, cz = box.center
    ex, ey, ez = (e / 2 for e in box.extent)
    c, s = math.cos(box.yaw), math.sin(box.yaw)
    local = np.array([[-ex, -ey], [ex, -ey], [ex, ey], [-ex, ey]])
    xy = local @ np.array([[c, s], [-s, c]]) + [cx, cy]
    bottom = np.column_stack([xy, np.full(4, cz - ez)])
    top = np.column_stack([xy, np.full(4, cz + ez)])
    return np.vstack([bottom, top])
