"""The household knowledge term: matching scene categories to the table, and the place credit."""

from __future__ import annotations

import pytest

from tidyscene.prior.knowledge import DECAY, OTHER_ROOM, STAR, Entry, knowledge


@pytest.fixture(scope="module")
def kn():
    return knowledge()


def test_exact_alias_and_plural_match_at_full_strength(kn):
    m = kn.match("milk_carton")
    assert (m.entry.kind, m.strength, m.how) == ("milk", 1.0, "exact")
    assert kn.match("Milk Carton").entry.kind == "milk"  # scene-graph spelling, same phrase
    assert kn.match("oat_milk_3").entry.kind == "milk"  # instance suffix dropped
    assert kn.match("apples").entry.kind == "apple"


def test_sub_phrase_match_is_weaker_than_exact(kn):
    m = kn.match("chocolate_powder")
    assert m.how == "sub-phrase" and m.entry.kind == "chocolate"
    assert m.strength == pytest.approx(0.6 + 0.4 * 1 / 2)


def test_receptacle_spellings_and_rooms_normalise(kn):
    assert kn.receptacle_kind("top_cabinet") == "kitchen_cabinet"
    assert kn.receptacle_kind("Refrigerator") == "fridge"
    assert kn.receptacle_kind("wooden_bookshelf") == "bookshelf"  # head sub-phrase
    assert kn.room("kitchen_0") == "kitchen"
    assert kn.room("living_room_1") == "living_room"
    assert kn.room("hallway") == "corridor"


def test_place_credit_decays_best_first_and_is_partial_elsewhere(kn):
    e = Entry("x", (("kitchen", "fridge"), ("*", "freezer"), ("kitchen", "counter")), False)
    assert kn.place_credit(e, "kitchen", "fridge") == 1.0
    assert kn.place_credit(e, "garage", "freezer") == pytest.approx(STAR * DECAY)
    assert kn.place_credit(e, "dining_room", "counter") == pytest.approx(OTHER_ROOM * DECAY**2)
    assert kn.place_credit(e, "kitchen", "sofa") == 0.0
    assert kn.place_credit(e, "kitchen", None) == 0.0
    g = Entry("y", (("bathroom", "bathroom_cabinet"),), False)
    assert 0.0 < kn.place_credit(g, "bathroom", "cabinet") < 1.0  # generic cabinet, partial


def test_term_prefers_the_obvious_place(kn):
    fridge = kn.term("milk_carton", "kitchen_0", "fridge")
    cabinet = kn.term("milk_carton", "kitchen_0", "top_cabinet")
    sofa = kn.term("milk_carton", "living_room", "sofa")
    assert fridge == 1.0 and cabinet < fridge and sofa == 0.0


def test_is_rubbish(kn):
    assert kn.is_rubbish("empty_soda_can") is True
    assert kn.is_rubbish("milk_carton") is False
