"""The method's commands as a user runs them (real embedding judge, no text model: fast)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


def run(*args, tmp_path, check=True):
    env = {**os.environ, "TIDYSCENE_CACHE_DIR": str(tmp_path / "cache"), "HF_HUB_OFFLINE": "1"}
    p = subprocess.run(
        [sys.executable, "-m", "tidyscene", *map(str, args)],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    if check and p.returncode != 0:
        raise AssertionError(f"exit {p.returncode}: {p.stderr[-2000:]}")
    return p


@pytest.fixture(scope="module")
def tidied(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("cli")
    plan = tmp / "plan.json"
    # --unsafe: the paper's planner moves every flagged object (safe moves: tests/aeg/test_trust)
    p = run("tidy", DEMO, "-o", plan, "--llm", "embedding", "--unsafe", "--json", tmp_path=tmp)
    return tmp, plan, json.loads(p.stdout)


@pytest.mark.model
def test_tidy_json_contract(tidied):
    _, plan, out = tidied
    assert set(out) >= {"misplaced", "moves", "usage"}
    assert out["misplaced"] and all(
        set(m) == {"object", "receptacle", "score"} for m in out["misplaced"]
    )
    assert all(set(mv) >= {"object", "from", "to", "ranking", "analysis"} for mv in out["moves"])
    assert all(len(mv["ranking"]) <= 8 and mv["ranking"][0] == mv["to"] for mv in out["moves"])
    scene = json.loads(DEMO.read_text())
    recs = {o["id"] for o in scene["objects"] if o["type"] == "receptacle"}
    assert all(mv["to"] in recs for mv in out["moves"])
    assert {m["object"] for m in out["misplaced"]} == {mv["object"] for mv in out["moves"]}
    assert out["unsure"] == []
    assert json.loads(plan.read_text())["format"] == "tidyscene.plan"


@pytest.mark.model
def test_apply_then_detect_and_heatmap(tidied):
    tmp, plan, out = tidied
    tidy_scene = tmp / "tidied.json"
    run("apply", plan, "-o", tidy_scene, tmp_path=tmp)
    g = json.loads(tidy_scene.read_text())
    on = {r["source"]: r["target"] for r in g["relations"] if r["kind"] == "on"}
    for mv in out["moves"]:
        assert on[mv["object"]] == mv["to"]
    det = json.loads(run("detect", tidy_scene, "--llm", "random", "--json", tmp_path=tmp).stdout)
    assert len(det["judgements"]) == 9
    png = tmp / "coffee.png"
    hm = json.loads(
        run(
            "heatmap",
            tidy_scene,
            "--activity",
            "make coffee",
            "-o",
            png,
            "--llm",
            "random",
            "--json",
            tmp_path=tmp,
        ).stdout
    )
    assert png.stat().st_size > 1000 and len(hm["scores"]) == len(g["objects"])
    top = next(iter(hm["scores"]))
    assert top and all(0 <= v <= 100 for v in hm["scores"].values())
    table = run("detect", tidy_scene, "--llm", "random", tmp_path=tmp).stdout
    assert "carriables misplaced" in table


def test_bad_input_is_one_line_and_exit_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "tidyscene.scene", "version": 1, "objects": [{"id": "a"}]}')
    p = run(
        "tidy", bad, "-o", tmp_path / "p.json", "--llm", "random", tmp_path=tmp_path, check=False
    )
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert str(bad) in p.stderr and "$.objects[0]" in p.stderr
    p = run("apply", DEMO, "-o", tmp_path / "x.json", tmp_path=tmp_path, check=False)
    assert p.returncode == 2 and "not a plan file" in p.stderr
    p = run(
        "tidy",
        DEMO,
        "-o",
        tmp_path / "p.json",
        "--context",
        "nonsense",
        "--llm",
        "random",
        tmp_path=tmp_path,
        check=False,
    )
    assert p.returncode == 2 and "--context" in p.stderr
    p = run(
        "tidy",
        DEMO,
        "-o",
        tmp_path / "p.json",
        "--llm",
        "random+embedding",
        tmp_path=tmp_path,
        check=False,
    )
    assert p.returncode == 2 and "language model" in p.stderr
