"""``tidyscene execute`` under hostile input and conditions, through the installed console script.

A full disk for the video (a file-size limit: ffmpeg dies of SIGXFSZ as it would of ENOSPC),
SIGTERM and Ctrl-C during a recording, temporary videos left by killed runs, a box in
millimetres, a GL that cannot work, a plan inside RUN_DIR named like a file the run writes, a
plan of another version, a move whose ``from`` disagrees with the scene, a no-op move, a failed
move's exit code, the captions of a plan with a failed move, and ``report --run`` with another
house's run.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest
from sim_fixtures import EXE, cli_env, plan_for, run_cli, small_scene

from tidyscene.aeg.results import save_plan
from tidyscene.scene.model import Box, SceneObject


def _scene_with_high_shelf():
    g = small_scene()
    # a shelf far above any reach: a move onto it fails before the robot sets off
    g.objects.append(g.obj("table_b").model_copy(update={
        "id": "high_shelf", "box": g.obj("table_b").box.model_copy(
            update={"center": (2.5, 3.7, 2.6), "extent": (0.8, 0.3, 0.1)})}))
    return g


def _temps(d: Path) -> list[str]:
    return sorted(p.name for p in d.iterdir() if p.name.startswith("."))


def _ffmpegs_writing_into(d: Path) -> list[int]:
    """ffmpeg processes whose command line names a file in ``d`` (the run's encoder)."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"ffmpeg" in Path(cmd[0].decode(errors="replace")).name.encode() and any(
                str(d).encode() in part for part in cmd):
            found.append(int(proc.name))
    return found


def _one_error_line(p: subprocess.CompletedProcess) -> str:
    assert "Traceback" not in p.stderr, p.stderr
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, p.stderr
    return lines[0]


@pytest.fixture(scope="module")
def good_run(tmp_path_factory):
    """A recorded run of two moves, one of which cannot be done, into a folder that holds
    temporary videos of earlier runs: one whose writer is gone, one without a process id that
    has not changed for two hours, and one of a writer still running (this test process)."""
    d = tmp_path_factory.mktemp("good")
    plan = d / "plan.json"
    save_plan(plan_for([("cup", "table_b"), ("book", "high_shelf")], _scene_with_high_shelf()),
              plan)
    out = d / "run"
    out.mkdir()
    dead = subprocess.Popen(["true"])
    dead.wait()
    stale_pid = out / f".run.mp4.abcd1234.{dead.pid}.tmp.mp4"
    stale_old = out / ".run.mp4.k2j3h4.tmp.mp4"
    live = out / f".run.mp4.efgh5678.{os.getpid()}.tmp.mp4"
    for f in (stale_pid, stale_old, live):
        f.write_bytes(b"\0" * 4096)
    two_hours_ago = time.time() - 7200
    os.utime(stale_old, (two_hours_ago, two_hours_ago))
    p = run_cli("execute", plan, "-o", out, "--video", "--json")
    return {"dir": d, "plan": plan, "out": out, "proc": p,
            "stale": (stale_pid, stale_old), "live": live}


def test_a_failed_move_exits_1_and_is_documented_in_help(good_run):
    p = good_run["proc"]
    assert "Traceback" not in p.stderr, p.stderr
    assert p.returncode == 1, p.stderr
    s = json.loads(p.stdout)
    assert s["succeeded"] == 1 and [f["object"] for f in s["failed"]] == ["book"]
    helptext = run_cli("execute", "--help").stdout
    assert "1 some move failed" in " ".join(helptext.split())


def test_the_captions_count_every_planned_move_and_show_the_failed_one(good_run):
    vtt = (good_run["out"] / "run.vtt").read_text()
    assert vtt.startswith("WEBVTT")
    assert "move 1/2: cup -> table_b\n" in vtt
    assert "move 1/2: cup -> table_b: done\n" in vtt  # its outcome, on a still frame
    assert "move 2/2: book -> high_shelf: failed (unreachable" in vtt
    assert "/1:" not in vtt


def test_temporary_videos_of_killed_runs_are_swept_and_a_running_ones_kept(good_run):
    for f in good_run["stale"]:
        assert not f.exists(), f
    assert good_run["live"].exists()
    good_run["live"].unlink()
    assert (good_run["out"] / "run.mp4").read_bytes()[4:8] == b"ftyp"


def _copy_run(good_run, tmp_path) -> Path:
    out = tmp_path / "run"
    shutil.copytree(good_run["out"], out)
    for f in out.glob(".*"):
        f.unlink()
    return out


def test_a_full_disk_keeps_the_good_video_and_says_so_in_one_line(good_run, tmp_path):
    out = _copy_run(good_run, tmp_path)
    before = (out / "run.mp4").read_bytes()
    limit = len(before) // 2  # ffmpeg runs out of room halfway through the new video

    def small_disk():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    p = run_cli("execute", good_run["plan"], "-o", out, "--video", preexec_fn=small_disk)
    line = _one_error_line(p)  # ffmpeg's own messages stay out of the terminal
    assert p.returncode == 2 and "run.mp4" in line and "ffmpeg failed" in line, p.stderr
    assert (out / "run.mp4").read_bytes() == before
    assert _temps(out) == []


@pytest.mark.parametrize("sig, code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_signal_during_the_recording_kills_ffmpeg_and_leaves_no_temporary_file(
        good_run, tmp_path, sig, code, sigint_default):
    out = _copy_run(good_run, tmp_path)
    before = (out / "run.mp4").read_bytes()
    # started with Ctrl-C at its default (``sigint_default``), as from a terminal
    proc = subprocess.Popen([str(EXE), "execute", str(good_run["plan"]), "-o", str(out),
                             "--video"], env=cli_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 600
        while not [n for n in _temps(out) if n.endswith(".tmp.mp4")]:
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
            time.sleep(0.05)
        time.sleep(0.5)  # frames are being written
        # the run is frozen while ffmpeg is checked and the signal queued: on a loaded machine
        # the run could otherwise finish between the check and the signal (exit 1, no signal)
        proc.send_signal(signal.SIGSTOP)
        assert _ffmpegs_writing_into(out)
        proc.send_signal(sig)
        proc.send_signal(signal.SIGCONT)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGCONT)
            proc.kill()
    assert proc.returncode == code, err
    assert "Traceback" not in err, err
    for _ in range(50):
        if not _ffmpegs_writing_into(out):
            break
        time.sleep(0.1)
    assert _ffmpegs_writing_into(out) == []
    assert _temps(out) == []
    assert (out / "run.mp4").read_bytes() == before


def _limited_memory():
    # a guard for the code under test: an 8 GiB grid would fail here instead of swapping
    resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30))


def test_a_box_in_millimetres_is_one_error_line_naming_it_not_gigabytes(tmp_path):
    g = small_scene()
    g.objects.append(SceneObject(id="crate_mm", category="crate", room="kitchen_0",
                                 type="other", box=Box(center=(3000, 1000, 1),
                                                       extent=(0.4, 0.3, 0.2))))
    plan = tmp_path / "plan.json"
    save_plan(plan_for([("cup", "table_b")], g), plan)
    p = run_cli("execute", plan, "-o", tmp_path / "run", timeout=300,
                preexec_fn=_limited_memory)
    line = _one_error_line(p)
    assert p.returncode == 2, p.stderr
    assert "crate_mm" in line and "millimetres" in line and "$.aeg.objects[" in line, line
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("gl, video", [("bogus", False), ("glfw", True), ("osmesa", True)])
def test_a_gl_that_cannot_work_is_one_line_and_leaves_no_run_folder(tmp_path, gl, video):
    plan = tmp_path / "plan.json"
    save_plan(plan_for([("cup", "table_b")]), plan)
    out = tmp_path / "run"
    args = ["execute", plan, "-o", out] + (["--video"] if video else [])
    p = run_cli(*args, env=cli_env(MUJOCO_GL=gl, PYOPENGL_PLATFORM=None, DISPLAY=None,
                                   WAYLAND_DISPLAY=None), timeout=300)
    line = _one_error_line(p)
    assert p.returncode == 2 and "MUJOCO_GL" in line and repr(gl) in line, p.stderr
    assert not out.exists()


def test_a_bad_gl_in_a_batch_is_one_line_before_the_batch_folder_exists(tmp_path):
    plans = []
    for name in ("a", "b"):
        plans.append(tmp_path / f"{name}.json")
        save_plan(plan_for([("cup", "table_b")]), plans[-1])
    p = run_cli("execute", *plans, "--out", tmp_path / "batch",
                env=cli_env(MUJOCO_GL="bogus"), timeout=300)
    line = _one_error_line(p)
    assert p.returncode == 2 and "MUJOCO_GL='bogus'" in line, p.stderr
    assert not (tmp_path / "batch").exists()


@pytest.mark.parametrize("name", ["tidied.json", "result.json"])
def test_a_plan_inside_run_dir_named_like_its_output_is_refused_before_any_work(tmp_path, name):
    out = tmp_path / "run"
    out.mkdir()
    plan = out / name
    save_plan(plan_for([("cup", "table_b")]), plan)
    before = plan.read_bytes()
    p = run_cli("execute", plan, "-o", out, timeout=300)
    line = _one_error_line(p)
    assert p.returncode == 2 and "would overwrite the input file" in line, p.stderr
    assert plan.read_bytes() == before
    assert sorted(x.name for x in out.iterdir()) == [name]


def _edited_plan(tmp_path, edit) -> Path:
    plan = tmp_path / "plan.json"
    save_plan(plan_for([("cup", "table_b")]), plan)
    data = json.loads(plan.read_text())
    edit(data)
    plan.write_text(json.dumps(data))
    return plan


def test_a_plan_of_another_version_is_refused_as_apply_and_score_refuse_it(tmp_path):
    plan = _edited_plan(tmp_path, lambda d: d.update(version=99))
    for args in (["execute", plan], ["apply", plan, "-o", tmp_path / "t.json"]):
        p = run_cli(*args, timeout=300)
        line = _one_error_line(p)
        assert p.returncode == 2 and "$.version" in line and "99" in line, (args, p.stderr)


def test_a_move_whose_from_disagrees_with_the_scene_is_refused(tmp_path):
    plan = _edited_plan(tmp_path, lambda d: d["moves"][0].update({"from": "counter"}))
    p = run_cli("execute", plan, timeout=300)
    line = _one_error_line(p)
    assert p.returncode == 2 and "$.moves[0].from" in line, p.stderr
    assert "'counter'" in line and "'table_a'" in line


def test_a_no_op_move_is_reported_as_a_no_op_not_a_success(tmp_path):
    plan = tmp_path / "plan.json"
    save_plan(plan_for([("cup", "table_a")]), plan)  # the cup is on table_a already
    p = run_cli("execute", plan, "-o", tmp_path / "run", "--json", timeout=600)
    assert p.returncode == 0, p.stderr
    s = json.loads(p.stdout)
    assert s["succeeded"] == 0 and s["failed"] == []
    assert s["no_op"] == [{"object": "cup", "on": "table_a"}]
    result = json.loads((tmp_path / "run" / "result.json").read_text())
    assert result["outcomes"][0]["status"] == "no-op"
    assert result["outcomes"][0]["path_m"] == 0
    report = (tmp_path / "run" / "report.html").read_text()
    assert "0 of 1 moves done in the simulator; 1 no-op (already on the target)" in report


def test_report_refuses_a_run_of_another_house(good_run, tmp_path):
    other = small_scene()
    other.name = "another_house"
    other.obj("table_b").box = other.obj("table_b").box.model_copy(
        update={"center": (3.5, 2.5, 0.375)})
    plan = tmp_path / "other_plan.json"
    save_plan(plan_for([("cup", "table_b")], other), plan)
    p = run_cli("report", plan, "-o", tmp_path / "r.html", "--run", good_run["out"],
                timeout=300)
    line = _one_error_line(p)
    assert p.returncode == 2 and "another scene" in line and "result.json" in line, p.stderr
    assert not (tmp_path / "r.html").exists()
    # its own plan's report takes the run
    ok = run_cli("report", good_run["plan"], "-o", tmp_path / "own.html", "--run",
                 good_run["out"], timeout=300)
    assert ok.returncode == 0, ok.stderr
