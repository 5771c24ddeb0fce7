"""The MP4 is written atomically: a failed run leaves no partial file and keeps the old one."""

from __future__ import annotations

import pytest
from sim_fixtures import small_scene

from tidyscene.sim.control import Controller
from tidyscene.sim.video import Recorder
from tidyscene.sim.world import build_world


@pytest.fixture(scope="module")
def world():
    return build_world(small_scene())


def _record(world, path, frames: int) -> Recorder:
    rec = Recorder(world, path, fps=15)
    ctl = Controller(world, rec)
    for _ in range(frames):
        ctl.wait(0.2)
    return rec


def test_abort_keeps_the_previous_video_and_leaves_no_partial(world, tmp_path):
    path = tmp_path / "run.mp4"
    assert _record(world, path, 3).close() == str(path)
    old = path.read_bytes()
    assert old[4:8] == b"ftyp" and len(old) > 1000
    rec = _record(world, path, 3)
    assert path.read_bytes() == old  # frames go to a temporary file, not over the old video
    rec.abort()
    assert path.read_bytes() == old
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.mp4", "run.vtt"]


def test_close_replaces_the_previous_video(world, tmp_path):
    path = tmp_path / "run.mp4"
    path.write_bytes(b"an older run")
    _record(world, path, 3).close()
    assert path.read_bytes()[4:8] == b"ftyp"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.mp4", "run.vtt"]
