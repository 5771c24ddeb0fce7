"""The household knowledge term: matching scene categories to the table, and the place credit."""

from __future__ import annotations

from pathlib import Path

import pytest

from tidyscene.prior.knowledge import (
    DECAY,
    OTHER_ROOM,
    STAR,
    WEAK,
    Entry,
    Knowledge,
    _same_head,
    knowledge,
)

#: Older weights files kept as test data (no longer shipped; docs/history.md).
TEST_DATA = Path(__file__).resolve().parents[1] / "data" / "prior"


@pytest.fixture(scope="module")
def kn():
    return knowledge()


@pytest.fixture(scope="module")
def kn2():
    """Matcher version 2 (head-aware, with the additions file)."""
    return knowledge(2)


def test_exact_alias_and_plural_match_at_full_strength(kn):
    m = kn.match("milk_carton")
    assert (m.entry.kind, m.strength, m.how) == ("milk", 1.0, "exact")
    assert kn.match("Milk Carton").entry.kind == "milk"  # scene-graph spelling, same phrase
    assert kn.match("oat_milk_3").entry.kind == "milk"  # instance suffix dropped
    assert kn.match("apples").entry.kind == "apple"


def test_sub_phrase_match_is_weaker_than_exact(kn, kn2):
    m = kn.match("chocolate_powder")
    assert m.how == "sub-phrase" and m.entry.kind == "chocolate"
    assert m.strength == pytest.approx(0.6 + 0.4 * 1 / 2)
    m = kn2.match("striped_socks")
    assert m.how == "sub-phrase" and m.entry.kind == "socks"
    assert m.strength == pytest.approx(0.6 + 0.4 * 1 / 2)


def test_a_modifier_before_another_head_word_is_not_the_thing(kn2):
    # "spoon" of spoon_rest is a modifier: a spoon rest is no spoon. Before the fix it matched
    # the spoon entry as a sub-phrase at 0.8; now only the embedding stage can, and weakly.
    m = kn2.match("spoon_rest")
    assert m.how != "sub-phrase"
    assert m.entry is None or m.entry.kind != "spoon" or m.strength <= WEAK
    # a modifier that names another entry loses to the head: sprinkles, not sugar
    assert kn2.match("sugar_sprinkles").entry.kind == kn2.match("sprinkles").entry.kind
    assert kn2.match("sugar_sprinkles").entry.kind != "sugar"


def test_packaging_heads_leave_the_contents_matched(kn2):
    for name, kind in (("chocolate_box", "chocolate"), ("cookie_tin", "cookies")):
        m = kn2.match(name)
        assert (m.how, m.entry.kind) == ("sub-phrase", kind), name
        assert m.strength == pytest.approx(0.8)
    assert kn2.match("tea_can_pack").entry.kind == kn2.match("tea").entry.kind


def test_an_embedding_match_with_another_head_is_weak(kn2):
    m = kn2.match("spoon_rest")
    if m.entry is not None:
        assert m.how == "embedding" and m.strength <= WEAK
    assert _same_head("racquetball", "ball") and _same_head("herring_fillets", "fish_fillet")
    assert not _same_head("peppermint", "bell_pepper")
    assert not _same_head("coffeemaker", "coffee_beans")


def test_closed_compounds_match_their_open_spelling(kn2):
    assert (kn2.match("frypan").entry.kind, kn2.match("frypan").how) == ("frying_pan", "exact")
    assert kn2.match("coffeemaker").entry.kind == "coffee_maker"
    assert kn2.match("coffeemakers").entry.kind == "coffee_maker"
    assert kn2.match("coffeemaker").entry.places[0] == ("kitchen", "counter")


def test_receptacle_spellings_and_rooms_normalise(kn):
    assert kn.receptacle_kind("top_cabinet") == "kitchen_cabinet"
    assert kn.receptacle_kind("Refrigerator") == "fridge"
    assert kn.receptacle_kind("wooden_bookshelf") == "bookshelf"  # head sub-phrase
    assert kn.room("kitchen_0") == "kitchen"
    assert kn.room("living_room_1") == "living_room"
    assert kn.room("hallway") == "corridor"


def test_exact_receptacle_is_matcher_1s_exact_step_alone(kn):
    """Reading 4 tells Housekeep's receptacle names by the exact step alone (no vectors): it
    must say not None exactly where matcher 1's full match says "exact", on every name of the
    vocabularies, the table's spellings and names that reach the later steps."""
    from tidyscene.prior.reading import TRAINED_VOCABULARY

    wide = knowledge(3)
    names = {n for v in wide.vocabularies.values() for n in v["names"]}
    names |= set(kn.rec_kind) | {f"{s}s" for s in kn.rec_kind}
    names |= {"Kitchen Cabinet", "coffee-table_2", "", "wall_mounted_tv", "bathroom_mirror",
              "shiny_thing", "top_cabinet"}
    assert len(wide.vocabularies[TRAINED_VOCABULARY]["names"]) > 100
    seen = set()
    for name in sorted(names):
        kind, how = kn.receptacle_match(name)
        got = kn.exact_receptacle(name)
        assert (got is not None) == (how == "exact"), name
        if how == "exact":
            assert got == kind, name
        seen.add(how)
    assert {"exact", "none"} <= seen and len(seen) >= 3


def test_place_credit_decays_best_first_and_is_partial_elsewhere(kn):
    e = Entry("x", (("kitchen", "fridge"), ("*", "freezer"), ("kitchen", "counter")), False)
    assert kn.place_credit(e, "kitchen", "fridge") == 1.0
    assert kn.place_credit(e, "garage", "freezer") == pytest.approx(STAR * DECAY)
    assert kn.place_credit(e, "dining_room", "counter") == pytest.approx(OTHER_ROOM * DECAY**2)
    assert kn.place_credit(e, "kitchen", "sofa") == 0.0
    assert kn.place_credit(e, "kitchen", None) == 0.0
    g = Entry("y", (("bathroom", "bathroom_cabinet"),), False)
    assert 0.0 < kn.place_credit(g, "bathroom", "cabinet") < 1.0  # generic cabinet, partial
    # a weights file may set the other-room factor (prior-v7: 0): the right kind elsewhere,
    # and a generic kind elsewhere, earn nothing then; the room's own places are unchanged
    assert kn.place_credit(e, "dining_room", "counter", other_room=0.0) == 0.0
    assert kn.place_credit(g, "bedroom", "cabinet", other_room=0.0) == 0.0
    assert kn.place_credit(g, "bedroom", "cabinet") > 0.0
    assert kn.place_credit(e, "garage", "freezer", other_room=0.0) == pytest.approx(STAR * DECAY)
    assert kn.term("milk", "garage", "fridge", other_room=0.0) == 0.0 < kn.term(
        "milk", "garage", "fridge")


def test_term_prefers_the_obvious_place(kn):
    fridge = kn.term("milk_carton", "kitchen_0", "fridge")
    cabinet = kn.term("milk_carton", "kitchen_0", "top_cabinet")
    sofa = kn.term("milk_carton", "living_room", "sofa")
    assert fridge == 1.0 and cabinet < fridge and sofa == 0.0


def test_is_rubbish(kn):
    assert kn.is_rubbish("empty_soda_can") is True
    assert kn.is_rubbish("milk_carton") is False


def test_camel_case_scene_spellings_split(kn):
    assert kn.receptacle_kind("DiningTable") == "dining_table"
    assert kn.receptacle_kind("TVStand") == "tv_stand"
    assert kn.room("LivingRoom") == "living_room"
    assert kn.match("AlarmClock").entry.kind == "alarm_clock"


def test_generic_head_yields_to_a_distinctive_qualifier(kn):
    assert kn.receptacle_kind("media_shelf") == "tv_stand"  # a TV/media place, not a shelf
    assert kn.receptacle_kind("media_storage_unit") == "tv_stand"  # qualifier alone
    assert kn.receptacle_kind("broom_cupboard") == "cleaning_cabinet"
    assert kn.receptacle_kind("shoe_cupboard") == "shoe_rack"
    # no distinctive qualifier: the generic kind, never the kitchen cabinet of bare "cupboard"
    assert kn.receptacle_kind("cupboard") == "kitchen_cabinet"
    assert kn.receptacle_kind("hall_cupboard") == "cabinet"
    assert kn.receptacle_kind("sink_cabinet") == "cabinet"  # "sink" names several kinds
    assert kn.receptacle_kind("top_cabinet") == "kitchen_cabinet"  # exact spelling still wins
    assert kn.receptacle_kind("wooden_bookshelf") == "bookshelf"  # a specific head stays


def test_new_receptacle_kinds_and_related_credit(kn):
    for spelling, kind in [
        ("linen_closet", "linen_cabinet"),
        ("key_hooks", "key_rack"),
        ("potting_bench", "potting_bench"),
        ("wine_fridge", "wine_rack"),
        ("printer_stand", "printer_stand"),
        ("pegboard", "tool_cabinet"),
        ("chest_freezer", "freezer"),
        ("storage_cubbies", "shelf"),
    ]:
        assert kn.receptacle_kind(spelling) == kind, spelling
    towel = kn.match("bath_towel").entry
    assert kn.place_credit(towel, "corridor", "linen_cabinet") == pytest.approx(STAR * DECAY)
    # a related kind stands in at GENERIC credit: a spare towel's linen place vs a vanity
    wine = kn.match("wine_bottle").entry
    assert kn.place_credit(wine, "dining_room", "wine_rack") == STAR
    assert (
        0.0
        < kn.place_credit(
            Entry("z", (("*", "linen_cabinet"),), False), "bathroom", "bathroom_cabinet"
        )
        < STAR
    )


def test_room_synonyms_and_head_sub_phrase(kn):
    for name, room in [
        ("ensuite", "bathroom"),
        ("ensuite_bathroom", "bathroom"),
        ("master_bathroom", "bathroom"),
        ("powder_room", "bathroom"),
        ("mudroom", "lobby"),
        ("scullery", "utility_room"),
        ("nursery", "childs_room"),
        ("family_room", "living_room"),
        ("attic", "storage_room"),
        ("basement_1", "storage_room"),
        ("workshop", "garage"),
        ("shed", "garden_shed"),
        ("garden_shed", "garden_shed"),
        ("upstairs_bathroom", "bathroom"),  # rightmost sub-phrase
        ("kids_bedroom", "childs_room"),  # whole-phrase synonym before the head
    ]:
        assert kn.room(name) == room, name


def test_garden_things_go_to_the_shed(kn):
    shed = kn.term("trowel", "garden_shed", "potting_bench")
    assert shed == 1.0
    assert kn.term("trowel", "garage", "garage_shelf") < shed


def test_dirty_modifier_puts_the_washing_place_first(kn):
    m = kn.match("dirty_socks")
    assert m.entry.kind == "socks" and m.strength == 1.0 and m.modifiers == ("dirty",)
    assert m.entry.places[0] == ("laundry_room", "laundry_basket")
    assert kn.term("dirty_socks", "bathroom", "hamper") > kn.term(
        "dirty_socks", "bedroom", "dresser"
    )
    assert kn.term("socks", "bedroom", "dresser") > kn.term("socks", "bathroom", "hamper")
    plate = kn.match("dirty_plate").entry
    assert plate.kind == "plate" and plate.places[0] == ("kitchen", "dishwasher")
    assert kn.match("used_frying_pan").entry.places[:2] == (
        ("kitchen", "dishwasher"),
        ("kitchen", "sink"),
    )
    # a family without washing places is left alone: muddy boots stay boots on the shoe rack
    assert kn.match("muddy_boots").entry.places == kn.match("boots").entry.places


def test_spare_modifier_prefers_storage_over_the_in_use_spot(kn):
    roll = kn.match("spare_toilet_roll").entry
    assert roll.kind == "toilet_paper" and ("bathroom", "toilet") not in roll.places
    assert kn.term("spare_toilet_roll", "bathroom", "bathroom_cabinet") > kn.term(
        "spare_toilet_roll", "bathroom", "toilet"
    )
    assert kn.term("toilet_roll", "bathroom", "toilet") == 1.0  # in use: on the toilet
    cover = kn.match("spare_duvet_cover").entry
    assert cover.places[0] == ("*", "linen_cabinet") and ("bedroom", "bed") not in cover.places


def test_frozen_opened_and_clean_modifiers(kn):
    assert kn.match("frozen_croissants").entry.places[0] == ("kitchen", "freezer")
    assert kn.match("frozen_socks").entry.places == kn.match("socks").entry.places  # not food
    assert kn.match("opened_jam").entry.places[0] == ("kitchen", "fridge")
    clean = kn.match("clean_plate").entry
    assert ("kitchen", "dishwasher") not in clean.places


def test_empty_containers_are_rubbish_but_empty_dishes_are_not(kn):
    assert kn.is_rubbish("empty_ketchup_bottle") is True
    assert kn.match("empty_ketchup_bottle").entry.kind == "empty_bottle"
    assert kn.match("empty_jam_jar").entry.kind == "empty_jar"
    assert kn.is_rubbish("empty_mug") is False
    assert kn.is_rubbish("empty_vase") is False
    assert kn.is_rubbish("ketchup_bottle") is False


def test_matcher_1_is_unchanged_and_is_what_prior_v7_reads(kn):
    from tidyscene.prior.model import DEFAULT_WEIGHTS, load_model

    assert kn.matcher == 1 and knowledge(1) is kn and knowledge(2).matcher == 2
    assert kn.match("knife_block").entry.kind == "table_knife"  # the legacy behaviour, kept
    assert kn.match("coffeemaker").how == "embedding"
    assert load_model(TEST_DATA / "prior-v7.npz").knowledge_matcher == 1
    assert load_model(DEFAULT_WEIGHTS).knowledge_matcher in (1, 2, 3)
    with pytest.raises(ValueError, match="matcher"):
        knowledge(4)


def test_an_addition_naming_a_known_name_is_refused_at_load(tmp_path):
    bad = tmp_path / "additions.yaml"
    bad.write_text("aliases:\n  candy: [milk]\n")
    with pytest.raises(ValueError, match="'milk': already a name of 'milk'"):
        Knowledge(additions=bad)
    bad.write_text("aliases:\n  no_such_entry: [thing]\n")
    with pytest.raises(ValueError, match="unknown entry"):
        Knowledge(additions=bad)


def test_audited_train_names_match_their_own_entry(kn2):
    # found by auditing Knowledge.match over Housekeep train object names (session 4): each
    # matched a modifier's or a look-alike's entry before
    for name, kind in (
        ("knife_block", "knife_block"),
        ("coffeemaker", "coffee_maker"),
        ("blender_jar", "blender"),
        ("condiment", "condiment_sauces"),
        ("peppermint", "candy"),
        ("fruit_snack", "candy"),
        ("saute_pan", "frying_pan"),
        ("skillet_lid", "pot_lid"),
        ("heavy_duty_gloves", "work_gloves"),
    ):
        m = kn2.match(name)
        assert (m.entry.kind, m.how) == (kind, "exact"), name


def test_train_style_names_match(kn):
    assert kn.match("master_chef_can").entry is not None
    assert kn.match("master_chef_can").strength == 1.0
    assert kn.match("fondant").entry is not None
    assert kn.match("virtual_reality_viewer").entry.kind == "vr_headset"


def test_leftover_food_goes_to_the_fridge(kn):
    assert kn.match("rice").entry.places[0] != ("kitchen", "fridge")
    assert kn.match("leftover_rice").entry.places[0] == ("kitchen", "fridge")
    assert kn.match("half_eaten_sandwich").modifiers == ("leftover",)


def test_wall_hangings_and_screens_are_no_receptacle_kind(kn):
    """A picture or mirror is a scene 'receptacle' nothing is put away on: its word being a
    qualifier of a real kind (mirror of mirror_cabinet) must not give it that kind's credit."""
    for c in (
        "mirror",
        "picture",
        "wall_mounted_tv",
        "standing_tv",
        "floor_lamp",
        "monitor",
        "bathroom_mirror",
        "range_hood",
        "pictures",
    ):
        assert kn.receptacle_kind(c) is None, c
    assert kn.term("hair_dryer", "bathroom", "mirror") == 0.0
    assert kn.receptacle_kind("mirror_cabinet") == "bathroom_cabinet"  # a real cabinet stays
    assert kn.receptacle_kind("tv_stand") == "tv_stand"


def test_receptacle_fallback_vectors_ship_with_the_package(kn, tmp_path, monkeypatch):
    """The spellings' vectors are read from the shipped file, never computed per run, and so
    never copied into the cache folder."""
    from tidyscene.llm.embeddings import shipped
    from tidyscene.prior.knowledge import Knowledge, phrase

    monkeypatch.setenv("TIDYSCENE_CACHE_DIR", str(tmp_path))
    fresh = Knowledge()
    # no spelling, sub-phrase or qualifier matches: the MiniLM-nearest spelling decides
    assert fresh.receptacle_kind("frigidaire") == kn.receptacle_kind("frigidaire")
    assert [s for s in fresh._spellings if not shipped(phrase(s))] == []
    assert not list(tmp_path.glob(f"knowledge-{fresh.sha[:16]}-receptacles-*.npz"))


def test_frozen_food_counts_any_freezer(kn):
    garage = kn.term("ice_cream", "garage", "chest_freezer")
    assert garage >= kn.term("ice_cream", "kitchen", "fridge")
    assert kn.term("ice_cream", "kitchen", "freezer") == 1.0


def test_a_modifier_naming_an_unknown_entry_is_refused_at_load(tmp_path):
    from tidyscene.prior.knowledge import KNOWLEDGE_FILE, Knowledge

    text = KNOWLEDGE_FILE.read_text(encoding="utf-8")
    bad = tmp_path / "table.yaml"
    bad.write_text(text.replace("replace: empty_carton", "replace: no_such_entry"), "utf-8")
    with pytest.raises(ValueError, match="no_such_entry"):
        Knowledge(bad)


def test_parts_of_a_kind_prefer_the_named_part(kn):
    """Pans go low and cutlery in a drawer; plates may go in any kitchen cabinet."""
    assert kn.receptacle_kind("top_cabinet") == kn.receptacle_kind("bottom_cabinet")
    assert kn.receptacle_part("top_cabinet") == "upper"
    assert kn.receptacle_part("bottom_cabinet") == "lower"
    assert kn.receptacle_part("cutlery_drawer") == "drawer"
    assert kn.receptacle_part("lower_kitchen_cupboard") == "lower"  # by its words
    assert kn.receptacle_part("cupboard") is None  # not told: full credit
    assert kn.receptacle_part("bathroom_cabinet") is None  # a kind without parts
    pan = kn.term("saucepan", "kitchen", "bottom_cabinet")
    assert pan > kn.term("saucepan", "kitchen", "top_cabinet") > 0
    assert pan == kn.term("saucepan", "kitchen", "cupboard")
    assert kn.term("fork", "kitchen", "cutlery_drawer") > kn.term("fork", "kitchen", "top_cabinet")
    plate = kn.term("plate", "kitchen", "top_cabinet")
    assert plate == kn.term("plate", "kitchen", "bottom_cabinet")
