"""The method's options are made once (tidyscene.aeg.settings.OPTIONS): every command that
takes them, and the benchmarks' ``ours:key=value``, read the same table and reach the same
settings."""

import ast
from pathlib import Path

import click
import pytest
import typer.main

from tidyscene.aeg.safety import Rules
from tidyscene.aeg.settings import OPTIONS, RULES, Settings, configure_options
from tidyscene.bench import housekeep
from tidyscene.bench.methods import ours_config, parse_method
from tidyscene.cli import _register, app
from tidyscene.errors import InputError

SRC = Path(__file__).resolve().parents[2] / "src" / "tidyscene"


def command(name: str) -> click.Command:
    _register()
    return typer.main.get_command(app).commands[name]


def flags(name: str) -> set[str]:
    return {f for p in command(name).params for f in (*p.opts, *p.secondary_opts)}


def test_tidy_takes_every_option_and_plan_every_one_but_the_context():
    want = {o.flag for o in OPTIONS.values()}
    assert want <= flags("tidy")
    assert want - {"--context"} <= flags("plan") and "--context" not in flags("plan")
    assert {"--mode", "--threshold"} <= flags("rank")
    assert "--known" in flags("tidy") and "--no-known" in flags("tidy")


def test_help_reads_the_default_from_the_settings():
    helps = {p.name: p.help for p in command("tidy").params}
    r, s = Rules(), Settings()
    assert helps["margin"].endswith(f"Default {r.margin:g}.")
    assert helps["room_margin"].endswith(f"Default {r.room_margin:g}.")
    assert helps["decision_margin"].endswith(f"Default {s.decision_margin:g}.")
    assert helps["context"].endswith("Default full; lazy with --fast.")
    assert helps["top_k"].endswith(f"Default {s.top_k}.")
    assert helps["known"].endswith("Default off.")


def test_every_option_is_a_benchmark_option_with_the_cli_s_meaning():
    given = {"margin": "30", "target_bar": "60", "lead": "5", "lead_kind": "room",
             "room_margin": "5", "second": "knowledge", "agree": "10", "agree_bar": "20",
             "known": "1", "decision_margin": "5", "top_k": "4", "threshold": "55",
             "all_scores": "1", "retrieval": "score", "context": "vanilla", "mode": "auto",
             "prompting": "calibrated"}
    assert set(given) | {"fast", "unsafe"} == set(OPTIONS)
    spec = parse_method("ours:" + ",".join(f"{k}={v}" for k, v in given.items()),
                        housekeep.METHODS)
    cli = {k: (OPTIONS[k].kind(v) if OPTIONS[k].kind is not bool else v == "1")
           for k, v in given.items()}
    assert ours_config(spec) == configure_options(cli)
    s = ours_config(spec)[1]
    assert s.safety == Rules(margin=30, target_bar=60, lead=5, lead_kind="room",
                             room_margin=5, second="knowledge", agree=10, agree_bar=20,
                             known=True)
    assert (s.decision_margin, s.top_k, s.threshold, s.all_scores) == (5, 4, 55, True)
    assert spec.label.startswith("ours:agree=10,agree_bar=20,all_scores=1,")
    unsafe = ours_config(parse_method("ours:unsafe=1", housekeep.METHODS))[1]
    assert unsafe.safety is None and unsafe.decision_margin is None
    assert ours_config(parse_method("ours:fast=1", housekeep.METHODS))[1].context == "lazy"


def test_a_benchmark_option_s_value_is_checked():
    for bad in ("ours:margin=lots", "ours:margin=nan", "ours:lead_kind=house",
                "ours:unsafe=1,margin=3"):
        with pytest.raises(InputError):
            parse_method(bad, housekeep.METHODS)


def test_no_command_module_spells_a_planning_option():
    """A new option is a row of OPTIONS and a field of the settings: the commands that plan
    take them all from the table, so no command module names one (the few a judging command
    lists, such as ``mode`` and ``threshold``, aside)."""
    planning = [*RULES, "decision_margin", "top_k", "retrieval", "all_scores", "unsafe"]
    names = set(planning) | {OPTIONS[k].flag for k in planning}
    for path in [*(SRC / "cli").glob("*.py"), SRC / "bench" / "methods.py"]:
        spelled = {n.value for n in ast.walk(ast.parse(path.read_text(encoding="utf-8")))
                   if isinstance(n, ast.Constant) and n.value in names}
        assert not spelled, (path.name, spelled)
