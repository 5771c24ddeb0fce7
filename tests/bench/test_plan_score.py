"""tidyscene score: a plan against the truth of its scene."""

import json
from pathlib import Path

import pytest

from tidyscene.aeg.results import Misplacement, Move, Plan, Unsure, save_plan
from tidyscene.bench.plan_score import aggregate, score_plan
from tidyscene.errors import InputError
from tidyscene.scene.io import load_scene
from tidyscene.scene.relations import relate
from tidyscene.scene.truth import load_truth

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "examples" / "two_rooms.json"
TRUTH = ROOT / "examples" / "two_rooms.truth.json"


def make_plan(moves, unsure=()):
    g = relate(load_scene(SCENE))
    judged = [Misplacement(object=o, receptacle=g.support_of(o), score=s, misplaced=s <= 50)
              for o, s in (("plate_0", 10.0), ("remote_control_0", 20.0), ("book_0", 80.0))]
    return Plan(aeg=g, judgements=judged, moves=list(moves), unsure=list(unsure))


def mv(obj, src, dst, scores, from_score=None):
    return Move(object=obj, from_=src, to=dst, ranking=[dst], scores=scores,
                from_score=from_score)


def test_verdicts_and_rates():
    plan = make_plan([
        mv("plate_0", "sofa_0", "bottom_cabinet_0", {"bottom_cabinet_0": 90.0}, 10.0),
        mv("book_0", "coffee_table_0", "counter_0", {"counter_0": 30.0}, 80.0),
    ], unsure=[Unsure(object="remote_control_0", receptacle="counter_0", score=20.0,
                      reason="no clearly better place")])
    s = score_plan(plan, load_truth(TRUTH))
    assert [r.verdict for r in s.objects] == ["fixed", "left misplaced (unsure)", "broken"]
    assert (s.moved, s.moved_misplaced, s.moved_correct, s.fixed) == (2, 1, 1, 1)
    assert (s.misplaced, s.left_misplaced, s.misplaced_after, s.unsure) == (2, 1, 2, 1)
    assert s.worse_moves == 1  # the book: 80 where it was, 30 where it goes
    d = s.as_dict()
    assert d["rates"] == {"moved_misplaced": 0.5, "moved_correct": 0.5, "fixed_of_misplaced": 0.5}
    agg = aggregate([s, s])
    assert agg["plans"] == 2 and agg["moved"] == 4 and agg["rates"]["moved_correct"] == 0.5


def test_worse_move_falls_back_to_detection_score():
    plan = make_plan([mv("remote_control_0", "counter_0", "sofa_0", {"sofa_0": 15.0})])
    s = score_plan(plan, load_truth(TRUTH))
    assert s.worse_moves == 1 and s.objects[1].verdict == "fixed"


def test_truth_of_another_scene_is_rejected(tmp_path):
    t = json.loads(TRUTH.read_text())
    t["items"][0]["start"] = "counter_0"
    bad = tmp_path / "t.json"
    bad.write_text(json.dumps(t))
    with pytest.raises(InputError, match=r"\$\.items\[0\]\.start.*another scene"):
        score_plan(make_plan([]), load_truth(bad), str(bad))


def run(*args):
    from tidyscene.cli import run_captured

    res = run_captured(list(args))
    return res.returncode, res.stdout, res.stderr


def test_cli_score(tmp_path):
    p = tmp_path / "plan.json"
    save_plan(make_plan([mv("plate_0", "sofa_0", "bottom_cabinet_0", {"bottom_cabinet_0": 90.0},
                           10.0)]), p)
    code, out, _ = run("score", p, "--truth", TRUTH, "--json")
    assert code == 0
    d = json.loads(out)
    assert d["moved"] == 1 and d["rates"]["moved_correct"] == 1.0 and d["left_misplaced"] == 1
    code, out, _ = run("score", p, "--truth", TRUTH)
    assert code == 0 and "fixed" in out
    assert "1 goes to a correct place" in out and "1 was misplaced" in out
    code, _, err = run("score", p, "--truth", tmp_path / "nope.json")
    assert code == 2 and "no such file" in err


def test_report_shows_truth_and_unsure(tmp_path):
    plan = make_plan(
        [mv("plate_0", "sofa_0", "bottom_cabinet_0", {"bottom_cabinet_0": 90.0}, 10.0)],
        unsure=[Unsure(object="remote_control_0", receptacle="counter_0", score=20.0,
                       best="sofa_0", best_score=24.0, reason="no place scores clearly higher")])
    p = tmp_path / "plan.json"
    save_plan(plan, p)
    out = tmp_path / "r.html"
    code, _, err = run("report", p, "-o", out, "--truth", TRUTH)
    assert code == 0, err
    html = out.read_text()
    assert "Against the truth" in html and "left misplaced (unsure)" in html
    assert "Unsure, left in place" in html and "no place scores clearly higher" in html
    code, _, _ = run("report", p, "-o", tmp_path / "r2.json")
    assert code == 0 and "Against the truth" not in (tmp_path / "r2.json").read_text()
