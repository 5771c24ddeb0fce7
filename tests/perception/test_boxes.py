from __future__ import annotations

import math

import numpy as np
import pytest

from tidyscene.perception.boxes import box_corners, fit_box, min_area_yaw
from tidyscene.scene.model import Box


def box_surface(center, extent, yaw, n=4000, seed=0):
    """Points on the surface of a yawed box (what depth sees, minus occlusion)."""
    rng = np.random.default_rng(seed)
    local = rng.uniform(-0.5, 0.5, (n, 3)) * extent
    axis = rng.integers(0, 3, n)
    side = rng.choice([-0.5, 0.5], n)
    local[np.arange(n), axis] = side * np.asarray(extent)[axis]
    c, s = math.cos(yaw), math.sin(yaw)
    x = local[:, 0] * c - local[:, 1] * s
    y = local[:, 0] * s + local[:, 1] * c
    return np.column_stack([x, y, local[:, 2]]) + center


@pytest.mark.parametrize("yaw", [0.0, 0.3, -0.6, 1.2])
def test_yaw_and_extent_recovered(yaw):
    pts = box_surface((1.0, -2.0, 0.5), (1.2, 0.6, 1.0), yaw)
    b = fit_box(pts, trim=0.0)
    # the same rectangle every quarter turn: compare folded yaw and sorted extents
    want = (yaw + math.pi / 4) % (math.pi / 2) - math.pi / 4
    assert abs(b.yaw - want) < 1e-6
    assert sorted(b.extent[:2]) == pytest.approx([0.6, 1.2], abs=1e-2)
    assert b.extent[2] == pytest.approx(1.0, abs=1e-2)
    assert b.center == pytest.approx((1.0, -2.0, 0.5), abs=1e-2)
    assert -math.pi / 4 <= b.yaw < math.pi / 4


def test_square_footprint_is_not_ambiguous():
    """PCA cannot orient a square; the minimum-area rectangle can."""
    pts = box_surface((0, 0, 0.4), (0.8, 0.8, 0.8), 0.5)
    assert abs(min_area_yaw(pts[:, :2]) - (0.5 - math.pi / 2 + math.pi / 2)) < 1e-6 or \
        abs(min_area_yaw(pts[:, :2]) - (0.5 - math.pi / 2)) < 1e-6


def test_trimming_ignores_stray_points():
    pts = box_surface((0, 0, 0.5), (1.0, 0.5, 1.0), 0.0)
    strays = np.array([[3.0, 0.0, 0.5], [0.0, 0.0, 4.0], [-2.0, 2.0, -1.0]])
    b = fit_box(np.vstack([pts, strays]), trim=1.0)
    assert b.extent == pytest.approx((1.0, 0.5, 1.0), abs=0.05)
    assert abs(b.yaw) < 0.02
    untrimmed = fit_box(np.vstack([pts, strays]), trim=0.0)
    assert untrimmed.extent[2] > 4  # the stray would have stretched the box


def test_degenerate_inputs():
    line = np.column_stack([np.linspace(0, 1, 20), np.zeros(20), np.zeros(20)])
    b = fit_box(line)
    assert b.extent[1] == pytest.approx(0, abs=1e-9)
    assert fit_box(np.array([[1.0, 2.0, 3.0]])).center == (1.0, 2.0, 3.0)
    with pytest.raises(ValueError):
        fit_box(np.empty((0, 3)))


def test_corners_round_trip():
    b = Box(center=(1, 2, 3), extent=(2, 1, 0.5), yaw=0.4)
    c = box_corners(b)
    assert c.mean(0) == pytest.approx((1, 2, 3))
    refit = fit_box(c, trim=0)
    assert refit.extent == pytest.approx((2, 1, 0.5), abs=1e-9)
    assert refit.yaw == pytest.approx(0.4, abs=1e-9)
