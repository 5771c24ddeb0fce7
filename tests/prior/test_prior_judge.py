"""The shipped prior, as a Judge, tells good placements from bad ones."""

from __future__ import annotations

from pathlib import Path

import pytest

from tidyscene.judging import Judge, JudgeRequest
from tidyscene.prior.judge import PriorJudge
from tidyscene.prior.texts import phrase

#: Older weights files kept as test data (no longer shipped; docs/history.md).
TEST_DATA = Path(__file__).resolve().parents[1] / "data" / "prior"

pytestmark = pytest.mark.model


def req(obj, room, rec, wording="place", text="", holds=()):
    return JudgeRequest(
        wording=wording,
        subject_id=obj,
        subject_category=obj,
        subject_text="",
        place_id=f"{room}-{rec}",
        place_category=rec,
        room_category=room,
        place_text=text,
        place_holds=holds,
    )


@pytest.fixture(scope="module")
def judge():
    return PriorJudge()


def test_is_a_judge(judge):
    assert isinstance(judge, Judge)
    assert judge.name == "prior"
    assert judge.rate([]) == []


def test_good_places_beat_bad_ones(judge):
    # held-out objects (test split) and objects outside Housekeep
    pairs = [
        (("bowl", "kitchen", "top_cabinet"), ("bowl", "bathroom", "toilet")),
        (("hair_conditioner", "bathroom", "shelf"), ("hair_conditioner", "kitchen", "oven")),
        (("book", "home_office", "shelf"), ("book", "kitchen", "sink")),
        (("coffee_mug", "kitchen", "counter"), ("coffee_mug", "bedroom", "bed")),
        (("toothbrush", "bathroom", "counter"), ("toothbrush", "garage", "carpet")),
    ]
    reqs = [req(*good) for good, _ in pairs] + [req(*bad) for _, bad in pairs]
    s = [j.score for j in judge.rate(reqs)]
    n = len(pairs)
    for i in range(n):
        assert s[i] > s[n + i], pairs[i]
    assert all(0.0 <= x <= 100.0 for x in s)


def test_detect_and_place_agree_and_order_is_kept(judge):
    a = req("apple", "kitchen", "fridge", "place")
    b = req("apple", "kitchen", "fridge", "detect")
    c = req("apple", "bathroom", "toilet", "detect")
    ja, jb, jc = judge.rate([a, b, c])
    assert ja.score == pytest.approx(jb.score)
    assert ja.score > jc.score
    # batching does not change a score
    assert judge.rate([c])[0].score == pytest.approx(jc.score)


def test_instance_suffixes_and_spelling_are_normalised(judge):
    x = judge.rate([req("coffee_table", "living_room", "shelf")])[0].score
    y = judge.rate([req("Coffee table", "living_room_0", "shelf")])[0].score
    assert x == pytest.approx(y)
    assert phrase("kitchen_0") == "kitchen"
    assert phrase("Bottom_Cabinet") == "bottom cabinet"


def test_activity_falls_back_to_similarity(judge):
    def act(obj):
        return JudgeRequest(
            wording="activity",
            subject_id="make coffee",
            subject_category="make coffee",
            subject_text="make coffee",
            place_id=obj,
            place_category=obj,
            room_category="kitchen",
            place_text="",
        )

    coffee, toilet = judge.rate([act("coffee_machine"), act("toilet")])
    assert coffee.score > toilet.score
    assert "cosine" in coffee.extra


def test_calibration_is_monotone_and_shipped(judge):
    """The Platt map in the weights keeps every ranking and moves 50 off the vote-fraction 0.5."""
    import numpy as np

    cal = judge.model.arrays["calibration"]
    assert cal.shape == (2,) and cal[0] > 0
    z = np.linspace(-5, 5, 41)
    assert np.all(np.diff(judge.model.calibrate(z)) > 0)
    reqs = [req("apple", "kitchen", r) for r in ("fridge", "counter", "toilet", "bed", "sink")]
    raw = judge.prior_logits(reqs)
    got = [j.extra["p_correct"] for j in judge.rate(reqs)]
    assert np.argsort(raw).tolist() == np.argsort(got).tolist()
    np.testing.assert_allclose(got, 1 / (1 + np.exp(-(cal[0] * raw + cal[1]))), rtol=1e-9)


def test_context_term_off_by_default_and_boosts_when_on(judge):
    from tidyscene.prior.judge import GATED_CONTEXT, PriorJudge

    a = req("stapler", "home_office", "shelf", holds=("paper_clip", "pen", "notebook"))
    b = req("stapler", "home_office", "shelf")
    sa, sb = (j.score for j in judge.rate([a, b]))
    assert sa == pytest.approx(sb)  # default: context ignored
    on = PriorJudge(judge.model, context=GATED_CONTEXT)
    sa, sb = (j.score for j in on.rate([a, b]))
    assert sa > sb  # similar held objects raise the score
    one = req("stapler", "home_office", "shelf", holds=("pen",))
    assert on.rate([one])[0].score == pytest.approx(sb)  # gate: fewer than 2 held -> no term


def test_knowledge_term_is_gated_by_the_nearest_train_object(judge):
    """An object far from every train object gets the table's credit in full; a train object
    (cosine 1 to itself) gets none unless the table knows it by name (prior-v5), so the
    annotations speak alone only for objects the table cannot name."""
    import numpy as np

    from tidyscene.llm.embeddings import embed
    from tidyscene.prior.knowledge import knowledge
    from tidyscene.prior.model import KNOWLEDGE

    assert judge.model.uses_knowledge and judge.model.knowledge_exact
    e = embed(["spatula", "herring fillets"])
    assert judge.model.knowledge_gate(e, np.array([False, False]))[0] == 0.0  # a train object
    assert judge.model.knowledge_gate(e, np.array([True, False]))[0] == 1.0  # ... named exactly
    with pytest.raises(ValueError, match="exact"):
        judge.model.knowledge_gate(e)
    w = float(judge.model.arrays[KNOWLEDGE][0])
    off_model = type(judge.model)({**judge.model.arrays, KNOWLEDGE: np.zeros(4)}, {})
    off = PriorJudge(off_model)
    for obj, room, rec in [
        ("toothpaste", "bathroom", "bathroom_cabinet"),
        ("milk", "kitchen", "fridge"),
    ]:
        m = knowledge().match(obj)
        g = judge.model.knowledge_gate(embed([obj]), np.array([m.how == "exact"]))[0]
        k = knowledge().terms([(obj, room, rec)], judge.model.knowledge_other_room)[0]
        r = [req(obj, room, rec)]
        assert judge.prior_logits(r)[0] - off.prior_logits(r)[0] == pytest.approx(w * g * k)
    # milk is near a train object (cosine >= 0.6) yet the table names it: the term is on
    assert knowledge().match("milk").how == "exact"
    assert judge.model.knowledge_gate(embed(["milk"]), np.array([True]))[0] == 1.0


def test_other_room_credit_is_the_weights_files_own(judge):
    """The default file stores the other-room factor (0); a file that stores none (prior-v6,
    kept as test data) keeps the table's 0.5: milk in a garage fridge gains nothing from the
    table under the default and half a fridge's credit under prior-v6, whose judgements are
    unchanged."""
    import numpy as np

    from tidyscene.prior.knowledge import OTHER_ROOM
    from tidyscene.prior.model import KNOWLEDGE, LEGACY_OTHER_ROOM

    assert LEGACY_OTHER_ROOM == OTHER_ROOM
    v6 = PriorJudge(TEST_DATA / "prior-v6.npz")
    assert v6.model.knowledge_other_room == OTHER_ROOM and len(v6.model.arrays[KNOWLEDGE]) == 4
    assert judge.model.knowledge_other_room == 0.0
    r = [req("milk", "garage", "fridge"), req("milk", "kitchen", "fridge")]
    for j in (judge, v6):
        off = PriorJudge(type(j.model)({**j.model.arrays, KNOWLEDGE: np.zeros(4)}, {}))
        gain = j.prior_logits(r) - off.prior_logits(r)
        w = float(j.model.arrays[KNOWLEDGE][0])
        assert gain[1] == pytest.approx(w)  # the table's first place for milk, full credit
        # approx: the two logits differ by rounding only (a few 1e-16 with another BLAS order)
        assert gain[0] == pytest.approx(0.0 if j is judge else w * OTHER_ROOM, abs=1e-9)


def test_rubbish_question_is_answered_from_the_table(judge):
    from tidyscene.aeg.safety import RUBBISH, rubbish_score

    assert rubbish_score(judge, "empty_soda_can", "kitchen", "tidy") == 100.0
    assert rubbish_score(judge, "milk_carton", "kitchen", "tidy") == 0.0
    # unknown to the table: the similarity fallback still answers
    j = judge.rate(
        [
            JudgeRequest(
                wording="activity",
                subject_id=RUBBISH,
                subject_category=RUBBISH,
                subject_text=RUBBISH,
                place_id="xq",
                place_category="zzqx_blorp",
                room_category="kitchen",
                place_text="",
            )
        ]
    )[0]
    assert "cosine" in j.extra


def test_parts_are_reported_and_add_up(judge):
    """Each placement judgement carries the prior's parts (the safe moves' second opinion):
    the score without the knowledge term (``towers``), the table's credit and the gate; with
    the term's own weight they give the score back."""
    import numpy as np

    from tidyscene.aeg.safety import reports_parts
    from tidyscene.prior.model import KNOWLEDGE

    assert reports_parts(judge)
    w = float(judge.model.arrays[KNOWLEDGE][0])
    rs = [req("hat", "kitchen", "shelf"), req("mug", "kitchen", "top_cabinet"),
          req("plate", "living_room", "sofa"), req("spatula", "kitchen", "drawer")]
    from tidyscene.prior.knowledge import knowledge

    js = judge.rate(rs)
    j_cat = {id(j): r.subject_category for j, r in zip(js, rs, strict=True)}
    assert any(j.extra["named"] for j in js)
    for j in js:
        e = j.extra
        assert set(e) == {"p_correct", "towers", "credit", "gate", "named", "trained"}
        assert e["named"] == float(knowledge().named(j_cat[id(j)]))
        z = np.log(e["towers"] / (100 - e["towers"]))  # the calibrated logit without the term
        a = float(judge.model.arrays["calibration"][0])
        assert 100 / (1 + np.exp(-(z + a * w * e["gate"] * e["credit"]))) == pytest.approx(
            j.score, abs=1e-6)
        if not e["gate"] * e["credit"]:
            assert e["towers"] == pytest.approx(j.score)
    # the rubbish question is no placement: no parts
    assert "towers" not in judge.rate([req("rubbish to throw away", "kitchen", "sofa",
                                           wording="activity")])[0].extra


def test_trained_part_says_where_the_towers_saw_votes(judge):
    """``trained`` is 1 exactly at the (room, receptacle) places of Housekeep's annotations,
    as the towers read them (phrases): a kitchen fridge or a ``living room``'s sofa, not a
    desk, a nightstand, a sofa in the bathroom or a ``LivingRoom``."""
    from tidyscene.bench.annotations import load_annotations
    from tidyscene.prior.judge import trained_places

    assert len(trained_places()) == len(load_annotations().places) == 128
    rs = [req("yogurt", "kitchen", "fridge"), req("mug", "living room", "sofa"),
          req("stapler", "home_office", "desk"), req("lamp", "bedroom", "nightstand"),
          req("towel", "bathroom", "sofa"), req("book", "LivingRoom", "sofa")]
    got = {(r.room_category, r.place_category): j.extra["trained"]
           for r, j in zip(rs, judge.rate(rs), strict=True)}
    assert got == {("kitchen", "fridge"): 1.0, ("living room", "sofa"): 1.0,
                   ("home_office", "desk"): 0.0, ("bedroom", "nightstand"): 0.0,
                   ("bathroom", "sofa"): 0.0, ("LivingRoom", "sofa"): 0.0}


def test_scores_rise_strictly_and_never_reach_100():
    """The judge's 0-100 map tells apart logits 1e-3 apart from -30 to 200 in float64 (the
    plain logistic curve is 100.0 from 37 on) and is the logistic curve up to TAIL."""
    import numpy as np

    from tidyscene.prior.judge import TAIL, _sigmoid

    z = np.arange(-30.0, 200.0, 1e-3)
    s = 100.0 * _sigmoid(z)
    assert np.all(np.diff(s) > 0) and s.max() < 100.0
    low = z[z <= TAIL]
    np.testing.assert_array_equal(_sigmoid(low), 0.5 * (1.0 + np.tanh(0.5 * low)))
    assert 100.0 * (1.0 - float(_sigmoid(np.array(TAIL + 10.0)))) < 2e-7


def test_the_knowledge_matcher_is_the_weights_files_own(judge):
    """A file storing matcher 2 (a sixth knowledge number) is judged with the head-aware matcher;
    prior-v7 stores none and keeps matcher 1: a knife block on the kitchen counter is credited
    only under matcher 2 (matcher 1 reads it as a table knife, whose places are drawers)."""
    import numpy as np

    from tidyscene.prior.knowledge import knowledge
    from tidyscene.prior.model import KNOWLEDGE

    assert judge.model.knowledge_matcher == 1
    arrays = {**judge.model.arrays, KNOWLEDGE: np.r_[judge.model.arrays[KNOWLEDGE], 2.0]}
    v2 = PriorJudge(type(judge.model)(arrays, {}))
    assert v2.model.knowledge_matcher == 2
    r = [req("knife_block", "kitchen", "counter")]
    got1, got2 = {}, {}
    judge.prior_logits(r, got1)
    v2.prior_logits(r, got2)
    t = ("knife_block", "kitchen", "counter")
    assert got1["credit"][0] == knowledge(1).terms([t], 0.0)[0]
    assert got2["credit"][0] == knowledge(2).terms([t], 0.0)[0] == 1.0
    assert got1["credit"][0] < got2["credit"][0]


def test_the_place_table_reads_the_graphs_rooms_not_the_rooms_of_its_places(judge):
    # a hallway without receptacles: the house is named otherwise than Housekeep's, so every
    # name in it is read by matcher 3 (a bedroom's bottom cabinet is a chest of drawers, the
    # sweater's place). The rooms of the places alone (bedroom, kitchen) would read it as a
    # Housekeep house (matcher 1: a kitchen cabinet)
    from dataclasses import replace

    places = [("bedroom/bottom_cabinet", "bedroom", "bottom_cabinet"),
              ("bedroom/bed", "bedroom", "bed"), ("kitchen/counter", "kitchen", "counter")]
    house = ("bedroom", "hallway", "kitchen")
    rated = [float(j.score) for j in judge.rate([
        replace(req("sweater", room, rec), place_id=pid, house_rooms=house)
        for pid, room, rec in places])]
    assert [float(x) for x in judge.place_table(places, house)("s", "sweater")] == rated
    by_places = judge.place_table(places, ("bedroom", "kitchen"))("s", "sweater")
    assert float(by_places[0]) < rated[0]
