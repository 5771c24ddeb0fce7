"""``bench ask``'s numbers from its records: the ``--json`` contract, the episodes it samples."""

import json
from pathlib import Path

from tidyscene.bench.ask import aggregate, arm_label, arms, plot_curve, sample

ROOT = Path(__file__).resolve().parents[2]
HOUSE = ROOT / "src" / "tidyscene" / "data" / "housekeep" / "episodes" / \
    "train__Pomaria_0_int.json.gz"


def rec(house, ep, k, rule, **n):
    base = {"misplaced": 4, "fixed": 1, "moved": 2, "moved_misplaced": 2, "moved_correct": 1,
            "unsure": 1, "worse_moves": 0, "carriables": 8, "moved_already_correct": 0,
            "broken": 0, "questions": k, "answered": k, "leave": 0}
    base.update(n)
    return {**base, "item": f"{house}/ep{ep:04d}", "house": house,
            "method": arm_label(k, rule), "method_key": arm_label(k, rule) + "#x", "k": k,
            "rule": rule}


def test_the_json_contract_per_k_and_per_rule(tmp_path):
    todo = arms((0, 1), ("naive",))
    assert todo == [(0, "value"), (1, "value"), (1, "naive")]
    files = [Path("train__A.json.gz"), Path("train__B.json.gz")]
    recs = [rec("train__A", 1, 0, "value"), rec("train__B", 2, 0, "value"),
            rec("train__A", 1, 1, "value", fixed=3, moved_correct=3, moved=3,
                moved_already_correct=1, broken=1),
            rec("train__B", 2, 1, "value", fixed=2, moved_correct=2, moved=4),
            rec("train__A", 1, 1, "naive", questions=0, answered=0),
            rec("train__C", 3, 1, "value", fixed=4)]  # another house: not in this result
    res = aggregate(recs, todo, files)
    k1 = res["k"]["1"]
    assert set(res["k"]) == {"0", "1"} and set(res["compare"]) == {"value", "naive"}
    assert (k1["questions_asked"], k1["fixed"], k1["misplaced"]) == (2, 5, 8)
    assert k1["fixed_share"] == 0.625 and k1["correct_share"] == round(5 / 7, 4)
    assert (k1["worse"], k1["moved_already_correct"], k1["broken"]) == (0, 1, 1)
    # objects in a correct place: 16 scored, 8 misplaced, 5 fixed, 1 broken
    assert (k1["net"], k1["objects"], k1["correct_after"]) == (4, 16, 12)
    assert k1["correct_after_share"] == 0.75
    assert res["compare"]["value"] == k1 and res["compare"]["naive"]["questions_asked"] == 0
    assert res["houses"]["train__A"]["k"]["1"]["fixed"] == 3
    json.dumps(res)  # the --json result as printed
    out = plot_curve({**res, "paired": {"list": res["compare"]["naive"]}}, tmp_path / "ask.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_episodes_are_bench_trusts_sample():
    import random

    from tidyscene.scene.importers.housekeep import read_episodes

    idx = list(range(len(read_episodes(HOUSE)["episodes"])))
    random.Random(f"{HOUSE.name}:0").shuffle(idx)
    assert sample(HOUSE, 5) == sorted(idx[:5]) == sorted(sample(HOUSE, 5))
    assert sample(HOUSE, 5, start=180) == sorted(idx[180:185])


ASK = ["bench", "ask", "--episodes", str(HOUSE), "--episodes-per-house", "3", "--k", "0,1",
       "--compare", "naive", "--quiet", "--json"]


def _ask(out: Path, *extra: str) -> dict:
    from tidyscene.cli import run_captured

    r = run_captured([*ASK, "--out", str(out), *extra])
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def _records(out: Path) -> list[str]:
    from tidyscene.bench.runs import read_items

    return sorted(json.dumps(r, sort_keys=True) for r in read_items(out))


def test_on_ray_the_same_records_and_a_resumed_chain_goes_on_with_its_memory(tmp_path):
    # a real local Ray instance (one task per (house, arm) chain) against the run without it
    import pytest

    ray = pytest.importorskip("ray")
    from tidyscene.bench.runs import ITEMS_FILE

    plain = _ask(tmp_path / "plain")
    ray.init(address="local", num_cpus=2, include_dashboard=False, logging_level="ERROR")
    try:
        on_ray = _ask(tmp_path / "ray", "--ray")
        assert on_ray["k"] == plain["k"] and on_ray["compare"] == plain["compare"]
        assert _records(tmp_path / "ray") == _records(tmp_path / "plain")
        assert len(_records(tmp_path / "ray")) == 3 * 3  # episodes x arms
        # the last two episodes of the K=1 chain lost: resumed from the first one's memory
        items = tmp_path / "ray" / ITEMS_FILE
        lines = items.read_text(encoding="utf-8").splitlines()
        last = [i for i, ln in enumerate(lines) if json.loads(ln)["method"] == "value@1"][1:]
        items.write_text("".join(ln + "\n" for i, ln in enumerate(lines) if i not in last),
                         encoding="utf-8")
        again = _ask(tmp_path / "ray", "--ray")
        assert again["k"] == plain["k"]
        assert _records(tmp_path / "ray") == _records(tmp_path / "plain")
    finally:
        ray.shutdown()


def test_paired_records_and_their_per_episode_differences():
    from tidyscene.bench.ask import paired_diff, paired_label

    def prec(ep, rule, fixed, moved=2, moved_correct=1, broken=0):
        r = rec("train__A", ep, 1, rule, fixed=fixed, moved=moved, moved_correct=moved_correct,
                broken=broken)
        return {**r, "method": paired_label(rule), "method_key": paired_label(rule) + "#x"}

    recs = [prec(1, "value", 3), prec(1, "list", 1, broken=1), prec(2, "value", 2),
            prec(2, "list", 2), prec(3, "value", 1, moved_correct=2), prec(3, "list", 2)]
    res = aggregate(recs, arms((1,), ()), [Path("train__A.json.gz")], paired=("value", "list"))
    assert res["paired"]["value"]["fixed"] == 6 and res["paired"]["list"]["fixed"] == 5
    d = res["paired_diff"]["list"]
    assert d["episodes"] == 3
    assert (d["fixed"]["total"], d["fixed"]["better"], d["fixed"]["worse"]) == (1, 1, 1)
    assert (d["wrong_moves"]["total"], d["wrong_moves"]["better"]) == (-1, 1)
    assert (d["broken"]["total"], d["broken"]["better"], d["broken"]["worse"]) == (-1, 1, 0)
    # net = fixed - broken: +3 vs 0 in episode 1, 2 vs 2, 1 vs 2
    assert (d["net"]["total"], d["net"]["better"], d["net"]["worse"]) == (2, 1, 1)
    assert res["paired"]["list"]["net"] == 4 and res["paired"]["value"]["net"] == 6
    lo, hi = d["fixed"]["ci95"]
    assert lo <= 1 <= hi and d["fixed"]["sign_p"] == 1.0
    # only the episodes both rules have
    assert paired_diff({"a": recs[0]}, {"b": recs[1]})["episodes"] == 0


def test_a_paired_run_keeps_its_value_chain_as_the_k1_arm_without_running_it_twice(tmp_path):
    # the K = 1 value arm asks the same questions from the same memory as the paired chain's
    # value records: it is those records, the same as a run without --paired gives
    from tidyscene.bench.runs import read_items

    plain = _ask(tmp_path / "plain")
    paired = _ask(tmp_path / "paired", "--paired")
    assert paired["k"] == plain["k"]
    recs = list(read_items(tmp_path / "paired"))
    by = {}
    for r in recs:
        by.setdefault(r["method"], []).append(r)
    assert sorted(by) == ["paired-naive@1", "paired-value@1", "value@0", "value@1"]
    assert all(len(v) == 3 for v in by.values())  # each episode once per arm: nothing twice
    # written by the paired chain (each just before the paired record of its episode), not by
    # a chain of its own
    for i, r in enumerate(recs):
        if r["method"] == "value@1":
            assert (recs[i + 1]["method"], recs[i + 1]["item"]) == ("paired-value@1", r["item"])
    k1 = sorted(json.dumps(r, sort_keys=True) for r in by["value@1"])
    assert k1 == sorted(json.dumps(r, sort_keys=True) for r in read_items(tmp_path / "plain")
                        if r["method"] == "value@1")
    assert [{**r, "method": "", "method_key": ""} for r in by["value@1"]] == \
        [{**r, "method": "", "method_key": ""} for r in by["paired-value@1"]]
    assert paired["paired"]["value"] == plain["k"]["1"]


def test_an_unknown_calibration_is_one_line_before_any_episode(tmp_path):
    from tidyscene.cli import run_captured

    r = run_captured([*ASK, "--out", str(tmp_path / "x"), "--calibration", "ask-v0"])
    assert r.returncode == 2 and "ask-v0" in r.stderr and "ask-v3" in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()
