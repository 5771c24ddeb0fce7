"""The batch forms ``tidy SCENE... --out DIR`` and ``execute PLAN... --out DIR`` (no Ray here;
tests/test_scale.py runs them on a real local Ray instance)."""

import json
import shutil
from pathlib import Path

import pytest

from tidyscene.aeg.results import load_plan
from tidyscene.cli import run_captured

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def plans(tmp_path_factory):
    """Two plans from the batch tidy of the two example houses."""
    out = tmp_path_factory.mktemp("batch") / "plans"
    scenes = [EXAMPLES / "two_rooms.json", EXAMPLES / "merom_1_ep0.json"]
    r = run_captured(["tidy", *scenes, "--out", out, "--json"])
    assert r.returncode == 0, r.stderr
    return out, json.loads(r.stdout), scenes


def test_batch_tidy_writes_a_plan_per_scene_and_resumes(plans):
    out, info, scenes = plans
    assert info["inputs"] == 2 and info["done_now"] == 2 and not info["failed"]
    for name in ("two_rooms", "merom_1_ep0"):
        p = load_plan(out / f"{name}.plan.json")
        assert p.aeg.name  # a real plan of that scene
    recs = [json.loads(x) for x in (out / "items.jsonl").read_text().splitlines()]
    assert sorted(r["item"] for r in recs) == ["merom_1_ep0", "two_rooms"]
    assert info["moves"] == sum(r["moves"] for r in recs) > 0
    again = run_captured(["tidy", *scenes, "--out", out, "--json"])
    assert again.returncode == 0, again.stderr
    info2 = json.loads(again.stdout)
    assert info2["done_now"] == 0 and info2["skipped"] == 2 and info2["moves"] == info["moves"]
    assert len((out / "items.jsonl").read_text().splitlines()) == 2


def test_batch_execute_matches_one_plan_runs(plans, tmp_path):
    out, _, _ = plans
    files = [out / "two_rooms.plan.json", out / "merom_1_ep0.plan.json"]
    r = run_captured(["execute", *files, "--out", tmp_path / "runs", "--json"])
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    one = run_captured(["execute", files[0], "-o", tmp_path / "one", "--json"])
    assert one.returncode == 0, one.stderr
    a = json.loads((tmp_path / "one" / "result.json").read_text())
    b = json.loads((tmp_path / "runs" / "two_rooms" / "result.json").read_text())
    for d in (a, b):
        d.pop("wall_seconds")
    assert a == b
    for f in ("tidied.json", "world.xml", "report.html"):
        assert (tmp_path / "runs" / "two_rooms" / f).exists()
    assert (tmp_path / "one" / "world.xml").read_text() == (
        tmp_path / "runs" / "two_rooms" / "world.xml").read_text()
    assert info["moves"] >= json.loads(one.stdout)["moves"]


@pytest.mark.parametrize(
    "args, says",
    [
        (["tidy", "A", "B", "-o", "x.json"], "give --out DIR"),
        (["tidy", "A", "--out", "D", "-o", "x.json"], "drop --output"),
        (["execute", "A", "--out", "D", "--video"], "drop --video"),
        (["execute", "A", "--ray"], "--ray: give --out DIR"),
    ],
)
def test_batch_options_are_not_mixed(args, says):
    r = run_captured(args)
    assert r.returncode == 2 and says in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_two_inputs_of_one_name_are_refused(tmp_path):
    (tmp_path / "a").mkdir()
    shutil.copy(EXAMPLES / "two_rooms.json", tmp_path / "a" / "two_rooms.json")
    r = run_captured(["tidy", EXAMPLES / "two_rooms.json", tmp_path / "a" / "two_rooms.json",
                      "--out", tmp_path / "o"])
    assert r.returncode == 2 and "same name" in r.stderr, r.stderr
