"""The question rule's calibration: the shipped weights, read as the rule reads them."""

import json

import pytest

from tidyscene.ask.questions import CALIBRATION, AskParams, Open, chances, worth


def unsure(here, best):
    return Open("x_0", "unsure", 1.0, "why", here, top=best)


def move(here, top, lead):
    return Open("x_0", "move", 1.0, "why", here, top=top, lead=lead)


def test_the_shipped_weights_are_read_and_name_their_fit():
    data = json.loads(CALIBRATION.read_text(encoding="utf-8"))
    assert set(data["models"]) == {"unsure_fix", "move_fix", "move_save"}
    assert "benchmarks/ask_calibration.py" in data["fit"]
    for name, m in data["models"].items():
        names = data["features"][name.split("_")[0]]
        assert len(m["coef"]) == len(names) and 0 < m["rate"] < 1 and m["n"] > 100
        # every feature the weights read is one the open objects give
        assert set(names) <= set(unsure(5, 70).features()) == set(move(5, 95, 5).features())
    # the calibration the rule shipped before is still read, with its own features
    for o in (unsure(20, 60), move(10, 90, 30)):
        assert 0 < chances(o, "ask-v2")[0] < 1


def test_what_the_judge_says_without_the_preferences_is_read():
    o = move(10, 90, 30)
    o.judged = {"here": {"score": 10.0}, "top": {"score": 60.0, "towers": 40.0}}
    f = o.features()
    assert (f["here"], f["top"], f["lead"]) == (0.1, 0.9, 0.3)
    # the preferences raised the target from 60 to 90; the prior without its table says 40
    assert f["pull_top"] == pytest.approx(0.3) and f["towers_top"] == pytest.approx(0.4)
    assert f["pull_here"] == 0 and f["towers_here"] == pytest.approx(0.1)
    # not asked: the plan's own scores stand for the judge's
    assert move(10, 90, 30).features()["pull_top"] == 0
    assert unsure(20, 60).features()["towers_top"] == pytest.approx(0.6)


def test_an_unknown_calibration_is_an_input_error():
    from tidyscene.errors import InputError

    with pytest.raises(InputError, match="ask-v3"):
        chances(unsure(5, 70), "ask-v0")


def test_what_the_calibration_says():
    # an unsure object on a place the judge scores low is more often misplaced
    assert chances(unsure(5, 70))[0] > chances(unsure(45, 70))[0]
    assert chances(unsure(5, 70))[1] == 0.0  # nothing to save an unsure object from
    # a move far ahead of its rival, or from a place the judge scores well: more often a
    # correct object sent to a wrong place
    assert chances(move(5, 95, 80))[1] > chances(move(5, 95, 5))[1]
    assert chances(move(40, 95, 5))[1] > chances(move(5, 95, 5))[1]
    for o in (unsure(20, 60), move(10, 90, 30)):
        fix, save = chances(o)
        assert 0 < fix < 1 and 0 <= save < 1
        # a save is worth a fix: either leaves one more object in a correct place
        assert worth(o, AskParams()) == pytest.approx(min(1.0, fix + save))
        assert worth(o, AskParams(save_weight=0.5)) == pytest.approx(min(1.0, fix + 0.5 * save))
        assert worth(o, AskParams(save_weight=0)) == pytest.approx(fix)
    # the first design's u is kept as it was
    o = move(10, 90, 5)
    o.u = 0.75
    assert worth(o, AskParams(calibrated=False)) == 0.75
