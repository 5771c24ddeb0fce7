"""The checker of texts shown to people, and the grounded templates that replace bad ones."""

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
    # a sub-phrase match names the kind it matched
    sweet = idx["plate_0"].model_copy(update={"category": "xylitol_sweetener",
                                              "name": "xylitol sweetener"})
    assert ("The household knowledge table agrees: its places for sugar (the nearest kind it "
            "knows) are a kitchen cabinet in a kitchen") in g.table_note(
                sweet, idx["bottom_cabinet_0"])
    # a judge without a table, and an object the table does not know: no note
    assert "knowledge table" not in Grounding(scene, TableJudge({})).move_analysis(
        idx["plate_0"], idx["sofa_0"], idx["bottom_cabinet_0"], 12.0, 90.0, "judge")
    odd = idx["plate_0"].model_copy(update={"category": "zxqv_gizmo", "name": "zxqv gizmo"})
    assert g.table_note(odd, idx["bottom_cabinet_0"]) is None
