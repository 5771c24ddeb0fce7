"""Planning with the prior's vectorised place table gives what one request per pair gives."""

from pathlib import Path

import pytest

from tidyscene.aeg.detect import detect
from tidyscene.aeg.plan import plan
from tidyscene.aeg.profiles import NoTextModel
from tidyscene.aeg.safety import Rules
from tidyscene.aeg.settings import Settings
from tidyscene.scene.io import load_scene

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


class PerPair:
    """The same prior, seen without its place table: the plan falls back to per-pair requests."""

    def __init__(self, judge):
        # the parts too: the second opinion (on by default) reads them on both paths
        self.judge, self.name, self.parts = judge, judge.name, judge.parts

    def rate(self, requests):
        return self.judge.rate(requests)


@pytest.fixture(scope="module")
def prior():
    from tidyscene.prior.judge import PriorJudge

    return PriorJudge()


@pytest.mark.parametrize("all_scores", [False, True])
def test_table_and_per_pair_plans_agree(prior, all_scores):
    g = load_scene(DEMO)
    judgements = detect(g, prior, threshold=70)
    assert any(j.misplaced for j in judgements)
    lm = NoTextModel("prior")
    s = Settings(safety=None, decision_margin=None, all_scores=all_scores)
    fast = plan(g, judgements, (lm, prior), s, progress=False).moves
    slow = plan(g, judgements, (lm, PerPair(prior)), s, progress=False).moves
    assert [m.model_dump() for m in fast] == [m.model_dump() for m in slow]
    recs = {r.id for r in g.receptacles}
    for m in fast:
        assert (set(m.scores) == recs - {m.from_}) if all_scores else len(m.scores) <= 9


@pytest.mark.parametrize("settings", [
    Settings(decision_margin=None, safety=r, threshold=t) for r, t in (
        (Rules(), 50.0), (Rules(margin=5.0, target_bar=40.0), 60.0),
        (Rules(margin=5.0, target_bar=40.0, lead=3.0), 50.0),
        (Rules(margin=5.0, target_bar=40.0, lead=3.0, lead_kind="room"), 50.0),
    )
])
def test_table_and_per_pair_agree_under_safe_moves(prior, settings):
    """The table hands the safe-move rules only the eligible places up to the top-k-th
    non-disposal one; the moves and the unsure objects (with their reasons) are those of the
    whole list. The later rule sets make many places eligible, and the lead rule reads the
    best place of another kind."""
    g = load_scene(DEMO)
    judgements = detect(g, prior, threshold=70)
    lm = NoTextModel("prior")
    runs = []
    for judge in (prior, PerPair(prior)):
        got = plan(g, judgements, (lm, judge), settings, progress=False)
        runs.append(([m.model_dump() for m in got.moves], [u.model_dump() for u in got.unsure]))
    assert runs[0] == runs[1]
    assert runs[0][0]  # something was moved


@pytest.mark.parametrize("settings", [
    Settings(decision_margin=None, safety=r, threshold=t, top_k=k) for r, t, k in (
        (Rules(), 50.0, 1), (Rules(margin=5.0, target_bar=40.0), 60.0, 1),
        (Rules(margin=5.0, target_bar=40.0), 50.0, 3),
        (Rules(margin=5.0, target_bar=40.0, room_margin=30.0), 50.0, 2),
        (Rules(margin=5.0, target_bar=40.0, agree=30.0, agree_bar=60.0), 50.0, 2),
    )
])
@pytest.mark.parametrize("first", [1, 3])
def test_the_rules_read_a_prefix_of_the_order_and_decide_as_over_all_of_it(
        prior, settings, first, monkeypatch):
    """The safe-move rules read a prefix of the judge's order: the prior's place table tells
    its length at once (its arrays), a judge without one grows it until it holds top_k
    accepted places. Every move (its candidates, ranking and the passed-over places above its
    target) and every unsure object (with its reason) are those of the rules over the whole
    order -- here also with prefixes from 1 place, so that they grow many times."""
    import tidyscene.aeg.plan as plan_mod

    g = load_scene(DEMO)
    judgements = detect(g, prior, threshold=70)
    lm = NoTextModel("prior")
    runs = []
    for judge, prefix in ((PerPair(prior), 10**9), (PerPair(prior), first), (prior, first)):
        monkeypatch.setattr(plan_mod, "FIRST_PREFIX", prefix)
        got = plan(g, judgements, (lm, judge), settings, progress=False)
        runs.append(([m.model_dump() for m in got.moves], [u.model_dump() for u in got.unsure]))
    assert runs[0] == runs[1] == runs[2]
    assert runs[0][0]  # something was moved


def test_the_place_parts_table_is_what_rate_reports(prior):
    """``place_parts`` (every place at once per subject category) gives, to the bit, the parts
    ``rate`` reports for each (object, place) request of the scene."""
    from tidyscene.aeg.requests import Context

    g = load_scene(DEMO)
    ctx = Context(g)
    recs = g.receptacles
    table = prior.place_parts([(r.id, ctx.room_category(r), r.category) for r in recs],
                              ctx.house_rooms)
    for o in g.carriables:
        got = table(o.id, o.category)
        rated = prior.rate([ctx.request("place", o, r) for r in recs])
        for i, j in enumerate(rated):
            want = {k: v for k, v in j.extra.items() if k != "p_correct"}
            assert {k: float(v[i]) for k, v in got.items()} == want


def test_placement_scores_are_the_scores_rate_gives(prior):
    """The vocabulary's scores in explanations come from ``placement_scores`` (no Judgement
    each); they are, to the bit, the scores ``rate`` gives."""
    from tidyscene.aeg.requests import Context
    from tidyscene.judging import ReportsPartsAtOnce, ScoresPlacements

    assert isinstance(prior, ScoresPlacements) and isinstance(prior, ReportsPartsAtOnce)
    g = load_scene(DEMO)
    ctx = Context(g)
    reqs = [ctx.request("place", o, r) for o in g.carriables for r in g.receptacles]
    assert list(prior.placement_scores(reqs)) == [j.score for j in prior.rate(reqs)]


@pytest.mark.parametrize("first", [1, 10**9])
def test_table_and_per_pair_agree_where_the_towers_never_saw_the_place(
        prior, first, monkeypatch):
    """The commonsense check's house laid out with every object on a wrong place: its desk,
    nightstand and TV stand are places the towers never saw votes for (the ``trained`` part
    0), where the second opinion has no say. The place table's masks and the rules over the
    whole order give the same moves and unsure objects, and the desk things reach the desk."""
    import tidyscene.aeg.plan as plan_mod
    from tidyscene.prior.check import house_scene, load_check

    g = house_scene(load_check().houses[0])
    judgements = detect(g, prior, threshold=50)
    lm = NoTextModel("prior")
    monkeypatch.setattr(plan_mod, "FIRST_PREFIX", first)
    s = Settings(decision_margin=None)
    runs = []
    for judge in (prior, PerPair(prior)):
        got = plan(g, judgements, (lm, judge), s, progress=False)
        runs.append(([m.model_dump() for m in got.moves], [u.model_dump() for u in got.unsure]))
    assert runs[0] == runs[1]
    idx = g.index()
    to = {idx[m["object"]].category: idx[m["to"]].category for m in runs[0][0]}
    assert to["stapler"] == to["paper_clips"] == "desk"
