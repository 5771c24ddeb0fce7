"""``tidyscene prior eval --json`` keeps its contract; ``prior train`` writes weights + record."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

import tidyscene.cli as cli

pytestmark = pytest.mark.model


@pytest.fixture(scope="module")
def app():
    cli._register()
    return cli.app


def test_eval_json_contract(app):
    r = CliRunner().invoke(app, ["prior", "eval", "--json"])
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    assert set(out["orr_map"]) == {"prior", "roberta-cm", "glove-cm", "zs-mlm"}
    assert out["orr_map"]["roberta-cm"] == pytest.approx(0.81, abs=0.006)
    assert out["orr_map"]["glove-cm"] == pytest.approx(0.76, abs=0.006)
    # the shipped prior beats Housekeep's best baseline on unseen objects
    assert out["orr_map"]["prior"] > out["orr_map"]["roberta-cm"]
    assert "minilm-cosine" in out["extra"]["orr_map"]


def test_eval_with_missing_weights_is_one_line_exit_2(tmp_path):
    import subprocess
    import sys

    p = subprocess.run(
        [sys.executable, "-m", "tidyscene", "prior", "eval", "--weights", str(tmp_path / "x.npz")],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2
    assert "x.npz" in p.stderr and "Traceback" not in p.stderr


def test_check_json_contract(app):
    r = CliRunner().invoke(app, ["prior", "check", "--llm", "random:0", "--json"])
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    assert set(out) == {"llm", "top1", "passed", "total", "misses"}
    assert out["total"] >= 100 and 0 <= out["top1"] <= 1
    assert out["passed"] + len(out["misses"]) == out["total"]
