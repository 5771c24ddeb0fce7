"""Asking on the check sets' houses (``tidyscene.prior.asking``): the logic with a table judge
on a small house written here (the preference judge around it reads the real MiniLM), and the
shipped prior on a naming set against the plain ``prior check``."""

from __future__ import annotations

import pytest

from tidyscene.aeg.profiles import NoTextModel, make_judge
from tidyscene.aeg.settings import DEFAULT_PRESET, configure
from tidyscene.judging import Judgement
from tidyscene.prior.asking import ask_check, key_answer, layout
from tidyscene.prior.check import load_check, run_check

pytestmark = pytest.mark.model  # the preference judge embeds with MiniLM

HOUSE = """\
house:
  kitchen: [fridge, counter, cupboard]
  garage: [shelf, workbench]
  hall: [hook, console_table]
objects:
  key: [hall/hook, hall/console_table]
  house key: [hall/hook]
  milk: [kitchen/fridge]
  butter: [kitchen/fridge]
  plate: [kitchen/cupboard]
  mug: [kitchen/cupboard, kitchen/counter]
  screwdriver: [garage/workbench, garage/shelf]
  hammer: [garage/workbench]
"""

#: the keys: the garage shelf first (wrong), the hook close behind, nothing the safe-move
#: rules would move them to (unsure); everything else: its place 95, anywhere else 60 -- so
#: the judge's top place is right and where it lies is good enough not to move it
KEYS = {"shelf": 45.0, "hook": 40.0}
PLACES = {"milk": "fridge", "butter": "fridge", "plate": "cupboard", "mug": "cupboard",
          "screwdriver": "workbench", "hammer": "workbench"}


class TableJudge:
    name = "table"

    def rate(self, requests):
        out = []
        for r in requests:
            if r.subject_category in ("key", "house key"):
                out.append(Judgement(KEYS.get(r.place_category, 20.0)))
            else:
                out.append(Judgement(95.0 if PLACES[r.subject_category] == r.place_category
                                     else 60.0))
        return out


@pytest.fixture(scope="module")
def house(tmp_path_factory):
    f = tmp_path_factory.mktemp("askcheck") / "h.yaml"
    f.write_text(HOUSE)
    return load_check(f)


def test_the_answer_is_the_first_place_of_the_key(house):
    lay = layout(house.houses[0])
    answer = key_answer(lay)
    q = type("Q", (), {"object": lay.ids["key"]})()
    assert lay.places[answer(q)] == ("hall", "hook")  # listed first, not the console table
    assert lay.scene.obj(answer(q)).category == "hook"


def test_an_answer_fixes_the_asked_object_and_counts_the_others_it_fixes(house):
    _, settings = configure(DEFAULT_PRESET)
    judge = TableJudge()
    got = ask_check(house, (0, 1), (NoTextModel("table"), judge), settings)
    k0, k1 = got["ask"]["0"], got["ask"]["1"]
    # K = 0: the plain check's number, and nothing moves right: the keys are unsure, the rest
    # lie where the judge does not flag them
    assert k0["top1"] == run_check(judge, house).passed == 6
    assert (k0["questions"], k0["plan_correct"]) == (0, 0)
    (q,) = got["houses"]["house"]["1"]["items"]
    other = {"key": "house key", "house key": "key"}[q["object"]]
    assert q["kind"] == "unsure" and q["answer"] == "hall/hook"
    assert (q["right_before"], q["right_after"], q["planned_right"]) == (False, True, False)
    # the answer pulls the other key to the hook, and nothing else changes
    assert (q["fixed"], q["broke"]) == ([other], [])
    assert (k1["top1"], k1["top1_unasked"], k1["unasked"]) == (8, 7, 7)
    assert (k1["others_fixed"], k1["others_broken"], k1["asked_right_before"]) == (1, 0, 0)
    # the plan moves the asked key to its answer
    assert k1["plan_correct"] >= 1 and q["object"] not in got["houses"]["house"]["1"][
        "plan_misses"]


def test_the_shipped_prior_on_a_naming_set():
    check = load_check("scannet")
    choice, settings = configure(DEFAULT_PRESET)
    from tidyscene.aeg.profiles import resolve_profile

    profile = resolve_profile("prior", choice=choice, progress=False)
    seen = []
    got = ask_check(check, (0, 2), profile, settings, progress=lambda *a: seen.append(a))
    plain = run_check(make_judge("prior", None, progress=False), check)
    k0, k2 = got["ask"]["0"], got["ask"]["2"]
    assert (k0["top1"], k0["objects"]) == (plain.passed, plain.total)
    assert got["houses"]["house"]["0"]["misses"] == plain.misses
    assert seen == [(1, 1, "house", 0), (1, 1, "house", 2)]
    qs = got["houses"]["house"]["2"]["items"]
    assert len(qs) == k2["questions"] <= 2
    assert all(q["right_after"] for q in qs)  # an asked object is pinned to its answer
    assert k2["top1"] == k2["top1_unasked"] + len(qs)
    # every change of the top places is one question's: its object or the others it moved
    assert k2["top1"] - k0["top1"] == sum(
        len(q["fixed"]) - len(q["broke"]) + (not q["right_before"]) for q in qs)
