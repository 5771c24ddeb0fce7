"""A real Housekeep scene and a plan built from it, for the picture and report tests.

The scene is ``examples/merom_1_ep0.json`` (the project's import of Housekeep Merom_1,
episode 0: real positions, estimated extents). The plan is built in code from the episode's
truth file (``examples/merom_1_ep0.truth.json``): objects the episode starts misplaced are
judged misplaced and moved to one of their correct receptacles -- ground truth standing in
for a model's answer, with texts that contain HTML to prove the report escapes them.
"""

from __future__ import annotations

import json
from pathlib import Path

from tidyscene.aeg.results import Candidate, Misplacement, Move, Plan
from tidyscene.scene.io import load_scene, read_json
from tidyscene.scene.model import Affordance, Relation, SceneGraph

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "merom_1_ep0.json"
TRUTH = REPO / "examples" / "merom_1_ep0.truth.json"
NASTY = '<script>window.__pwned = 1</script><b>bold</b> & "quotes"'


def housekeep_scene() -> SceneGraph:
    return load_scene(EXAMPLE)


def housekeep_plan(g: SceneGraph | None = None) -> Plan:
    """A plan over the Housekeep scene: every carriable judged, misplaced ones moved."""
    g = g if g is not None else housekeep_scene()
    truth = {t["object"]: t for t in read_json(TRUTH)["items"]}
    receptacles = [o for o in g.objects if o.type == "receptacle"]
    objects = []
    for o in g.objects:
        if o.type == "carriable":
            aff = Affordance(geometry=f"A small {o.name}. {NASTY}",
                             fine_category=f"{o.name} (fine)")
        else:
            aff = Affordance(geometry=f"A {o.name} in the {o.room or 'house'}.",
                             usage=f"Holds things that belong with a {o.name}.",
                             fine_category=f"{o.name}, wooden")
        objects.append(o.model_copy(update={"affordance": aff}))
    rels = list(g.relations)
    carriables = [o for o in g.objects if o.type == "carriable"]
    judgements: list[Misplacement] = []
    moves: list[Move] = []
    for n, o in enumerate(carriables):
        sup = g.support_of(o.id)
        t = truth.get(o.id, {})
        good = set(t.get("correct", []))
        misplaced = bool(t.get("misplaced", sup not in good))
        score = 10.0 + 7 * n if misplaced else 70.0 + 3 * n
        judgements.append(Misplacement(
            object=o.id, receptacle=sup, score=score, misplaced=misplaced,
            analysis=f"The {o.name} {'does not belong' if misplaced else 'belongs'} there."))
        if misplaced:
            scored = sorted(
                receptacles,
                key=lambda r, good=good, o=o: (r.id not in good, r.room != o.room, r.id))
            scores = {r.id: (90.0 - k) if r.id in good else 20.0 - k / 10
                      for k, r in enumerate(scored)}
            ranking = [r.id for r in scored[:8]]
            moves.append(Move(
                object=o.id, from_=sup, to=ranking[0], ranking=ranking,
                candidates=[Candidate(receptacle=r, score=scores[r]) for r in ranking[:3]],
                scores=scores,
                analysis=f"A {o.name} is kept on a {g.obj(ranking[0]).name}. {NASTY}"))
    areas = [a.model_copy(update={"name": f"{a.room} corner {i}",
                                  "description": "where <things> are kept"})
             for i, a in enumerate(g.areas)]
    recs = [o for o in objects if o.type == "receptacle"]
    if len(recs) >= 2:
        rels.append(Relation(kind="semantic", source=recs[0].id, target=recs[1].id,
                             text=f"used together with <i>{recs[1].name}</i>"))
    judgements.sort(key=lambda j: j.score)
    aeg = g.model_copy(update={"objects": objects, "relations": rels, "areas": areas})
    return Plan(
        aeg=aeg, judgements=judgements, moves=moves,
        settings={"llm": "fake:ground-truth", "k": 3, "threshold": 50},
        usage={"calls": 42, "cache_hits": 7, "prompt_tokens": 12345, "completion_tokens": 678,
               "seconds": 12.5},
    )


def write_plan(plan: Plan, path: Path) -> Path:
    path.write_text(json.dumps(plan.model_dump(mode="json", by_alias=True, exclude_none=True)))
    return path
