"""``tidyscene graph categories --check SCENE`` as a user runs it."""

import json
import os
import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(*args, tmp_path):
    env = {**os.environ, "TIDYSCENE_CACHE_DIR": str(tmp_path / "cache"), "HF_HUB_OFFLINE": "1"}
    return subprocess.run([sys.executable, "-m", "tidyscene", "graph", "categories",
                           *map(str, args)], capture_output=True, text=True, env=env,
                          timeout=600)


def test_check_reports_every_name_with_how_kind_and_strength(tmp_path):
    p = run("--check", EXAMPLES / "two_rooms.json", "--json", tmp_path=tmp_path)
    assert p.returncode == 0, p.stderr[-2000:]
    out = json.loads(p.stdout)
    assert set(out) == {"file", "matcher", "names", "summary"}
    rows = out["names"]
    assert {"id", "type", "category", "room", "how", "kind", "strength", "modifiers"} == set(
        rows[0])
    assert {r["type"] for r in rows} == {"room", "carriable", "receptacle"}
    assert all(r["how"] in ("exact", "alias", "sub-phrase", "embedding", "not a receptacle",
                            "none") for r in rows)
    text = run("--check", EXAMPLES / "two_rooms.json", "--type", "receptacle",
               tmp_path=tmp_path)
    assert text.returncode == 0 and "at full strength" in text.stdout


def test_check_bad_input_is_one_line_exit_2(tmp_path):
    p = run("--check", tmp_path / "missing.json", tmp_path=tmp_path)
    assert p.returncode == 2 and "Traceback" not in p.stderr
    p = run("--check", EXAMPLES / "two_rooms.json", "--type", "other", tmp_path=tmp_path)
    assert p.returncode == 2 and "--type" in p.stderr and "Traceback" not in p.stderr
