"""Reading 4 (:mod:`tidyscene.prior.reading`): matcher 1 for the names the default prior was
trained on, matcher 3 for every other name, with prior-v8's weights unchanged.

The identity tests read every Housekeep name -- the annotations' objects (all splits: this
checks that nothing changes for them, it tunes nothing), rooms and receptacles, and every
shipped house's imported categories -- and require exactly matcher 1's reading, so no Housekeep
number can move except through the one rule reading 4 adds for them on purpose: a room that
serves as another (a child's room's bed is a right place for a pillow)."""

from __future__ import annotations

import pytest

from tidyscene.aeg.detect import THRESHOLD
from tidyscene.bench.annotations import load_annotations
from tidyscene.bench.synth import SCENE_METADATA, house_receptacles
from tidyscene.judging import JudgeRequest
from tidyscene.prior.check import CheckHouse, house_requests
from tidyscene.prior.judge import PriorJudge
from tidyscene.prior.knowledge import knowledge
from tidyscene.prior.reading import READING, Reading, table
from tidyscene.scene.importers.housekeep import room_category

HOUSES = sorted(SCENE_METADATA.glob("*.yaml"))


@pytest.fixture(scope="module")
def kn():
    return table(READING)


@pytest.fixture(scope="module")
def k1():
    return knowledge(1)


@pytest.fixture(scope="module")
def ann():
    return load_annotations()


@pytest.fixture(scope="module")
def shipped():
    """``{house: [(room category, receptacle category)]}`` as the importer names them."""
    return {m.stem: [(room_category(r["room"]), r["category"]) for r in house_receptacles(m)
                     if r["room"]] for m in HOUSES}


def test_the_default_judge_reads_the_table_with_reading_4(kn):
    judge = PriorJudge()
    assert judge.model.knowledge_matcher == 1 and judge.model.knowledge_reading == READING
    assert isinstance(kn, Reading)
    assert len(HOUSES) == 10


def test_every_housekeep_object_name_is_matched_as_matcher_1_matches_it(kn, k1, ann):
    for o in ann.objects:
        a, b = kn.match(o), k1.match(o)
        assert (a.entry, a.strength, a.how, a.modifiers) == (b.entry, b.strength, b.how,
                                                             b.modifiers), o
        assert kn.named(o) == k1.named(o) and kn.opens(o, 0.7) == k1.opens(o, 0.7), o
        assert kn.is_rubbish(o) == k1.is_rubbish(o), o


def test_every_housekeep_room_and_receptacle_name_keeps_matcher_1s_kind(kn, k1, ann, shipped):
    places = set(zip(ann.place_rooms, ann.place_receptacles, strict=True))
    places |= {p for recs in shipped.values() for p in recs}
    assert len(places) > 100
    for room, rec in places:
        assert kn.room(room) == k1.room(room), room
        r = kn.room(room)
        assert kn.receptacle_kind(rec, r) == k1.receptacle_kind(rec), (room, rec)
        assert kn.receptacle_part(rec, r) == k1.receptacle_part(rec), (room, rec)


def test_housekeep_credits_are_matcher_1s_except_a_room_serving_as_another(kn, k1, ann,
                                                                           shipped):
    """Every annotated object at every annotated place, and at every shipped house's places
    with that house's rooms and receptacles: the credit is matcher 1's, except that a room
    serving as another (a child's room as a bedroom) may gain that room's places; it never
    loses."""
    served = set(kn.serves)
    gained = 0
    places = list(zip(ann.place_rooms, ann.place_receptacles, strict=True))
    for o in ann.objects:
        for room, rec in places:
            a, b = kn.term(o, room, rec, 0.0), k1.term(o, room, rec, 0.0)
            if a != b:
                assert a > b and kn.room(room) in served, (o, room, rec)
                gained += 1
    assert gained  # the child's room's bedroom places
    objects = ann.objects[::7]
    for recs in shipped.values():
        house, places = tuple(sorted({r for r, _ in recs})), frozenset(recs)
        for o in objects:
            for room, rec in places:
                a = kn.term(o, room, rec, 0.0, house=house, places=places)
                b = k1.term(o, room, rec, 0.0)
                assert a == b or (a > b and kn.room(room) in served), (o, room, rec)


@pytest.mark.parametrize(("name", "room", "kind"), [
    ("SideTable", "Bedroom", "nightstand"),
    ("SideTable", "LivingRoom", "side_table"),
    ("Dresser", "Bedroom", "dresser"),
    ("CounterTop", "Kitchen", "counter"),
    ("GarbageCan", "Kitchen", "trash_can"),
    ("ShelvingUnit", "LivingRoom", "shelf"),
    ("Drawer", "Kitchen", "kitchen_cabinet"),
    ("end table", "bedroom", "nightstand"),
    ("kitchen cabinet", "kitchen", "kitchen_cabinet"),
    ("frl_apartment_tvstand", "living_room", "tv_stand"),
    ("drawer", "kitchen", "kitchen_cabinet"),  # not one of Housekeep's receptacle names
])
def test_other_conventions_are_read_by_matcher_3_in_their_room(kn, name, room, kind):
    assert kn.receptacle_kind(name, kn.room(room)) == kind


def test_object_names_of_other_conventions_use_the_vocabularies(kn, k1):
    assert kn.match("025_mug").entry.kind == "mug" and kn.match("025_mug").strength == 1.0
    assert kn.match("stapler (stapling machine)").entry.kind == "stapler"
    assert kn.match("AppleSliced").how == "alias" != k1.match("AppleSliced").how
    # Housekeep's convention keeps matcher 1's reading, strength and all
    assert kn.match("chocolate_box") == k1.match("chocolate_box")


def test_a_house_named_otherwise_has_every_name_read_by_matcher_3(kn, k1):
    """One lower-case word is spelled alike in Housekeep's convention and in ScanNet's or
    free text: the house's rooms tell which (module docstring of prior.reading)."""
    housekeep = ("bedroom", "kitchen", "living_room")
    scannet = ("bedroom", "kitchen", "living room")
    assert kn.in_house(housekeep) is kn and kn.in_house(()) is kn
    wide = kn.in_house(scannet)
    assert wide is kn.wide and wide.matcher == 3
    # ScanNet200's `bottle` is a water bottle (its vocabulary's alias); Housekeep's keeps
    # matcher 1's reading (a weak embedding match) in a Housekeep house
    assert wide.match("bottle").entry.kind == "water_bottle"
    assert kn.match("bottle") == k1.match("bottle")
    for name in ("bottle", "pillow", "alarm_clock"):
        for room, rec in (("kitchen", "kitchen_cabinet"), ("bedroom", "bed"), ("kitchen", "table")):
            r2 = "living room" if room == "living_room" else room
            assert kn.term(name, r2, rec, 0.0, house=scannet) == kn.wide.term(
                name, r2, rec, 0.0, house=scannet)
            assert kn.term(name, room, rec, 0.0, house=housekeep) == kn.term(
                name, room, rec, 0.0)
    # every shipped Housekeep house (val's included) is spelled the Housekeep way: read by
    # reading 4 itself, never by matcher 3 throughout
    # (the places' rooms as the plan's place tables see them: a receptacle outside every room
    # stands in "house", which is no room and no convention)
    for m in HOUSES:
        rooms = {room_category(r["room"]) if r["room"] else "house" for r in house_receptacles(m)}
        assert kn.in_house(tuple(sorted(rooms))) is kn, m.stem
    assert kn.in_house(("bedroom", "house", "kitchen")) is kn
    assert kn.in_house(("house", "living room")) is kn.wide
    # the receptacles too: a ScanNet `table` in a kitchen is the kitchen table
    assert wide.receptacle_kind("table", "kitchen") == "kitchen_table"
    assert kn.receptacle_kind("table", "kitchen") == k1.receptacle_kind("table")


def _top(judge, house: CheckHouse, obj: str) -> list[tuple[float, str]]:
    reqs = [r for r in house_requests(house) if r.subject_category == obj]
    return sorted(((j.score, r.place_id) for r, j in zip(reqs, judge.rate(reqs), strict=True)),
                  key=lambda t: -t[0])


PLAIN = CheckHouse(
    name="plain",
    places=(("Kitchen", "Cabinet"), ("Kitchen", "Drawer"), ("Kitchen", "CounterTop"),
            ("Kitchen", "ShelvingUnit"), ("Bedroom", "Bed"), ("Bedroom", "SideTable"),
            ("Bedroom", "Desk"), ("Bedroom", "ShelvingUnit"), ("LivingRoom", "Sofa"),
            ("LivingRoom", "ShelvingUnit"), ("Garage", "ShelvingUnit")),
    objects={"Pen": frozenset(), "Stapler": frozenset(), "Fork": frozenset(),
             "AlarmClock": frozenset()},
)


@pytest.fixture(scope="module")
def judge():
    return PriorJudge()


@pytest.mark.model
def test_desk_things_go_to_the_desk_wherever_it_stands(judge):
    """No home office: the bedroom desk, not a shelf (a pen lists a kitchen cabinet late, and
    the house has a kitchen: the usual place still leads)."""
    for obj in ("Pen", "Stapler"):
        assert _top(judge, PLAIN, obj)[0][1] == "Bedroom/Desk", obj


@pytest.mark.model
def test_a_fork_ranks_the_drawer_before_the_cabinet_and_the_alarm_clock_the_nightstand(judge):
    fork = dict((p, s) for s, p in _top(judge, PLAIN, "Fork"))
    assert fork["Kitchen/Drawer"] > fork["Kitchen/Cabinet"]
    assert _top(judge, PLAIN, "Fork")[0][1] == "Kitchen/Drawer"
    assert _top(judge, PLAIN, "AlarmClock")[0][1] == "Bedroom/SideTable"


def _bedroom_like(kn, room: str) -> bool:
    r = kn.room(room)
    return r == "bedroom" or "bedroom" in kn.serves.get(r, ())


@pytest.mark.model
@pytest.mark.parametrize("meta", HOUSES, ids=lambda p: p.stem)
def test_a_pillow_on_any_bedroom_like_rooms_bed_is_not_misplaced(judge, kn, shipped, meta):
    """Under the DEFAULT judge, in every shipped house as the importer names it."""
    recs = shipped[meta.stem]
    house = tuple(sorted({room for room, _ in recs}))
    beds = sorted({(room, cat) for room, cat in recs
                   if _bedroom_like(kn, room) and kn.receptacle_kind(cat, kn.room(room)) == "bed"})
    if not beds:
        pytest.skip(f"{meta.stem} has no bed in a bedroom-like room")
    reqs = [JudgeRequest(wording="detect", subject_id="pillow_1", subject_category="pillow",
                         subject_text="", place_id=cat, place_category=cat, room_category=room,
                         place_text="", house_rooms=house) for room, cat in beds]
    scores = {b: j.score for b, j in zip(beds, judge.rate(reqs), strict=True)}
    assert all(s > THRESHOLD for s in scores.values()), scores


def test_the_shipped_houses_have_a_childs_room_bed_and_guest_rooms_are_bedrooms(kn, shipped):
    assert any(room == "childs_room" and cat == "bed"
               for recs in shipped.values() for room, cat in recs)
    assert kn.room("guest_room") == kn.room("guest_bedroom") == "bedroom"
    assert kn.room("kids_bedroom") == "childs_room" and _bedroom_like(kn, "kids_bedroom")


def test_terms_of_many_questions_are_each_questions_term(kn, ann, shipped):
    """Reading.terms (the object's match once, the place once, one credit per entry and
    place) gives every question exactly the term it gets alone: Housekeep names in shipped
    houses, other conventions, a house named otherwise and no house."""
    objects = [*sorted(ann.objects)[::4], "AlarmClock", "alarm clock", "025_mug",
               "stapler_(stapling_machine)", "pen/pencil", "dirty_plate", "no_such_thing"]
    houses = [tuple(sorted({r for r, _ in places})) for places in shipped.values()][:2]
    houses += [("LivingRoom", "kitchen"), (), ("bedroom", "kitchen")]  # the last: no sitting room
    for places, house in zip([*list(shipped.values())[:2], [("LivingRoom", "SideTable"),
                              ("kitchen", "drawer")], [("bedroom", "bed")], [("bedroom", "bed")]],
                             houses, strict=True):
        places = [*places, ("house", "table"), ("childs_room", "bed"), ("kitchen", "sofa"),
                  ("kitchen", "coffee_table")]
        questions = [(o, r, c, house) for r, c in places for o in objects]
        got = kn.terms(questions)
        want = [kn.term(o, r, c, house=h) for o, r, c, h in questions]
        assert got.tolist() == want
        assert kn.terms(questions, 0.25).tolist() == [
            kn.term(o, r, c, 0.25, house=h) for o, r, c, h in questions]
        # with the house's places, which the rooms' roles read
        questions = [(*q, frozenset(places)) for q in questions]
        assert kn.terms(questions).tolist() == [
            kn.term(o, r, c, house=h, places=ps) for o, r, c, h, ps in questions]
