"""``tidyscene rank`` as a user runs it (real learned prior, no text model)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


def run(*args, tmp_path):
    env = {**os.environ, "TIDYSCENE_CACHE_DIR": str(tmp_path / "cache"), "HF_HUB_OFFLINE": "1"}
    return subprocess.run(
        [sys.executable, "-m", "tidyscene", "rank", *map(str, args)],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )


@pytest.mark.model
def test_rank_json_contract_matches_detect(tmp_path):
    p = run(DEMO, "--llm", "prior", "--json", tmp_path=tmp_path)
    assert p.returncode == 0, p.stderr[-2000:]
    out = json.loads(p.stdout)
    assert set(out) == {"objects", "usage"}
    d = subprocess.run(
        [sys.executable, "-m", "tidyscene", "detect", str(DEMO), "--llm", "prior", "--json"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    verdict = {
        j["object"]: (j["misplaced"], j["score"]) for j in json.loads(d.stdout)["judgements"]
    }
    assert len(out["objects"]) == len(verdict)
    for o in out["objects"]:
        assert set(o) == {"object", "current", "misplaced", "score", "scores"}
        assert (o["misplaced"], o["score"]) == verdict[o["object"]]
        assert o["current"] is None or o["current"] in o["scores"]
        assert all(0 <= v <= 100 for v in o["scores"].values())
    t = run(DEMO, "--llm", "prior", tmp_path=tmp_path)
    assert t.returncode == 0 and "#1" in t.stdout


def test_rank_bad_scene_is_one_line_exit_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"objects": 3}')
    p = run(bad, tmp_path=tmp_path)
    assert p.returncode == 2
    assert len(p.stderr.strip().splitlines()) == 1 and str(bad) in p.stderr
    assert "Traceback" not in p.stderr


@pytest.mark.model
def test_rank_table_names_places_as_the_moves_table_does(tmp_path, monkeypatch):
    """A CamelCase house (AI2-THOR names): the table shows names and rooms in words, with ids."""
    from tidyscene.prior.check import NAMING_SETS, house_scene, load_check
    from tidyscene.scene.io import save_scene

    scene = tmp_path / "camelcase.json"
    save_scene(house_scene(load_check(NAMING_SETS["camelcase"]).houses[0]), scene)
    monkeypatch.setenv("COLUMNS", "300")  # one row per object: the cells are not folded
    t = run(scene, "--llm", "prior", tmp_path=tmp_path)
    assert t.returncode == 0, t.stderr[-2000:]
    assert "side table in the bedroom side_table_1" in t.stdout
    assert "alarm clock alarm_clock_0" in t.stdout
    assert "(Bedroom)" not in t.stdout and "LivingRoom" not in t.stdout
