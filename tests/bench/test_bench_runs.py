"""Results on disk: resume after an interruption, shards + merge give an unsharded run's numbers."""

import json

import pytest

from tidyscene.bench import housekeep
from tidyscene.bench.episodes import bundled_episode_files
from tidyscene.bench.merge import merge
from tidyscene.bench.methods import parse_methods
from tidyscene.bench.runs import ITEMS_FILE, Run, parse_shard, read_items, sum_usage
from tidyscene.errors import InputError

VAL = [p for p in bundled_episode_files(("val",)) if "Merom" in p.name]
METHODS = parse_methods(["random,housekeep-roberta-cm"], housekeep.METHODS, ())


def _run(out, **kw):
    args = dict(
        files=VAL,
        methods=METHODS,
        llm="embedding",
        out=out,
        per_scene=4,
        messy=4,
        seed=3,
        progress=False,
    )
    args.update(kw)
    return housekeep.run_housekeep(**args)


def test_parse_shard():
    assert parse_shard("2/4") == (2, 4) and parse_shard(None) == (1, 1)
    for bad in ("0/2", "3/2", "x", "1/0"):
        with pytest.raises(InputError):
            parse_shard(bad)


def test_torn_last_line_is_skipped(tmp_path):
    (tmp_path / ITEMS_FILE).write_text('{"item": "a", "method_key": "m"}\n{"item": "b", "met')
    assert [r["item"] for r in read_items(tmp_path)] == ["a"]


def test_sum_usage():
    assert sum_usage([{"calls": 1, "seconds": 0.5}, {"calls": 2, "seconds": 0.25}, {}]) == {
        "calls": 3,
        "seconds": 0.75,
    }


def test_shards_merge_to_the_unsharded_numbers(tmp_path):
    whole = _run(tmp_path / "whole")
    parts = [tmp_path / "p1", tmp_path / "p2"]
    p1 = _run(parts[0], shard=(1, 2))
    _run(parts[1], shard=(2, 2))
    assert p1["methods"]["random"]["counts"]["episodes"] == 2
    _, _, merged = merge(parts, tmp_path / "merged")
    assert merged["methods"] == whole["methods"]
    assert whole["methods"]["random"]["counts"]["messy_scenes"] == 4
    # merging refuses parts made with different settings
    _run(tmp_path / "other", seed=4, shard=(2, 2))
    with pytest.raises(InputError):
        merge([parts[0], tmp_path / "other"], tmp_path / "bad")


def test_killed_run_resumes_without_redoing_finished_items(tmp_path, monkeypatch):
    full = _run(tmp_path / "full")
    real = housekeep.run_unit
    done: list[tuple[str, str]] = []

    def interrupting(unit, ut, spec, *a, **k):
        if len(done) == 3:
            raise KeyboardInterrupt
        rec = real(unit, ut, spec, *a, **k)
        done.append((unit.item, spec.label))
        return rec

    monkeypatch.setattr(housekeep, "run_unit", interrupting)
    out = tmp_path / "killed"
    with pytest.raises(KeyboardInterrupt):
        _run(out)
    first = {(r["item"], r["method"]) for r in read_items(out)}
    assert first == set(done) and len(first) == 3

    again: list[tuple[str, str]] = []

    def spying(unit, ut, spec, *a, **k):
        again.append((unit.item, spec.label))
        return real(unit, ut, spec, *a, **k)

    monkeypatch.setattr(housekeep, "run_unit", spying)
    resumed = _run(out)
    assert not set(again) & first  # nothing finished is done twice
    assert len(again) == 8 - 3  # 4 episodes x 2 methods, 3 were finished
    assert resumed["methods"] == full["methods"]
    lines = (out / ITEMS_FILE).read_text().splitlines()
    assert len(lines) == 8 and all(json.loads(x)["method_key"] for x in lines)


def test_results_dir_of_another_bench_is_refused(tmp_path):
    Run.open(tmp_path, "tidybot", {})
    with pytest.raises(InputError):
        Run.open(tmp_path, "housekeep", {})
