"""What a run reports: each move's outcome and the run's result (``execute --json``,
``result.json``)."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Any

from tidyscene.scene.model import SceneGraph


@dataclass
class MoveOutcome:
    """What happened to one planned move."""

    object: str
    target: str
    status: str = "pending"  # done (on the planned target) | alternative | failed | no-op
    reason: str | None = None
    path_m: float = 0.0  # driving for this move: to the pick pose, then to the place pose
    sim_seconds: float = 0.0
    position: list[float] | None = None  # where the object ended (x, y, z)
    on: str | None = None  # what it rests on at the end, by contact
    placed_on: str | None = None  # the receptacle it was put on (the target, or a fallback)
    fallback: str | None = None  # why it went to the plan's next choice instead of the target

    def as_dict(self) -> dict[str, Any]:
        return {
            "object": self.object, "target": self.target, "status": self.status,
            "reason": self.reason, "path_m": round(self.path_m, 3),
            "sim_seconds": round(self.sim_seconds, 2),
            "position": [round(x, 4) for x in self.position] if self.position else None,
            "on": self.on, "placed_on": self.placed_on, "fallback": self.fallback,
        }


@dataclass
class RunResult:
    """The outcome of a run; ``summary()`` is the ``execute --json`` result."""

    outcomes: list[MoveOutcome]
    order: list[str]
    travel_m: float
    baseline_travel_m: float
    driven_m: float
    sim_seconds: float
    wall_seconds: float
    scene: SceneGraph
    routes: list[dict[str, Any]] = field(default_factory=list)  # per leg: object, kind, points
    start: list[float] = field(default_factory=list)
    video: str | None = None
    world_xml: str = ""
    house: dict[str, Any] = field(default_factory=dict)  # the plan's scene: name, digest

    @property
    def succeeded(self) -> int:
        """Moves verified on the plan's own target (an alternative does not count)."""
        return sum(1 for o in self.outcomes if o.status == "done")

    @property
    def all_done(self) -> bool:
        """Every move verified on its planned target or a no-op (the exit code's 0)."""
        return all(o.status in ("done", "no-op") for o in self.outcomes)

    def summary(self) -> dict[str, Any]:
        """The ``execute --json`` result: the moves, how many were verified on the planned
        target, the ones that were not (with their reasons), the order and driving, then
        ``placed_on_alternative`` (moves verified on the plan's next choice instead, which
        are listed in ``failed`` too, since they did not reach the planned target) and
        ``no_op`` (moves whose object was on its target already: nothing to do, neither a
        success nor a failure). ``moves == succeeded + len(failed) + len(no_op)``."""
        return {
            "moves": len(self.outcomes),
            "succeeded": self.succeeded,
            "failed": [{"object": o.object, "reason": o.reason}
                       for o in self.outcomes if o.status not in ("done", "no-op")],
            "order": self.order,
            "travel_m": round(self.travel_m, 3),
            "baseline_travel_m": round(self.baseline_travel_m, 3),
            "sim_seconds": round(self.sim_seconds, 2),
            "wall_seconds": round(self.wall_seconds, 2),
            "video": self.video,
            "placed_on_alternative": [
                {"object": o.object, "on": o.placed_on, "reason": o.fallback}
                for o in self.outcomes if o.status == "alternative"],
            "no_op": [{"object": o.object, "on": o.target}
                      for o in self.outcomes if o.status == "no-op"],
        }

    def as_dict(self) -> dict[str, Any]:
        """``result.json``: the summary, every move's outcome and the driven route."""
        return {
            "format": "tidyscene.run", "version": 1, **self.summary(),
            "driven_m": round(self.driven_m, 3),
            "outcomes": [o.as_dict() for o in self.outcomes],
            "start": [round(x, 3) for x in self.start],
            "routes": self.routes,
            "scene": self.house,
        }


def scene_digest(g: SceneGraph) -> dict[str, Any]:
    """Which house a run was made in: the scene's name and a digest of every object's id, type,
    room and box as the plan had them (before the robot moved anything). ``report --run``
    compares it with the plan's, so a report never shows another house's run."""
    rows = sorted(
        [o.id, o.type, o.room] + ([list(o.box.center), list(o.box.extent), o.box.yaw]
                                  if o.box is not None else [])
        for o in g.objects)
    text = json.dumps(rows, separators=(",", ":"), ensure_ascii=False)
    return {"name": g.name, "digest": hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]}
