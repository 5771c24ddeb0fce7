"""What detection and planning return: the plan file that ``plot``/``report``/``apply`` read.

The plan embeds the AEG it was made from so that a plan file alone can be drawn, reported and
traced back to every model reply (the AEG's ``provenance``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from tidyscene.scene.model import SceneGraph

PLAN_FORMAT = "tidyscene.plan"
#: receptacles kept in a move's ranking (what NDCG@1..8 reads)
RANKING_SIZE = 8
PLAN_VERSION = 1


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Misplacement(_Model):
    """A carriable judged on its current receptacle; ``misplaced`` when score <= threshold."""

    object: str
    receptacle: str | None
    score: float
    misplaced: bool
    analysis: str | None = None


class Candidate(_Model):
    receptacle: str
    score: float


class Move(_Model):
    object: str
    from_: str | None = Field(None, alias="from")
    to: str
    ranking: list[str] = Field(description="receptacle ids, best first, at most 8")
    candidates: list[Candidate] = Field(
        default_factory=list, description="the top-k given to the decision"
    )
    scores: dict[str, float] = Field(
        default_factory=dict,
        description="placement scores of the ranking and candidates (of every receptacle with "
        "--all-scores)",
    )
    analysis: str | None = None
    from_score: float | None = Field(
        None, description="placement score of the place it is moved from (safe moves)"
    )
    decided_by: str | None = Field(
        None,
        description="'judge' (its best stood: no other candidate within the decision margin), "
        "'writer' (the language model chose among the candidates within the margin) or "
        "'fallback' (the writer's reply named no candidate, twice: the judge's best taken)",
    )

    model_config = ConfigDict(extra="forbid", populate_by_name=True)


class Unsure(_Model):
    """A flagged carriable left where it is: no place is clearly better than its current one
    (by the judge, with the safety margin), or every better place is one the run would flag."""

    object: str
    receptacle: str | None
    score: float = Field(description="placement score of its current place")
    best: str | None = Field(None, description="the best other receptacle the judge found")
    best_score: float | None = None
    reason: str


class Plan(_Model):
    format: str = PLAN_FORMAT
    version: int = PLAN_VERSION
    aeg: SceneGraph
    judgements: list[Misplacement] = Field(description="every carriable, ascending score")
    moves: list[Move]
    unsure: list[Unsure] = Field(
        default_factory=list, description="flagged, but left in place (no clearly better place)"
    )
    settings: dict[str, Any] = Field(default_factory=dict)
    usage: dict[str, Any] = Field(default_factory=dict)

    @property
    def misplaced(self) -> list[Misplacement]:
        return [j for j in self.judgements if j.misplaced]

    def summary(self) -> dict[str, Any]:
        """The ``tidy --json`` result."""
        return {
            "misplaced": [
                {"object": m.object, "receptacle": m.receptacle, "score": m.score}
                for m in self.misplaced
            ],
            "moves": [
                {
                    "object": m.object,
                    "from": m.from_,
                    "to": m.to,
                    "ranking": m.ranking[:RANKING_SIZE],
                    "analysis": m.analysis,
                    "from_score": m.from_score,
                    "to_score": m.scores.get(m.to),
                    "decided_by": m.decided_by,
                }
                for m in self.moves
            ],
            "unsure": [u.model_dump(mode="json") for u in self.unsure],
            "usage": self.usage,
        }


def save_plan(plan: Plan, path: str | Path) -> None:
    from tidyscene.scene.io import dump_json

    dump_json(plan.model_dump(mode="json", by_alias=True), path)


def load_plan(path: str | Path) -> Plan:
    """A plan file, with errors that name the file and the JSON path (exit 2 in the CLI)."""
    from tidyscene.errors import InputError
    from tidyscene.scene.io import read_json, validate_model

    data = read_json(path)
    if not isinstance(data, dict) or data.get("format") != PLAN_FORMAT:
        raise InputError(
            f'not a plan file (expected "format": "{PLAN_FORMAT}")', file=str(path), path="$.format"
        )
    return validate_model(Plan, data, str(path))
