"""A judge that follows the household's examples and falls back to commonsense.

:class:`PreferenceJudge` wraps any judge (the commonsense one: the learned prior by default)
for one scene with preferences:

* **pinned objects** -- an example that *is* a scene object (``object_id``: TidyBot's seen
  placements, a ``tidyscene prefer`` correction of an object; or an example in words that names
  it exactly) scores 100 on its receptacle and 0 elsewhere, so it is never moved away from where
  the user put it, and is moved back if it lies elsewhere;
* **objects like the examples** -- for every other carriable the examples' evidence
  (:mod:`tidyscene.prefs.similarity`) gives a distribution ``Q`` over the receptacles that have
  examples, a weight ``g``: how much the examples speak for this object at all (an example
  must be about as like it as its closest objects in play are), and the same weight ``g(r)``
  of each receptacle's own examples. On a receptacle with examples the score is::

      g * (50 + 50 * (Q(r) - max_{r' != r} g(r') * Q(r')))  +  (1 - g) * commonsense(r)

  and, on the examples' best receptacle (the highest ``Q``), never less than
  ``commonsense(r)``. The first term puts the examples' best receptacle above the 50 threshold
  and every other one below it, by how much it is preferred -- detection and placement read
  the same number, so a planned target is never a place the same run would flag. Where no
  example speaks (``g`` near 0: nothing like it was shown) the commonsense judge decides
  alone. A receptacle *without* examples keeps the commonsense score: one correction ("the
  mug goes on this shelf") says nothing against the cupboard the plates are in.

  Why the rival's ``g(r')`` and the floor: without them the examples' evidence turned
  against the place it agrees with. ``Q`` is a softmax over the receptacles with examples, so
  answers about unlike objects take a share of it, and the rival term pulled the place the
  like examples name down: milk's fridge, with butter and leftovers answered into it, scored
  94, and after "shampoo -> bathtub" 73, below the untouched top cabinet's 78 -- shampoo
  spoke against the fridge for milk although it is nothing like milk. A rival now speaks only
  as far as its own examples are like the object. And a best receptacle whose ``Q`` is split
  (0.6 against 0.4: an example score of 60) was pulled below what commonsense alone gives
  it, although the examples agree with commonsense there; they may raise it, not lower it.
  Two stronger forms broke fewer objects in the commonsense check's houses but lost TidyBot
  accuracy, where every receptacle has examples and a household sorts by an attribute the
  plain cosine that ``g(r)`` reads misses (the centred ``Q`` sees it): ``Q`` renormalised over
  the receptacles whose own examples speak, and the floor on every receptacle no rival is
  preferred to (docs/history.md). So ``Q`` and the best receptacle are the centred evidence's.

A language-model judge does not get the similarity evidence: like the paper, it reads the
examples in its prompts -- what the person keeps on each place, and the rules in words
(:mod:`tidyscene.prefs.prompting`); only the pins are fixed for it. The decision prompt of
``plan`` carries the same text for any writer.

Places that are not receptacles (the floor pile, "other" objects) and activity requests go to
the commonsense judge unchanged. A scene without preferences never gets this wrapper, so its
results are exactly the commonsense judge's.
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from tidyscene.judging import (
    AsksAModel,
    Judge,
    Judgement,
    JudgeRequest,
    KnowsPlaces,
    Place,
    PlaceScores,
    RatesPlacesAtOnce,
    ReportsParts,
)
from tidyscene.prefs.prompting import kept_here
from tidyscene.prefs.similarity import Params, closest_aspect, evidence, load_params
from tidyscene.scene.model import SceneGraph

PINNED = 100.0
#: below this weight the explanation credits commonsense, not the examples
SPEAKS = 0.5


def words(o) -> str:
    """An object in words, as examples name objects (the importer's name, else the category)."""
    return str(o.attributes.get("name") or o.category.replace("_", " "))


def _statements(scene: SceneGraph) -> tuple[dict[str, tuple[str, str]],
                                             dict[str, tuple[str, str]]]:
    """The scene's examples, the latest statement about each object (a correction replaces an
    example): ``(object words or id -> (words, receptacle), pinned object id -> (receptacle,
    source))``. An example in words that names a scene object exactly is about that object
    too: "prefer kitchen.json 'paper towels' counter" pins every "paper towels" of the
    scene."""
    index = scene.index()
    latest: dict[str, tuple[str, str]] = {}
    pinned: dict[str, tuple[str, str]] = {}
    for e in scene.preferences.examples:
        if e.receptacle not in index:
            continue
        latest[e.object_id or e.object.lower()] = (e.object, e.receptacle)
        if e.object_id:
            pinned[e.object_id] = (e.receptacle, e.source)
    named = {k: v for k, v in latest.items() if k not in pinned}
    src = {(e.object_id or e.object.lower()): e.source for e in scene.preferences.examples}
    for o in scene.carriables:
        said = words(o).lower()
        hit = named.get(said)
        if o.id not in pinned and hit is not None:
            pinned[o.id] = (hit[1], src[said])
    return latest, pinned


def pins(scene: SceneGraph) -> dict[str, str]:
    """Object id -> the receptacle the person said it belongs on (a correction, an answer, a
    seen placement): what :class:`PreferenceJudge` pins. The plan obeys them
    (:func:`tidyscene.aeg.safety.eligible_places`: the person's word is not second-guessed by
    a rule about the kind of place, such as the disposal rule)."""
    return {o: r for o, (r, _) in _statements(scene)[1].items()}


@dataclass
class _Said:
    probs: np.ndarray  # Q over the scene's receptacles (0 where no example)
    weight: float  # g: how much the examples speak for this subject
    nearest: list[list[int]]
    covered: np.ndarray  # bool per receptacle: it has examples
    speaks_at: np.ndarray  # g per receptacle: how much its own examples speak for this subject


class PreferenceJudge:
    """Examples first, commonsense where they are silent (see the module docstring)."""

    def __init__(
        self,
        base: Judge,
        scene: SceneGraph,
        params: Params | None = None,
        *,
        similarity: bool = True,
    ):
        self.base = base
        #: False: pins only -- for a language-model judge, which reads the examples in its
        #: prompt instead of having them scored by similarity
        self.similarity = similarity
        self.params = params or load_params()
        self.name = f"preferences+{getattr(base, 'name', type(base).__name__)}"
        self._words = {o.id: words(o) for o in scene.objects}
        self.receptacles = tuple(o.id for o in scene.receptacles)
        latest, pinned = _statements(scene)
        self.examples = list(latest.values())
        self.pins: dict[str, str] = {o: r for o, (r, _) in pinned.items()}
        self._pin_source: dict[str, str] = {o: src for o, (_, src) in pinned.items()}
        self.kept = kept_here(scene)
        self.rules = tuple(scene.preferences.rules)
        self.context = [self._words[o.id] for o in scene.carriables]
        self._said: dict[str, _Said] = {}
        self._whys: dict[tuple[str, int], str] = {}

    # -- what the examples say -------------------------------------------------------------

    def _evidence_for(self, subjects: list[str]) -> None:
        new = [s for s in dict.fromkeys(subjects) if s not in self._said]
        if not new:
            return
        ev = evidence(new, self.examples, self.receptacles, self.context, self.params)
        probs = ev.probabilities(self.params)
        weights = ev.speaks(self.params)
        each = ev.speaks_at_each(self.params)
        for i, s in enumerate(new):
            self._said[s] = _Said(probs[i], float(weights[i]), ev.nearest[i] if ev.nearest else [],
                                  ~np.isnan(ev.sims[i]), each[i])

    def said(self, subject_words: str) -> tuple[dict[str, float], float]:
        """``(Q per receptacle id, g)`` for an object in words."""
        self._evidence_for([subject_words])
        s = self._said[subject_words]
        return dict(zip(self.receptacles, map(float, s.probs), strict=True)), s.weight

    def _example_score(self, s: _Said, k: int) -> float:
        """``50 + 50 * (Q(k) - the rival)``, the rival the best other receptacle's share as
        far as its own examples speak for the subject (module docstring)."""
        q = s.probs
        other = np.delete((q * s.speaks_at)[s.covered], int(s.covered[:k].sum()))
        rival = float(other.max()) if other.size else 0.0
        return 50.0 + 50.0 * (float(q[k]) - rival)

    def _blend(self, s: _Said, k: int, ex: float, base: float) -> float:
        """The score of receptacle ``k`` (it has examples; ``ex`` its :meth:`_example_score`)
        for a subject whose commonsense score there is ``base`` (module docstring): the
        examples' best receptacle never below ``base``."""
        score = s.weight * ex + (1.0 - s.weight) * base
        return max(score, base) if k == int(np.argmax(s.probs)) else score

    def _why(self, subject: str, s: _Said, k: int) -> str:
        if (subject, k) not in self._whys:
            self._whys[(subject, k)] = self._explain(subject, s, k)
        return self._whys[(subject, k)]

    def _explain(self, subject: str, s: _Said, k: int) -> str:
        rec_words = self._words.get(self.receptacles[k], self.receptacles[k])
        group = [self.examples[j][0] for j in s.nearest[k][:2]] if s.nearest else []
        if not group:
            return f"no example like the {subject} is on the {rec_words}"
        others = [o for o, r in self.examples if r != self.receptacles[k]]
        aspect = closest_aspect(subject, group, others)
        like = " and ".join(group)
        by = f", most alike by {aspect}" if aspect else ""
        return f"like the {like}, which you keep on the {rec_words}{by}"

    def reason_for(self, subject_id: str, subject_category: str, place_id: str) -> str | None:
        """Why the household's preferences put this object on ``place_id``, in words -- the
        pin (a correction: "you said it belongs on the shelf"; TidyBot's seen placement: "you
        keep it on ..."), or the examples where they speak for it and this is their best
        receptacle -- else None (commonsense decided). Explanations quote it."""
        pinned = self.pins.get(subject_id)
        if pinned is not None:
            if pinned != place_id:
                return None
            said = ("you said it belongs on" if self._pin_source[subject_id] == "correction"
                    else "you keep it on")
            return f"{said} the {self._words.get(pinned, pinned)}"
        if not self.similarity or place_id not in self.receptacles:
            return None
        subject = self._words.get(subject_id, subject_category.replace("_", " "))
        self._evidence_for([subject])
        s = self._said[subject]
        k = self.receptacles.index(place_id)
        if s.weight < SPEAKS or not s.covered[k] or int(np.argmax(s.probs)) != k:
            return None
        return self._why(subject, s, k)

    # -- the abilities of the judge it wraps (tidyscene.judging) ----------------------------

    @property
    def parts(self) -> tuple[str, ...]:
        """The base judge's parts (:class:`~tidyscene.judging.ReportsParts`), reported for
        the scores this judge gives: a pinned place is all the user's word (its ``towers``,
        the score without the knowledge table, is the score; no table credit), a place the
        examples speak for blends the base's parts as it blends the score."""
        if not self.similarity or not isinstance(self.base, ReportsParts):
            return ()  # pins only (a language model reads the examples): no parts to blend
        return tuple(self.base.parts)

    @property
    def lm(self):
        """The base judge's language model (:class:`~tidyscene.judging.AsksAModel`)."""
        return self.base.lm if isinstance(self.base, AsksAModel) else None

    def table_places(self, category: str, house_rooms: tuple[str, ...] = ()):
        """The base judge's knowledge table (:class:`~tidyscene.judging.KnowsPlaces`)."""
        if not isinstance(self.base, KnowsPlaces):
            return None
        return self.base.table_places(category, house_rooms)

    def table_credit(self, category: str, room_category: str, receptacle_category: str,
                     house_rooms: tuple[str, ...] = (),
                     house_places: frozenset[tuple[str, str]] = frozenset()) -> float:
        if not isinstance(self.base, KnowsPlaces):
            return 0.0
        return self.base.table_credit(category, room_category, receptacle_category,
                                      house_rooms, house_places)

    def table_match(self, category: str, room_category: str, receptacle_category: str,
                    house_rooms: tuple[str, ...] = (),
                    house_places: frozenset[tuple[str, str]] = frozenset()):
        if not isinstance(self.base, KnowsPlaces):
            return None
        return self.base.table_match(category, room_category, receptacle_category,
                                     house_rooms, house_places)

    def place_table(self, places: Sequence[Place], house_rooms: tuple[str, ...],
                    house_places: frozenset[tuple[str, str]] = frozenset(),
                    ) -> _PreferenceTable | None:
        """The base judge's place table (:class:`~tidyscene.judging.RatesPlacesAtOnce`) with
        the pins and the examples' scores put in, as :meth:`rate` puts them: the same numbers
        for every place, in one call per subject."""
        if not isinstance(self.base, RatesPlacesAtOnce):
            return None
        base = self.base.place_table(places, house_rooms, house_places=house_places)
        return _PreferenceTable(self, base, [p[0] for p in places]) if base is not None else None

    def _pinned_parts(self, score: float) -> dict[str, float]:
        if not self.parts:
            return {}
        return {"towers": score, "credit": 0.0, "gate": 0.0, "named": 0.0}

    # -- the Judge protocol ----------------------------------------------------------------

    def _prompted(self, r: JudgeRequest) -> JudgeRequest:
        """A language-model judge reads the preferences in its prompt (prefs.prompting)."""
        if self.similarity or r.wording == "activity":
            return r
        return replace(r, kept_here=self.kept.get(r.place_id, ()), rules=self.rules)

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        ask = [i for i, r in enumerate(requests)
               if r.wording == "activity" or r.subject_id not in self.pins]
        asked = self.base.rate([self._prompted(requests[i]) for i in ask]) if ask else []
        base_out: list[Judgement | None] = [None] * len(requests)
        for i, j in zip(ask, asked, strict=True):
            base_out[i] = j
        rec_pos = {r: k for k, r in enumerate(self.receptacles)}
        todo = [
            self._words.get(r.subject_id, r.subject_category.replace("_", " "))
            for r in requests
            if r.wording != "activity" and r.subject_id not in self.pins
        ]
        if self.similarity:
            self._evidence_for(todo)
        out: list[Judgement] = []
        for r, b in zip(requests, base_out, strict=True):
            if r.wording == "activity":
                out.append(b)
                continue
            pinned = self.pins.get(r.subject_id)
            if pinned is not None:
                here = r.place_id == pinned
                where = self._words.get(pinned, pinned)
                said = ("you said it belongs on" if self._pin_source[r.subject_id] ==
                        "correction" else "you keep it on")
                score = PINNED if here else 0.0
                out.append(Judgement(
                    score=score,
                    analysis=f"{said} the {where}",
                    extra={"preference": 1.0, **self._pinned_parts(score)},
                ))
                continue
            k = rec_pos.get(r.place_id)
            subject = self._words.get(r.subject_id, r.subject_category.replace("_", " "))
            said = self._said.get(subject) if self.similarity else None
            if k is None or said is None or not said.covered[k]:
                # not a receptacle (floor pile, "other"), or no example is on it
                out.append(b)
                continue
            s = said
            ex = self._example_score(s, k)
            score = self._blend(s, k, ex, b.score)
            best = int(np.argmax(s.probs))
            analysis = b.analysis
            if s.weight >= SPEAKS:
                analysis = self._why(subject, s, best)
                if k != best:
                    best_words = self._words.get(self.receptacles[best], self.receptacles[best])
                    analysis = f"the {best_words} suits it better: {analysis}"
            extra = {**b.extra, "preference": round(s.weight, 4),
                     "examples_score": round(ex, 2), "commonsense_score": round(b.score, 2)}
            if "towers" in b.extra:  # the score without the knowledge table, blended alike
                extra["towers"] = self._blend(s, k, ex, float(b.extra["towers"]))
            out.append(Judgement(
                score=float(score),
                analysis=analysis,
                prompt_id=b.prompt_id,
                cache_key=b.cache_key,
                extra=extra,
            ))
        return out


class _PreferenceTable:
    """:meth:`PreferenceJudge.place_table`: the base's table, a pinned subject's row replaced
    by its pin, and the places with examples blended as :meth:`PreferenceJudge.rate` blends
    them."""

    def __init__(self, judge: PreferenceJudge, base: PlaceScores, ids: list[str]):
        self.judge, self.base = judge, base
        self.ids = np.array(ids, dtype=object)
        pos = {r: k for k, r in enumerate(judge.receptacles)}
        #: (position among the places, position among the judge's receptacles)
        self.recs = [(j, pos[r]) for j, r in enumerate(ids) if r in pos]

    def _words(self, subject_id: str, subject_category: str) -> str:
        return self.judge._words.get(subject_id, subject_category.replace("_", " "))

    def key(self, subject_id: str, subject_category: str) -> Hashable:
        if subject_id in self.judge.pins:
            return ("pinned", subject_id)
        base = self.base.key(subject_id, subject_category)
        if not self.judge.similarity:
            return ("base", base)
        return ("examples", self._words(subject_id, subject_category), base)

    def __call__(self, subject_id: str, subject_category: str) -> np.ndarray:
        j = self.judge
        pinned = j.pins.get(subject_id)
        if pinned is not None:
            return np.where(self.ids == pinned, PINNED, 0.0)
        out = np.array(self.base(subject_id, subject_category), dtype=float)
        if not j.similarity:
            return out
        subject = self._words(subject_id, subject_category)
        j._evidence_for([subject])
        s = j._said[subject]
        for at, k in self.recs:
            if s.covered[k]:
                out[at] = j._blend(s, k, j._example_score(s, k), float(out[at]))
        return out


def with_preferences(judge: Judge, scene: SceneGraph, *, language_model: bool = False) -> Judge:
    """The judge to use on ``scene``: unchanged without preferences (exactly today's results),
    else wrapped so the household's examples lead and commonsense fills in.

    A language-model judge (``language_model=True``, the caller knows) keeps its own reading of
    objects (the examples go into its prompts); only the pinned objects are fixed for it.
    """
    prefs = scene.preferences
    if not prefs.examples and not (language_model and prefs.rules):
        return judge  # the offline judge reads examples only; rules are for language models
    return PreferenceJudge(judge, scene, similarity=not language_model)
