"""The safe-move rules: clearly better, not flagged there, disposal only for rubbish, the
judge's lead."""

from tidyscene.aeg.safety import Rules, decision_set, eligible_places, is_disposal, rubbish_score
from tidyscene.judging import Judgement

CATS = {"cab": "bottom_cabinet", "shelf": "shelf", "bin": "trash_can", "sofa": "sofa"}


def order(scores):
    return sorted(scores, key=lambda k: (-scores[k], k))


def test_clearly_better_and_not_flagged():
    rules = Rules(margin=20, target_bar=50)
    s = {"cab": 80.0, "shelf": 65.0, "sofa": 45.0}
    el = eligible_places(order(s), s, 50.0, CATS, lambda: False, rules)
    assert el.places == ["cab"] and el.reason is None  # shelf: only 15 above
    el = eligible_places(order(s), s, 70.0, CATS, lambda: False, rules)
    assert el.places == [] and "the bottom cabinet, scores 80" in el.reason
    assert el.reason.startswith("no place is clearly better than its current place (score 70)")
    s = {"cab": 45.0, "shelf": 40.0}
    el = eligible_places(order(s), s, 5.0, CATS, lambda: False, rules)
    assert el.places == [] and "would still be flagged" in el.reason


def test_disposal_only_for_rubbish_and_asked_once():
    rules = Rules(margin=10, target_bar=50)
    s = {"bin": 90.0, "cab": 70.0}
    asked = []

    def rubbish():
        asked.append(1)
        return False

    assert eligible_places(order(s), s, 10.0, CATS, rubbish, rules).places == ["cab"]
    assert asked == [1]
    assert eligible_places(order(s), s, 10.0, CATS, lambda: True, rules).places == ["bin", "cab"]
    el = eligible_places(["bin"], {"bin": 90.0}, 10.0, CATS, lambda: False, rules)
    assert el.places == [] and "rubbish" in el.reason
    # no disposal receptacle in reach: the judge is never asked
    eligible_places(["cab"], {"cab": 90.0}, 10.0, CATS, lambda: 1 / 0, rules)
    assert is_disposal("recycling_bin") and is_disposal("Trash Can") and not is_disposal("basket")


def test_disposal_for_the_place_the_person_named():
    rules = Rules(margin=10, target_bar=50)
    s = {"bin": 100.0, "cab": 0.0}
    el = eligible_places(order(s), s, 0.0, CATS, lambda: False, rules, pinned="bin")
    assert el.places == ["bin"]
    # only the named bin: another disposal receptacle is still for rubbish only
    cats = {**CATS, "bin2": "trash_can"}
    s = {"bin2": 95.0, "bin": 90.0, "cab": 70.0}
    el = eligible_places(order(s), s, 10.0, cats, lambda: False, rules, pinned="bin")
    assert el.places == ["bin", "cab"] and "rubbish" in el.passed["bin2"]


def test_target_bar():
    s = {"cab": 75.0, "shelf": 90.0}
    el = eligible_places(order(s), s, 10.0, CATS, lambda: False, Rules(margin=10, target_bar=80))
    assert el.places == ["shelf"]
    el = eligible_places(["cab"], s, 10.0, CATS, lambda: False, Rules(margin=10, target_bar=80))
    assert el.places == [] and "scores 80 or more" in el.reason


def test_decision_set_keeps_only_close_candidates():
    s = {"a": 90.0, "b": 85.0, "c": 60.0}
    assert decision_set(["a", "b", "c"], s, 3, 10.0) == ["a", "b"]
    assert decision_set(["a", "b", "c"], s, 3, 2.0) == ["a"]
    assert decision_set(["a", "b", "c"], s, 2, None) == ["a", "b"]


class Fixed:
    name = "fixed"

    def __init__(self):
        self.requests = []

    def rate(self, reqs):
        self.requests += reqs
        return [Judgement(73.0) for _ in reqs]


def test_rubbish_question_is_an_activity_on_the_category():
    j = Fixed()
    assert rubbish_score(j, "banana_peel", "kitchen", "tidy the house") == 73.0
    [r] = j.requests
    assert r.wording == "activity" and r.place_category == "banana_peel" and r.place_text == ""


def test_lead_over_another_kind_of_place():
    cats = {"cab": "bottom_cabinet", "cab2": "bottom_cabinet", "shelf": "shelf",
            "lshelf": "shelf"}
    room = {"cab": "kitchen", "cab2": "kitchen", "shelf": "kitchen", "lshelf": "living_room"}
    s = {"cab": 90.0, "cab2": 90.0, "shelf": 84.0, "lshelf": 70.0}

    def el(kind, lead, scores=s):
        return eligible_places(order(scores), scores, 10.0, cats, lambda: False,
                               Rules(margin=10, target_bar=50, lead=lead, lead_kind=kind),
                               room=room)

    # the twin cabinet is the same kind of place: no rival; the kitchen shelf is 6 behind
    assert el("place", 5).places == ["cab", "cab2", "shelf", "lshelf"]
    r = el("place", 10)
    assert r.places == [] and r.reason == (
        "the judge cannot tell the bottom cabinet in the kitchen (score 90) from the shelf in "
        "the kitchen (score 84), another kind of place: a move needs a lead of 10 points")
    # by room, the rival is the living-room shelf, 20 behind
    assert el("room", 20).places[0] == "cab" and not el("room", 21).places
    assert el("receptacle", 6).places and not el("receptacle", 7).places
    # off, and a house of one kind of place: nothing to be unsure between
    assert el("place", 0).places[0] == "cab"
    assert el("place", 50, {"cab": 90.0, "cab2": 90.0}).places == ["cab", "cab2"]
    # the kind is checked
    import pytest

    with pytest.raises(ValueError, match="lead_kind"):
        Rules(lead_kind="house")


def test_another_room_needs_the_room_margin():
    s = {"cab": 80.0, "sofa": 70.0}
    rooms = {"cab": "kitchen", "sofa": "living_room"}
    rules = Rules(margin=10, target_bar=50, room_margin=30)  # no parts given: no second opinion
    # the object is in the living room: the kitchen cabinet needs 40 + 10 + 30 = 80
    el = eligible_places(order(s), s, 40.0, CATS, lambda: False, rules, room=rooms,
                         here_room="living_room")
    assert el.places == ["cab", "sofa"]
    el = eligible_places(order(s), s, 45.0, CATS, lambda: False, rules, room=rooms,
                         here_room="living_room")
    assert el.places == ["sofa"]  # the cabinet would need 85
    el = eligible_places(["cab"], s, 45.0, CATS, lambda: False, rules, room=rooms,
                         here_room="living_room")
    assert el.places == [] and el.reason == (
        "every clearly better place is in another room and none scores 85 (45 + 10 + 30 for "
        "another room): the best, the bottom cabinet in the kitchen, scores 80")
    # a need above the scale's 100 says so (no place can reach it)
    el = eligible_places(["cab"], {"cab": 99.0}, 65.0, CATS, lambda: False, rules, room=rooms,
                         here_room="living_room")
    assert el.reason == (
        "every clearly better place is in another room and none scores 105 (65 + 10 + 30 for "
        "another room, more than any place can score): the best, the bottom cabinet in the "
        "kitchen, scores 99")
    el = eligible_places(["cab"], {"cab": 99.0}, 95.0, CATS, lambda: False, rules)
    assert el.reason.endswith("(a move needs 10 points more, more than any place can score)")
    # off (0), or the object's room not given: no extra margin
    for r, here_room in ((Rules(margin=10, target_bar=50, room_margin=0), "living_room"),
                         (rules, None)):
        el = eligible_places(order(s), s, 45.0, CATS, lambda: False, r, room=rooms,
                             here_room=here_room)
        assert el.places == ["cab", "sofa"]
    assert rules.exhaustive and not Rules(second="off", room_margin=0).exhaustive


def test_second_opinion_of_the_judges_parts():
    import pytest

    s = {"cab": 95.0, "shelf": 80.0}
    # the cabinet leads by the table's credit; without the table the shelf is better
    parts = {"cab": {"towers": 30.0, "credit": 1.0, "gate": 1.0},
             "shelf": {"towers": 60.0, "credit": 0.0, "gate": 1.0}}
    here = {"towers": 20.0, "credit": 0.0, "gate": 1.0}

    def R(**kw):  # the defaults spelled out: the second opinion's are the shipped ones
        return Rules(**{"margin": 10, "target_bar": 50, "agree": 0, "agree_bar": 0, **kw})

    def places(rules, p=parts, h=here, keys=None):
        return eligible_places(keys or order(s), s, 10.0, CATS, lambda: False, rules,
                               parts=p, here_parts=h)

    assert places(R(second="off")).places == ["cab", "shelf"]
    assert places(R(second="always", agree=0)).places == ["cab", "shelf"]
    assert places(R(second="always", agree=20)).places == ["shelf"]
    assert places(R(second="always", agree_bar=50)).places == ["shelf"]
    # only the knowledge-led places are second-guessed
    no_table = {k: {**v, "gate": 0.0} for k, v in parts.items()}
    assert places(R(second="knowledge", agree=20), p=no_table).places == [
        "cab", "shelf"]
    assert places(R(second="knowledge", agree=20)).places == ["shelf"]
    el = places(R(second="always", agree=20), keys=["cab"])
    assert el.places == [] and el.reason == (
        "the judge's parts disagree: the bottom cabinet scores 95, but without the household "
        "knowledge table 30 against 20 for its current place (a move needs, without the table "
        "too, 20 points more than its current place)")
    el = places(R(second="always", agree_bar=50), keys=["cab"])
    assert el.reason.endswith("(a move needs, without the table too, at least 50 and no less "
                              "than its current place)")
    # a judge that reports no parts is not second-guessed
    assert places(R(second="always", agree=20), p=None, h=None).places == [
        "cab", "shelf"]
    # the towers speak only of places they were trained on: not of the target ...
    unseen = {**parts, "cab": {**parts["cab"], "trained": 0.0}}
    assert places(R(second="always", agree=20), p=unseen).places == ["cab", "shelf"]
    seen = {k: {**v, "trained": 1.0} for k, v in parts.items()}
    assert places(R(second="always", agree=20), p=seen).places == ["shelf"]
    # ... nor of the current place the target is compared with
    assert places(R(second="always", agree=20), p=seen,
                  h={**here, "trained": 0.0}).places == ["cab", "shelf"]
    assert places(R(second="always", agree=20), p=seen,
                  h={**here, "trained": 1.0}).places == ["shelf"]
    with pytest.raises(ValueError, match="second"):
        Rules(second="sometimes")


def test_the_tables_places_for_an_object_it_knows():
    """``known``: an object the table knows by name goes only to a place the table credits;
    an object it does not know, or a judge without parts, is not held back."""
    s = {"cab": 95.0, "shelf": 80.0}
    parts = {"cab": {"towers": 95.0, "credit": 0.0, "gate": 1.0, "named": 1.0},
             "shelf": {"towers": 40.0, "credit": 0.5, "gate": 1.0, "named": 1.0}}
    here = {"towers": 10.0, "credit": 0.0, "gate": 1.0, "named": 1.0}
    rules = Rules(margin=10, target_bar=50, second="off", known=True)

    def places(p=parts, h=here, keys=None, r=rules):
        return eligible_places(keys or order(s), s, 10.0, CATS, lambda: False, r,
                               parts=p, here_parts=h)

    assert places().places == ["shelf"]
    assert places(r=Rules(margin=10, target_bar=50, second="off")).places == ["cab", "shelf"]
    unknown = {k: {**v, "named": 0.0} for k, v in parts.items()}
    assert places(p=unknown, h={**here, "named": 0.0}).places == ["cab", "shelf"]
    assert places(p=None, h=None).places == ["cab", "shelf"]
    el = places(keys=["cab"])
    assert el.places == [] and el.reason == (
        "the household knowledge table knows this object, and none of its places for it is "
        "among the clearly better ones: the best, the bottom cabinet (score 95), gets no credit "
        "from the table")
    assert rules.exhaustive and rules.reads_parts


def test_the_reasons_name_places_in_words():
    """A CamelCase or childs_room house's reasons read as the explanations do: "the side table
    in the child's room", not "the SideTable in the childs room"."""
    rules = Rules(margin=20, target_bar=50, room_margin=10)
    s = {"st": 80.0, "cab": 30.0}
    cats = {"st": "SideTable", "cab": "Cabinet"}
    el = eligible_places(order(s), s, 55.0, cats, lambda: False, rules,
                         room={"st": "childs_room", "cab": "Kitchen"}, here_room="Kitchen")
    assert el.places == []
    assert "the side table in the child's room" in el.reason, el.reason
    assert "SideTable" not in el.reason and "childs" not in el.reason
