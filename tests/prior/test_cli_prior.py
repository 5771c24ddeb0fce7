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
    assert set(out) == {"llm", "set", "top1", "passed", "total", "misses"}
    assert out["total"] >= 100 and 0 <= out["top1"] <= 1
    assert out["passed"] + len(out["misses"]) == out["total"]


def test_check_dev_set_and_bad_path(app, tmp_path):
    r = CliRunner().invoke(app, ["prior", "check", "--llm", "random:0", "--set", "dev", "--json"])
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    assert (out["set"], out["total"]) == ("dev", 201)
    assert all("/" in k for k in out["misses"])  # house/object keys in a multi-house set
    from tidyscene.errors import InputError

    # the CLI's entry point turns an InputError into one line and exit 2
    r = CliRunner().invoke(app, ["prior", "check", "--set", str(tmp_path / "none.yaml")])
    assert isinstance(r.exception, InputError) and "none.yaml" in str(r.exception)


def test_check_ask_json_and_bad_k(app):
    r = CliRunner().invoke(app, ["prior", "check", "--llm", "random:0", "--set", "scannet",
                                 "--ask", "0,1", "--json"])
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    # the plain check's keys as they are, then the per-K totals and the houses
    assert {"llm", "set", "top1", "passed", "total", "misses"} < set(out)
    assert set(out["ask"]) == {"0", "1"} and set(out["houses"]) == {"house"}
    assert out["ask"]["0"]["top1"] == out["passed"] and out["ask"]["0"]["questions"] == 0
    assert "house 1 of 1" in r.stderr
    from tidyscene.errors import InputError

    for bad in ("1,x", "-1", ""):
        r = CliRunner().invoke(app, ["prior", "check", "--set", "scannet", "--ask", bad])
        assert isinstance(r.exception, InputError) and "--ask" in str(r.exception)


def test_check_ask_table(app):
    r = CliRunner().invoke(app, ["prior", "check", "--llm", "random:0", "--set", "scannet",
                                 "--ask", "1"])
    assert r.exit_code == 0, r.output
    from tidyscene.aeg.profiles import make_judge
    from tidyscene.prior.check import load_check, run_check

    plain = run_check(make_judge("random:0", None), load_check("scannet"))
    assert f"{plain.total} objects in 1 house(s)" in r.stdout
    assert f"plain check: top place acceptable for {plain.passed} of {plain.total}" in r.stdout
    assert "K=1 house: " in r.stdout  # the one question, its object and answer
