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
    for m in data["models"].values():
        assert len(m["coef"]) in (2, 3) and 0 < m["rate"] < 1 and m["n"] > 100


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
