"""The trust benchmark's held-out checks run the default ``tidy`` (the CLI's composition) on
real episodes: the val check scores each plan against its truth, and the writer study reads
who decided each move from the plans themselves."""

from __future__ import annotations

import pytest

from tidyscene.trust.heldout import val, writer

pytestmark = pytest.mark.slow


def test_val_scores_one_default_plan_per_house():
    res = val(1, None, safe=True)
    assert res["plans"] == 2 and res["judge"].startswith("prior")
    assert res["settings"]["margin"] is not None  # the shipped safe-move rules
    assert res["moved"] >= res["moved_correct"] >= 0
    assert res["analysis_problems"] == 0 and res["moved_flagged_after_apply"] == 0


def test_without_a_writer_the_decision_is_the_judges_best(tmp_path):
    res = writer(1, "prior", tmp_path / "decisions.jsonl")
    # the prior writes no text: every move with candidates to choose from takes the first
    assert res["decisions"] > 0
    assert res["writer_correct"] == res["judge_correct"] and res["unreadable"] == 0
    lines = (tmp_path / "decisions.jsonl").read_text().splitlines()
    assert len(lines) == res["decisions"]
