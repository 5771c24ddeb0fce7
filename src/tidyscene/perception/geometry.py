"""Pixels to world points, and world points back to pixels.

Camera convention (OpenCV / ScanNet): x right, y down, z forward; a pose is the 4x4
camera-to-world matrix; the world is z-up, metres. A pixel (u, v) with depth d lies at
``d * ((u - cx) / fx, (v - cy) / fy, 1)`` in camera coordinates, so with the ray table below
back-projection is one multiply and one matrix product per frame.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from tidyscene.perception.frames import Intrinsics


@lru_cache(maxsize=4)
def ray_table(intr: Intrinsics) -> np.ndarray:
    """Per-pixel ray ``((u - cx) / fx, (v - cy) / fy, 1)`` at pixel centres: (H*W, 3) float32.

    Flat and contiguous so that selecting pixels by flat index is one gather.
    """
    u = (np.arange(intr.width, dtype=np.float32) - np.float32(intr.cx)) / np.float32(intr.fx)
    v = (np.arange(intr.height, dtype=np.float32) - np.float32(intr.cy)) / np.float32(intr.fy)
    rays = np.ones((intr.height, intr.width, 3), dtype=np.float32)
    rays[..., 0] = u[None, :]
    rays[..., 1] = v[:, None]
    rays = rays.reshape(-1, 3)
    rays.setflags(write=False)
    return rays


def backproject(depth: np.ndarray, sel: np.ndarray, intr: Intrinsics,
                pose: np.ndarray) -> np.ndarray:
    """World points (N, 3) of the pixels ``sel`` (flat indices) of ``depth``.

    float32 throughout: at 10 m its rounding is ~1 micrometre, far below any voxel, and it
    halves the memory traffic that dominates this step.
    """
    cam = ray_table(intr)[sel] * depth.ravel()[sel][:, None]
    r = pose[:3, :3].astype(np.float32)
    return cam @ r.T + pose[:3, 3].astype(np.float32)


def flying_pixels(depth: np.ndarray, rel_jump: float) -> np.ndarray:
    """Pixels next to a depth jump larger than ``rel_jump`` x depth.

    Real depth sensors smear object silhouettes into points floating between the object and
    what is behind it; those points would stretch boxes towards the background. Dropping the
    pixels on either side of a jump costs a one-pixel rim per view, which other views restore.
    """
    bad = np.zeros(depth.shape, dtype=bool)
    if rel_jump <= 0:
        return bad
    # In log depth a relative jump is a difference: |log a - log b| > log(1 + rel). A missing
    # reading (log 0 = -inf) next to a valid one is an infinite jump, as it should be.
    with np.errstate(divide="ignore", invalid="ignore"):
        ld = np.log(depth.astype(np.float32, copy=False))
    limit = np.float32(np.log1p(rel_jump))
    # Compare each pixel with its right and lower neighbour; mark both ends of a big jump.
    for axis in (0, 1):
        a = ld[:-1, :] if axis == 0 else ld[:, :-1]
        b = ld[1:, :] if axis == 0 else ld[:, 1:]
        with np.errstate(invalid="ignore"):
            jump = np.abs(a - b) > limit
        if axis == 0:
            bad[:-1, :] |= jump
            bad[1:, :] |= jump
        else:
            bad[:, :-1] |= jump
            bad[:, 1:] |= jump
    return bad


def project(points: np.ndarray, intr: Intrinsics,
            pose: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pixel coordinates (N, 2) and camera depth (N,) of world points."""
    w2c = np.linalg.inv(pose)
    cam = points @ w2c[:3, :3].T + w2c[:3, 3]
    z = cam[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = np.stack([intr.fx * cam[:, 0] / z + intr.cx, intr.fy * cam[:, 1] / z + intr.cy], 1)
    return uv, z


def to_camera(points: np.ndarray, pose: np.ndarray) -> np.ndarray:
    w2c = np.linalg.inv(pose)
    return points @ w2c[:3, :3].T + w2c[:3, 3]
