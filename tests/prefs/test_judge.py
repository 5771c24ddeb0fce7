"""The preference judge: pins, objects like the examples, commonsense where they are silent."""

import numpy as np
import pytest

from tidyscene.aeg.requests import Context
from tidyscene.judging import Judgement
from tidyscene.paths import TIDYBOT_SCENARIOS
from tidyscene.prefs.judge import PreferenceJudge, with_preferences
from tidyscene.prefs.store import prefer
from tidyscene.scene.importers.tidybot import import_scenario
from tidyscene.scene.model import Preferences

pytestmark = pytest.mark.model  # MiniLM


class Flat:
    """A commonsense judge that has no opinion (30 everywhere): what the examples add shows."""

    name = "flat"

    def rate(self, requests):
        return [Judgement(score=30.0) for _ in requests]


@pytest.fixture(scope="module")
def scene():
    g, truth = import_scenario(TIDYBOT_SCENARIOS, 0)  # toys -> storage box, fruit -> table
    return g, truth


def _place(j, g, oid):
    ctx = Context(g)
    recs = g.receptacles
    out = j.rate([ctx.request("place", ctx.index[oid], r) for r in recs])
    return {r.id: o.score for r, o in zip(recs, out, strict=True)}


def test_no_preferences_is_the_same_judge(scene):
    g, _ = scene
    base = Flat()
    bare = g.model_copy(update={"preferences": Preferences()})
    assert with_preferences(base, bare) is base


def test_unseen_objects_follow_the_examples_and_seen_ones_are_pinned(scene):
    g, truth = scene
    j = with_preferences(Flat(), g)
    assert isinstance(j, PreferenceJudge)
    for t in truth.items:
        s = _place(j, g, t.object)
        assert max(s, key=s.get) == t.correct[0], t.object
        assert s[t.correct[0]] > 50 > min(s.values())
    for e in g.preferences.examples:
        s = _place(j, g, e.object_id)
        assert s[e.receptacle] == 100 and min(s.values()) == 0
    ctx = Context(g)
    det = j.rate([ctx.request("detect", c, ctx.index[g.support_of(c.id)]) for c in g.carriables])
    flagged = {c.id for c, d in zip(g.carriables, det, strict=True) if d.score <= 50}
    assert flagged == {t.object for t in truth.items}  # the pile on the floor, not the examples


def test_a_correction_in_words_moves_objects_like_it(scene):
    g, _ = scene
    taught = prefer(g, "peach", "storage_box")  # words, and unlike the rule the examples show
    s = _place(with_preferences(Flat(), taught), taught, "peach")
    assert max(s, key=s.get) == "storage_box"


def test_commonsense_decides_where_no_example_is_alike(scene):
    g, _ = scene
    j = PreferenceJudge(Flat(), g)
    q, weight = j.said("circular saw blade")
    assert weight < 0.5  # nothing like it was shown: commonsense weighs more
    q, weight = j.said("teddy bear")
    assert weight > 0.9 and max(q, key=q.get) == "storage_box"
    assert np.isclose(sum(q.values()), 1.0)


def test_explanations_name_the_alike_examples(scene):
    g, truth = scene
    j = with_preferences(Flat(), g)
    ctx = Context(g)
    orange = ctx.index["orange"]
    [out] = j.rate([ctx.request("place", orange, ctx.index["coffee_table"])])
    assert "coffee table" in out.analysis and ("banana" in out.analysis or "apple" in out.analysis)


def test_a_correction_in_words_that_names_a_scene_object_pins_it(scene):
    g, _ = scene
    taught = prefer(g, "Orange", "storage_box")  # words, not the id "orange"
    assert taught.preferences.examples[-1].object_id is None
    s = _place(with_preferences(Flat(), taught), taught, "orange")
    assert s == {"storage_box": 100.0, "coffee_table": 0.0}


class Parted(Flat):
    """A commonsense judge made of parts, as the prior reports them (the second opinion of
    the safe-move rules reads ``towers``)."""

    parts = ("towers", "credit", "gate", "named")

    def rate(self, requests):
        return [Judgement(score=30.0, extra={"towers": 20.0, "credit": 0.0, "gate": 0.0,
                                             "named": 0.0}) for _ in requests]


def test_the_base_judges_parts_stay_for_the_second_opinion(scene):
    from tidyscene.aeg.safety import reports_parts

    g, truth = scene
    j = with_preferences(Parted(), g)
    assert reports_parts(j) and not reports_parts(with_preferences(Flat(), g))
    ctx = Context(g)
    pinned = g.preferences.examples[0]
    out = j.rate([ctx.request("place", ctx.index[pinned.object_id], r) for r in g.receptacles])
    for r, o in zip(g.receptacles, out, strict=True):
        # the household has spoken: its score is the towers' too, nothing overrules it
        assert o.extra["towers"] == o.score == (100 if r.id == pinned.receptacle else 0)
    t = truth.items[0]
    [o] = j.rate([ctx.request("place", ctx.index[t.object], ctx.index[t.correct[0]])])
    w = o.extra["preference"]
    assert o.extra["towers"] == pytest.approx(w * o.extra["examples_score"] + (1 - w) * 20.0,
                                              abs=0.02)


@pytest.fixture(scope="module")
def prior():
    from tidyscene.aeg.profiles import make_judge

    return make_judge("prior", None, progress=False)


def test_an_answer_about_an_unlike_object_leaves_the_right_place_of_others(prior):
    """Answers into the fridge, then one about shampoo: milk's fridge -- the place its like
    examples agree on -- is not pulled down by the unlike answer, nor below what commonsense
    alone gives it (the commonsense check's house, every object on a wrong place)."""
    from tidyscene.prior.asking import layout, top_misses
    from tidyscene.prior.check import load_check

    lay = layout(load_check().houses[0])
    fridge, bathtub = (lay.receptacle(p) for p in (("kitchen", "fridge"), ("bathroom", "bathtub")))
    g = lay.scene
    for obj, rec in (("butter", fridge), ("leftovers", fridge), ("shampoo", bathtub)):
        g = prefer(g, lay.ids[obj], rec)
        assert top_misses(lay, g, prior)["milk"] is None, obj
    ctx = Context(g)
    milk = ctx.index[lay.ids["milk"]]
    alone, taught = (j.rate([ctx.request("place", milk, ctx.index[fridge])])[0].score
                     for j in (prior, with_preferences(prior, g)))
    assert taught >= alone
