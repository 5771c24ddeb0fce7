"""Plans a person can trust, through the one composition (``tidy``): safe moves, the judge's
lead, checked texts. Logic on the two-room example with a table judge; the default profile
end to end on a real Housekeep episode."""

from pathlib import Path

import pytest
from aeg_fakes import FakeLM
from test_explain import TableJudge

from tidyscene.aeg.apply import apply_plan
from tidyscene.aeg.detect import detect
from tidyscene.aeg.explain import named_ids, names
from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.profiles import NoTextModel
from tidyscene.aeg.safety import Rules
from tidyscene.aeg.settings import Settings
from tidyscene.scene.io import load_scene
from tidyscene.scene.model import SceneObject
from tidyscene.scene.relations import relate

ROOT = Path(__file__).resolve().parents[2]
SAFE = Settings(safety=Rules(margin=20, target_bar=60), decision_margin=10)


@pytest.fixture(scope="module")
def scene():
    g = relate(load_scene(ROOT / "examples" / "two_rooms.json"))
    bin_ = SceneObject(id="trash_can_0", category="trash_can", room="kitchen_0",
                       type="receptacle")
    return g.model_copy(update={"objects": [*g.objects, bin_]})


def judge_for(extra=None):
    table = {
        ("plate", "sofa"): 10.0, ("plate", "bottom_cabinet"): 95.0, ("plate", "counter"): 90.0,
        ("remote_control", "counter"): 20.0, ("remote_control", "coffee_table"): 35.0,
        ("remote_control", "trash_can"): 90.0,
        ("book", "coffee_table"): 30.0, ("book", "sofa"): 70.0,
    }
    table.update(extra or {})
    return TableJudge(table, default=5.0)


def test_only_clearly_better_unflagged_non_disposal_places(scene):
    p = tidy(scene, (NoTextModel("table"), judge_for()), SAFE, progress=False)
    assert {m.object: m.to for m in p.moves} == {"plate_0": "bottom_cabinet_0",
                                                 "book_0": "sofa_0"}
    u = {x.object: x for x in p.unsure}
    # the remote's only clearly better place is a trash can, and it is not rubbish (5)
    assert set(u) == {"remote_control_0"} and "rubbish" in u["remote_control_0"].reason
    assert {j.object for j in p.misplaced} == {m.object for m in p.moves} | set(u)
    for m in p.moves:
        assert m.scores[m.to] >= m.from_score + 20 and m.decided_by == "judge"
    assert p.usage["unsure"] == 1
    # rated as rubbish, the trash can is a target like any other
    rub = judge_for({("rubbish to throw away", "remote_control"): 90.0})
    p = tidy(scene, (NoTextModel("table"), rub), SAFE, progress=False)
    assert {m.object: m.to for m in p.moves}["remote_control_0"] == "trash_can_0"


def test_an_unsure_ranking_leaves_the_object_with_the_reason(scene):
    # plate: the bottom cabinet (95) leads the counter (90) by 5 points only
    p = tidy(scene, (NoTextModel("table"), judge_for()), SAFE.given(lead=10), progress=False)
    u = {x.object: x for x in p.unsure}
    assert "plate_0" not in {m.object for m in p.moves}
    assert u["plate_0"].reason.startswith("the judge cannot tell the bottom cabinet in the "
                                          "kitchen (score 95) from the counter in the kitchen")
    assert p.settings["lead"] == 10 and p.settings["lead_kind"] == "place"
    # by room the counter is no rival (same room): the plate moves
    p = tidy(scene, (NoTextModel("table"), judge_for()),
             SAFE.given(lead=10, lead_kind="room"), progress=False)
    assert {m.object: m.to for m in p.moves}["plate_0"] == "bottom_cabinet_0"


class PartsJudge:
    """A table judge that also reports a second opinion (``towers``), like the prior."""

    name = "parts"
    parts = ("towers",)

    def __init__(self, judge, towers):
        self.judge, self.towers = judge, towers

    def rate(self, requests):
        from tidyscene.judging import Judgement

        return [Judgement(j.score, extra={"towers": self.towers.get(
                    (r.subject_category, r.place_category), j.score)})
                for r, j in zip(requests, self.judge.rate(requests), strict=True)]


def test_another_room_and_a_second_opinion_through_tidy(scene):
    lm = NoTextModel("table")
    # the plate (living room, sofa 10) may go to the kitchen only 20 + 80 points clearer
    p = tidy(scene, (lm, judge_for()), SAFE.given(room_margin=80), progress=False)
    u = {x.object: x for x in p.unsure}
    assert {m.object: m.to for m in p.moves} == {"book_0": "sofa_0"}  # the same room
    assert u["plate_0"].reason.startswith("every clearly better place is in another room")
    assert p.settings["room_margin"] == 80
    # without the table's credit the cabinet scores 30 for the plate, the counter 70
    towers = {("plate", "bottom_cabinet"): 30.0, ("plate", "counter"): 70.0,
              ("plate", "sofa"): 20.0}
    rules = SAFE.given(second="always", agree=20)
    p = tidy(scene, (lm, PartsJudge(judge_for(), towers)), rules, progress=False)
    assert {m.object: m.to for m in p.moves}["plate_0"] == "counter_0"
    assert p.usage["second_opinion"] == "applied"
    assert p.settings["second"] == "always" and p.settings["agree"] == 20
    p = tidy(scene, (lm, PartsJudge(judge_for(), {**towers, ("plate", "counter"): 30.0})),
             rules, progress=False)
    assert "plate_0" not in {m.object for m in p.moves}
    assert {x.object: x for x in p.unsure}["plate_0"].reason.startswith(
        "the judge's parts disagree: the bottom cabinet in the kitchen scores 95, but without "
        "the household knowledge table 30 against 20 for the sofa")
    # a judge without parts is not second-guessed, and the plan says so
    p = tidy(scene, (lm, judge_for()), rules, progress=False)
    assert {m.object: m.to for m in p.moves}["plate_0"] == "bottom_cabinet_0"
    assert p.usage["second_opinion"] == "not applied: the judge (table) reports no parts"


def test_the_writer_decides_only_near_ties_and_its_text_is_checked(scene):
    lm = FakeLM()
    p = tidy(scene, (lm, judge_for()), SAFE.given(context="vanilla"), progress=False)
    by = {m.object: m for m in p.moves}
    # plate: cabinet 95 and counter 90 are within 10 points -> the writer chose
    assert by["plate_0"].decided_by == "writer" and len(by["plate_0"].candidates) == 2
    assert by["book_0"].decided_by == "judge" and len(by["book_0"].candidates) == 1
    assert lm.calls.count("decide") == 1
    # the fake's "it fits." names neither object nor place: replaced, counted, and said why
    t = p.usage["texts"]
    assert t["analyses_replaced"] == 1 and t["analyses_grounded"] == 1
    assert by["plate_0"].analysis.startswith("The plate goes from the sofa")
    assert "writer's choice among the places within 10 points" in by["plate_0"].analysis
    assert "does not name the plate" in p.aeg.meta["aeg"]["replaced_texts"]["move:plate_0"]
    # the paper's planner: every flagged object moves, the writer picks among the top k
    paper = Settings(context="vanilla", safety=None, decision_margin=None)
    p = tidy(scene, (FakeLM(), judge_for()), paper, progress=False)
    assert {m.object for m in p.moves} == {j.object for j in p.misplaced} and not p.unsure


#: the first 8 episodes of each val house, not chosen by outcome. Over all 200 val episodes
#: about 1 move in 5 (prior-v6, 10/50), 10 (prior-v6, the second opinion) or 6 (prior-v7, 30/70)
#: is of an object the truth already calls correctly placed
#: (``benchmarks/bench_trust.py val``); on these 16, prior-v6 with 10/50 moved 59 objects, 45
#: of them misplaced (76 %), with the second opinion (10/60, towers >= 50) 41, 35 of them
#: misplaced (85 %); prior-v7 with 30/70 moves 49, 41 of them misplaced (84 %). The guard is a
#: share, not "never": a strict check on hand-picked episodes broke on every change of the judge.
REAL = tuple((h, ep) for h in ("val__Ihlen_1_int.json.gz", "val__Merom_1_int.json.gz")
             for ep in range(8))


@pytest.mark.model
def test_default_profile_on_a_real_house(tmp_path):
    """The default ``tidy`` on real Housekeep episodes, against each episode's truth: it moves
    something in most, at least 70 % of its moves are of misplaced objects, never to a place the
    judge scores lower (or less than the margin higher), every analysis names both categories
    and only ids of the scene, and ``detect`` on the applied plan flags no moved object."""
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.paths import HOUSEKEEP_DIR
    from tidyscene.scene.importers.housekeep import import_episode

    prof = resolve_profile(DEFAULT_LLM, cache=tmp_path / "c.sqlite", progress=False)
    s = Settings()
    moved = misplaced = 0
    for house, ep in REAL:
        g, truth = import_episode(HOUSEKEEP_DIR / "episodes" / house, ep)
        by = truth.by_object()
        p = tidy(g, prof, s, progress=False)
        idx = p.aeg.index()
        for m in p.moves:
            moved += 1
            misplaced += by[m.object].misplaced
            assert m.from_score is not None
            assert m.scores[m.to] >= m.from_score + s.safety.margin, f"{m.object}: no better"
            a = m.analysis
            assert names(a, idx[m.object].category) and names(a, idx[m.to].category), a
            assert all(i in idx for i in named_ids(a)), a
        for u in p.unsure:
            assert u.reason and u.object not in {m.object for m in p.moves}
        flagged = {j.object for j in detect(apply_plan(p), prof.judge) if j.misplaced}
        assert not flagged & {m.object for m in p.moves}
        assert p.usage["texts"]["analyses_grounded"] == len(p.moves)
        # the prior reports its parts: a second opinion, when the defaults ask for one, applies
        assert p.usage.get("second_opinion") == ("applied" if s.safety.second != "off" else None)
    assert moved >= 30, f"the default plans moved only {moved} objects in {len(REAL)} episodes"
    assert misplaced >= 0.7 * moved, f"{misplaced} of {moved} moved objects were misplaced"
