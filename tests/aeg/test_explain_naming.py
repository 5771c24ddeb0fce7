"""What the default ``tidy`` says about houses named in every convention of the design naming
sets is true of the house and reads as words.

Each set's house is laid out as a scene (:func:`tidyscene.prior.check.house_scene`: every
object on a receptacle that is not one of its places) and tidied as ``make demo`` does. Every
move's analysis must state the reason that chose it (the val audit's checks) and say only true,
readable things of the scene (``explain_checks.naming_problems``); the reasons for leaving
flagged things in place and the detection analyses must name only places of the scene, in
words; the terminal's moves table and the
report name things in the same words as the texts. The held-out ``plain4`` and ``mixed4`` are
left out: their one look is kept for the judge's final check.
"""

from __future__ import annotations

import pytest
from explain_checks import naming_problems, other_problems, reason_problems

from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.profiles import resolve_profile
from tidyscene.aeg.settings import Settings
from tidyscene.prior.check import NAMING_SETS, house_scene, load_check
from tidyscene.scene.text import in_words

pytestmark = [pytest.mark.model, pytest.mark.slow, pytest.mark.timeout(1800)]

DESIGN_SETS = ("camelcase", "freetext", "scannet", "snake_case", "replicacad", "mixed",
               "mixed2", "mixed3", "plain2", "plain3")


@pytest.fixture(scope="module")
def profile():
    return resolve_profile("prior")


@pytest.fixture(scope="module", params=DESIGN_SETS)
def planned(request, profile):
    g = house_scene(load_check(NAMING_SETS[request.param]).houses[0])
    return request.param, tidy(g, profile, Settings(), progress=False)


def test_every_move_of_a_naming_set_house_says_true_readable_things(planned, profile):
    name, plan = planned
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

    name, plan = planned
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
