"""``tidyscene execute``: outputs in RUN_DIR, --json keys, bad input as one line and exit 2."""

from __future__ import annotations

import json

import pytest
from sim_fixtures import plan_for

from tidyscene.aeg.results import save_plan
from tidyscene.cli import main


class _Result:
    def __init__(self, code, out, err):
        self.returncode, self.stdout, self.stderr = code, out, err


@pytest.fixture
def _run(capsys):
    def run(*args):
        with pytest.raises(SystemExit) as e:
            main([str(a) for a in args])
        out, err = capsys.readouterr()
        return _Result(e.value.code, out, err)

    return run


def test_execute_writes_run_dir_and_video(tmp_path, _run):
    plan = tmp_path / "plan.json"
    save_plan(plan_for([("cup", "table_b")]), plan)
    out = tmp_path / "run"
    r = _run("execute", plan, "-o", out, "--video", "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert list(s) == ["moves", "succeeded", "failed", "order", "travel_m", "baseline_travel_m",
                       "sim_seconds", "wall_seconds", "video", "placed_on_alternative", "no_op"]
    assert s["succeeded"] == 1 and s["order"] == ["cup"]
    video = out / "run.mp4"
    assert s["video"] == str(video) and video.stat().st_size > 10_000
    assert video.read_bytes()[4:8] == b"ftyp"  # an MP4 container
    result = json.loads((out / "result.json").read_text())
    assert result["outcomes"][0]["status"] == "done"
    tidied = json.loads((out / "tidied.json").read_text())
    assert {"kind": "on", "source": "cup", "target": "table_b"} in tidied["relations"]
    assert (out / "world.xml").read_text().startswith("<mujoco")
    assert 'src="run.mp4"' in (out / "report.html").read_text()


@pytest.mark.parametrize("moves, problem", [
    ([("ghost", "table_b")], "unknown object id 'ghost'"),
    ([("cup", "plant")], "target 'plant' is not a receptacle (other)"),
    ([("cup", "table_b"), ("cup", "counter")], "moves 'cup' twice"),
    ([("table_a", "table_b")], "'table_a' is a receptacle, not a carriable"),
])
def test_bad_plans_exit_2_with_one_line(tmp_path, _run, moves, problem):
    plan = tmp_path / "plan.json"
    save_plan(plan_for(moves), plan)
    r = _run("execute", plan)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and problem in lines[0] and str(plan) in lines[0], r.stderr


def test_not_a_plan_exits_2(tmp_path, _run):
    bad = tmp_path / "x.json"
    bad.write_text('{"format": "tidyscene.scene"}')
    r = _run("execute", bad)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
