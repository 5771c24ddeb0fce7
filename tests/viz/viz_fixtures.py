"""Real Housekeep scenes and plans built from them, for the picture and report tests.

The scene is ``examples/merom_1_ep0.json`` (the project's Housekeep import) when it exists;
until then it is converted here from the bundled episode file directly (positions real,
Habitat y-up -> z-up; extents a per-category guess). The plan is built in code: the episode's
own misplaced objects (start receptacle not among the correct ones) are judged misplaced and
moved to a correct receptacle -- ground truth standing in for a model's answer, with texts
that contain HTML to prove the report escapes them.
"""

from __future__ import annotations

import gzip
import json
from pathlib import Path

from tidyscene.aeg.results import Candidate, Misplacement, Move, Plan
from tidyscene.paths import HOUSEKEEP_DIR
from tidyscene.scene.io import load_scene
from tidyscene.scene.model import Affordance, Box, Relation, Room, SceneGraph, SceneObject

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "merom_1_ep0.json"
EPISODES = HOUSEKEEP_DIR / "episodes" / "val__Merom_1_int.json.gz"
NASTY = '<script>window.__pwned = 1</script><b>bold</b> & "quotes"'

_SIZES = {  # full extents (x, y, z) in metres, a rough guess per category
    "bed": (2.0, 1.6, 0.55), "bottom_cabinet": (0.8, 0.6, 0.9), "top_cabinet": (0.8, 0.35, 0.7),
    "carpet": (2.0, 1.4, 0.02), "chair": (0.5, 0.5, 0.9), "coffee_table": (1.1, 0.6, 0.45),
    "table": (1.6, 0.9, 0.75), "sofa_chair": (0.9, 0.85, 0.85), "bathtub": (1.7, 0.75, 0.55),
    "fridge": (0.8, 0.7, 1.8), "shelf": (0.9, 0.35, 1.6), "sink": (0.6, 0.5, 0.9),
    "stove": (0.75, 0.65, 0.9), "dishwasher": (0.6, 0.6, 0.85), "toilet": (0.4, 0.65, 0.75),
    "door": (0.9, 0.1, 2.0), "window": (1.0, 0.1, 1.2), "picture": (0.6, 0.05, 0.5),
    "mirror": (0.6, 0.05, 0.8), "basket": (0.4, 0.3, 0.3), "trash_can": (0.35, 0.35, 0.5),
}
_OTHER = {"door", "window", "picture", "mirror", "plant", "floor_lamp", "range_hood"}


def _y_up_to_z_up(p: list[float]) -> tuple[float, float, float]:
    return (p[0], -p[2], p[1])


def converted_scene() -> SceneGraph:
    """Housekeep Merom_1 episode 0 as a scene graph (the fallback before the example lands)."""
    ep = json.loads(gzip.decompress(EPISODES.read_bytes()))["episodes"][0]
    rooms: dict[str, Room] = {}
    objects: list[SceneObject] = []
    rec_ids: list[str] = []
    for key, cat, pos in zip(ep["recs_keys"], ep["recs_cats"], ep["recs_pos"], strict=True):
        room, name = key.split("-", 1)
        room_id = None if room == "None" else room
        if room_id and room_id not in rooms:
            rooms[room_id] = Room(id=room_id, category=room_id.rsplit("_", 1)[0])
        oid = name.removesuffix(".urdf")
        rec_ids.append(oid)
        ext = _SIZES.get(cat, (0.6, 0.5, 0.6))
        objects.append(SceneObject(
            id=oid, category=cat, room=room_id,
            type="other" if cat in _OTHER else "receptacle",
            box=Box(center=_y_up_to_z_up(pos), extent=ext, source="estimated: category prior"),
        ))
    relations: list[Relation] = []
    rec_room = {o.id: o.room for o in objects}
    for i, (key, cat, pos) in enumerate(zip(ep["objs_keys"], ep["objs_cats"], ep["objs_pos"],
                                             strict=True)):
        on = [rec_ids[r] for r, row in enumerate(ep["start_matrix"]) if row[i]]
        objects.append(SceneObject(
            id=key, category=cat, room=rec_room.get(on[0]) if on else None, type="carriable",
            box=Box(center=_y_up_to_z_up(pos), extent=(0.15, 0.15, 0.12),
                    source="estimated: category prior"),
        ))
        if on:
            relations.append(Relation(kind="on", source=key, target=on[0]))
            relations.append(Relation(kind="support", source=on[0], target=key))
    return SceneGraph(name="Merom_1_int episode 0", source={"dataset": "housekeep"},
                      rooms=list(rooms.values()), objects=objects, relations=relations)


def housekeep_scene() -> SceneGraph:
    return load_scene(EXAMPLE) if EXAMPLE.exists() else converted_scene()


def _correct(ep: dict, rec_ids: list[str], i: int) -> list[str]:
    return [rec_ids[r] for r, row in enumerate(ep["end_matrix"]) if row[i]]


def housekeep_plan(g: SceneGraph | None = None) -> Plan:
    """A plan over the Housekeep scene: every carriable judged, misplaced ones moved.

    Misplaced = its receptacle is not one the episode lists as correct (or it has none);
    when the scene came from the example file we fall back to the receptacle categories the
    episode marks correct, by category name.
    """
    g = g if g is not None else housekeep_scene()
    ep = json.loads(gzip.decompress(EPISODES.read_bytes()))["episodes"][0]
    rec_cat = dict(zip((k.split("-", 1)[1].removesuffix(".urdf") for k in ep["recs_keys"]),
                       ep["recs_cats"], strict=True))
    rec_ids = list(rec_cat)
    receptacles = [o for o in g.objects if o.type == "receptacle"]
    correct_cats = {
        key: {rec_cat[r] for r in _correct(ep, rec_ids, i)} for i, key in enumerate(ep["objs_keys"])
    }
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
        sup_cat = g.obj(sup).category if sup else None
        good = correct_cats.get(o.id, set())
        misplaced = sup_cat not in good
        score = 10.0 + 7 * n if misplaced else 70.0 + 3 * n
        judgements.append(Misplacement(
            object=o.id, receptacle=sup, score=score, misplaced=misplaced,
            analysis=f"The {o.name} {'does not belong' if misplaced else 'belongs'} there."))
        if misplaced:
            scored = sorted(
                receptacles,
                key=lambda r, good=good, o=o: (r.category not in good, r.room != o.room, r.id))
            scores = {r.id: (90.0 - k) if r.category in good else 20.0 - k / 10
                      for k, r in enumerate(scored)}
            ranking = [r.id for r in scored[:8]]
            moves.append(Move(
                object=o.id, from_=sup, to=ranking[0], ranking=ranking,
                candidates=[Candidate(receptacle=r, score=scores[r]) for r in ranking[:3]],
                scores=scores,
                analysis=f"A {o.name} is kept on a {g.obj(ranking[0]).name}. {NASTY}"))
    recs = [o for o in objects if o.type == "receptacle"]
    if len(recs) >= 2:
        rels.append(Relation(kind="semantic", source=recs[0].id, target=recs[1].id,
                             text=f"used together with <i>{recs[1].name}</i>"))
    judgements.sort(key=lambda j: j.score)
    aeg = g.model_copy(update={"objects": objects, "relations": rels})
    return Plan(
        aeg=aeg, judgements=judgements, moves=moves,
        settings={"llm": "fake:ground-truth", "k": 3, "threshold": 50},
        usage={"calls": 42, "cache_hits": 7, "prompt_tokens": 12345, "completion_tokens": 678,
               "seconds": 12.5},
    )


def write_plan(plan: Plan, path: Path) -> Path:
    path.write_text(json.dumps(plan.model_dump(mode="json", by_alias=True, exclude_none=True)))
    return path
