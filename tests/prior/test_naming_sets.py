"""The naming check sets (``prior/data/naming``): a house each, named in one convention and
lacking some usual rooms, written before any judge ran on them. Their results are reported once
per shipped prior (``tidyscene prior check --set NAME``; ``docs/names.md``)."""

from __future__ import annotations

import re

import pytest

from tidyscene.prior.check import NAMING_SETS, SETS, CheckHouse, load_check
from tidyscene.prior.knowledge import knowledge

USUAL = {"kitchen", "living_room", "bedroom", "bathroom", "dining_room", "home_office",
         "corridor", "laundry_room", "garage", "childs_room"}
#: mixed3's room kinds: six rooms with a garage and a laundry room, no home office or hallway
MIXED3_ROOMS = {"kitchen", "living_room", "bedroom", "bathroom", "garage", "laundry_room"}


def on_lists(vocabs: tuple[str, ...], *, any_case: bool = False):
    """The public vocabularies (``prior/data/vocabularies``) that publish a name, spaces and
    underscores alike (ScanNet's `end table` is `end_table` in snake_case), and, with
    ``any_case``, upper and lower case alike (Objects365's `Hair Dryer` typed `hair dryer`)."""
    kn = knowledge(3)

    def key(name: str) -> str:
        return name.replace(" ", "_").lower() if any_case else name.replace(" ", "_")

    published = {v: {key(n) for n in kn.vocabularies[v]["names"]} for v in vocabs}
    return lambda name: {v for v, names in published.items() if key(name) in names}


def unpublished(h, lists) -> list[str]:
    """The object and receptacle names of a check house that no public list publishes."""
    return [n for n in (*h.objects, *(rec for _, rec in h.places)) if not lists(n)]


def room_kinds(h) -> set[str | None]:
    """The knowledge table's room kinds of a check house's rooms."""
    kn = knowledge(3)
    return {kn.room(r) for r, _ in h.places}


def test_a_made_up_name_or_a_missing_room_is_caught():
    # the checks below can fail: an invented name is on no public list, a house without its
    # garage has other room kinds
    kn = knowledge(3)
    lists = on_lists(("ai2thor", "lvis", "hssd", "scannet200", "housekeep"))
    fake = CheckHouse("fake", (("Kitchen", "CounterTop"), ("Kitchen", "FlyingShelf")),
                      {"Zorblax": frozenset({("Kitchen", "CounterTop")}), "Mug": frozenset()})
    assert unpublished(fake, lists) == ["Zorblax", "FlyingShelf"]
    (h,) = load_check("mixed3").houses
    no_garage = CheckHouse("no garage", tuple(p for p in h.places if kn.room(p[0]) != "garage"),
                           {})
    assert room_kinds(h) == MIXED3_ROOMS and room_kinds(no_garage) != MIXED3_ROOMS


@pytest.mark.parametrize("name", sorted(NAMING_SETS))
def test_each_set_is_one_house_of_40_plus_objects_lacking_usual_rooms(name):
    assert SETS[name] == NAMING_SETS[name]
    (h,) = load_check(name).houses
    assert len(h.objects) >= 40
    kn = knowledge(3)
    rooms = {kn.room(r) for r, _ in h.places}
    assert None not in rooms and "kitchen" in rooms and "bedroom" in rooms
    assert USUAL - rooms  # some usual rooms are missing
    assert all(ok <= set(h.places) for ok in h.objects.values())


def test_the_sets_are_in_five_conventions_and_one_mix():
    names = {n: list(load_check(n).houses[0].objects) for n in NAMING_SETS}
    assert all(o[0].isupper() and " " not in o and "_" not in o for o in names["camelcase"])
    assert all(o == o.lower() and "_" not in o for o in names["freetext"])
    assert any("(" in o for o in names["freetext"])  # LVIS's senses in brackets
    assert all(o == o.lower() and "_" not in o for o in names["scannet"])
    assert all(" " not in o and o == o.lower() for o in names["snake_case"])
    # ReplicaCAD's assets and YCB's numbered objects, HSSD's furniture where ReplicaCAD has none
    numbered = [o for o in names["replicacad"] if o[:3].isdigit() or o.startswith("frl_")]
    assert len(numbered) >= 40
    # the mixed house: CamelCase types beside snake_case names, in its rooms too; six rooms
    # with a garage and a laundry room, no home office
    (mixed,) = load_check("mixed").houses
    camel = [o for o in names["mixed"] if o[0].isupper() and "_" not in o]
    snake = [o for o in names["mixed"] if o == o.lower() and " " not in o]
    assert len(camel) >= 20 and len(snake) >= 20 and len(camel) + len(snake) == len(mixed.objects)
    assert len(mixed.objects) >= 50
    rooms = {r for r, _ in mixed.places}
    assert any(r[0].isupper() for r in rooms) and any("_" in r for r in rooms)
    assert {knowledge(3).room(r) for r in rooms} == {"kitchen", "living_room", "bedroom",
                                                      "bathroom", "garage", "laundry_room"}


def test_the_second_mixed_house_takes_every_name_from_the_public_lists_in_four_conventions():
    # mixed2: AI2-THOR CamelCase beside free text (LVIS, HSSD in words), ScanNet200 labels and
    # Objects365's Title Case, in a five-room flat with no hallway, garage or laundry room
    (h,) = load_check("mixed2").houses
    kn = knowledge(3)
    lists = on_lists(("ai2thor", "lvis", "scannet200", "hssd", "objects365"))
    assert unpublished(h, lists) == []
    objs = list(h.objects)
    camel = [o for o in objs if "ai2thor" in lists(o) and " " not in o and o != o.lower()]
    title = [o for o in objs if lists(o) == {"objects365"} and o[0].isupper()]
    words = [o for o in objs if o == o.lower()]
    assert len(camel) >= 20 and len(words) >= 20 and len(title) >= 8
    assert len(camel) + len(words) + len(title) == len(objs) >= 50
    assert any("(" in o for o in words) and any(" " in o for o in words)
    assert {"scannet200", "lvis", "hssd"} <= set().union(*(lists(o) for o in words))
    rooms = {r for r, _ in h.places}
    assert any(r[0].isupper() for r in rooms) and any(" " in r for r in rooms)
    assert {kn.room(r) for r in rooms} == {"kitchen", "living_room", "bedroom", "bathroom",
                                           "home_office"}


def _key(name: str) -> str:
    return name.lower().replace("_", "").replace(" ", "")


def test_the_third_mixed_house_is_another_six_room_house_in_camelcase_and_snake_case():
    # mixed3: AI2-THOR CamelCase beside snake_case (LVIS, HSSD, ScanNet200, Housekeep's train
    # objects), six rooms with a garage and a laundry room, no home office or hallway, and a
    # house other than mixed's: its own receptacles and mostly its own objects
    (h,) = load_check("mixed3").houses
    kn = knowledge(3)
    lists = on_lists(("ai2thor", "lvis", "hssd", "scannet200", "housekeep"))
    assert unpublished(h, lists) == []
    assert 56 <= len(h.objects) <= 70
    camel = [o for o in h.objects if "ai2thor" in lists(o) and o[0].isupper() and "_" not in o]
    # lower-case snake_case, LVIS's senses in brackets as published (`football_(American)`)
    snake = [o for o in h.objects if re.fullmatch(r"[a-z_]+(_\([A-Za-z_]+\))?", o)]
    assert len(camel) >= 20 and len(snake) >= 20 and len(camel) + len(snake) == len(h.objects)
    recs = [rec for _, rec in h.places]
    assert all(" " not in r for r in recs)
    assert sum(r[0].isupper() for r in recs) >= 10 and sum("_" in r for r in recs) >= 10
    rooms = {r for r, _ in h.places}
    assert any(r[0].isupper() for r in rooms) and any("_" in r for r in rooms)
    assert room_kinds(h) == MIXED3_ROOMS  # so no home office, no hallway
    # things of every room: each room is an acceptable place of at least five objects
    for room in rooms:
        assert sum(any(r == room for r, _ in ok) for ok in h.objects.values()) >= 5, room
    (old,) = load_check("mixed").houses
    repeated = {_key(o) for o in h.objects} & {_key(o) for o in old.objects}
    assert len(repeated) * 3 <= len(h.objects)
    mine = {(kn.room(r), _key(c)) for r, c in h.places}
    theirs = {(kn.room(r), _key(c)) for r, c in old.places}
    assert len(mine & theirs) * 3 <= len(mine)


def test_the_second_plain_house_is_typed_in_plain_words_from_the_public_lists():
    # plain2: lower-case words as a person types them, six rooms with a kids' room and a
    # hallway, no dining room, home office, laundry room or garage
    (h,) = load_check("plain2").houses
    lists = on_lists(("lvis", "scannet200", "hssd", "objects365", "housekeep"), any_case=True)
    assert unpublished(h, lists) == []
    assert 45 <= len(h.objects) <= 60
    words = [*h.objects, *(rec for _, rec in h.places), *(r for r, _ in h.places)]
    assert [w for w in words if not re.fullmatch(r"[a-z]+( [a-z]+)*", w)] == []
    assert sum(" " in o for o in h.objects) >= 10  # `alarm clock`, `hair dryer`, ...
    rooms = room_kinds(h)
    assert rooms == {"kitchen", "living_room", "bedroom", "childs_room", "bathroom", "corridor"}
    assert not rooms & {"dining_room", "home_office", "laundry_room", "garage"}


#: plain3's room kinds: a study, a garage and a utility room; the kitchen is the only sitting room
PLAIN3_ROOMS = {"kitchen", "bedroom", "home_office", "bathroom", "garage", "utility_room"}


def plain_faults(h: CheckHouse, rooms: set[str], sizes: range, *older: str) -> list[str]:
    """What keeps a plain-English house from its shape: a name on no public list or not in plain
    lower-case words, another set of room kinds, too few or too many objects, or more than a
    third of the objects of one of the ``older`` plain sets."""
    lists = on_lists(("lvis", "scannet200", "hssd", "objects365", "housekeep"), any_case=True)
    faults = [f"unpublished {n!r}" for n in unpublished(h, lists)]
    words = [*h.objects, *(rec for _, rec in h.places), *(r for r, _ in h.places)]
    faults += [f"not plain words {w!r}" for w in words if not re.fullmatch(r"[a-z]+( [a-z]+)*", w)]
    if len(h.objects) not in sizes:
        faults.append(f"{len(h.objects)} objects")
    if room_kinds(h) != rooms:
        faults.append(f"rooms {sorted(map(str, room_kinds(h)))}")
    return faults + copied_from(h, *older)


def copied_from(h: CheckHouse, *older: str) -> list[str]:
    """The ``older`` sets that share more than a third of a house's object names."""
    faults = []
    for name in older:
        (old,) = load_check(name).houses
        if len({_key(o) for o in h.objects} & {_key(o) for o in old.objects}) * 3 > len(h.objects):
            faults.append(f"more than a third of {name}'s objects")
    return faults


def rooms_of(h: CheckHouse, rec: str) -> set[str | None]:
    """The room kinds of the rooms where a house has a receptacle."""
    kn = knowledge(3)
    return {kn.room(r) for r, c in h.places if c == rec}


def not_alone(h: CheckHouse, rec: str, kind: str, room: str) -> list[str]:
    """The fault of a house whose ``rec`` is missing or stands in a room of another kind than
    ``kind``, the one room kind its set keeps it in (``room``: that room in words)."""
    return [] if rooms_of(h, rec) == {kind} else [f"the {rec} is not the {room}'s alone"]


def rooms_with_few_things(h: CheckHouse) -> list[str]:
    """The rooms of a house that are an acceptable place of fewer than five of its objects."""
    return [room for room in dict.fromkeys(r for r, _ in h.places)
            if sum(any(r == room for r, _ in ok) for ok in h.objects.values()) < 5]


def renamed(h: CheckHouse, old: str, new: str) -> CheckHouse:
    """A house with one object renamed (a made-up name for the checks to catch)."""
    return CheckHouse(h.name, h.places,
                      {(new if o == old else o): ok for o, ok in h.objects.items()})


def room_renamed(h: CheckHouse, old: str, new: str) -> CheckHouse:
    """A house with one room renamed (another room kind for the checks to catch)."""
    return CheckHouse(h.name, tuple((new if r == old else r, c) for r, c in h.places), h.objects)


def with_objects_of(h: CheckHouse, name: str) -> CheckHouse:
    """A house with its first 30 objects and all of another set's (copied objects to catch)."""
    (old,) = load_check(name).houses
    return CheckHouse(h.name, h.places, {**dict(list(h.objects.items())[:30]), **old.objects})


def plain3_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being plain3's shape (``plain_faults``) or has a sofa outside the
    kitchen."""
    faults = plain_faults(h, PLAIN3_ROOMS, range(45, 61), "plain2")
    if rooms_of(h, "couch") != {"kitchen"}:
        faults.append("the couch is not the kitchen's")
    return faults


def test_the_third_plain_house_is_typed_in_plain_words_with_the_kitchen_as_its_sitting_room():
    # plain3: lower-case words as a person types them, six rooms with a study, a garage and a
    # utility room (the back door), the open-plan kitchen the only sitting room
    (h,) = load_check("plain3").houses
    assert plain3_faults(h) == []
    assert not room_kinds(h) & {"living_room", "dining_room", "corridor", "laundry_room",
                                "childs_room"}
    assert sum(" " in o for o in h.objects) >= 10  # `shaving cream`, `duct tape`, ...
    assert rooms_with_few_things(h) == []  # things of every room
    # the check can fail: a made-up name, a study called a living room, plain2's objects
    assert plain3_faults(renamed(h, "butter", "zorblax")) == ["unpublished 'zorblax'"]
    assert plain3_faults(room_renamed(h, "study", "living room"))[0].startswith("rooms ")
    assert "more than a third of plain2's objects" in plain3_faults(with_objects_of(h, "plain2"))


#: plain4's room kinds: a city flat with a nursery and a hallway, no study, garage or laundry room
PLAIN4_ROOMS = {"kitchen", "living_room", "bedroom", "childs_room", "bathroom", "corridor"}


def plain4_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being plain4's shape (``plain_faults``, against plain2 and
    plain3) or has its desk outside the living room or its washing machine outside the
    bathroom (plain2 has the same room kinds, its desk in the kids' room and its washing machine
    in the kitchen)."""
    faults = plain_faults(h, PLAIN4_ROOMS, range(50, 61), "plain2", "plain3")
    faults += not_alone(h, "desk", "living_room", "living room")
    faults += not_alone(h, "washing machine", "bathroom", "bathroom")
    return faults


def test_the_fourth_plain_house_is_a_city_flat_with_its_desk_in_the_living_room():
    # plain4: lower-case words as a person types them, a six-room city flat (a nursery, a
    # hallway whose cabinet is the store), the only desk in the living room, the washing machine
    # in the bathroom
    (h,) = load_check("plain4").houses
    assert plain4_faults(h) == []
    assert sum(" " in o for o in h.objects) >= 10  # `wooden spoon`, `cell phone`, ...
    assert rooms_with_few_things(h) == []
    # desk things have only the living room's desk, laundry things only the bathroom's machine
    assert {r for r, _ in h.objects["notepad"]} == {"living room"}
    assert {r for r, _ in h.objects["laundry detergent"]} == {"bathroom"}
    # the check can fail: a made-up name, a wrong room, the desk in the nursery, plain3's objects
    assert plain4_faults(renamed(h, "cereal", "zorblax")) == ["unpublished 'zorblax'"]
    assert plain4_faults(room_renamed(h, "nursery", "study"))[0].startswith("rooms ")
    desk = tuple(p for p in h.places if p[1] != "desk") + (("nursery", "desk"),)
    assert plain4_faults(CheckHouse(h.name, desk, {})) == [
        "0 objects", "the desk is not the living room's alone"]
    assert "more than a third of plain3's objects" in plain4_faults(with_objects_of(h, "plain3"))


#: plain5's room kinds: a terraced house with a dining room, a kids' room, a porch and a shed,
#: no hallway, study, utility room, laundry room or garage
PLAIN5_ROOMS = {"kitchen", "dining_room", "living_room", "bedroom", "childs_room", "bathroom",
                "lobby", "garden_shed"}


def plain5_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being plain5's shape (``plain_faults``, against plain2, plain3
    and plain4), has its desk outside the dining room or its washing machine outside the
    kitchen, or has a room few things belong in."""
    faults = plain_faults(h, PLAIN5_ROOMS, range(50, 61), "plain2", "plain3", "plain4")
    faults += not_alone(h, "desk", "dining_room", "dining room")
    faults += not_alone(h, "washing machine", "kitchen", "kitchen")
    return faults + [f"few things in {room}" for room in rooms_with_few_things(h)]


def test_the_fifth_plain_house_is_a_terraced_house_whose_dining_room_is_the_desk_room():
    # plain5: lower-case words as a person types them, eight rooms (a porch for the front door,
    # a garden shed for the tools, the closet under the stairs for the store), the only desk in
    # the dining room, the washing machine in the kitchen
    (h,) = load_check("plain5").houses
    assert plain5_faults(h) == []
    assert not room_kinds(h) & {"corridor", "home_office", "utility_room", "laundry_room",
                                "storage_room", "garage"}
    assert sum(" " in o for o in h.objects) >= 10  # `peanut butter`, `paperback book`, ...
    # desk things have only the dining room's desk, tools and garden things only the shed
    assert {r for r, _ in h.objects["printer"]} == {"dining room"}
    assert {r for r, _ in h.objects["shovel"]} == {"shed"}
    # the check can fail: a made-up name, a wrong room, the desk in the kids room, plain4's
    # objects, a room nothing belongs in
    assert plain5_faults(renamed(h, "pasta", "zorblax")) == ["unpublished 'zorblax'"]
    assert plain5_faults(room_renamed(h, "porch", "hallway"))[0].startswith("rooms ")
    desk = tuple(p for p in h.places if p[1] != "desk") + (("kids room", "desk"),)
    assert "the desk is not the dining room's alone" in plain5_faults(
        CheckHouse(h.name, desk, h.objects))
    assert "more than a third of plain4's objects" in plain5_faults(with_objects_of(h, "plain4"))
    empty = CheckHouse(h.name, (*h.places, ("attic", "shelf")), h.objects)
    assert plain5_faults(empty)[-1] == "few things in attic"


#: plain6's room kinds: a two-storey house with a hall and a landing, a study, a utility room and
#: a garage, no dining room, kids' room, laundry room, storage room or shed
PLAIN6_ROOMS = {"kitchen", "living_room", "home_office", "bedroom", "bathroom", "corridor",
                "utility_room", "garage"}


def plain6_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being plain6's shape (``plain_faults``, against plain2 to plain5),
    has its desk outside the study or its washing machine outside the utility room, has no
    linen cupboard on the landing, or has a room few things belong in (plain3 has a study and a
    utility room too, with no living room and no hallway)."""
    faults = plain_faults(h, PLAIN6_ROOMS, range(50, 61), "plain2", "plain3", "plain4", "plain5")
    faults += not_alone(h, "desk", "home_office", "study")
    faults += not_alone(h, "washing machine", "utility_room", "utility room")
    if ("landing", "cupboard") not in h.objects.get("bath towel", ()):
        faults.append("the towels are not in the landing's cupboard")
    return faults + [f"few things in {room}" for room in rooms_with_few_things(h)]


def test_the_sixth_plain_house_is_a_two_storey_house_with_a_landing_a_study_and_a_garage():
    # plain6: lower-case words as a person types them, nine rooms over two floors (a hall for
    # the front door, an upstairs landing with the linen cupboard), the only desk in the study,
    # the washing machine in the utility room, the tools, garden things and sports gear in the
    # garage, the couple eating in the kitchen
    (h,) = load_check("plain6").houses
    assert plain6_faults(h) == []
    assert not room_kinds(h) & {"dining_room", "childs_room", "laundry_room", "storage_room",
                                "garden_shed"}
    assert sum(" " in o for o in h.objects) >= 10  # `salt shaker`, `dental floss`, ...
    # two rooms of the hallway kind, one a floor above the other
    assert {r for r, _ in h.places if knowledge(3).room(r) == "corridor"} == {"hall", "landing"}
    # desk things have only the study's desk, laundry things only the utility room
    assert h.objects["laptop"] == {("study", "desk")}
    assert {r for r, _ in h.objects["detergent"]} == {"utility room"}
    # the check can fail: a made-up name, a wrong room, the desk in the bedroom, plain3's
    # objects, the towels off the landing, a room nothing belongs in
    assert plain6_faults(renamed(h, "hummus", "zorblax")) == ["unpublished 'zorblax'"]
    assert plain6_faults(room_renamed(h, "study", "kids room"))[0].startswith("rooms ")
    desk = tuple(p for p in h.places if p[1] != "desk") + (("bedroom", "desk"),)
    assert "the desk is not the study's alone" in plain6_faults(
        CheckHouse(h.name, desk, h.objects))
    assert "more than a third of plain3's objects" in plain6_faults(with_objects_of(h, "plain3"))
    towels = {**h.objects, "bath towel": frozenset({("bathroom", "towel rack")})}
    assert plain6_faults(CheckHouse(h.name, h.places, towels)) == [
        "the towels are not in the landing's cupboard"]
    empty = CheckHouse(h.name, (*h.places, ("attic", "shelf")), h.objects)
    assert plain6_faults(empty)[-1] == "few things in attic"


#: plain7's room kinds: a cottage with a kitchen diner, a sitting room and a conservatory, a
#: cloakroom at the back door, a box room and a potting shed, no hallway, dining room, office,
#: kids' room, utility room, laundry room or garage
PLAIN7_ROOMS = {"kitchen", "living_room", "lobby", "bedroom", "storage_room", "bathroom",
                "garden_shed"}


def plain7_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being plain7's shape (``plain_faults``, against plain2 to plain6),
    has its washing machine outside the cloakroom or its sewing machine off the box room's
    table, has a desk, or has a room few things belong in (plain5 has a porch and a shed too,
    with a dining room, a kids' room and the washing machine in the kitchen)."""
    faults = plain_faults(h, PLAIN7_ROOMS, range(50, 61), "plain2", "plain3", "plain4", "plain5",
                          "plain6")
    faults += not_alone(h, "washing machine", "lobby", "cloakroom")
    if h.objects.get("sewing machine") != {("box room", "table")}:
        faults.append("the sewing machine is not on the box room's table")
    if rooms_of(h, "desk"):
        faults.append("a desk")
    return faults + [f"few things in {room}" for room in rooms_with_few_things(h)]


def test_the_seventh_plain_house_is_a_cottage_with_a_cloakroom_a_box_room_and_no_desk():
    # plain7: lower-case words as a person types them, eight rooms: a kitchen diner, a sitting
    # room whose cabinet is the bureau, a conservatory, a cloakroom at the back door that is the
    # only toilet and the laundry, a box room that is the sewing room and the store, a shower
    # room with no toilet and a potting shed for the garden things, tools and sports gear
    (h,) = load_check("plain7").houses
    assert plain7_faults(h) == []
    assert not room_kinds(h) & {"corridor", "dining_room", "home_office", "childs_room",
                                "utility_room", "laundry_room", "garage"}
    assert sum(" " in o for o in h.objects) >= 10  # `tea bag`, `flower arrangement`, ...
    # two rooms of the living-room kind; the only toilet is the cloakroom's
    assert {r for r, _ in h.places if knowledge(3).room(r) == "living_room"} == {
        "sitting room", "conservatory"}
    assert rooms_of(h, "toilet") == {"lobby"} and rooms_of(h, "shower") == {"bathroom"}
    # laundry things only the cloakroom, tools only the shed, paper things the bureau first
    assert {r for r, _ in h.objects["laundry detergent"]} == {"cloakroom"}
    assert {r for r, _ in h.objects["screwdriver"]} == {"potting shed"}
    assert ("sitting room", "cabinet") in h.objects["envelope"]
    # the check can fail: a made-up name, a wrong room, the washing machine in the kitchen, a
    # desk, plain5's objects, a room nothing belongs in
    assert plain7_faults(renamed(h, "honey", "zorblax")) == ["unpublished 'zorblax'"]
    assert plain7_faults(room_renamed(h, "box room", "study"))[0].startswith("rooms ")
    washer = tuple(p for p in h.places if p[1] != "washing machine") + (
        ("kitchen diner", "washing machine"),)
    assert plain7_faults(CheckHouse(h.name, washer, h.objects)) == [
        "the washing machine is not the cloakroom's alone"]
    desk = CheckHouse(h.name, (*h.places, ("sitting room", "desk")), h.objects)
    assert plain7_faults(desk) == ["a desk"]
    assert "more than a third of plain5's objects" in plain7_faults(with_objects_of(h, "plain5"))
    empty = CheckHouse(h.name, (*h.places, ("attic", "shelf")), h.objects)
    assert plain7_faults(empty)[-1] == "few things in attic"


#: mixed4's room kinds: seven rooms with a kids' room, a home office and an entry hallway
MIXED4_ROOMS = {"kitchen", "living_room", "bedroom", "childs_room", "bathroom", "home_office",
                "corridor"}
MIXED4_LISTS = ("ai2thor", "lvis", "hssd", "scannet200", "housekeep", "objects365")


def mixed4_styles(h: CheckHouse) -> dict[str, list[str]]:
    """A mixed house's object names by convention: AI2-THOR CamelCase, lower-case snake_case
    (LVIS's senses and hyphens as published: `first-aid_kit`), free text in lower-case words
    (`rag doll`, `file (tool)`) and Objects365 names as published (`Wallet/Purse`)."""
    lists = on_lists(MIXED4_LISTS)
    return {
        "camel": [o for o in h.objects
                  if "ai2thor" in lists(o) and re.fullmatch(r"[A-Z][A-Za-z]+", o)],
        "snake": [o for o in h.objects if o == o.lower() and " " not in o],
        "words": [o for o in h.objects if o == o.lower() and " " in o],
        "objects365": [o for o in h.objects if lists(o) == {"objects365"} and o[0].isupper()],
    }


def mixed_faults(h: CheckHouse, rooms: set[str], *older: str) -> list[str]:
    """What keeps a house from the shape of a house in the four mixed conventions: a name on no
    public list, an object in no convention of the mix, receptacles or rooms not mixed, another
    set of room kinds than ``rooms``, too few or too many objects, a room few things belong in,
    or more than a third of the objects of one of the ``older`` mixed houses."""
    faults = [f"unpublished {n!r}" for n in unpublished(h, on_lists(MIXED4_LISTS))]
    styles = mixed4_styles(h)
    if sum(map(len, styles.values())) != len(h.objects):
        faults.append("an object in no convention")
    need = {"camel": 15, "snake": 15, "words": 8, "objects365": 3}
    faults += [f"{len(styles[s])} {s}" for s, n in need.items() if len(styles[s]) < n]
    if not 50 <= len(h.objects) <= 60:
        faults.append(f"{len(h.objects)} objects")
    recs = [rec for _, rec in h.places]
    if not (sum(r[0].isupper() for r in recs) >= 10 and sum("_" in r for r in recs) >= 5
            and sum(" " in r for r in recs) >= 3):
        faults.append("receptacles not mixed")
    names = {r for r, _ in h.places}
    if not (any(r[0].isupper() for r in names) and any("_" in r for r in names)
            and any(" " in r for r in names)):
        faults.append("rooms not mixed")
    if room_kinds(h) != rooms:
        faults.append(f"rooms {sorted(map(str, room_kinds(h)))}")
    faults += [f"few things in {room}" for room in rooms_with_few_things(h)]
    return faults + copied_from(h, *older)


def mixed4_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being mixed4's shape (``mixed_faults``, against mixed, mixed2 and
    mixed3) or has its washer-dryer outside the hallway."""
    faults = mixed_faults(h, MIXED4_ROOMS, "mixed", "mixed2", "mixed3")
    if rooms_of(h, "washer_dryer") != {"corridor"}:
        faults.append("the washer-dryer is not the hallway's")
    return faults


def test_the_fourth_mixed_house_names_a_seven_room_house_as_a_merged_scene_graph_would():
    # mixed4: CamelCase, snake_case, free text and Objects365 names in one graph, seven rooms
    # with a kids' room, a home office and an entry hallway whose closet holds the washer-dryer
    (h,) = load_check("mixed4").houses
    assert mixed4_faults(h) == []
    assert not room_kinds(h) & {"garage", "laundry_room", "utility_room", "dining_room"}
    assert any("(" in o for o in mixed4_styles(h)["words"])  # LVIS's senses: `file (tool)`
    # the bedroom's SideTable and the living room's are two places
    assert {r for r, rec in h.places if rec == "SideTable"} == {"LivingRoom", "master_bedroom"}
    # the check can fail: a made-up name, the hallway called a garage, mixed3's objects
    assert mixed4_faults(renamed(h, "Egg", "Zorblax")) == ["unpublished 'Zorblax'",
                                                           "an object in no convention"]
    faults = mixed4_faults(room_renamed(h, "Hallway", "Garage"))
    assert any(f.startswith("rooms ") for f in faults)
    assert "the washer-dryer is not the hallway's" in faults
    assert "more than a third of mixed3's objects" in mixed4_faults(with_objects_of(h, "mixed3"))


#: mixed5's room kinds: a single-floor house with a kids' room and a garage, no hallway or office
MIXED5_ROOMS = {"kitchen", "living_room", "bedroom", "childs_room", "bathroom", "garage"}


def mixed5_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being mixed5's shape (``mixed_faults``, against the four earlier
    mixed houses) or has its washer and dryer outside the garage (the laundry) or its desk
    outside the bedroom (mixed3 has a garage too, with a laundry room and the desk in the living
    room)."""
    faults = mixed_faults(h, MIXED5_ROOMS, "mixed", "mixed2", "mixed3", "mixed4")
    if rooms_of(h, "washer") | rooms_of(h, "dryer") != {"garage"}:
        faults.append("the washer and dryer are not the garage's")
    if rooms_of(h, "Desk") != {"bedroom"}:
        faults.append("the desk is not the bedroom's alone")
    return faults


def test_the_fifth_mixed_house_is_a_single_floor_house_whose_garage_is_the_laundry_and_entry():
    # mixed5: CamelCase, snake_case, free text and Objects365 names in one graph, six rooms with
    # a kids' room and a garage that is the entry from the car, the laundry and the store; the
    # family eats in the kitchen, the only desk is in the master bedroom
    (h,) = load_check("mixed5").houses
    assert mixed5_faults(h) == []
    assert not room_kinds(h) & {"corridor", "home_office", "dining_room", "laundry_room",
                                "utility_room"}
    assert any("(" in o for o in mixed4_styles(h)["words"])  # LVIS's senses: `orange (fruit)`
    # desk things have only the bedroom's desk, laundry things only the garage
    assert h.objects["Laptop"] == {("master bedroom", "Desk")}
    assert {r for r, _ in h.objects["detergent"]} == {"Garage"}
    # the bedroom's SideTable and the living room's are two places
    assert {r for r, rec in h.places if rec == "SideTable"} == {"LivingRoom", "master bedroom"}
    # the check can fail: a made-up name, the garage called a laundry room, the desk moved to
    # the living room, mixed4's objects
    assert mixed5_faults(renamed(h, "mallet", "zorblax")) == ["unpublished 'zorblax'"]
    faults = mixed5_faults(room_renamed(h, "Garage", "LaundryRoom"))
    assert any(f.startswith("rooms ") for f in faults)
    assert "the washer and dryer are not the garage's" in faults
    desk = tuple(p for p in h.places if p[1] != "Desk") + (("LivingRoom", "Desk"),)
    assert "the desk is not the bedroom's alone" in mixed5_faults(CheckHouse(h.name, desk,
                                                                             h.objects))
    assert "more than a third of mixed4's objects" in mixed5_faults(with_objects_of(h, "mixed4"))


#: mixed6's room kinds: a farmhouse with a pantry, a boot room at the back door and a tool shed,
#: no garage, kids' room, office, hallway, dining room or laundry room (its guest bedroom is a
#: guest room, which matcher 3 tells apart from the master bedroom)
MIXED6_ROOMS = {"kitchen", "pantry_room", "living_room", "bedroom", "guest_room", "bathroom",
                "lobby", "garden_shed"}


def desk_not_in(h: CheckHouse, room: str) -> list[str]:
    """The fault of a house whose ``Desk`` stands elsewhere than in the one room named ``room``
    (by the room's own name: another room of the same kind is another place)."""
    desks = {r for r, rec in h.places if rec == "Desk"}
    return [] if desks == {room} else [f"the desk is not the {room}'s alone"]


def mixed6_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being mixed6's shape (``mixed_faults``, against the five earlier
    mixed houses) or has its washing machine outside the boot room (the laundry) or its desk
    outside the guest bedroom (mixed5's desk is in the master bedroom, a room of the same kind,
    so the room's own name is checked)."""
    faults = mixed_faults(h, MIXED6_ROOMS, "mixed", "mixed2", "mixed3", "mixed4", "mixed5")
    faults += not_alone(h, "washing machine", "lobby", "boot room")
    return faults + desk_not_in(h, "guest bedroom")


def test_the_sixth_mixed_house_is_a_farmhouse_with_a_boot_room_a_pantry_and_a_tool_shed():
    # mixed6: CamelCase, snake_case, free text and Objects365 names in one graph, eight rooms:
    # a pantry, a guest bedroom that is the farm office, a boot room at the back door that is
    # the mudroom and the laundry, a tool shed for the tools, garden and sports things
    (h,) = load_check("mixed6").houses
    assert mixed6_faults(h) == []
    assert not room_kinds(h) & {"garage", "childs_room", "home_office", "corridor",
                                "dining_room", "laundry_room", "utility_room", "storage_room"}
    assert any("(" in o for o in mixed4_styles(h)["words"])  # LVIS's senses: `cayenne (spice)`
    # desk things have only the guest bedroom's desk, tools only the shed
    assert h.objects["Laptop"] == {("guest bedroom", "Desk")}
    assert {r for r, _ in h.objects["Pliers"]} == {"tool_shed"}
    # the master bedroom's SideTable and the living room's are two places
    assert {r for r, rec in h.places if rec == "SideTable"} == {"LivingRoom", "master_bedroom"}
    # the check can fail: a made-up name, the shed called a garage, the desk moved to the master
    # bedroom, mixed2's objects
    assert mixed6_faults(renamed(h, "pitchfork", "zorblax")) == ["unpublished 'zorblax'"]
    assert any(f.startswith("rooms ") for f in mixed6_faults(room_renamed(h, "tool_shed",
                                                                          "Garage")))
    faults = mixed6_faults(room_renamed(h, "boot room", "LaundryRoom"))
    assert "the washing machine is not the boot room's alone" in faults
    desk = tuple(p for p in h.places if p[1] != "Desk") + (("master_bedroom", "Desk"),)
    assert "the desk is not the guest bedroom's alone" in mixed6_faults(
        CheckHouse(h.name, desk, h.objects))
    assert "more than a third of mixed2's objects" in mixed6_faults(with_objects_of(h, "mixed2"))


#: mixed7's room kinds: a duplex apartment with a walk-in closet, a home gym, a balcony and a
#: bike storage room in the basement, no dining room, hallway, office, kids' room, laundry room,
#: garage or shed
MIXED7_ROOMS = {"kitchen", "living_room", "bedroom", "closet", "bathroom", "exercise_room",
                "patio", "storage_room"}


def mixed7_faults(h: CheckHouse) -> list[str]:
    """What keeps a house from being mixed7's shape (``mixed_faults``, against the six earlier
    mixed houses), has its washer-dryer outside the walk-in closet (the laundry), its bike rack
    outside the basement's bike storage or its desk outside the loft bedroom (mixed5's desk is in
    a bedroom too, so the room's own name is checked)."""
    faults = mixed_faults(h, MIXED7_ROOMS, "mixed", "mixed2", "mixed3", "mixed4", "mixed5",
                          "mixed6")
    faults += not_alone(h, "washer_dryer", "closet", "walk-in closet")
    faults += not_alone(h, "rack", "storage_room", "bike storage")
    return faults + desk_not_in(h, "loft bedroom")


def test_the_seventh_mixed_house_is_a_duplex_with_a_walk_in_closet_a_gym_and_a_bike_store():
    # mixed7: CamelCase, snake_case, free text and Objects365 names in one graph, nine rooms on
    # two floors and a basement: a loft bedroom with the only desk, a walk-in closet that is the
    # laundry, a home gym, a half bathroom downstairs, a balcony that is the only garden and a
    # bike storage room for the bikes, tools and camping things
    (h,) = load_check("mixed7").houses
    assert mixed7_faults(h) == []
    assert not room_kinds(h) & {"dining_room", "corridor", "home_office", "childs_room",
                                "laundry_room", "utility_room", "garage", "garden_shed"}
    assert any("(" in o for o in mixed4_styles(h)["words"])  # LVIS's senses: `shaver (electric)`
    # desk things have only the loft's desk, laundry things only the walk-in closet, bikes only
    # the basement
    assert h.objects["laptop computer"] == {("loft bedroom", "Desk")}
    assert {r for r, _ in h.objects["detergent"]} == {"walk-in closet"}
    assert h.objects["bicycle"] == {("bike storage", "rack")}
    # two bathrooms, one a half bath; the loft's SideTable and the living room's are two places
    kn = knowledge(3)
    assert {r for r, _ in h.places if kn.room(r) == "bathroom"} == {"half_bath", "Bathroom"}
    assert {r for r, rec in h.places if rec == "SideTable"} == {"LivingRoom", "loft bedroom"}
    # the check can fail: a made-up name, the bike storage called a garage, the walk-in closet
    # called a laundry room, the desk moved to the living room, mixed2's objects
    assert mixed7_faults(renamed(h, "wrench", "zorblax")) == ["unpublished 'zorblax'"]
    faults = mixed7_faults(room_renamed(h, "bike storage", "Garage"))
    assert any(f.startswith("rooms ") for f in faults)
    assert "the rack is not the bike storage's alone" in faults
    faults = mixed7_faults(room_renamed(h, "walk-in closet", "LaundryRoom"))
    assert "the washer_dryer is not the walk-in closet's alone" in faults
    desk = tuple(p for p in h.places if p[1] != "Desk") + (("LivingRoom", "Desk"),)
    assert "the desk is not the loft bedroom's alone" in mixed7_faults(
        CheckHouse(h.name, desk, h.objects))
    assert "more than a third of mixed2's objects" in mixed7_faults(with_objects_of(h, "mixed2"))
