"""Asking on houses the judge never saw: ``tidyscene prior check --set NAME --ask K``.

On a house it never saw the judge's top place misses where *this* household keeps some
things (a shed or the closet under the stairs, a porch hook or the coat rack); the person in
the house knows. This measures what a few questions buy there. Each house of a commonsense
check set (:mod:`tidyscene.prior.check`) is laid out with every object on a place its key does
not accept (:func:`~tidyscene.prior.check.house_scene`) and tidied by the real asking loop
(:func:`~tidyscene.ask.loop.tidy_asking`: the shipped question rule and calibration), answered
as the person who knows the house: for the object asked, the **first** place the set's key
lists for it (its ``room/receptacle``, the scene's receptacle of that room and name). Per K:

* **top place**: the final judge -- the run's judge with the answers as preferences, the
  preference judge pinning each object asked and pulling the objects like it -- scored exactly
  as ``prior check`` scores (every object against every place of its house, ties by place
  id), so K = 0 is the plain check's number; over all objects and over the objects **not
  asked** (an asked object is pinned to its answer: trivially right);
* **plan**: the objects the final plan leaves on an acceptable place (moved there; an unsure
  object left where it is stays on the wrong place the layout gave it);
* **each question**: the object, the answer, whether the judge's top place and the draft
  plan asked about already had it right, and the other objects whose top place went wrong ->
  right and right -> wrong with that answer.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from tidyscene.ask.loop import Asking, tidy_asking
from tidyscene.ask.questions import LEAVE, Question
from tidyscene.prior.check import CheckHouse, CheckSet, house_requests, house_scene, score_house
from tidyscene.scene.model import SceneGraph

Place = tuple[str, str]  # (room, receptacle) as the check set names them


@dataclass(frozen=True)
class Layout:
    """A check house laid out as a scene, and the names between the two."""

    house: CheckHouse
    scene: SceneGraph
    ids: dict[str, str]  # the house's object -> its carriable id in the scene
    places: dict[str, Place]  # receptacle id -> its (room, receptacle) in the house

    @property
    def objects(self) -> dict[str, str]:
        """Carriable id -> the house's object."""
        return {i: o for o, i in self.ids.items()}

    def receptacle(self, place: Place) -> str:
        """The scene's receptacle of ``place`` (the first, if the house lists it twice)."""
        return next(r for r, p in self.places.items() if p == place)

    def name(self, rid: str | None) -> str | None:
        """``room/receptacle`` of a receptacle id, as the set writes places."""
        return "/".join(self.places[rid]) if rid in self.places else None


def layout(house: CheckHouse, seed: int = 0) -> Layout:
    """``house`` laid out by :func:`~tidyscene.prior.check.house_scene` (``seed``: which wrong
    place each object starts on)."""
    g = house_scene(house, seed)
    rooms = g.room_index()
    return Layout(house, g, {o.category: o.id for o in g.carriables},
                  {r.id: (rooms[r.room].category, r.category) for r in g.receptacles})


def key_answer(lay: Layout) -> Callable[[Question], str | None]:
    """The answerer who knows the house: the first place of the key for the object asked."""
    objects = lay.objects

    def answer(q: Question) -> str | None:
        obj = objects.get(q.object)
        return None if obj is None else lay.receptacle(lay.house.first_place(obj))

    return answer


class _CheckIds:
    """``judge`` asked under ``prior check``'s own ids (the object's name, ``room/rec``): a
    judge that reads ids (the seeded random one) then scores exactly as the plain check."""

    def __init__(self, judge, lay: Layout):
        self.judge, self.lay, self.objects = judge, lay, lay.objects

    def __getattr__(self, name: str):
        return getattr(self.judge, name)

    def rate(self, requests):
        return self.judge.rate([replace(r, subject_id=self.objects.get(r.subject_id,
                                                                       r.subject_id),
                                        place_id=self.lay.name(r.place_id) or r.place_id)
                                for r in requests])


def top_misses(lay: Layout, g: SceneGraph, judge) -> dict[str, str | None]:
    """For each object of the house, the top place of ``judge`` with ``g``'s preferences when
    the key does not accept it, else None. The requests are ``prior check``'s
    (:func:`~tidyscene.prior.check.house_requests`), scored and tie-broken as it scores them;
    the preference judge reads them under the scene's ids (its pins and examples are the
    scene's), ``judge`` under the check's."""
    from tidyscene.aeg.scoring import LMJudge
    from tidyscene.prefs.judge import with_preferences

    at = {p: lay.receptacle(p) for p in dict.fromkeys(lay.places.values())}
    reqs = [replace(r, subject_id=lay.ids[r.subject_id],
                    place_id=at[(r.room_category, r.place_category)])
            for r in house_requests(lay.house)]
    final = with_preferences(_CheckIds(judge, lay), g,
                             language_model=isinstance(judge, LMJudge))  # as the loop's
    scores = [j.score for j in final.rate(reqs)]
    return score_house(lay.house, scores)


def _share(n: int, of: int) -> float | None:
    return round(n / of, 4) if of else None


def ask_house(lay: Layout, k: int, models, settings, *,
              kept: dict[tuple, dict[str, str | None]] | None = None) -> dict[str, Any]:
    """One house tidied with at most ``k`` questions (module docstring): its numbers and its
    questions. ``kept``: the top places of earlier runs of the same layout, by the answers
    given (the same answers give the same judge)."""
    from tidyscene.aeg.profiles import Profile

    judge = models.judge if isinstance(models, Profile) else models[1]
    kept = {} if kept is None else kept
    house, objects = lay.house, lay.objects
    p = tidy_asking(lay.scene, models, settings, Asking(n=k, answer=key_answer(lay)),
                    progress=False, explain=False)
    items = p.usage["questions"]["items"]
    examples = p.aeg.preferences.examples

    def misses_after(n: int) -> dict[str, str | None]:
        """The top places missed after the first ``n`` answers."""
        said = {i["object"] for i in items[:n]}
        mine = [e for e in examples if e.object_id in said]
        key = tuple((e.object_id, e.receptacle) for e in mine)
        if key not in kept:
            prefs = p.aeg.preferences.model_copy(update={"examples": mine})
            kept[key] = top_misses(lay, p.aeg.model_copy(update={"preferences": prefs}), judge)
        return kept[key]

    questions = []
    for n, item in enumerate(items):
        before = {o: m is None for o, m in misses_after(n).items()}
        after = {o: m is None for o, m in misses_after(n + 1).items()}
        obj = objects[item["object"]]
        planned = lay.places.get(item["planned"])
        answer = item["here"] if item["answer"] == LEAVE else item["answer"]
        others = [o for o in house.objects if o != obj]
        questions.append({
            "object": obj, "id": item["object"], "kind": item["kind"],
            "answer": lay.name(answer), "right_before": before[obj],
            "planned": lay.name(item["planned"]),
            "planned_right": planned in house.objects[obj],
            "right_after": after[obj],
            "fixed": [o for o in others if after[o] and not before[o]],
            "broke": [o for o in others if before[o] and not after[o]],
        })
    missed = misses_after(len(items))
    top = {o: m is None for o, m in missed.items()}
    to = {m.object: m.to for m in p.moves}
    ends = {o: lay.places.get(to.get(i, lay.scene.support_of(i))) for o, i in lay.ids.items()}
    plan = {o: ends[o] in ok for o, ok in house.objects.items()}
    asked = {q["object"] for q in questions}
    rest = [o for o in house.objects if o not in asked]
    return {
        "objects": len(house.objects), "questions": len(questions),
        "top1": sum(top.values()), "top1_unasked": sum(top[o] for o in rest),
        "unasked": len(rest),
        "plan_correct": sum(plan.values()), "plan_correct_unasked": sum(plan[o] for o in rest),
        "misses": {o: m for o, m in missed.items() if m is not None},
        "plan_misses": {o: "/".join(ends[o]) if ends[o] else None
                        for o in house.objects if not plan[o]},
        "items": questions,
    }


#: the counts a K's total adds up over the houses
COUNTS = ("objects", "questions", "top1", "top1_unasked", "unasked", "plan_correct",
          "plan_correct_unasked")


def totals(houses: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """One K's numbers over the houses (:func:`ask_house` records), with their shares and
    what the questions did: asked about objects the judge's top place or the draft plan
    already had right, and the other objects their answers fixed and broke."""
    t = {c: sum(h[c] for h in houses) for c in COUNTS}
    qs = [q for h in houses for q in h["items"]]
    return {
        **t,
        "top1_share": _share(t["top1"], t["objects"]),
        "top1_unasked_share": _share(t["top1_unasked"], t["unasked"]),
        "plan_correct_share": _share(t["plan_correct"], t["objects"]),
        "plan_correct_unasked_share": _share(t["plan_correct_unasked"], t["unasked"]),
        "asked_right_before": sum(q["right_before"] for q in qs),
        "asked_planned_right": sum(q["planned_right"] for q in qs),
        "others_fixed": sum(len(q["fixed"]) for q in qs),
        "others_broken": sum(len(q["broke"]) for q in qs),
        "answers_breaking": sum(bool(q["broke"]) for q in qs),
    }


def ask_check(check: CheckSet, ks: Sequence[int], models, settings, *,
              progress: Callable[[int, int, str, int], None] | None = None) -> dict[str, Any]:
    """Every house of ``check`` at every K of ``ks`` (module docstring): ``{"ask": {K: totals},
    "houses": {house: {K: its numbers and questions}}}``. ``progress(n, m, house, k)`` is
    told before each run."""
    houses: dict[str, dict[str, Any]] = {}
    for n, house in enumerate(check.houses, 1):
        lay = layout(house)
        kept: dict[tuple, dict[str, str | None]] = {}
        mine = houses[house.name] = {}
        for k in ks:
            if progress is not None:
                progress(n, len(check.houses), house.name, k)
            mine[str(k)] = ask_house(lay, k, models, settings, kept=kept)
    return {"ask": {str(k): totals([h[str(k)] for h in houses.values()]) for k in ks},
            "houses": houses}
