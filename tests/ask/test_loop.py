"""The question loop through the one composition (``tidy``): logic on the two-room example with
a table judge (the preference judge around it reads the real MiniLM), and the default profile
on a real Housekeep episode answered from its truth."""

from dataclasses import replace
from pathlib import Path

import pytest

from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.profiles import NoTextModel
from tidyscene.aeg.safety import Rules
from tidyscene.aeg.settings import Settings
from tidyscene.ask.household import Household, with_household
from tidyscene.ask.loop import Asking, StopAsking, tidy_asking
from tidyscene.ask.questions import (
    LEAVE,
    AskParams,
    chances,
    choose,
    open_objects,
    rank_open,
)
from tidyscene.errors import InputError
from tidyscene.judging import Judgement
from tidyscene.scene.io import load_scene
from tidyscene.scene.relations import relate

ROOT = Path(__file__).resolve().parents[2]
SAFE = Settings(safety=Rules(margin=20, target_bar=60), decision_margin=10)
#: only moves leading by fewer than 20 points open: the book's sure move to the sofa is not
NEAR = AskParams(move_lead=20)
pytestmark = pytest.mark.model  # the preference judge embeds with MiniLM


class TableJudge:
    name = "table"

    def __init__(self, table, default=5.0):
        self.table, self.default = table, default

    def rate(self, requests):
        return [Judgement(self.table.get((r.subject_category, r.place_category), self.default))
                for r in requests]


TABLE = {
    ("plate", "sofa"): 10.0, ("plate", "bottom_cabinet"): 95.0, ("plate", "counter"): 90.0,
    ("remote_control", "counter"): 20.0, ("remote_control", "coffee_table"): 35.0,
    ("book", "coffee_table"): 30.0, ("book", "sofa"): 70.0,
}


@pytest.fixture(scope="module")
def scene():
    return relate(load_scene(ROOT / "examples" / "two_rooms.json"))


def models(table=TABLE):
    return (NoTextModel("table"), TableJudge(table))


def moves(p):
    return {m.object: m.to for m in p.moves}


def test_no_questions_is_exactly_tidy(scene):
    base = tidy(scene, models(), SAFE, progress=False)
    p = tidy_asking(scene, models(), SAFE, Asking(0, lambda q: pytest.fail("asked")),
                    progress=False)
    assert moves(p) == moves(base) and p.unsure == base.unsure
    assert p.usage["questions"]["asked"] == 0 and p.questions() == {
        "asked": 0, "answered": 0, "leave": 0}


def test_an_answer_is_a_correction_used_at_once_and_remembered(scene):
    base = tidy(scene, models(), SAFE, progress=False)
    assert [u.object for u in base.unsure] == ["remote_control_0"]
    asked = []

    def answer(q):
        asked.append(q)
        return "coffee_table_0"

    memory = Household()
    saved = []
    p = tidy_asking(scene, models(), SAFE,
                    Asking(1, answer, household=memory, remember=saved.append, params=NEAR),
                    progress=False)
    q = asked[0]
    assert q.object == "remote_control_0" and q.kind == "unsure"
    # the question says where it is and why, with the judge's own numbers
    assert "on the counter in the kitchen now" in q.text()
    assert "no place is clearly better than the counter (score 20)" in q.text()
    assert [o.receptacle for o in q.options][-1] is None  # "leave it where it is"
    assert q.options[0].receptacle == "coffee_table_0" and q.options[0].score == 35
    assert moves(p)["remote_control_0"] == "coffee_table_0"
    assert not p.unsure
    ex = p.aeg.preferences.examples[-1]
    assert (ex.object_id, ex.receptacle, ex.source) == (
        "remote_control_0", "coffee_table_0", "correction")
    assert p.questions() == {"asked": 1, "answered": 1, "leave": 0}
    # the record says where the draft would have left it: an unsure object stays where it is
    assert p.usage["questions"]["items"][0]["planned"] == "counter_0"
    assert [a.receptacle for a in memory.answers] == ["coffee_table_0"] and saved == [memory]
    # the next tidy-up of the house starts from the memory and asks nothing about it
    later = with_household(scene, memory)
    seen = []
    p2 = tidy_asking(later, models(), SAFE, Asking(1, lambda q: seen.append(q.object) or LEAVE,
                                                   params=NEAR), progress=False)
    assert moves(p2)["remote_control_0"] == "coffee_table_0" and seen == ["plate_0"]


def test_leave_it_and_no_answer_pin_it_where_it_is(scene):
    for reply, answered in ((LEAVE, 1), (None, 0)):
        memory = Household()
        p = tidy_asking(scene, models(), SAFE, Asking(1, lambda q, r=reply: r, household=memory,
                                                      params=NEAR), progress=False)
        assert "remote_control_0" not in moves(p) and not p.unsure
        assert p.questions() == {"asked": 1, "answered": answered, "leave": 1}
        assert [(a.receptacle, a.leave) for a in memory.answers] == (
            [("counter_0", True)] if answered else [])


def test_stop_asking_keeps_the_plan_so_far(scene):
    def stop(q):
        raise StopAsking

    p = tidy_asking(scene, models(), SAFE, Asking(3, stop), progress=False)
    assert p.usage["questions"]["stopped"] is True and p.questions()["asked"] == 0
    assert [u.object for u in p.unsure] == ["remote_control_0"]


def test_an_answer_naming_no_receptacle_is_an_input_error(scene):
    with pytest.raises(InputError, match="not a receptacle"):
        tidy_asking(scene, models(), SAFE, Asking(1, lambda q: "book_0"), progress=False)


def test_a_planned_move_with_little_lead_is_asked_about(scene):
    # nothing unsure: the remote has a clear place; the plate's cabinet leads the counter by 5
    table = {**TABLE, ("remote_control", "coffee_table"): 90.0}
    base = tidy(scene, models(table), SAFE, progress=False)
    assert not base.unsure and moves(base)["plate_0"] == "bottom_cabinet_0"
    first = AskParams(move_lead=20, calibrated=False)  # the first design: u = 1 - lead / 20
    found = open_objects(base, base.aeg, first)
    assert [(o.object, o.kind, round(o.u, 2)) for o in found] == [("plate_0", "move", 0.75)]
    assert "only 5 points less" in found[0].why
    # calibrated: u = P(fix) + P(save) of a move from 10 to 95 leading by 5
    found = open_objects(base, base.aeg, NEAR)
    fix, save = chances(found[0])
    assert [o.object for o in found] == ["plate_0"] and 0 < save < fix < 1
    assert found[0].u == pytest.approx(fix + save)
    assert (found[0].here_score, found[0].top, found[0].lead) == (10.0, 95.0, 5.0)
    # the default: every planned move with a rival of another kind is open, sure ones too
    wide = open_objects(base, base.aeg, AskParams())
    assert [o.object for o in wide] == ["plate_0", "remote_control_0", "book_0"]
    assert all(o.lead >= 20 for o in wide[1:])
    fix, save = chances(wide[2])
    assert (f"{wide[2].lead:.0f} points ahead" in wide[2].why and
            f"a move like it is wrong at about {100 * (fix + save):.0f} %" in wide[2].why)
    seen = []
    p = tidy_asking(scene, models(table), SAFE,
                    Asking(2, lambda q: seen.append(q.object) or "counter_0", params=NEAR),
                    progress=False)
    assert seen[0] == "plate_0"
    assert moves(p)["plate_0"] == "counter_0"
    # move_lead 0: planned moves are never asked about
    assert open_objects(base, base.aeg, AskParams(move_lead=0)) == []


def test_rules_pick_differently(scene):
    table = {**TABLE, ("book", "sofa"): 40.0}  # the book is unsure too now
    p = tidy(scene, models(table), SAFE, progress=False)
    found = open_objects(p, p.aeg, AskParams())
    # the scene's order; the plate is open too (its cabinet leads the counter by 5)
    assert [o.object for o in found] == ["plate_0", "remote_control_0", "book_0"]
    assert choose(p.aeg, found, "list", AskParams()).open.object == "plate_0"
    # naive: the unsure object with the lowest current score (the remote 20, the book 30)
    assert choose(p.aeg, found, "naive", AskParams()).open.object == "remote_control_0"
    r = [choose(p.aeg, found, "random", AskParams(), seed=s).open.object for s in range(8)]
    assert set(r) == {"plate_0", "remote_control_0", "book_0"}
    assert r == [choose(p.aeg, found, "random", AskParams(), seed=s).open.object
                 for s in range(8)]
    v = choose(p.aeg, found, "value", AskParams())
    # the value rule: at least the object's own doubt, and the most of any open object
    assert v.value >= v.open.u and v.value == max(
        r.value for r in rank_open(p.aeg, found, AskParams()))
    with pytest.raises(InputError):
        Asking(1, lambda q: None, rule="loudest")


@pytest.mark.slow
def test_default_profile_on_a_housekeep_episode_answered_from_its_truth():
    """K = 0 is the default tidy; K = 2 asks two questions, each answer from the truth, and
    every asked object ends where the truth says it may be. (Not: more objects fixed. In this
    episode an answer pulls a like object away from a correct target -- the cost of
    generalising an answer, measured over many episodes by ``bench ask``.)"""
    from tidyscene.aeg.profiles import resolve_profile
    from tidyscene.aeg.settings import configure
    from tidyscene.ask.answers import truth_answer
    from tidyscene.bench.plan_score import score_plan
    from tidyscene.paths import HOUSEKEEP_DIR
    from tidyscene.scene.hierarchy import build_areas
    from tidyscene.scene.importers.housekeep import import_episode

    choice, s = configure("full")
    prof = resolve_profile("prior", choice=choice, progress=False)
    g, truth = import_episode(HOUSEKEEP_DIR / "episodes" / "train__Pomaria_0_int.json.gz", 3)
    g = build_areas(g)
    base = tidy(g, prof, s, progress=False, explain=False)
    p0 = tidy_asking(g, prof, s, Asking(0, truth_answer(truth)), progress=False, explain=False)
    assert moves(p0) == moves(base)
    p = tidy_asking(g, prof, replace(s), Asking(2, truth_answer(truth)), progress=False)
    items = p.usage["questions"]["items"]
    assert len(items) == 2 and "texts" in p.usage  # the final plan is explained
    by = truth.by_object()
    for it in items:
        ok = by[it["object"]].correct
        end = moves(p).get(it["object"], by[it["object"]].start)
        assert end in ok or it["answer"] == LEAVE
    assert score_plan(p, truth).worse_moves == 0


def test_the_open_objects_read_the_judge_without_the_preferences(scene):
    # the plate's move: the table judge's own scores of its sofa and its cabinet; with the
    # household's answer that plates go on the counter, the preferences pull the counter up
    judge = TableJudge(TABLE)
    base = tidy(scene, models(), SAFE, progress=False)
    found = {o.object: o for o in open_objects(base, base.aeg, NEAR, judge)}
    plate = found["plate_0"]
    assert plate.judged == {"here": {"score": 10.0}, "top": {"score": 95.0}}
    assert plate.features()["pull_top"] == 0 and plate.features()["towers_top"] == 0.95
    remote = found["remote_control_0"]  # unsure: its best other place is the coffee table
    assert remote.judged["top"] == {"score": 35.0} and remote.judged["here"] == {"score": 20.0}
    assert open_objects(base, base.aeg, NEAR)[0].judged == {}
