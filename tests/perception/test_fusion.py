from __future__ import annotations

import numpy as np

from tidyscene.perception.fusion import Fragment, points_to_voxels, reduce_voxels, voxel_keys
from tidyscene.perception.merge import Associator, merge_fragments


def cube(center, size, n=3000, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(-size / 2, size / 2, (n, 3)) + center


def frag(label, pts, frame=0, voxel=0.02):
    f = Fragment(label=label, voxel=voxel)
    f.add(*points_to_voxels(pts, voxel))
    f.see(frame, len(pts), 0.0, 0.0)
    return f


def test_voxel_means_keep_sub_voxel_precision():
    pts = np.array([[0.001, 0.001, 0.001], [0.003, 0.005, 0.007], [0.05, 0.05, 0.05]])
    k, s, c = points_to_voxels(pts, 0.02)
    assert len(k) == 2 and sorted(c.tolist()) == [1, 2]
    means = s / c[:, None]
    assert any(np.allclose(m, [0.002, 0.003, 0.004]) for m in means)


def test_keys_distinguish_negative_coordinates():
    k = voxel_keys(np.array([[-0.01, 0, 0], [0.01, 0, 0], [0, -0.01, 0], [0, 0, -0.01]]), 0.02)
    assert len(set(k.tolist())) == 4


def test_incremental_equals_one_shot():
    pts = cube((0, 0, 0), 0.5, 20000)
    f = Fragment(label="x", voxel=0.02)
    for chunk in np.array_split(pts, 17):
        f.add(*points_to_voxels(chunk, 0.02))
    k, s, c = points_to_voxels(pts, 0.02)
    assert np.array_equal(f.keys, k)
    assert np.allclose(f.points(), s / c[:, None])
    k2, s2, c2 = reduce_voxels(np.concatenate([k, k]), np.vstack([s, s]), np.concatenate([c, c]))
    assert np.array_equal(k2, k) and np.array_equal(c2, 2 * c)


def test_merge_fragments_of_one_object_only():
    front = frag("mug", cube((0, 0, 0), 0.1)[:, :] * [1, 0.2, 1] + [0, -0.04, 0], frame=0)
    whole = frag("mug", cube((0, 0, 0), 0.1), frame=1)
    other = frag("mug", cube((1, 0, 0), 0.1), frame=1)
    book = frag("book", cube((0, 0, 0), 0.1), frame=2)
    out, merges = merge_fragments([whole, front, other, book])
    assert merges == 1
    assert sorted(f.label for f in out) == ["book", "mug", "mug"]
    merged = next(f for f in out if f.label == "mug" and f.n_frames == 2)
    assert set(merged.pixels) == {0, 1}


def test_associator_links_views_of_one_object():
    a = Associator()
    for i in range(5):
        a.add(frag("table", cube((i * 0.05, 0, 0), 1.0, seed=i), frame=i))
    a.add(frag("table", cube((5, 0, 0), 1.0), frame=6))
    assert len(a.objects) == 2 and a.merges == 4
