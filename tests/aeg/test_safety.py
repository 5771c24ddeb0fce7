"""The safe-move rules: clearly better, not flagged there, disposal only for rubbish, the
judge's lead."""

from tidyscene.aeg.safety import Rules, decision_set, eligible_places, is_disposal, rubbish_score
from tidyscene.judging import Judgement

CATS = {"cab": "bottom_cabinet", "shelf": "shelf", "bin": "trash_can", "sofa": "sofa"}


def order(scores):
    return sorted(scores, key=lambda k: (-scores[k], k))


def test_clearly_better_and_not_flagged():
    rules = Rules(margin=20, threshold=50, bar=50)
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
    rules = Rules(margin=10, threshold=50, bar=50)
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


def test_target_bar():
    s = {"cab": 75.0, "shelf": 90.0}
    el = eligible_places(order(s), s, 10.0, CATS, lambda: False, Rules(margin=10, bar=80))
    assert el.places == ["shelf"]
    el = eligible_places(["cab"], s, 10.0, CATS, lambda: False, Rules(margin=10, bar=80))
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
                               Rules(margin=10, bar=50, lead=lead, lead_kind=kind), room=room)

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
