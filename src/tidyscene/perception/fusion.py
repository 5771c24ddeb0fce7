"""Per-instance point fusion across frames with voxel down-sampling.

Each fragment (one instance id, or one segmenter mask when ids are per-frame) keeps, per voxel,
the sum of its points and their count. Storing sums instead of one representative point keeps
sub-voxel precision (the voxel mean), and merging two fragments is just concatenation followed
by one reduce. Pending chunks are reduced when they grow, so memory follows the surface area
seen, not the number of frames.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

_BITS = 21
_OFF = 1 << (_BITS - 1)
_MASK = (1 << _BITS) - 1


def voxel_keys(points: np.ndarray, voxel: float) -> np.ndarray:
    """One int64 per point naming its voxel (21 bits per axis: +-1M voxels, +-20 km at 2 cm)."""
    ijk = np.floor(points / voxel).astype(np.int64) + _OFF
    np.clip(ijk, 0, _MASK, out=ijk)
    return (ijk[:, 0] << (2 * _BITS)) | (ijk[:, 1] << _BITS) | ijk[:, 2]


def reduce_voxels(keys: np.ndarray, sums: np.ndarray,
                  counts: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Merge rows sharing a voxel key: sorted unique keys, summed coordinates, summed counts."""
    uk, inv = np.unique(keys, return_inverse=True)
    if len(uk) == len(keys):
        order = np.argsort(keys, kind="stable")
        return keys[order], sums[order], counts[order]
    s = np.empty((len(uk), 3), dtype=np.float64)
    for a in range(3):
        s[:, a] = np.bincount(inv, weights=sums[:, a], minlength=len(uk))
    c = np.bincount(inv, weights=counts, minlength=len(uk)).astype(np.int64)
    return uk, s, c


def points_to_voxels(points: np.ndarray, voxel: float
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    keys = voxel_keys(points, voxel)
    return reduce_voxels(keys, points, np.ones(len(points), dtype=np.int64))


@dataclass
class Fragment:
    """Points of one instance (or one mask) fused over the frames that saw it.

    ``pixels`` maps frame index -> visible pixels of the instance in that frame (the row of
    the object x frame visibility matrix); ``ids`` the (frame index or -1, instance id) pairs
    it was built from, so key frames can find its mask again.
    """

    label: str
    voxel: float
    pixels: dict[int, int] = field(default_factory=dict)
    centroid_sums: dict[int, tuple[float, float]] = field(default_factory=dict)
    ids: set[tuple[int, int]] = field(default_factory=set)
    _keys: list[np.ndarray] = field(default_factory=list)
    _sums: list[np.ndarray] = field(default_factory=list)
    _counts: list[np.ndarray] = field(default_factory=list)
    _pending: int = 0
    _reduced: int = 0

    def see(self, frame: int, pixels: int, sum_x: float, sum_y: float) -> None:
        """Record ``pixels`` visible pixels (and their coordinate sums) in ``frame``."""
        self.pixels[frame] = self.pixels.get(frame, 0) + pixels
        ox, oy = self.centroid_sums.get(frame, (0.0, 0.0))
        self.centroid_sums[frame] = (ox + sum_x, oy + sum_y)

    def add(self, keys: np.ndarray, sums: np.ndarray, counts: np.ndarray) -> None:
        self._keys.append(keys)
        self._sums.append(sums)
        self._counts.append(counts)
        self._pending += len(keys)
        if self._pending > max(4 * self._reduced, 50_000):
            self.compact()

    def compact(self) -> None:
        if len(self._keys) <= 1:
            return
        k, s, c = reduce_voxels(np.concatenate(self._keys), np.concatenate(self._sums),
                                np.concatenate(self._counts))
        self._keys, self._sums, self._counts = [k], [s], [c]
        self._pending = self._reduced = len(k)

    def absorb(self, other: Fragment) -> None:
        """Take over ``other``'s points, pixels and ids (a merge of two fragments)."""
        self._keys += other._keys
        self._sums += other._sums
        self._counts += other._counts
        self._pending += other._pending
        for f, n in other.pixels.items():
            self.pixels[f] = self.pixels.get(f, 0) + n
        for f, (sx, sy) in other.centroid_sums.items():
            ox, oy = self.centroid_sums.get(f, (0.0, 0.0))
            self.centroid_sums[f] = (ox + sx, oy + sy)
        self.ids |= other.ids
        self.compact()

    @property
    def keys(self) -> np.ndarray:
        self.compact()
        return self._keys[0] if self._keys else np.empty(0, dtype=np.int64)

    def points(self) -> np.ndarray:
        """Voxel means (M, 3): the fused, down-sampled cloud."""
        self.compact()
        if not self._keys:
            return np.empty((0, 3))
        return self._sums[0] / self._counts[0][:, None]

    @property
    def n_voxels(self) -> int:
        return len(self.keys)

    @property
    def n_frames(self) -> int:
        return sum(1 for n in self.pixels.values() if n > 0)
