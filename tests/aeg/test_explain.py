"""The checker of texts shown to people, and the grounded templates that replace bad ones."""

import re
from pathlib import Path

import pytest

from tidyscene.aeg.explain import (
    Grounding,
    check_affordance,
    check_affordances,
    check_analysis,
    check_text,
    echoes_prompt,
    names,
)
from tidyscene.judging import Judgement
from tidyscene.scene.io import load_scene
from tidyscene.scene.model import Affordance
from tidyscene.scene.relations import relate

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "two_rooms.json"


class TableJudge:
    """A deterministic judge for logic tests: a score per (subject, place) category pair."""

    name = "table"

    def __init__(self, table: dict[tuple[str, str], float], default: float = 10.0):
        self.table, self.default = table, default
        self.asked = 0

    def rate(self, requests):
        self.asked += len(requests)
        return [Judgement(self.table.get((r.subject_category, r.place_category), self.default))
                for r in requests]


@pytest.fixture(scope="module")
def scene():
    return relate(load_scene(EXAMPLE))


@pytest.mark.parametrize("text,fills,echo", [
    ("what this particular basket is used for here.", {"name": "basket"}, True),
    ("1. Geometry and position: its shape, size and where it stands in the room.",
     {"name": "shelf"}, True),
    ("A tall wooden shelf standing against the wall near the sofa.", {"name": "shelf"}, False),
    ("The cupboard is the best place for the mug because mugs are kept with other dishes.",
     {"subject_name": "mug"}, False),
])
def test_prompt_echo(text, fills, echo):
    assert echoes_prompt(text, fills) is echo


def test_an_echo_of_a_name_in_words_is_found():
    """The enhancement's prompts name a ``SideTable`` "side table": a copy of them is an echo
    though the node is spelled otherwise."""
    text = "Analyse the side table in this house. What this particular side table is used for."
    assert check_text(text, scene_ids=set(), fills={"name": "SideTable"}) == ["echoes the prompt"]


def test_a_tautology_about_camelcase_names_gives_no_reason():
    """SmolLM2's "The best receptacle for the remote control is the sofa in this house." names
    the two things and says nothing more, however the scene spells them."""
    text = "The best receptacle for the remote control is the sofa in this house."
    got = check_text(text, scene_ids=set(), must_name=("RemoteControl", "Sofa"), reason=True)
    assert got == ["gives no reason"]
    got = check_text("The best receptacle for the tennis racket is shelving unit 1.",
                     scene_ids=set(), must_name=("TennisRacket", "ShelvingUnit"), reason=True)
    assert got == ["gives no reason"]


def test_a_writer_saying_the_target_holds_what_it_does_not_is_caught():
    from tidyscene.scene.model import Relation, Room, SceneGraph, SceneObject

    g = SceneGraph(name="t", rooms=[Room(id="b", category="Bedroom")], objects=[
        SceneObject(id="c_1", category="Closet", room="b", type="receptacle"),
        SceneObject(id="h_1", category="GardenHose", room="b", type="carriable"),
        SceneObject(id="s_1", category="Sweater", room="b", type="carriable"),
        SceneObject(id="k_1", category="Cardigan", room="b", type="carriable")],
        relations=[Relation(kind="on", source="s_1", target="c_1")])
    idx = g.index()
    text = ("The closet is the best place for the cardigan: clothes are kept there. It supports "
            "the garden hose and the sweater.")
    assert check_analysis(text, g, idx["k_1"], idx["c_1"]) == [
        "says the closet holds the garden hose; it does not"]
    true = ("The closet is the best place for the cardigan: it holds the sweater, clothes too. "
            "It holds the garden hose reel and the sweater vest.")  # not the garden hose
    assert check_analysis(true, g, idx["k_1"], idx["c_1"]) == []


def test_an_id_with_a_hyphen_is_read_whole():
    from tidyscene.aeg.explain import named_ids

    assert named_ids("The set-top box (set-top_box_1) is near lamp_1.") == ["set-top_box_1",
                                                                            "lamp_1"]
    assert not check_text("It stands by the set-top box (set-top_box_1).",
                          scene_ids={"set-top_box_1"})


def test_names_by_phrase_or_head_noun():
    assert names("Put it in the bottom cabinet.", "bottom_cabinet")
    assert names("Cabinets hold dishes.", "bottom_cabinet")
    assert names("It goes on the coffee table.", "coffee_table")
    assert not names("It goes on the sofa.", "coffee_table")
    assert names("The mugs are kept there.", "mug")


def test_check_text_lists_every_problem():
    bad = "The plate goes in the cabinet_3 because plates are stored with dishes"
    got = check_text(bad, scene_ids={"plate_0"}, must_name=("plate", "shelf"), reason=True)
    assert got == ["names ids not in the scene: cabinet_3", "does not name the shelf",
                   "stops mid-sentence"]
    assert check_text("", scene_ids=set()) == ["empty"]


def test_tautology_gives_no_reason(scene):
    idx = scene.index()
    plate, cab, sofa = idx["plate_0"], idx["bottom_cabinet_0"], idx["sofa_0"]
    assert check_analysis("The best receptacle for the plate is the bottom cabinet.", scene,
                          plate, cab) == ["gives no reason"]
    assert check_analysis("The plate belongs in the bottom cabinet with the other dishes.",
                          scene, plate, cab) == []
    # the same analysis copied to another object or target does not name them
    assert "does not name the sofa" in check_analysis(
        "The plate belongs in the bottom cabinet with the other dishes.", scene, plate, sofa)


def test_grounded_analysis_passes_its_own_check(scene):
    idx = scene.index()
    judge = TableJudge({("plate", "bottom_cabinet"): 90.0, ("mug", "bottom_cabinet"): 85.0,
                        ("book", "coffee_table"): 80.0})
    g = Grounding(scene, judge, vocabulary=("plate", "mug", "book", "pillow"),
                  vocabulary_words="the known object categories")
    text = g.move_analysis(idx["plate_0"], idx["sofa_0"], idx["bottom_cabinet_0"], 12.0, 90.0,
                           "judge")
    assert text.startswith("The plate goes from the sofa in the living room (score 12) to the "
                           "bottom cabinet in the kitchen (score 90), the judge's best place")
    assert ("Of the known object categories, the judge puts the plate and the mug best on a "
            "bottom cabinet in a kitchen.") in text
    assert check_analysis(text, scene, idx["plate_0"], idx["bottom_cabinet_0"]) == []
    writer = g.move_analysis(idx["plate_0"], None, idx["bottom_cabinet_0"], None, 90.0, "writer",
                             margin=10)
    assert "from the floor" in writer and "within 10 points of the judge's best" in writer


def test_typical_objects_are_those_whose_best_place_it_is(scene):
    # the pillow scores high on every receptacle but best on the sofa; the mug best on the cabinet
    table = {("pillow", c): 70.0 for c in ("counter", "bottom_cabinet", "coffee_table")}
    table[("pillow", "sofa")] = 75.0
    table[("mug", "bottom_cabinet")] = 60.0
    g = Grounding(scene, TableJudge(table), vocabulary=("mug", "pillow"))
    assert g.typical(scene.obj("bottom_cabinet_0")) == ["mug"]
    assert g.typical(scene.obj("sofa_0")) == ["pillow"]
    assert Grounding(scene, TableJudge({})).typical(scene.obj("sofa_0")) == []


def test_check_affordances_replaces_echoes_and_counts(scene):
    g = scene.model_copy(deep=True)
    idx = g.index()
    idx["sofa_0"].affordance = Affordance(
        geometry="A long sofa against the wall.",
        usage="what this particular sofa is used for here.")
    idx["counter_0"].affordance = Affordance(
        geometry="A long kitchen counter by the wall.", usage="People prepare food on it.",
        fine_category="kitchen counter")
    done = check_affordances(g, Grounding(g, TableJudge({}), vocabulary=("plate",)))
    assert list(done.replaced) == ["sofa_0"]
    assert done.replaced["sofa_0"] == ["usage: echoes the prompt"]
    new = idx["sofa_0"].affordance
    assert new.geometry == "The sofa stands in the living room."
    assert new.relationship.startswith("The sofa holds the plate.")
    assert check_affordance(new, idx["sofa_0"], set(idx)) == []
    assert idx["counter_0"].affordance.usage == "People prepare food on it."


@pytest.mark.parametrize("name,plural", [
    ("herring fillets", True), ("scissors", True), ("plate", False), ("glass", False),
    ("canvas", False), ("bus", False), ("tennis racket", False), ("dirty socks", True),
])
def test_grounded_sentences_agree_with_plural_names(name, plural):
    from tidyscene.aeg.explain import _plural, _verb

    assert _plural(name) is plural
    assert _verb(name, "goes", "go") == ("go" if plural else "goes")


def test_the_table_note_says_what_the_judges_table_says(scene):
    """A judge with a household knowledge table (the prior, for real): a move the table agrees
    with says so, and one whose places the house lacks says that the table had no say."""
    from tidyscene.prior.judge import PriorJudge

    idx = scene.index()
    g = Grounding(scene, PriorJudge())
    plate = g.move_analysis(idx["plate_0"], idx["sofa_0"], idx["bottom_cabinet_0"], 12.0, 90.0,
                            "judge")
    assert "The household knowledge table agrees: its places for the plate are a " in plate
    assert check_analysis(plate, scene, idx["plate_0"], idx["bottom_cabinet_0"]) == []
    # a dumbbell: exercise room and garage places, none of which this two-room house has
    obj = idx["plate_0"].model_copy(update={"category": "dumbbell", "name": "dumbbell"})
    text = g.move_analysis(obj, idx["sofa_0"], idx["bottom_cabinet_0"], 12.0, 90.0, "judge")
    assert ("The household knowledge table's places for the dumbbell are a weight rack in an "
            "exercise room, a carpet in an exercise room, a shelf in an exercise room, and 1 "
            "more; this house has none of them, so the table had no say in this choice.") in text
    # a sub-phrase match names the object, the kind it matched, and how the target was read
    sweet = idx["plate_0"].model_copy(update={"category": "xylitol_sweetener",
                                              "name": "xylitol sweetener"})
    note = g.table_note(sweet, idx["bottom_cabinet_0"])
    assert ('The household knowledge table agrees: its places for the xylitol sweetener (read '
            'as "sugar", the nearest kind it knows) are a kitchen cabinet in a kitchen') in note
    assert note.endswith("; the bottom cabinet in the kitchen is read as a kitchen cabinet.")
    # a judge without a table, and an object the table does not know: no note
    assert "knowledge table" not in Grounding(scene, TableJudge({})).move_analysis(
        idx["plate_0"], idx["sofa_0"], idx["bottom_cabinet_0"], 12.0, 90.0, "judge")
    odd = idx["plate_0"].model_copy(update={"category": "zxqv_gizmo", "name": "zxqv gizmo"})
    assert g.table_note(odd, idx["bottom_cabinet_0"]) is None


@pytest.mark.parametrize("name,plural", [
    ("frozen peas", True), ("house keys", True), ("pajamas", True), ("avocados", True),
    ("chest of drawers", False), ("box of tissues", False), ("lens", False),
    # a sense in brackets is no part of the name's number
    ("clippers (for plants)", True), ("iron (for clothing)", False),
])
def test_plurals_of_household_names(name, plural):
    from tidyscene.aeg.explain import _plural

    assert _plural(name) is plural


def test_articles_and_table_kinds_read_as_words():
    from tidyscene.aeg.explain import _a, _table_kind, _table_place

    assert _a("utensil holder") == "a utensil holder" and _a("umbrella stand") == \
        "an umbrella stand"
    assert _a("shelves") == "shelves" and _a("hour glass") == "an hour glass"
    assert _table_kind("kitchen_cabinet:lower") == "a lower kitchen cabinet"
    assert _table_kind("kitchen_cabinet:drawer") == "a kitchen cabinet drawer"
    assert _table_place("*", "utensil_holder") == "a utensil holder in any room"


def _camel_house():
    from tidyscene.prior.check import CheckHouse, house_scene

    house = CheckHouse(
        name="camel",
        places=(("Kitchen", "CounterTop"), ("Kitchen", "Cabinet"), ("Bedroom", "SideTable"),
                ("Bedroom", "Bed"), ("LivingRoom", "ShelvingUnit"), ("LivingRoom", "Sofa")),
        objects={"AlarmClock": frozenset({("Bedroom", "SideTable")}),
                 "SaltShaker": frozenset({("Kitchen", "Cabinet")}),
                 "HouseKeys": frozenset({("LivingRoom", "ShelvingUnit")})})
    return house_scene(house, seed=1)


def test_a_camelcase_house_is_explained_in_words():
    """CamelCase names (AI2-THOR) read as words in the grounded texts: the object, both
    places and their rooms, what the target holds and is near; a plural name takes "go"."""
    g = _camel_house()
    idx = g.index()
    grounding = Grounding(g, TableJudge({}))
    for oid, to in (("alarm_clock_0", "side_table_0"), ("salt_shaker_0", "cabinet_0"),
                    ("house_keys_0", "shelving_unit_0")):
        src = idx[g.targets(oid, "on")[0]]
        text = grounding.move_analysis(idx[oid], src, idx[to], 12.0, 90.0, "judge")
        name = {"alarm_clock_0": "alarm clock", "salt_shaker_0": "salt shaker",
                "house_keys_0": "house keys"}[oid]
        room = {"side_table_0": "bedroom", "cabinet_0": "kitchen",
                "shelving_unit_0": "living room"}[to]
        verb = "go" if oid == "house_keys_0" else "goes"
        assert text.startswith(f"The {name} {verb} from the "), text
        assert f"in the {room} (score 90)" in text, text
        assert not re.search(r"[a-z][A-Z]|[A-Z][a-z]+[A-Z]|_", text), text
        assert check_analysis(text, g, idx[oid], idx[to]) == []
    affordance = grounding.affordance(idx["side_table_0"])
    assert affordance.geometry == "The side table stands in the bedroom."


def test_a_table_kind_the_scene_does_not_use_is_said_as_what_the_name_was_read_as():
    """The judge reads a bedroom ``SideTable`` as a nightstand: the text says so, and never
    calls the scene's side table a nightstand."""
    from tidyscene.prior.judge import PriorJudge

    g = _camel_house()
    idx = g.index()
    text = Grounding(g, PriorJudge()).move_analysis(
        idx["alarm_clock_0"], idx["bed_0"], idx["side_table_0"], 12.0, 90.0, "judge")
    assert "the side table in the bedroom is read as a nightstand" in text, text
    assert "the nightstand in the bedroom" not in text


def test_a_room_the_table_names_otherwise_is_said_as_what_it_was_read_as():
    """The table's coat rack is in a corridor; this flat calls its corridor a hallway: the
    agreement says how the hallway's coat rack was read, so the two names meet."""
    from tidyscene.prior.check import CheckHouse, house_scene
    from tidyscene.prior.judge import PriorJudge

    house = CheckHouse(name="flat", places=(("hallway", "coat rack"), ("kitchen", "cupboard")),
                       objects={"coat": frozenset({("hallway", "coat rack")})})
    g = house_scene(house)
    idx = g.index()
    text = Grounding(g, PriorJudge()).table_note(idx["coat_0"], idx["coat_rack_0"])
    assert text.startswith("The household knowledge table agrees"), text
    assert text.endswith("; the coat rack in the hallway is read as a coat rack in a corridor.")


def test_a_plural_receptacle_read_as_a_table_kind_takes_are():
    """``shelves`` in a garage are read as a garage shelf: "are read as", as "The shelves
    hold" and "They are near" say of the same place."""
    from tidyscene.prior.check import CheckHouse, house_scene
    from tidyscene.prior.judge import PriorJudge

    house = CheckHouse(name="house", places=(("garage", "shelves"), ("kitchen", "cupboard")),
                       objects={"dumbbell": frozenset({("garage", "shelves")})})
    g = house_scene(house)
    idx = g.index()
    text = Grounding(g, PriorJudge()).table_note(idx["dumbbell_0"], idx["shelves_0"])
    assert "the shelves in the garage are read as a garage shelf" in text, text
    assert " is read as" not in text, text
