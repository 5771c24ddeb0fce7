from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from tidyscene.errors import InputError
from tidyscene.perception import frames as fr
from tidyscene.perception.geometry import backproject, flying_pixels, project


def layout(tmp_path, **intr):
    k = {"fx": 100, "fy": 100, "cx": 15.5, "cy": 11.5, "width": 32, "height": 24, **intr}
    (tmp_path / "intrinsics.json").write_text(json.dumps(k))
    d = tmp_path / "frames" / "000000"
    d.mkdir(parents=True)
    return tmp_path, d


def test_pose_readers(tmp_path):
    root, d = layout(tmp_path)
    f = fr.discover(root).frames[0]
    assert fr.read_pose(f) is None  # no pose.txt
    (d / "pose.txt").write_text(" ".join(["-inf"] * 16))
    f = fr.discover(root).frames[0]
    assert fr.read_pose(f) is None  # tracking lost
    (d / "pose.txt").write_text(" ".join(str(x) for x in (2 * np.eye(4)).ravel()))
    assert fr.read_pose(f) is None  # not a rotation
    np.savetxt(d / "pose.txt", np.eye(4))
    assert np.array_equal(fr.read_pose(f), np.eye(4))
    (d / "pose.txt").write_text("1 2 x")
    with pytest.raises(InputError, match="16 numbers"):
        fr.read_pose(f)


def test_depth_units(tmp_path):
    root, d = layout(tmp_path, depth_scale=4000)
    Image.fromarray(np.full((24, 32), 8000, np.uint16)).save(d / "depth.png")
    fs = fr.discover(root)
    assert fr.read_depth(fs.frames[0], fs.intrinsics) == pytest.approx(2.0)
    (d / "depth.png").unlink()
    a = np.full((24, 32), 1.5, np.float32)
    a[0, 0] = np.nan
    np.save(d / "depth.npy", a)
    fs = fr.discover(root)
    got = fr.read_depth(fs.frames[0], fs.intrinsics)
    assert got[0, 0] == 0 and got[1, 1] == pytest.approx(1.5)


def test_intrinsics_errors(tmp_path):
    root, _ = layout(tmp_path, fx=-1)
    with pytest.raises(InputError, match=r"must be > 0"):
        fr.discover(root)
    (root / "intrinsics.json").write_text("{")
    with pytest.raises(InputError, match="truncated JSON"):
        fr.discover(root)


def test_labels_file_errors(tmp_path):
    root, _ = layout(tmp_path)
    (root / "instances.json").write_text(json.dumps({"a": "mug"}))
    with pytest.raises(InputError, match="whole numbers"):
        fr.discover(root)
    (root / "instances.json").write_text(json.dumps({"3": 7}))
    with pytest.raises(InputError, match=r"non-empty string"):
        fr.discover(root)


def test_backproject_then_project_round_trip():
    intr = fr.Intrinsics(fx=100, fy=110, cx=15.5, cy=11.5, width=32, height=24)
    depth = np.random.default_rng(0).uniform(0.5, 3, (24, 32)).astype(np.float32)
    pose = np.eye(4)
    c, s = np.cos(0.7), np.sin(0.7)
    pose[:3, :3] = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    pose[:3, 3] = [1, 2, 3]
    sel = np.arange(32 * 24)
    pts = backproject(depth, sel, intr, pose)
    uv, z = project(pts.astype(np.float64), intr, pose)
    assert np.allclose(uv[:, 0], sel % 32, atol=1e-3)
    assert np.allclose(uv[:, 1], sel // 32, atol=1e-3)
    assert np.allclose(z, depth.ravel(), atol=1e-5)


def test_flying_pixels_mark_both_sides_of_a_jump():
    d = np.ones((4, 6), np.float32)
    d[:, 3:] = 3.0
    bad = flying_pixels(d, 0.1)
    assert bad[:, 2:4].all() and not bad[:, :2].any() and not bad[:, 4:].any()
    assert not flying_pixels(d, 0).any()
