"""Which question to ask: the candidates a plan leaves open, and the value of asking each.

A plan leaves two kinds of open questions:

* an **unsure** object (flagged, but no place is clearly better, so it stays): the judge does
  not know where it goes;
* a **planned move with little lead**: the target beats the best place of another kind
  (another receptacle category, or the same one in another kind of room) by fewer than
  ``move_lead`` points -- the judge moves it, but could as well have sent it elsewhere.

How unsure the judge is, ``u`` (0..1): 1 for an unsure object; ``1 - lead / move_lead`` for a
planned move (0 when the lead is ``move_lead`` or more: not a candidate).

**The value rule.** An answer about object ``c`` becomes a correction; the preference judge
then pins ``c`` and pulls the objects like it towards the answer with weight ``g(o | c)``
(:mod:`tidyscene.prefs.similarity`: 1 for objects of the same words, near 0 for unlike ones);
the household memory carries it to the same words in every later tidy-up of the house. The
value of asking about ``c`` is the expected number of open objects the answer settles,
weighted by how unsure the judge is about each::

    value(c) = u(c) + sum over the other open objects o of g(o | c) * u(o)
                    + later * sum over the settled objects o of this scene of g(o | c)

The last term stands for later scenes of the house: objects the judge is sure of now (the
kinds of objects the house has) will be open in some later tidy-up, and the memory answers
them there (``later`` = 0 turns it off). The question asked is the one of highest value (ties:
the more unsure, then the object id). ``list``, ``random`` and ``naive`` are the rules it is
measured against (``tidyscene bench ask``): the first open object in the scene's order, a
seeded random one, and the unsure object with the lowest current score (no planned moves).
"""

from __future__ import annotations

import json
import math
import random
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from tidyscene.scene.model import SceneGraph
from tidyscene.scene.text import in_words, reads_plural, room_words

#: the answer "leave it where it is" (the object belongs where it is)
LEAVE = "leave"
RULES = ("value", "list", "random", "naive")


@dataclass(frozen=True)
class AskParams:
    """The design of the value rule (chosen on the train houses, ``docs/ask.md``)."""

    #: a planned move whose target leads the best place of another kind by fewer points than
    #: this is open; 0: planned moves are never asked about (100: every move with a rival of
    #: another kind -- the calibration says how much asking about it is worth)
    move_lead: float = 100.0
    #: weight of the objects of this scene the judge is sure of (later scenes)
    later: float = 0.0
    #: the judge's best places offered, besides "leave it" and "somewhere else"
    options: int = 3
    #: u from the calibration (the chance that asking fixes the object, and that it saves a
    #: correct object from a wrong move); False: the first design's u (1 for an unsure
    #: object, ``1 - lead / move_lead`` for a move)
    calibrated: bool = True
    #: what saving a correct object from a wrong move is worth against fixing a misplaced one
    #: (1: either leaves one more object in a correct place, docs/ask.md)
    save_weight: float = 1.0
    #: weight of the other open objects an answer is expected to settle (``g(o | c) u(o)``)
    spread: float = 0.0
    #: the calibration's weights (``ask/weights/NAME.json``) that ``u`` is read from
    calibration: str = "ask-v4"


@dataclass(frozen=True)
class Option:
    """One numbered answer: a receptacle (``receptacle``), or "leave it" (None)."""

    receptacle: str | None
    label: str
    score: float | None = None


@dataclass(frozen=True)
class Question:
    """A question about one object, with the true reasons of the judge's doubt."""

    object: str
    name: str
    here: str | None
    here_label: str
    kind: str  # "unsure" | "move"
    why: str
    options: tuple[Option, ...]
    value: float
    unsure: float
    settles: tuple[str, ...] = ()  # other open objects the answer is expected to settle

    def text(self) -> str:
        """The question as a person reads it (the numbered options follow)."""
        does = "do" if reads_plural(self.name) else "does"
        return (f"Where {does} the {self.name} ({self.object}) go? It is on the "
                f"{self.here_label} now. {self.why}")

    def lines(self) -> list[str]:
        out = [self.text()]
        for i, o in enumerate(self.options, 1):
            score = f" (judge's score {o.score:.0f})" if o.score is not None else ""
            out.append(f"  {i}. {o.label}{score}")
        out.append(f"  {len(self.options) + 1}. somewhere else (a receptacle id or its name)")
        return out

    def as_dict(self) -> dict:
        return {
            "object": self.object, "kind": self.kind, "here": self.here, "why": self.why,
            "value": round(self.value, 4), "unsure": round(self.unsure, 4),
            "options": [o.receptacle or LEAVE for o in self.options],
            "settles": list(self.settles),
        }


@dataclass
class Open:
    """An object whose outcome the plan leaves uncertain."""

    object: str
    kind: str
    u: float
    why: str
    here_score: float
    places: list[tuple[str, float]] = field(default_factory=list)  # best first, if known
    #: unsure: the best other place's score; move: the target's score
    top: float | None = None
    #: move: the target's lead over the best place of another kind
    lead: float | None = None
    #: what the run's judge says without the scene's preferences (the household memory's
    #: answers and corrections among them) of the current place (``"here"``) and of the
    #: target or the best other place (``"top"``): ``score``, and ``towers`` where the judge
    #: reports it (the prior's score without its knowledge table). Empty: not asked (the
    #: plan's own scores stand for both)
    judged: dict[str, dict[str, float]] = field(default_factory=dict)

    def features(self) -> dict[str, float]:
        """What the calibration may read (:data:`CALIBRATION` names the ones it does), scores
        on 0..1. ``pull_*``: how far the scene's preferences moved the judge's score of a
        place (a memory that already speaks for the object, or for objects like it);
        ``towers_*``: the score the prior gives without its knowledge table (a place the
        table alone carries is less sure).

        What tells a judge that is wrong on a house with names it never saw (measured in
        docs/ask.md; a judge that does not report them gives the value of a house named as
        the train houses are): ``trained_*``, 1 when the place is one the towers learned
        from votes (a ``desk`` or a ``LivingRoom``'s anything is not: the towers' score there
        is an extrapolation); ``credit_*``, the knowledge table's credit for the place (0-1);
        ``named``, 1 when the table knows the object by name; ``reading``, how strongly the
        table matched the object's name (1 exact or alias, 0.6-1 a sub-phrase, lower an
        embedding, 0 none); ``novel``, 1 when the house is named otherwise than the train
        houses (read by the wide matcher)."""
        top = (self.top if self.top is not None else
               self.here_score if self.kind == "unsure" else 0.0)
        out = {"here": self.here_score / 100, "top": top / 100,
               "lead": min(max(self.lead or 0.0, 0.0), 100.0) / 100}
        for name, mine in (("here", self.here_score), ("top", top)):
            j = self.judged.get(name, {})
            base = j.get("score", mine)
            out[f"towers_{name}"] = j.get("towers", base) / 100
            out[f"pull_{name}"] = (mine - base) / 100
            out[f"trained_{name}"] = float(j.get("trained", 1.0))
            out[f"credit_{name}"] = float(j.get("credit", 0.0))
        name = self.judged.get("name", {})
        out["named"] = float(self.judged.get("top", {}).get("named", 1.0))
        out["reading"] = float(name.get("reading", 1.0))
        out["novel"] = float(name.get("novel", 0.0))
        return out


#: How often asking about an open object pays (``benchmarks/ask_calibration.py``): logistic
#: models of "asking fixes it" (an unsure object that is misplaced; a move of a misplaced
#: object to a wrong place) and, for moves, "asking saves a correct object from a wrong move",
#: over :meth:`Open.features`. ``ask-v4`` is fit on the train houses' episodes and the first
#: drafts of the commonsense check's houses (every object misplaced, the key's answers), with
#: one set of models for houses named as the train houses and one for houses named otherwise:
#: on those, ``ask-v3`` (fit on Housekeep alone) sent most questions to moves already right,
#: because the towers' score and the lead it trusted mean the opposite at places the towers
#: never learned (docs/ask.md).
WEIGHTS = Path(__file__).resolve().parent / "weights"
CALIBRATION = WEIGHTS / f"{AskParams.calibration}.json"


@lru_cache(maxsize=4)
def load_calibration(name: str = AskParams.calibration) -> dict[
        str, tuple[tuple[float, ...], float, tuple[str, ...]]]:
    """``{model: (coefficients, intercept, the names of the features it reads)}`` of the
    weights ``name``; a model ``KIND_...`` reads the file's ``features[KIND]``
    (:meth:`Open.features`' names). A model ``novel:KIND_...`` is the one read for an object
    of a house named otherwise than the train houses (:func:`chances`)."""
    from tidyscene.errors import InputError

    path = WEIGHTS / f"{name}.json"
    if "/" in name or not path.is_file():
        known = ", ".join(sorted(p.stem for p in WEIGHTS.glob("*.json")))
        raise InputError(f"no question-rule calibration {name!r} (shipped: {known})")
    data = json.loads(path.read_text(encoding="utf-8"))
    return {k: (tuple(v["coef"]), float(v["intercept"]),
                tuple(data["features"][k.rpartition(":")[2].split("_")[0]]))
            for k, v in data["models"].items()}


@lru_cache(maxsize=8)
def calibration_source(name: str = AskParams.calibration, novel: bool = False) -> str:
    """The houses the models of the weights ``name`` that read an object were fit on, in
    words (the question's text says it); ``novel``: of a house named otherwise than the train
    houses."""
    data = json.loads((WEIGHTS / f"{name}.json").read_text(encoding="utf-8"))
    source = data.get("source", "the train houses")
    if isinstance(source, dict):  # by the models' part, as chances() picks them
        source = source.get("novel:" if novel else "", source.get("", "the train houses"))
    return str(source)


def reads_as_novel(o: Open, calibration: str = AskParams.calibration) -> bool:
    """Whether ``o`` is read by the models of the weights ``calibration`` for a house named
    otherwise than the train houses (where the weights have them): what the towers' and the
    table's scores say of a move differs there."""
    return bool(o.features()["novel"]) and "novel:unsure_fix" in load_calibration(calibration)


def chances(o: Open, calibration: str = AskParams.calibration) -> tuple[float, float]:
    """``(p_fix, p_save)`` of asking about ``o`` (the weights ``calibration``); p_save is 0
    for an unsure object (it stays where it is: no move to save it from)."""
    models = load_calibration(calibration)
    f = o.features()
    at = "novel:" if reads_as_novel(o, calibration) else ""

    def p(name: str) -> float:
        coef, b, names = models[at + name]
        x = [f[n] for n in names]
        return 1.0 / (1.0 + math.exp(-(b + sum(c * v for c, v in zip(coef, x, strict=True)))))

    if o.kind == "unsure":
        return p("unsure_fix"), 0.0
    return p("move_fix"), p("move_save")


def worth(o: Open, params: AskParams) -> float:
    """``u``: what an answer about ``o`` is worth for ``o`` itself (module docstring)."""
    if not params.calibrated:
        return o.u
    fix, save = chances(o, params.calibration)
    return min(1.0, fix + params.save_weight * save)


def label(g: SceneGraph, rid: str | None) -> str:
    """``bottom cabinet in the kitchen`` (a receptacle and its room, in words as every text
    shown: ``SideTable`` in ``LivingRoom`` is the side table in the living room) or
    ``floor``."""
    if rid is None:
        return "floor"
    o = g.obj(rid)
    room = g.room_index().get(o.room) if o.room else None
    name = in_words(o.category)
    return f"{name} in the {room_words(room.category)}" if room else name


def pinned(g: SceneGraph) -> set[str]:
    """Carriables the scene's preferences already place (by id, or by their exact words)."""
    from tidyscene.prefs.store import object_words

    ids = {e.object_id for e in g.preferences.examples if e.object_id}
    said = {e.object.lower() for e in g.preferences.examples if not e.object_id}
    return ids | {o.id for o in g.carriables if object_words(g, o.id).lower() in said}


def open_objects(plan, g: SceneGraph, params: AskParams, judge=None,
                 task: str = "tidy the house") -> list[Open]:
    """The plan's open objects (module docstring) in the scene's order, pinned ones left out.

    ``plan`` is a :class:`~tidyscene.aeg.results.Plan` of ``g``; ``judge``, the run's judge
    (without the scene's preferences), says what :attr:`Open.judged` holds (None: nothing)."""
    done = pinned(g)
    idx = g.index()
    rooms = g.room_index()

    def kind(rid: str) -> tuple[str | None, str]:
        o = idx[rid]
        return (rooms[o.room].category if o.room in rooms else None, o.category)

    found: dict[str, Open] = {}
    places: dict[str, str | None] = {}  # the target, or the best other place
    ctx = None
    if judge is not None:  # one request context per draft, shared by its open objects
        from tidyscene.aeg.requests import Context

        ctx = Context(g, task)
    for u in plan.unsure:
        if u.object in done:
            continue
        found[u.object] = Open(u.object, "unsure", 1.0, f"The judge is unsure: {u.reason}.",
                               u.score, top=u.best_score)
        places[u.object] = u.best
    if params.move_lead > 0:
        for m in plan.moves:
            if m.object in done or m.object in found:
                continue
            top = m.scores.get(m.to)
            if top is None:
                continue
            rivals = [(r, s) for r, s in sorted(m.scores.items(), key=lambda kv: (-kv[1], kv[0]))
                      if r != m.to and kind(r) != kind(m.to)]
            if not rivals:
                continue
            rival, rs = rivals[0]
            lead = top - rs
            u = min(1.0, 1.0 - lead / params.move_lead)
            if u <= 0:
                continue
            ranked = sorted(m.scores.items(), key=lambda kv: (-kv[1], kv[0]))
            o = Open(m.object, "move", u, "", m.from_score or 0.0, ranked, top=top, lead=lead)
            if ctx is not None:
                o.judged = judged(ctx, m.object, m.to, judge)
            if lead < 20:
                gap = (f"only {lead:.0f} points less" if lead > 0.5 else
                       "as much" if lead > -0.5 else "more than its target")
                o.why = (f"The plan would move it to the {label(g, m.to)} (score {top:.0f}), "
                         f"but the {label(g, rival)} scores {rs:.0f}, {gap}.")
            else:  # a clear lead: asked because moves like it are often wrong
                fix, save = chances(o, params.calibration)
                source = calibration_source(params.calibration,
                                            reads_as_novel(o, params.calibration))
                o.why = (f"The plan would move it to the {label(g, m.to)} (score {top:.0f}, "
                         f"{lead:.0f} points ahead of the {label(g, rival)}), but the "
                         f"calibration on {source} puts the chance that a move like it is "
                         f"wrong at about {100 * (fix + save):.0f} %.")
            found[m.object] = o
            places[m.object] = m.to
    for o in found.values():
        if ctx is not None and not o.judged:
            o.judged = judged(ctx, o.object, places[o.object], judge)
        o.u = worth(o, params)
    order = {o.id: i for i, o in enumerate(g.carriables)}
    return sorted(found.values(), key=lambda o: order.get(o.object, len(order)))


def judged(ctx, oid: str, top: str | None, judge) -> dict[str, dict]:
    """:attr:`Open.judged` of ``oid``: ``judge``'s score (and ``towers``, where it reports
    it) of its current place and of ``top``; ``ctx``: the draft's request context
    (:class:`~tidyscene.aeg.requests.Context`), shared by its open objects."""
    here = ctx.g.support_of(oid)
    named = [(k, r) for k, r in (("here", here), ("top", top)) if r is not None]
    rated = judge.rate([ctx.request("place", ctx.index[oid], ctx.index[r]) for _, r in named])
    out = {k: {"score": j.score, **{p: float(j.extra[p]) for p in PARTS if p in j.extra}}
           for (k, _), j in zip(named, rated, strict=True)}
    reading = name_reading(judge, ctx.index[oid].category, ctx.house_rooms)
    if reading is not None:
        out["name"] = reading
    return out


#: the parts of a judgement :attr:`Open.judged` keeps (the prior judge's: ``prior/judge.py``)
PARTS = ("towers", "trained", "credit", "gate", "named")


def name_reading(judge, category: str, house_rooms: tuple[str, ...]) -> dict[str, float] | None:
    """How the judge's knowledge table read an object's name in a house with these rooms
    (:meth:`tidyscene.prior.judge.PriorJudge.name_reading`: ``reading``, the match's strength,
    and ``novel``, read by the wide matcher); None for a judge without one. Asked of the judge,
    so the question rule needs no import of the prior (which imports this package)."""
    reads = getattr(judge, "name_reading", None)
    return reads(category, tuple(house_rooms)) if callable(reads) else None


def generalisation(g: SceneGraph, subjects: Sequence[str], about: str) -> dict[str, float]:
    """``g(o | about)`` for each object id in ``subjects``: how much an answer about ``about``
    speaks for it, as the preference judge would weigh it (1 for the same words)."""
    from tidyscene.prefs.similarity import evidence, load_params
    from tidyscene.prefs.store import object_words

    if not subjects:
        return {}
    w = {o: object_words(g, o) for o in {*subjects, about}}
    context = [object_words(g, o.id) for o in g.carriables]
    p = load_params()
    ev = evidence([w[s] for s in subjects], [(w[about], "_")], ("_",), context, p)
    return dict(zip(subjects, map(float, ev.speaks(p)), strict=True))


@dataclass(frozen=True)
class Ranked:
    open: Open
    value: float
    settles: tuple[str, ...]


def rank_open(g: SceneGraph, found: list[Open], params: AskParams) -> list[Ranked]:
    """Every open object with its value (module docstring), most valuable first."""
    ids = [o.object for o in found]
    done = pinned(g)
    sure = [o.id for o in g.carriables if o.id not in set(ids) and o.id not in done]
    u = {o.object: o.u for o in found}
    out = []
    for c in found:
        others = [x for x in ids if x != c.object]
        gen = generalisation(g, others + (sure if params.later > 0 else []), c.object)
        v = c.u + params.spread * sum(gen[x] * u[x] for x in others)
        if params.later > 0:
            v += params.later * sum(gen[x] for x in sure)
        settles = tuple(x for x in others if gen[x] >= 0.5)
        out.append(Ranked(c, v, settles))
    out.sort(key=lambda r: (-r.value, -r.open.u, r.open.object))
    return out


def choose(g: SceneGraph, found: list[Open], rule: str, params: AskParams, *,
           seed: int = 0, turn: int = 0) -> Ranked | None:
    """The open object to ask about under ``rule`` (module docstring); None: nothing to ask."""
    if rule not in RULES:
        raise ValueError(f"rule must be one of {RULES}, got {rule!r}")
    if rule == "naive":
        unsure = [o for o in found if o.kind == "unsure"]
        if not unsure:
            return None
        pick = min(unsure, key=lambda o: (o.here_score, o.object))
        return Ranked(pick, pick.u, ())
    if not found:
        return None
    if rule == "list":
        return Ranked(found[0], found[0].u, ())
    if rule == "random":
        pick = random.Random(f"ask|{seed}|{g.name}|{turn}").choice(found)
        return Ranked(pick, pick.u, ())
    return rank_open(g, found, params)[0]


def question(g: SceneGraph, ranked: Ranked, judge, params: AskParams, task: str) -> Question:
    """The question about ``ranked.open``: the judge's best places (by ``judge``, the run's
    judge with the scene's preferences), then "leave it where it is"."""
    o = ranked.open
    here = g.support_of(o.object)
    places = [(r, s) for r, s in o.places if r != here]
    if len(places) < params.options:
        places = best_places(g, o.object, judge, task)
    # the id too: a house has several top cabinets in its kitchen
    opts = [Option(r, f"{label(g, r)} ({r})", s) for r, s in places[: params.options]]
    opts.append(Option(None, f"leave it where it is (on the {label(g, here)})"
                       if here else "leave it where it is"))
    from tidyscene.prefs.store import object_words

    return Question(
        object=o.object, name=in_words(object_words(g, o.object)), here=here,
        here_label=label(g, here),
        kind=o.kind, why=o.why, options=tuple(opts), value=ranked.value, unsure=o.u,
        settles=ranked.settles,
    )


def best_places(g: SceneGraph, oid: str, judge, task: str) -> list[tuple[str, float]]:
    """Every other receptacle of ``g`` for ``oid`` by ``judge``, best first (ties by id)."""
    from tidyscene.aeg.requests import Context

    ctx = Context(g, task)
    here = g.support_of(oid)
    recs = [r for r in g.receptacles if r.id != here]
    rated = judge.rate([ctx.request("place", ctx.index[oid], r) for r in recs])
    scores = {r.id: j.score for r, j in zip(recs, rated, strict=True)}
    return sorted(scores.items(), key=lambda kv: (-kv[1], kv[0]))
