"""A language-model profile reads the household's preferences in its prompts (as the paper)."""

import sys
from pathlib import Path

import pytest

from tidyscene.aeg.plan import decision_messages
from tidyscene.aeg.requests import Context
from tidyscene.aeg.scoring import LMJudge, compact_messages, judge_messages
from tidyscene.paths import TIDYBOT_SCENARIOS
from tidyscene.prefs.judge import with_preferences
from tidyscene.scene.importers.tidybot import import_scenario
from tidyscene.scene.model import Preferences

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "aeg"))
from aeg_fakes import FakeLM  # noqa: E402


@pytest.fixture(scope="module")
def scene():
    g, truth = import_scenario(TIDYBOT_SCENARIOS, 0)
    prefs = g.preferences.model_copy(update={"rules": ["Toys go in the storage box."]})
    return g.model_copy(update={"preferences": prefs}), truth


class Recording(LMJudge):
    def __init__(self, lm):
        super().__init__(lm, mode="likelihood")
        self.seen = []

    def messages(self, req):
        pid, msgs = super().messages(req)
        self.seen.append((pid, msgs[-1].content))
        return pid, msgs


def test_judge_prompts_carry_examples_and_rules(scene):
    g, _ = scene
    judge = Recording(FakeLM())
    wrapped = with_preferences(judge, g, language_model=True)
    ctx = Context(g)
    orange = ctx.index["orange"]
    wrapped.rate([ctx.request("place", orange, r) for r in g.receptacles])
    texts = {pid: t for pid, t in judge.seen}
    table = next(t for t in texts.values() if "coffee table" in t.split("Place:")[1])
    assert "The person keeps these here: banana, apple." in table
    assert all("- Toys go in the storage box." in t for t in texts.values())
    assert all("+prefs@" in pid for pid in texts)
    # pinned examples are not asked: the user said where they go
    judge.seen.clear()
    [j] = wrapped.rate([ctx.request("place", ctx.index["banana"], ctx.index["storage_box"])])
    assert j.score == 0 and judge.seen == []


def test_without_preferences_the_prompts_are_unchanged(scene):
    g, _ = scene
    bare = g.model_copy(update={"preferences": Preferences()})
    ctx = Context(bare)
    req = ctx.request("place", ctx.index["orange"], ctx.index["coffee_table"])
    for pid, msgs in (judge_messages(req, "likelihood"), compact_messages(req)):
        text = "\n".join(m.content for m in msgs)
        assert "keeps" not in text and "rules" not in text and "+prefs" not in pid
    judge = FakeLM()
    assert with_preferences(LMJudge(judge), bare, language_model=True).__class__ is LMJudge


def test_compact_prompt_and_decision_prompt_carry_them(scene):
    g, _ = scene
    ctx = Context(g)
    from dataclasses import replace

    req = replace(ctx.request("place", ctx.index["orange"], ctx.index["coffee_table"]),
                  kept_here=("banana", "apple"), rules=("Fruit on the table.",))
    _, msgs = compact_messages(req)
    assert msgs[-1].content.endswith("The person keeps these here: banana, apple.")
    assert "- Fruit on the table." in msgs[-1].content
    _, msgs = decision_messages(ctx, ctx.index["orange"], ["coffee_table", "storage_box"],
                                "tidy the house")
    text = msgs[-1].content
    assert "keeps these here: banana, apple" in text and "Lego brick, toy car" in text
    assert "- Toys go in the storage box." in text
