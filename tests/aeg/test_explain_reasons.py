"""The stated reason of a move is the one that chose it: a user's correction is named as such,
and a place the safe-move rules took out above the target is named with its rule."""

from __future__ import annotations

from pathlib import Path

import pytest

from tidyscene.aeg.explain import Grounding
from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.profiles import resolve_profile
from tidyscene.aeg.results import PassedOver
from tidyscene.aeg.settings import Settings
from tidyscene.prefs.store import prefer
from tidyscene.scene.io import load_scene

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


class NoJudge:
    name = "none"

    def rate(self, requests):
        raise AssertionError("not asked")


def test_a_passed_over_place_is_named_with_its_rule():
    g = load_scene(DEMO)
    gr = Grounding(g, NoJudge())
    idx = g.index()
    obj, dst, bed = idx["plate_1"], idx["shelf_58_0"], idx["bed_7_2"]
    text = gr.move_analysis(obj, None, dst, 12.0, 90.0, "judge", passed_over=[
        PassedOver(receptacle=bed.id, score=99.0, rule="it is in another room, where a move "
                   "needs 110")])
    first = text.split(". The ")[0]
    assert "the best place that passed the safe-move rules" in first
    assert "the bed in the bedroom (score 99): it is in another room" in first
    assert "the judge's best place" not in first
    plain = gr.move_analysis(obj, None, dst, 12.0, 90.0, "judge")
    assert "the judge's best place for it" in plain


@pytest.mark.model
def test_a_correction_is_the_stated_reason():
    g = load_scene(DEMO)
    moved = tidy(g, resolve_profile("prior"), Settings())
    m0 = moved.moves[0]
    other = next(r.id for r in g.receptacles if r.id not in (m0.to, m0.from_))
    taught = prefer(g, m0.object, other)
    plan = tidy(taught, resolve_profile("prior"), Settings())
    (m,) = [m for m in plan.moves if m.object == m0.object]
    assert m.to == other
    name = g.index()[other].name
    assert f"where the household's preferences put it: you said it belongs on the {name}" in (
        m.analysis)
    assert "the judge's best place" not in m.analysis.split(". The ")[0]


def test_the_article_follows_the_sound_of_the_word():
    from tidyscene.aeg.explain import _a

    assert [_a(w) for w in ("utility room", "umbrella stand", "entry", "bedroom")] == [
        "a utility room", "an umbrella stand", "an entry", "a bedroom"]
