"""What the default ``tidy`` says about houses named in every convention of the seen naming
sets is true of the house and reads as words.

Each set's house is laid out as a scene (:func:`tidyscene.prior.check.house_scene`: every
object on a receptacle that is not one of its places) and tidied as ``make demo`` does. Every
move's analysis must state the reason that chose it (the val audit's checks) and say only true,
readable things of the scene (``explain_checks.naming_problems``); the reasons for leaving
flagged things in place and the detection analyses must name only places of the scene, in
words; the terminal's moves table and the report name things in the same words as the texts;
the AEG's affordances (the templated sentences: what ``graph show``, the report and a language
model read) name things in words, an id only beside a name two nodes share; and the question
``tidy --ask`` would put about every open object names its places in words and truly. Every
seen set is read (``explain_checks.SEEN_SETS``); the sets written blind are not.
"""

from __future__ import annotations

import pytest
from explain_checks import (
    SEEN_SETS,
    affordance_problems,
    naming_problems,
    other_problems,
    question_problems,
    reason_problems,
)

from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.profiles import resolve_profile
from tidyscene.aeg.settings import Settings
from tidyscene.prior.check import NAMING_SETS, house_scene, load_check
from tidyscene.scene.text import in_words, room_words

pytestmark = [pytest.mark.model, pytest.mark.slow, pytest.mark.timeout(1800)]



@pytest.fixture(scope="module")
def profile():
    return resolve_profile("prior")


@pytest.fixture(scope="module", params=SEEN_SETS)
def planned(request, profile):
    g = house_scene(load_check(NAMING_SETS[request.param]).houses[0])
    return request.param, g, tidy(g, profile, Settings(), progress=False)


def test_every_move_of_a_naming_set_house_says_true_readable_things(planned, profile):
    name, _, plan = planned
    assert len(plan.moves) >= 20, name  # the house was laid out wrong: too little to check
    bad = {}
    for m in plan.moves:
        problems = reason_problems(plan, m, profile.judge) + naming_problems(plan, m)
        if problems:
            bad[m.object] = problems
    assert not bad, dict(list(bad.items())[:5])
    assert not other_problems(plan)


def test_the_moves_table_and_the_report_name_things_as_the_texts_do(planned):
    import html

    from rich.console import Console

    from tidyscene.cli.method import _moves_table
    from tidyscene.viz.report import render_report

    name, _, plan = planned
    idx = plan.aeg.index()
    console = Console(width=400, record=True)
    console.print(_moves_table(plan.moves, plan.aeg))
    table = console.export_text()
    page = render_report(plan)
    for m in plan.moves:
        for oid in (m.object, m.to):
            words = in_words(idx[oid].category)
            assert words in table, (name, oid, words)
            # the report's moves table: the name in words, then the id
            assert f"{html.escape(words)}</b><br><span class=id>{oid}" in page or \
                f"<td>{html.escape(words)}<br><span class=id>{oid}" in page, (name, oid)
    for r in plan.aeg.rooms:  # the floor plan's room labels: "CHILD'S ROOM", "LIVING ROOM"
        assert html.escape(room_words(r.category).upper()) in page, (name, r.category)


def test_the_aeg_names_things_in_words_and_ids_only_where_names_are_shared(planned):
    name, _, plan = planned
    assert sum(o.affordance is not None for o in plan.aeg.objects) == len(plan.aeg.objects)
    bad = affordance_problems(plan.aeg)
    assert not bad, (name, dict(list(bad.items())[:3]))


def test_the_question_about_every_open_object_names_true_places_in_words(planned, profile):
    from tidyscene.ask.questions import AskParams, open_objects, question, rank_open

    name, g, plan = planned
    params = AskParams()
    ranked = rank_open(g, open_objects(plan, g, params, profile.judge), params)
    assert len(ranked) >= 5, name  # too few open objects: the check would say little
    bad = {}
    for r in ranked:
        q = question(g, r, profile.judge, params, "tidy the house")
        if problems := question_problems(q, g):
            bad[q.object] = problems
    assert not bad, (name, dict(list(bad.items())[:3]))
