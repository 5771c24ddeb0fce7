"""Real-data gaps (no depth, lost poses, empty masks, one-frame instances) and unusable input."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from synth import make_house, write_frames
from test_build import check_against_truth, run_cli


@pytest.fixture(scope="module")
def house():
    return make_house()


@pytest.fixture(scope="module")
def clean(house, tmp_path_factory) -> Path:
    return write_frames(tmp_path_factory.mktemp("clean"), house)


@pytest.fixture
def frames(clean, tmp_path) -> Path:
    dst = tmp_path / "frames_copy"
    shutil.copytree(clean, dst)
    return dst


def fdir(root: Path, i: int) -> Path:
    return root / "frames" / f"{i:06d}"


def test_gaps_are_skipped_and_counted(house, frames, tmp_path, capsys):
    # Each view of the house is part of a fan of >= 4 views, so losing one per fan is survivable.
    (fdir(frames, 1) / "depth.png").unlink()                     # no depth
    (fdir(frames, 7) / "pose.txt").unlink()                      # no pose
    (fdir(frames, 12) / "pose.txt").write_text(" ".join(["-inf"] * 16))  # tracking lost
    # A labelled instance in one frame only (a glimpse of a passing thing).
    inst = np.asarray(Image.open(fdir(frames, 3) / "instances.png")).copy()
    inst[100:104, 10:14] = 99
    Image.fromarray(inst).save(fdir(frames, 3) / "instances.png")
    labels = json.loads((frames / "instances.json").read_text())
    labels["99"] = "ghost"
    labels["98"] = "wall"
    (frames / "instances.json").write_text(json.dumps(labels))
    # An instance whose mask has no depth reading in one frame.
    inst5 = np.asarray(Image.open(fdir(frames, 5) / "instances.png"))
    depth5 = np.asarray(Image.open(fdir(frames, 5) / "depth.png")).copy()
    victim = int(np.bincount(inst5.ravel())[1:].argmax()) + 1
    depth5[inst5 == victim] = 0
    Image.fromarray(depth5).save(fdir(frames, 5) / "depth.png")
    # A frame with a room label missing.
    (fdir(frames, 15) / "room.txt").unlink()

    out = tmp_path / "scene.json"
    code, stdout, err = run_cli(["graph", "build", str(frames), "-o", str(out), "--json"], capsys)
    assert code == 0, err
    s = json.loads(stdout)
    assert s["frames"]["no_depth"] == 1
    assert s["frames"]["no_pose"] == 2
    assert s["frames"]["no_room"] == 1
    assert s["instances"]["single_frame"] == 1      # the ghost
    assert s["instances"]["empty_masks"] >= 1       # the victim in frame 5
    from tidyscene.scene.io import load_scene

    g = load_scene(out)
    assert "ghost" not in {o.category for o in g.objects}
    check_against_truth(house, g)


def test_min_points_drops_small_objects(frames, tmp_path, capsys):
    code, stdout, _ = run_cli(["graph", "build", str(frames), "-o", str(tmp_path / "s.json"),
                               "--json", "--min-points", "150"], capsys)
    assert code == 0
    s = json.loads(stdout)
    # mugs (~100 voxels) and the flat book on the shelf fall below 150 voxels
    assert s["instances"]["too_few_points"] >= 5
    assert s["objects"] + s["instances"]["too_few_points"] == 13


def test_npy_depth_and_stride(house, tmp_path, capsys):
    root = write_frames(tmp_path / "npy", house, depth_format="npy")
    code, stdout, err = run_cli(["graph", "build", str(root), "-o", str(tmp_path / "s.json"),
                                 "--json", "--stride", "1"], capsys)
    assert code == 0, err
    assert json.loads(stdout)["objects"] == 13


def _error(args, capsys) -> str:
    code, _, err = run_cli(args, capsys)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def test_unusable_input_is_one_line_exit_2(frames, tmp_path, capsys):
    out = str(tmp_path / "s.json")
    assert "no such folder" in _error(["graph", "build", str(tmp_path / "nope"), "-o", out],
                                      capsys)
    (frames / "intrinsics.json").rename(frames / "intr.bak")
    msg = _error(["graph", "build", str(frames), "-o", out], capsys)
    assert "intrinsics.json" in msg
    (frames / "intr.bak").rename(frames / "intrinsics.json")

    k = json.loads((frames / "intrinsics.json").read_text())
    (frames / "intrinsics.json").write_text(json.dumps({**k, "fx": "wide"}))
    assert "$.fx" in _error(["graph", "build", str(frames), "-o", out], capsys)
    (frames / "intrinsics.json").write_text(json.dumps(k))

    bad = fdir(frames, 4) / "depth.png"
    bad.write_bytes(b"\x89PNG not really")
    msg = _error(["graph", "build", str(frames), "-o", out], capsys)
    assert str(bad) in msg and "unreadable image" in msg
    shutil.copy(fdir(frames, 3) / "depth.png", bad)

    (fdir(frames, 2) / "pose.txt").write_text("1 0 0\n0 1 0\n")
    msg = _error(["graph", "build", str(frames), "-o", out], capsys)
    assert "pose.txt" in msg and "16 numbers" in msg
    np.savetxt(fdir(frames, 2) / "pose.txt", np.eye(4))

    small = np.zeros((10, 10), dtype=np.uint16)
    Image.fromarray(small).save(fdir(frames, 6) / "instances.png")
    msg = _error(["graph", "build", str(frames), "-o", out], capsys)
    assert "instances.png" in msg and "10x10" in msg

    (frames / "instances.json").unlink()
    assert "instances.json" in _error(["graph", "build", str(frames), "-o", out], capsys)

    empty = tmp_path / "empty"
    (empty / "frames").mkdir(parents=True)
    (empty / "intrinsics.json").write_text(json.dumps(k))
    assert "no frames" in _error(["graph", "build", str(empty), "-o", out], capsys)
    assert "MODULE:CLASS" in _error(["graph", "build", str(frames), "-o", out, "--segmenter",
                                     "nocolon"], capsys)


def test_no_masks_and_no_segmenter(house, tmp_path, capsys):
    root = write_frames(tmp_path / "bare", house, with_instances=False, with_labels=False,
                        views=house.views[:3])
    msg = _error(["graph", "build", str(root), "-o", str(tmp_path / "s.json")], capsys)
    assert "--segmenter" in msg
