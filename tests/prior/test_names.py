"""Matcher 3: public vocabularies' names, room-aware receptacle kinds, rooms that serve as
others, the absent-room rule, and what ``graph categories --check`` reports."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from tidyscene.prior.knowledge import VOCABULARY_DIR, Knowledge, knowledge
from tidyscene.prior.names import coverage, scene_names, summary
from tidyscene.scene.io import load_scene

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def kn():
    return knowledge(3)


@pytest.mark.parametrize(("name", "room", "kind"), [
    ("SideTable", "bedroom", "nightstand"),
    ("SideTable", "living_room", "side_table"),
    ("side_table", "childs_room", "nightstand"),
    ("Dresser", "bedroom", "dresser"),
    ("CounterTop", "kitchen", "counter"),
    ("GarbageCan", "kitchen", "trash_can"),
    ("ShelvingUnit", "living_room", "shelf"),
    ("ShelvingUnit", "garage", "garage_shelf"),
    ("Drawer", "kitchen", "kitchen_cabinet"),
    ("Cabinet", "bathroom", "bathroom_cabinet"),
    ("bottom_cabinet", "bathroom", "bathroom_cabinet"),
    ("bottom_cabinet", "kitchen", "kitchen_cabinet"),
    ("bottom_cabinet_no_top", "kitchen", "kitchen_cabinet"),
    ("shower", "bathroom", "bathtub"),
    ("frl_apartment_tvstand", "living_room", "tv_stand"),
    ("chestOfDrawers_01", "bedroom", "dresser"),
    ("Trash bin Can", "kitchen", "trash_can"),
])
def test_receptacle_names_resolve_in_their_room(kn, name, room, kind):
    assert kn.receptacle_kind(name, room) == kind


@pytest.mark.parametrize(("name", "kind", "how"), [
    ("AlarmClock", "alarm_clock", "exact"),
    ("stapler_(stapling_machine)", "stapler", "exact"),
    ("mouse_(computer_equipment)", "computer_mouse", None),
    ("Pen/Pencil", "pen", "exact"),
    ("002_master_chef_can", None, None),
    ("021_bleach_cleanser", None, "alias"),
    ("AppleSliced", "leftovers", "alias"),
    ("frl_apartment_cushion_01", "cushion", "exact"),
])
def test_object_names_from_public_vocabularies_match_at_full_strength(kn, name, kind, how):
    m = kn.match(name)
    assert m.entry is not None and m.strength == 1.0
    if kind is not None:
        assert m.entry.kind == kind or kn.names.get(kind) == m.entry.kind
    if how is not None:
        assert m.how == how


def test_a_vocabulary_name_is_read_as_spelled_before_a_guess_at_its_singular(kn):
    # `clothes` is no plural of `cloth`, nor LVIS's `grits` one of `grit` (for icy paths)
    assert kn.match("clothes").entry.kind == "clothes" != knowledge(1).match("clothes").entry.kind
    assert kn.match("clothes").strength == 1.0 and kn.full_name("clothes") == "clothes"
    assert kn.match("grits").entry.kind == "grains" and kn.match("grits").how == "alias"
    assert kn.full_name("grits") == "grains"
    assert kn.match("cloths").entry.kind == kn.match("cloth").entry.kind  # plurals still drop


def test_matchers_1_and_2_do_not_read_the_new_files():
    assert knowledge(1).vocab_names == {} and knowledge(2).rec_by_room == {}
    assert knowledge(1).receptacle_kind("SideTable", "bedroom") == "side_table"
    assert knowledge(2).match("AppleSliced").how != "alias"


def test_a_childs_room_serves_as_a_bedroom(kn):
    house = ("bathroom", "bedroom", "childs_room", "kitchen")
    bed = kn.term("pillow", "childs_room", "bed", 0.0, house=house)
    assert 0 < bed < kn.term("pillow", "bedroom", "bed", 0.0, house=house) == 1.0
    assert knowledge(1).term("pillow", "childs_room", "bed", 0.0) == 0.0  # the old reading
    # not the other way: a bedroom is no child's room for a child's things
    assert kn.term("teddy_bear", "bedroom", "toy_box", 0.0, house=house) < kn.term(
        "teddy_bear", "childs_room", "toy_box", 0.0, house=house)


def test_absent_rooms_send_an_object_to_its_kind_wherever_it_stands(kn):
    without = ("bathroom", "bedroom", "garage", "kitchen", "living_room")
    desk = kn.term("stapler", "bedroom", "desk", 0.0, house=without)
    shelf = kn.term("stapler", "garage", "storage_shelf", 0.0, house=without)
    assert desk > shelf >= 0 and desk > 0.5
    with_office = (*without, "home_office")
    assert kn.term("stapler", "bedroom", "desk", 0.0, house=with_office) == 0.0
    assert kn.term("stapler", "home_office", "desk", 0.0, house=with_office) == 1.0
    # an object one of whose rooms the house has keeps its other places at other_room
    assert kn.term("laptop", "bedroom", "desk", 0.0, house=without) > 0  # bedroom/desk listed
    assert kn.term("stapler", "bedroom", "desk", 0.0) == 0.0  # no house: the old reading


def test_rooms_standing_in_take_a_generic_kind_only_when_the_house_has_no_room_of_the_object(kn):
    # a suitcase: storage-room shelf, closet shelf, bedroom wardrobe, garage shelf. A house with
    # a bedroom: its wardrobe, not a bedroom shelf standing in for the closet's
    house = ("bathroom", "bedroom", "kitchen", "living_room")
    wardrobe = kn.term("suitcase", "bedroom", "wardrobe", 0.0, house=house)
    assert wardrobe > 0 and kn.term("suitcase", "bedroom", "shelf", 0.0, house=house) == 0.0
    # a specific kind is still taken: a bedroom desk stands in for the home office's
    assert kn.term("notebook", "bedroom", "desk", 0.0, house=house) > kn.term(
        "notebook", "bedroom", "nightstand", 0.0, house=house)
    # a tennis racket (garage, storage room, closet, exercise room: none in the house) keeps
    # the closet's shelf in the bedroom; the garage shelf's kin elsewhere (a kitchen shelf)
    # is no place of it: only its own kind counts wherever it stands
    assert kn.term("tennis_racket", "bedroom", "shelf", 0.0, house=house) > 0
    assert kn.term("tennis_racket", "kitchen", "shelf", 0.0, house=house) == 0.0


def test_a_kind_standing_in_takes_the_things_of_a_kind_the_house_lacks(kn):
    # boots: a shoe rack in a hallway, lobby, closet or garage. A flat of none of those rooms
    # and no shoe rack: the wardrobe, not whatever shelf the towers like
    flat = ("bathroom", "bedroom", "kitchen", "living_room")
    wardrobe = kn.term("boots", "bedroom", "wardrobe", 0.0, house=flat)
    assert wardrobe > 0 and kn.term("boots", "bedroom", "shelf", 0.0, house=flat) == 0.0
    # a rank below the kind itself where the house has it (the living room stands in for the
    # hallway), so a flat with a shoe rack keeps the boots there
    assert kn.term("boots", "living_room", "shoe_rack", 0.0, house=flat) > wardrobe
    e = kn.match("boots").entry
    assert kn.place_match(e, "bedroom", "wardrobe", None, 0.0, frozenset(flat))[1] \
        == "kind stands in"
    # keys without a key hook, hall table or coat rack: the living room's side table
    assert kn.term("keys", "living_room", "side_table", 0.0, house=flat) > 0
    # only for a place of a room the house lacks (or of any room): a house with a hallway
    # keeps the hallway's places as written, and without a house the rule is off
    assert kn.term("boots", "bedroom", "wardrobe", 0.0, house=(*flat, "corridor", "lobby",
                                                                 "closet", "garage")) == 0.0
    assert kn.term("boots", "bedroom", "wardrobe", 0.0) == 0.0
    # a room the house lacks can stand as a receptacle: a walk-in closet's shelf is a
    # wardrobe's (a tennis racket in a flat without garage, storage room or closet)
    assert kn.term("tennis_racket", "bedroom", "wardrobe", 0.0, house=flat) > kn.term(
        "tennis_racket", "kitchen", "shelf", 0.0, house=flat)


def test_a_specific_kind_counts_beyond_the_rooms_standing_in(kn):
    # no hallway: the living room stands in for it, and a shoe rack in the bedroom still
    # counts, a rank after the living room's
    flat = ("bathroom", "bedroom", "kitchen", "living_room")
    bedroom = kn.term("boots", "bedroom", "shoe_rack", 0.0, house=flat)
    assert kn.term("boots", "living_room", "shoe_rack", 0.0, house=flat) > bedroom > 0
    # not a generic kind: laundry detergent's laundry-room shelf (the bathroom stands in) is
    # no bedroom shelf
    assert kn.term("laundry_detergent", "bedroom", "shelf", 0.0, house=flat) == 0.0


def test_the_usual_kind_elsewhere_beats_a_generic_kind_of_the_room_standing_in(kn):
    # a flat without laundry or utility room, the washing machine in the kitchen: laundry
    # detergent (laundry-room shelf, then its washer) goes to the washer, not to the cabinet of
    # the bathroom standing in for the laundry room
    flat = ("bathroom", "bedroom", "childs_room", "corridor", "kitchen", "living_room")
    washer = kn.term("laundry_detergent", "kitchen", "washer", 0.0, house=flat)
    assert washer > kn.term("laundry_detergent", "bathroom", "bathroom_cabinet", 0.0,
                            house=flat) > 0
    e = kn.match("laundry_detergent").entry
    assert kn.place_match(e, "kitchen", "washer", None, 0.0, frozenset(flat)) \
        == (1, "absent room")
    # desk things to the only desk (the child's room's) before the bedroom's nightstand, the
    # entry's last place; a desk in the bedroom standing in for the home office comes first
    desk = kn.term("notebook", "childs_room", "desk", 0.0, house=flat)
    assert kn.term("notebook", "bedroom", "desk", 0.0, house=flat) > desk > kn.term(
        "notebook", "bedroom", "nightstand", 0.0, house=flat)


def test_the_hall_closet_stands_in_for_a_cleaning_cupboard(kn):
    # no cleaning cupboard: the vacuum, broom and mop go in the hallway's closet, then in a
    # kitchen cabinet; a bedroom wardrobe is no hall closet
    flat = ("bathroom", "bedroom", "corridor", "kitchen", "living_room")
    for obj in ("vacuum_cleaner", "broom", "mop"):
        closet = kn.term(obj, "corridor", "wardrobe", 0.0, house=flat)
        assert closet > kn.term(obj, "kitchen", "kitchen_cabinet", 0.0, house=flat) > 0, obj
        assert kn.term(obj, "bedroom", "wardrobe", 0.0, house=flat) == 0.0, obj
        assert kn.place_match(kn.match(obj).entry, "corridor", "wardrobe", None, 0.0,
                              frozenset(flat)) == (0, "kind stands in")


def test_a_room_furnished_as_a_missing_room_serves_as_it(kn):
    # an open-plan kitchen with the sofa and the coffee table is the sitting room, a utility
    # room with the coat rack and the shoe rack by the back door the entry
    rooms = ("kitchen", "bedroom", "study", "bathroom", "garage", "utility room")
    places = frozenset({("kitchen", "couch"), ("kitchen", "coffee table"),
                        ("kitchen", "dining table"), ("kitchen", "basket"),
                        ("utility room", "coat rack"), ("utility room", "shoe rack"),
                        ("utility room", "shelf"), ("bedroom", "chest of drawers"),
                        ("bedroom", "armchair"), ("garage", "shelves")})
    house = kn.house(rooms)
    assert kn.room_roles(places, house) == {"kitchen": frozenset({"living_room"}),
                                            "utility_room": frozenset({"corridor"})}

    def term(obj, room, rec, at=places):
        return kn.term(obj, room, rec, 0.0, house=rooms, places=at)

    # the vase to the dining table, not to whatever shelf scores high: the house has a
    # sitting room, so the living room's shelf is not its usual place "anywhere"
    assert term("vase", "utility room", "shelf") == 0.0
    assert term("vase", "utility room", "shelf", frozenset()) > 0  # without the furniture
    assert term("vase", "kitchen", "dining table") > 0
    # the gloves by the door they are worn out of, before the bedroom's chest of drawers
    assert term("gloves", "utility room", "coat rack") >= term(
        "gloves", "bedroom", "chest of drawers") > 0
    assert kn.term_match("gloves", "utility room", "coat rack", 0.0, rooms, places) == (
        1, "serves")
    # a room furnished as the entry need not have a hall table: the kinds standing in count
    assert kn.term_match("gloves", "utility room", "side table", 0.0, rooms,
                         places | {("utility room", "side table")}) == (0, "kind stands in")
    # toys to the basket of the sitting room (it stands in for a playroom), not the garage
    assert term("lego", "kitchen", "basket") > 0 == term("lego", "garage", "shelves")
    # the room furnished as the living room is as its first room standing in: the remote's
    # usual kind, a coffee table, still counts where it stands, a rank after that room
    sitting = frozenset({("kitchen", "couch"), ("kitchen", "tv stand"),
                         ("study", "coffee table")})
    elsewhere = term("remote control", "study", "coffee table", sitting)
    assert term("remote control", "kitchen", "tv stand", sitting) >= elsewhere > 0
    assert kn.term_match("remote control", "study", "coffee table", 0.0, rooms, sitting) == (
        0, "usual room absent")
    # one piece alone makes no room: an armchair in the bedroom
    alone = frozenset({("bedroom", "armchair"), ("kitchen", "dining table")})
    assert kn.room_roles(alone, house) == {}
    # a house with the room keeps its own: no room is furnished as a room it has
    assert kn.room_roles(places | {("living room", "sofa")},
                         kn.house((*rooms, "living room"))) == {
        "utility_room": frozenset({"corridor"})}


def test_a_toy_boxs_things_go_in_a_box_or_basket_of_the_room(kn):
    # a child's room with a storage bin and no toy box: the ball in the bin, not on a shelf
    house = ("kids room", "kitchen", "bedroom", "hallway")
    assert kn.term("soccer ball", "kids room", "storage bin", 0.0, house=house) > 0
    assert kn.term("soccer ball", "kids room", "shelf", 0.0, house=house) == 0.0
    # a basket is a laundry basket in a bedroom, a storage basket in a living room; a bin
    # there is the waste bin
    assert kn.receptacle_kind("basket", "bedroom") == "laundry_basket"
    assert kn.receptacle_kind("basket", "living_room") == "storage_box"
    assert kn.receptacle_kind("bin", "living_room") == "trash_can"
    toys = frozenset(("toy_box", "storage_box"))
    assert toys in kn.kin and toys not in knowledge(2).related  # matcher 3's only


@pytest.mark.parametrize(("stands_in", "error"), [
    ("{shoe_rack: [shelf]}", "generic kind 'shelf'"),
    ("{shoe_rack: [no_such_kind]}", "unknown or own kind 'no_such_kind'"),
    ("{no_such_room/*: [wardrobe]}", "unknown or own kind 'no_such_room/\\*'"),
    ("{cleaning_cabinet: [no_such_room/wardrobe]}", "unknown or own kind 'no_such_room/"),
    ("{cleaning_cabinet: [corridor/shelf]}", "generic kind 'shelf'"),
    ("{cleaning_cabinet: ['kitchen_cabinet:attic']}", "unknown or own kind 'kitchen_cabinet:at"),
    ("{cleaning_cabinet: [[corridor/wardrobe, no_such_kind]]}", "unknown or own kind 'no_such"),
])
def test_a_kind_standing_in_must_be_a_known_specific_kind(tmp_path, stands_in, error):
    _refused(tmp_path, lambda text: text.replace(
        "receptacle_stands_in:", f"receptacle_stands_in: {stands_in}\nunused_stands_in:"), error)


def _refused(tmp_path, edit, error: str) -> None:
    """The shipped names file changed by ``edit`` is refused at load with ``error``."""
    from tidyscene.prior.knowledge import ADDITIONS_FILE, NAMES_FILE

    names = tmp_path / "names.yaml"
    names.write_text(edit(NAMES_FILE.read_text(encoding="utf-8")))
    with pytest.raises(ValueError, match=error):
        Knowledge(additions=ADDITIONS_FILE, names=names, vocabularies=VOCABULARY_DIR)


def test_a_named_part_beats_an_unknown_part(kn):
    drawer = kn.term("fork", "kitchen", "Drawer", 0.0)
    cabinet = kn.term("fork", "kitchen", "Cabinet", 0.0)
    top = kn.term("fork", "kitchen", "top_cabinet", 0.0)
    assert drawer == 1.0 > cabinet > top > 0


def test_a_kitchens_small_stores_go_in_its_drawer(kn):
    # the odds-and-ends drawer: a named part before a cabinet whose part is not known
    for obj in ("battery", "flashlight", "matches", "tape", "scissors"):
        drawer = kn.term(obj, "kitchen", "Drawer", 0.0)
        assert drawer > kn.term(obj, "kitchen", "Cabinet", 0.0) > 0, obj
    # matcher 1 (Housekeep's names in Housekeep's houses) reads the table as it was trained
    one = knowledge(1).match("batteries").entry
    assert ("kitchen", "kitchen_cabinet") in one.places


def test_a_vocabularys_own_spelling_means_what_the_vocabulary_means(kn):
    # AI2-THOR's ScrubBrush is its bathrooms' toilet brush; a scrub brush in words a dish brush
    assert kn.match("ScrubBrush").entry.kind == "toilet_brush"
    assert kn.match("ScrubBrush").how == "alias"
    assert kn.match("scrub brush").entry.kind == "dish_brush"
    assert kn.full_name("ScrubBrush") == "toilet_brush"


def test_a_dishrag_washes_the_dishes_at_the_sink(kn):
    for name in ("dishrag", "dish rag", "dishcloth"):
        assert kn.match(name).entry.kind == "sponge", name
    assert kn.match("tea towel").entry.kind == "dish_towel"
    assert knowledge(1).match("dishcloth").entry.kind == "dish_towel"


def test_a_toilet_roll_holder_holds_the_roll_only(kn):
    assert kn.receptacle_kind("ToiletPaperHanger", "bathroom") == "toilet_roll_holder"
    assert kn.term("ToiletPaper", "bathroom", "ToiletPaperHanger", 0.0) == 1.0
    assert kn.term("ToiletPaper", "bathroom", "Toilet", 0.0) > 0
    for obj in ("Plunger", "ScrubBrush"):
        assert kn.term(obj, "bathroom", "ToiletPaperHanger", 0.0) == 0.0
        assert kn.term(obj, "bathroom", "Toilet", 0.0) == 1.0


def test_a_vocabularys_slashed_name_is_read_whole_first(kn):
    # Objects365's alternatives: the whole name as the vocabulary aliases it, else the best part
    m = kn.match("Cosmetics Brush/Eyeliner Pencil")
    assert (m.entry.kind, m.how) == ("makeup_brush", "alias")
    assert kn.full_name("Cosmetics Brush/Eyeliner Pencil") == "makeup_brush"
    assert kn.match("Pen/Pencil").entry.kind == "pen"
    # a sport's name for its ball or gear
    assert kn.match("Soccer").entry.kind == "sports_ball"
    assert kn.match("Tennis").entry.kind == "tennis_racket"


def test_holders_and_computers_are_read_as_what_they_hold(kn):
    assert kn.receptacle_kind("toilet paper holder", "bathroom") == "toilet_roll_holder"
    for name in ("Desktop", "Laptop", "desktop computer"):
        assert kn.receptacle_match(name, "bedroom") == (None, "not a receptacle"), name
    assert kn.receptacle_kind("computer desk", "bedroom") == "desk"


def test_an_iron_without_a_laundry_room_goes_in_the_wardrobe(kn):
    flat = ("bathroom", "bedroom", "kitchen", "living_room")
    wardrobe = kn.term("iron", "bedroom", "wardrobe", 0.0, house=flat)
    assert wardrobe > kn.term("iron", "bathroom", "bathroom_cabinet", 0.0, house=flat)
    assert wardrobe > kn.term("iron", "bedroom", "shelf", 0.0, house=flat)
    # with a laundry room, its places come first
    house = (*flat, "laundry_room")
    assert kn.term("iron", "laundry_room", "shelf", 0.0, house=house) > kn.term(
        "iron", "bedroom", "wardrobe", 0.0, house=house)


def test_a_room_with_the_washing_machine_and_the_dryer_is_the_laundry_room(kn):
    # a boot room by the back door with the washer, the dryer and the tall cabinet: the iron
    # goes in its cabinet; the bedroom's wardrobe is only for a house without a laundry room
    rooms = ("kitchen", "bedroom", "boot room", "bathroom")
    places = frozenset({("boot room", "washing machine"), ("boot room", "clothes dryer"),
                        ("boot room", "cabinet"), ("bedroom", "wardrobe")})
    assert kn.room_roles(places, kn.house(rooms))[kn.room("boot room")] >= {"laundry_room"}
    assert kn.term("iron", "boot room", "cabinet", 0.0, house=rooms, places=places) > 0
    assert kn.term("iron", "bedroom", "wardrobe", 0.0, house=rooms, places=places) == 0
    # one of them alone makes no laundry room: the wardrobe as before
    alone = places - {("boot room", "clothes dryer")}
    assert kn.term("iron", "bedroom", "wardrobe", 0.0, house=rooms, places=alone) > 0


def test_a_room_standing_in_lends_no_store_kept_for_one_kind_of_thing(kn):
    # a house without a playroom or child's room: the crayons (a playroom's shelf first) do not
    # go on the living room's bookcase, the living room's plain shelf stands in
    rooms = ("kitchen", "living room", "bedroom", "bathroom")
    assert kn.term("crayon", "living room", "bookcase", 0.0, house=rooms) == 0
    assert kn.term("crayon", "living room", "shelf", 0.0, house=rooms) > 0
    # a bathroom standing in for the laundry room still lends its cabinet to the detergent
    assert kn.term("laundry detergent", "bathroom", "bathroom cabinet", 0.0, house=rooms) > 0


def test_a_guest_room_is_a_bedroom_for_guests(kn):
    # the household's nightwear and watch go to their own bedroom, not the guest bed
    rooms = ("kitchen", "master_bedroom", "guest bedroom", "bathroom")
    assert kn.room("guest bedroom") == kn.room("spare room") == "guest_room"
    assert kn.room("master_bedroom") == "bedroom"
    for obj, rec in (("nightshirt", "bed"), ("watch", "nightstand")):
        own = kn.term(obj, "master_bedroom", rec, 0.0, house=rooms)
        assert own > kn.term(obj, "guest bedroom", rec, 0.0, house=rooms) > 0, obj
    # its side table is a nightstand, as a bedroom's is; it doubles as the missing study
    assert kn.receptacle_kind("SideTable", "guest_room") == "nightstand"
    assert kn.term_match("stapler", "guest bedroom", "desk", 0.0, rooms) == (0, "stands in")
    # a house whose only bedroom is the guest room keeps the bedroom's things there
    alone = ("kitchen", "guest room", "bathroom")
    assert kn.term("pillow", "guest room", "bed", 0.0, house=alone) > 0
    # Housekeep's names in Housekeep's houses (matcher 1) read it as a bedroom
    assert knowledge(1).room("guest_room") == "bedroom"


def test_lvis_names_read_for_what_they_are(kn):
    # WordNet pitchfork.n.01: a long-handled hand tool for lifting hay, a garden tool
    assert kn.match("pitchfork").entry.kind == "garden_tools"
    assert kn.match("pitchfork").how == "alias"


@pytest.mark.parametrize(("section", "error"), [
    ("place_parts: {kitchen/kitchen_cabinet:shelf: [batteries]}", "has no part 'shelf'"),
    ("place_parts: {kitchen/kitchen_cabinet:drawer: [pillow]}", "'pillow' has no place"),
    ("also_kept: {bedroom/no_such_kind: [iron]}", "unknown place"),
    ("also_kept: {laundry_room/shelf: [iron]}", "its own place 'iron'"),
    ("kept_first: {bathroom/toilet: [no_such_entry]}", "unknown entry"),
    ("senses: {no_such_name: sponge}", "not a table name"),
    ("senses: {dish_rag: no_such_entry}", "unknown entry 'no_such_entry'"),
    ("receptacle_kinds: {toilet: [loo]}", "'toilet' is a kind already"),
    ("room_furnished_as: {no_such_room: [sofa, coffee_table]}", "unknown room or kind"),
    ("room_furnished_as: {living_room: [sofa, no_such_kind]}", "unknown room or kind"),
    ("related: {toy_box: [no_such_kind]}", "unknown kind 'no_such_kind'"),
    ("outdoors: {rooms: [no_such_room], kinds: []}", "unknown room or kind 'no_such_room'"),
    ("outdoors: {rooms: [patio], kinds: [no_such_kind]}", "unknown room or kind 'no_such_kind'"),
    ("single_purpose: [bookshelf, no_such_kind]", "single_purpose: unknown kind 'no_such_kind'"),
    ("rooms_told_apart: {kitchen: {of: bedroom, spellings: [galley]}}", "a room already"),
    ("rooms_told_apart: {guest_room: {of: no_such_room, spellings: [x]}}", "unknown room"),
])
def test_a_place_refinement_naming_unknown_things_is_refused(tmp_path, section, error):
    key = section.split(":")[0]
    _refused(tmp_path, lambda text: text.replace(f"\n{key}:", f"\nunused_{key}:")
             + f"\n{section}\n", error)


def test_place_match_says_how_a_place_fits(kn):
    e = kn.match("pillow").entry
    assert kn.place_match(e, "bedroom", "bed", None, 0.0) == (0, "place")
    assert kn.place_match(e, "childs_room", "bed", None, 0.0) == (0, "serves")
    assert kn.place_match(e, "kitchen", "fridge", None, 0.0) is None
    e = kn.match("stapler").entry
    house = frozenset({"bedroom", "kitchen"})
    # a bedroom stands in for the missing home office
    assert kn.place_match(e, "bedroom", "desk", None, 0.0, house) == (0, "stands in")
    # place_credit is the credit of that match
    assert kn.place_credit(e, "bedroom", "desk", None, 0.0, house) == pytest.approx(0.75)
    # no room standing in: the usual place's kind counts anywhere
    no_stand_in = frozenset({"garage", "bathroom"})
    assert kn.place_match(e, "garage", "desk", None, 0.0, no_stand_in) == (0, "absent room")
    pen = kn.match("pen").entry
    assert any(r == "kitchen" for r, _ in pen.places)  # the house has one of its rooms
    assert kn.place_match(pen, "garage", "desk", None, 0.0, frozenset({"garage", "kitchen"})) \
        == (0, "usual room absent")
    # ... but only for a specific kind: a shelf would be whatever shelf the towers like
    assert kn.place_match(kn.match("pen").entry, "garage", "shelf", None, 0.0,
                          frozenset({"garage", "kitchen"})) is None


def test_every_vocabulary_names_its_source_and_aliases_known_kinds(kn):
    files = sorted(VOCABULARY_DIR.glob("*.yaml"))
    assert {f.stem for f in files} >= {"ai2thor", "scannet200", "lvis", "objects365", "hssd",
                                       "replicacad", "housekeep"}
    for f in files:
        text = f.read_text(encoding="utf-8")
        assert "Source" in text.split("vocabulary:")[0], f.name
        data = yaml.safe_load(text)
        assert data["names"], f.name
        for name in data.get("objects") or {}:
            assert name in data["names"], (f.name, name)
        for name in data.get("receptacles") or {}:
            assert name in data["names"], (f.name, name)
        for name in data.get("spelled") or {}:
            assert name in data["names"], (f.name, name)
    assert len(kn.vocabularies["lvis"]["names"]) == 1203
    assert len(kn.vocabularies["scannet200"]["names"]) == 200
    assert len(kn.vocabularies["objects365"]["names"]) == 365


def test_housekeep_vocabulary_holds_no_val_or_test_object(kn):
    splits = yaml.safe_load((ROOT / "src/tidyscene/data/housekeep/annotation_splits.yaml")
                            .read_text())
    held = set(splits["objects"]["val"]) | set(splits["objects"]["test"])
    held -= set(splits["objects"]["train"])
    names = set(kn.vocabularies["housekeep"]["names"])
    assert not names & held


def test_a_vocabulary_alias_naming_an_unknown_entry_is_refused(tmp_path):
    from tidyscene.prior.knowledge import ADDITIONS_FILE, NAMES_FILE

    (tmp_path / "v.yaml").write_text("names: [Thing]\nobjects: {Thing: no_such_entry}\n")
    with pytest.raises(ValueError, match="unknown entry 'no_such_entry'"):
        Knowledge(additions=ADDITIONS_FILE, names=NAMES_FILE, vocabularies=tmp_path)


def test_coverage_counts_full_strength_names(kn):
    c = coverage(kn, "ai2thor")
    assert c.names == 125 and 0.9 < c.share <= 1.0
    assert c.full + c.fixtures <= c.names


def test_scene_names_report_every_room_carriable_and_receptacle(kn):
    g = load_scene(ROOT / "examples" / "two_rooms.json")
    rows = scene_names(g, kn)
    assert {r.type for r in rows} == {"room", "carriable", "receptacle"}
    assert len(rows) == len(g.rooms) + len(g.carriables) + len(g.receptacles)
    s = summary(rows)
    assert sum(v["names"] for v in s.values()) == len(rows)
    for r in rows:
        assert (r.kind is None) == (r.how in ("none", "not a receptacle"))


def test_a_hallway_without_a_coat_rack_keeps_the_coats_in_its_closet(kn):
    # the house's receptacles are known: the hallway has a closet and a shoe rack but no coat
    # rack, so its closet takes the coat rack's things before any bedroom wardrobe
    rooms = ("kitchen", "bedroom", "bathroom", "hallway")
    places = frozenset({("hallway", "closet"), ("hallway", "shoe rack"),
                        ("hallway", "console table"), ("bedroom", "wardrobe"),
                        ("kitchen", "cupboard")})

    def term(obj, room, rec, at=places):
        return kn.term(obj, room, rec, 0.0, house=rooms, places=at)

    for obj in ("coat", "beanie", "umbrella"):
        assert term(obj, "hallway", "closet") > term(obj, "bedroom", "wardrobe"), obj
        assert kn.term_match(obj, "hallway", "closet", 0.0, rooms, places)[1] == (
            "kind stands in"), obj
    # the umbrella: the hall closet before the shoe rack
    assert term("umbrella", "hallway", "closet") > term("umbrella", "hallway", "shoe rack")
    # receptacles not known: the room's kinds are not known either, nothing stands in there
    assert term("coat", "hallway", "closet", frozenset()) < term("coat", "hallway", "closet")
    # a hallway with its coat rack keeps the coats there, first
    racked = places | {("hallway", "coat rack")}
    assert term("coat", "hallway", "coat rack", racked) > term("coat", "hallway", "closet",
                                                                racked)


def test_a_flats_hall_store_keeps_a_missing_garages_things(kn):
    # no garage, storage room or utility room: the tools go in the hall's cabinet, the ladder
    # and the ice skates in its closet -- not on a bathroom or kitchen shelf
    rooms = ("kitchen", "bedroom", "bathroom", "hallway")
    places = frozenset({("hallway", "closet"), ("hallway", "cabinet"),
                        ("bathroom", "shelf"), ("kitchen", "cupboard")})

    def term(obj, room, rec):
        return kn.term(obj, room, rec, 0.0, house=rooms, places=places)

    assert term("pliers", "hallway", "cabinet") > 0 == term("pliers", "bathroom", "shelf")
    for obj in ("stepladder", "ice skate"):
        assert term(obj, "hallway", "closet") > 0 == term(obj, "bathroom", "shelf"), obj
        assert term(obj, "kitchen", "cupboard") == 0, obj
    # a house with a garage keeps them there
    with_garage = (*rooms, "garage")
    more = places | {("garage", "tool cabinet")}
    garage = kn.term("pliers", "garage", "tool cabinet", 0.0, house=with_garage, places=more)
    assert garage > kn.term("pliers", "hallway", "cabinet", 0.0, house=with_garage,
                            places=more) == 0


def test_names_read_for_what_they_are(kn):
    # an ironing board is no ironing-board cover, garbage is the kitchen's rubbish, a headset
    # is desk equipment, a piggy bank a child's money box, a puppet a doll, a gym mat a yoga mat
    assert kn.match("ironing board").entry.kind == "ironing_board"
    assert kn.match("ironing board").strength == 1.0
    assert kn.match("garbage").entry.rubbish
    assert kn.match("headset").entry.kind == "webcam"
    assert kn.match("headphones").entry.kind == "headphones"
    assert kn.match("piggy bank").entry.kind == "coin_bank"
    assert kn.match("coins").entry.kind == "loose_change"
    assert kn.match("puppet").entry.kind == "doll"
    assert kn.match("mat (gym equipment)").entry.kind == "yoga_mat"
    assert kn.match("gargle").entry.kind == "mouthwash"
    # a shower cap is kept in the bathroom cabinet; a hair towel hangs to dry on the rack
    cap = kn.match("shower cap").entry
    assert cap.places[0] == ("bathroom", "bathroom_cabinet")
    assert kn.match("hair towel").entry.places[0] == ("bathroom", "towel_rack")
    assert knowledge(1).match("shower_cap").entry.places[0] == ("bathroom", "towel_rack")
    assert knowledge(1).match("piggy_bank").entry.kind == "loose_change"


#: a terraced house: the porch is the entry, the living room's closet under the stairs the
#: store, the garden shed keeps the tools, garden things and sports gear
TERRACE_ROOMS = ("kitchen", "dining room", "living room", "bedroom", "bathroom", "porch", "shed")
TERRACE = frozenset({
    ("kitchen", "cupboard"), ("kitchen", "drawer"), ("kitchen", "top cabinet"),
    ("kitchen", "bottom cabinet"), ("dining room", "dining table"), ("living room", "sofa"),
    ("living room", "coffee table"), ("living room", "closet"), ("bedroom", "wardrobe"),
    ("porch", "coat rack"), ("porch", "shoe rack"), ("porch", "hook"), ("shed", "shelves"),
    ("shed", "toolbox")})


def _terrace(kn, obj, room, rec, places=TERRACE, rooms=TERRACE_ROOMS):
    return kn.term(obj, room, rec, 0.0, house=rooms, places=places)


def test_a_garden_shed_keeps_no_indoor_things(kn):
    # a cleaning cupboard's things (any room's) are kept indoors: the shed's shelves, kin of a
    # cleaning cupboard as a garage's are, get nothing; the living room's closet keeps them
    assert _terrace(kn, "vacuum cleaner", "shed", "shelves") == 0.0
    for obj in ("vacuum cleaner", "mop"):
        # (the mop's last place, a garage's shelf, still counts in a shed serving as a garage)
        closet = _terrace(kn, obj, "living room", "closet")
        assert closet > _terrace(kn, obj, "shed", "shelves"), obj
        assert closet > _terrace(kn, obj, "kitchen", "cupboard") > 0, obj
        assert kn.term_match(obj, "living room", "closet", 0.0, TERRACE_ROOMS, TERRACE)[1] == (
            "kind stands in")
    # the shed's own things, and a garage's (which it serves as), stay there
    assert _terrace(kn, "garden hose", "shed", "shelves") > 0
    assert _terrace(kn, "tennis racket", "shed", "shelves") > 0
    # a garage is indoors: its shelves are still a cleaning cupboard's kin
    garage = ("kitchen", "bedroom", "garage")
    assert kn.term("mop", "garage", "shelves", 0.0, house=garage) > 0


def test_a_living_room_closet_is_the_store_as_a_hall_closet_is(kn):
    # the same rank as a hall's closet: an ironing board in the closet under the stairs before
    # the bedroom's wardrobe (its last place) and the kitchen's cupboards
    closet = _terrace(kn, "ironing board", "living room", "closet")
    assert closet > _terrace(kn, "ironing board", "bedroom", "wardrobe")
    assert closet > _terrace(kn, "ironing board", "kitchen", "cupboard")
    flat = ("kitchen", "bedroom", "hallway")
    hall = frozenset({("hallway", "closet"), ("kitchen", "cupboard"), ("bedroom", "wardrobe")})
    living = frozenset({("living room", "closet"), ("kitchen", "cupboard"),
                        ("bedroom", "wardrobe")})
    assert kn.term("vacuum cleaner", "hallway", "closet", 0.0, house=flat, places=hall) == (
        kn.term("vacuum cleaner", "living room", "closet", 0.0,
                house=("kitchen", "bedroom", "living room"), places=living))
    # a bedroom's wardrobe is no store
    assert kn.term("vacuum cleaner", "bedroom", "wardrobe", 0.0, house=flat, places=hall) == 0


def test_a_kitchen_keeps_its_cleaning_things_under_the_sink(kn):
    # a kind standing in names its part: no cleaning cupboard and no store closet, so the mop
    # goes in the kitchen's lower cupboard before a wall cupboard; so do the cloths and the
    # shopping bags, as the bin bags do
    rooms = ("kitchen", "bedroom", "bathroom")
    places = frozenset({("kitchen", "top cabinet"), ("kitchen", "bottom cabinet"),
                        ("kitchen", "drawer"), ("bedroom", "wardrobe")})
    for obj in ("mop", "cloth", "shopping bag"):
        low = kn.term(obj, "kitchen", "bottom cabinet", 0.0, house=rooms, places=places)
        assert low > kn.term(obj, "kitchen", "top cabinet", 0.0, house=rooms, places=places), obj
        assert low > kn.term(obj, "kitchen", "drawer", 0.0, house=rooms, places=places), obj


def test_table_linen_lies_in_a_kitchen_drawer(kn):
    # where there is no dining room's sideboard: place mats, napkins, tablecloths in the drawer
    for obj in ("place mat", "napkin", "tablecloth"):
        drawer = kn.term(obj, "kitchen", "Drawer", 0.0)
        assert drawer > kn.term(obj, "kitchen", "Cabinet", 0.0) > 0, obj
        assert drawer > kn.term(obj, "kitchen", "top_cabinet", 0.0), obj
    # the sideboard first where the house has one
    assert _terrace(kn, "place mat", "dining room", "sideboard") > _terrace(
        kn, "place mat", "kitchen", "drawer")


def test_the_hook_by_the_door_holds_the_keys_and_the_lead(kn):
    for obj in ("key", "dog collar"):
        assert _terrace(kn, obj, "porch", "hook") > _terrace(kn, obj, "porch", "coat rack"), obj
    assert kn.receptacle_kind("hook", "corridor") == "key_rack"
    # a row of hooks is the coats' rack; a hook elsewhere too
    assert kn.receptacle_kind("hooks", "corridor") == "coat_rack"
    assert kn.receptacle_kind("hook", "bedroom") == "coat_rack"
    # without a key hook the lead hangs on the coat rack by the door
    hall = ("kitchen", "bedroom", "hallway")
    racked = frozenset({("hallway", "coat rack"), ("bedroom", "dresser")})
    assert kn.term("dog collar", "hallway", "coat rack", 0.0, house=hall, places=racked) > (
        kn.term("dog collar", "bedroom", "dresser", 0.0, house=hall, places=racked))
