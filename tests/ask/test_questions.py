"""The question rule's calibration: the shipped weights, read as the rule reads them."""

import json

import pytest

from tidyscene.ask.questions import (
    CALIBRATION,
    AskParams,
    Open,
    calibration_source,
    chances,
    worth,
)


def unsure(here, best):
    return Open("x_0", "unsure", 1.0, "why", here, top=best)


def move(here, top, lead):
    return Open("x_0", "move", 1.0, "why", here, top=top, lead=lead)


def test_the_shipped_weights_are_read_and_name_their_fit():
    data = json.loads(CALIBRATION.read_text(encoding="utf-8"))
    # one set of models for houses named as the train houses, one for houses named otherwise
    assert set(data["models"]) == {f"{at}{m}" for at in ("", "novel:")
                                   for m in ("unsure_fix", "move_fix", "move_save")}
    assert "benchmarks/ask_calibration.py" in data["fit"]
    for name, m in data["models"].items():
        names = data["features"][name.rpartition(":")[2].split("_")[0]]
        assert len(m["coef"]) == len(names) and 0 < m["rate"] < 1 and m["n"] > 100
        # every feature the weights read is one the open objects give
        assert set(names) <= set(unsure(5, 70).features()) == set(move(5, 95, 5).features())
    # the calibrations the rule shipped before are still read, with their own features
    for o in (unsure(20, 60), move(10, 90, 30)):
        assert 0 < chances(o, "ask-v2")[0] < 1 and 0 < chances(o, "ask-v3")[0] < 1


def test_the_default_calibration_reads_how_the_judge_knows_the_house():
    # fit on the train houses and the check houses' drafts: it reads the places the towers
    # learned, the table's credit and how the object's name was read
    data = json.loads(CALIBRATION.read_text(encoding="utf-8"))
    assert AskParams().calibration == "ask-v4" and "check houses" in data["fit"]
    for kind in ("unsure", "move"):
        assert {"trained_here", "trained_top", "credit_here", "credit_top",
                "reading"} <= set(data["features"][kind])
    # what the question says of the chance a move is wrong names the houses it was fit on
    assert calibration_source("ask-v4", novel=True) == "the train houses and the check houses"
    assert calibration_source("ask-v4") == calibration_source("ask-v3") == "the train houses"


def test_the_judges_parts_are_read():
    o = move(10, 90, 30)
    o.judged = {"here": {"score": 10.0, "trained": 1.0, "credit": 0.0},
                "top": {"score": 90.0, "trained": 0.0, "credit": 0.75, "named": 1.0},
                "name": {"reading": 0.8, "novel": 1.0}}
    f = o.features()
    assert (f["trained_here"], f["trained_top"]) == (1.0, 0.0)
    assert (f["credit_here"], f["credit_top"], f["named"]) == (0.0, 0.75, 1.0)
    assert (f["reading"], f["novel"]) == (0.8, 1.0)
    # a judge that reports none of them: a house named as the train houses, a place the
    # towers learned, no credit
    f = move(10, 90, 30).features()
    assert (f["trained_top"], f["credit_top"], f["reading"], f["novel"]) == (1.0, 0.0, 1.0, 0.0)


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
    v3 = "ask-v3"
    # an unsure object on a place the judge scores low is more often misplaced
    assert chances(unsure(5, 70), v3)[0] > chances(unsure(45, 70), v3)[0]
    assert chances(unsure(5, 70))[1] == 0.0  # nothing to save an unsure object from
    # a move far ahead of its rival, or from a place the judge scores well: more often a
    # correct object sent to a wrong place
    assert chances(move(5, 95, 80), v3)[1] > chances(move(5, 95, 5), v3)[1]
    assert chances(move(40, 95, 5), v3)[1] > chances(move(5, 95, 5), v3)[1]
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


def _judged(o: Open, here: dict, top: dict, novel: float) -> Open:
    o.judged = {"here": {"score": o.here_score, "towers": o.here_score, **here},
                "top": {"score": o.top, "towers": o.top, **top},
                "name": {"reading": 1.0, "novel": novel}}
    return o


def test_what_the_default_calibration_says_of_the_table_and_the_towers():
    novel = 1.0  # a house named otherwise than the train houses
    # a move to a place the knowledge table credits is less often wrong than one it does not
    credited = _judged(move(10, 100, 0), {"credit": 0.0}, {"credit": 1.0, "trained": 0.0}, novel)
    uncredited = _judged(move(10, 100, 0), {"credit": 0.0}, {"credit": 0.0, "trained": 0.0},
                         novel)
    assert sum(chances(credited)) < sum(chances(uncredited))
    # an unsure object lying where the table credits it is seldom misplaced; lying on a place
    # the towers never learned and the table does not credit, it mostly is
    kept = _judged(unsure(40, 60), {"credit": 1.0, "trained": 1.0}, {}, novel)
    stray = _judged(unsure(40, 60), {"credit": 0.0, "trained": 0.0}, {}, novel)
    assert chances(kept)[0] < 0.1 < 0.8 < chances(stray)[0]
    # the calibration shipped before read none of it
    assert chances(kept, "ask-v3") == chances(stray, "ask-v3")


def test_a_house_named_as_the_train_houses_is_asked_as_before():
    # there the default keeps the models shipped before (refit, they measured worse on the
    # train episodes); a house named otherwise is read by its own
    for o in (unsure(20, 60), move(10, 90, 30), move(5, 100, 0)):
        for here, top in (({}, {}), ({"credit": 1.0, "trained": 0.0}, {"credit": 0.5})):
            mine = _judged(o, here, top, 0.0)
            assert chances(mine) == pytest.approx(chances(mine, "ask-v3"), abs=1e-12)
    other = _judged(move(10, 100, 0), {}, {"credit": 1.0, "trained": 0.0}, 1.0)
    assert chances(other) != pytest.approx(chances(other, "ask-v3"))


def test_a_question_names_its_places_in_words_and_its_verb_agrees():
    """``SideTable`` in ``LivingRoom`` is the side table in the living room, as every text
    shown; "scissors" take "do"."""
    from tidyscene.ask.questions import Question, label
    from tidyscene.scene.model import Room, SceneGraph, SceneObject

    g = SceneGraph(name="t", rooms=[Room(id="lr", category="LivingRoom")], objects=[
        SceneObject(id="t_1", category="SideTable", room="lr", type="receptacle"),
        SceneObject(id="s_1", category="scissors", room="lr", type="carriable")])
    assert label(g, "t_1") == "side table in the living room" and label(g, None) == "floor"
    q = Question(object="s_1", name="scissors", here="t_1", here_label=label(g, "t_1"),
                 kind="unsure", why="", options=(), value=1.0, unsure=1.0)
    assert q.text().startswith("Where do the scissors (s_1) go? It is on the side table in "
                               "the living room now.")
    assert Question(**{**q.__dict__, "name": "mug"}).text().startswith("Where does the mug")
