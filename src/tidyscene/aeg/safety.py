"""Safe moves: which places a flagged object may be moved to, and who decides among them.

A person trusts a plan that never makes things worse. The rules, all in the judge's own terms
(the placement scores the plan already computed):

* **clearly better**: a target must score at least ``margin`` points above the object's current
  place (its placement score there; the floor of its room when it rests on nothing);
* **not flagged there**: a target must score above the detection threshold -- otherwise the same
  run would flag the object again on its new place -- and at least ``bar``;
* **disposal only for rubbish**: trash cans, recycling bins and the like are targets only for an
  object the judge rates as rubbish (the activity question "rubbish to throw away", above
  :data:`RUBBISH_THRESHOLD` on the 0-100 scale) -- or for an object the person said belongs
  there (``pinned``: a correction, an answer): the rule guards against the judge's guess, and
  the person's word is not a guess;
* **a ranking the judge is sure of** (``lead``): the chosen target must beat the best place of
  a different *kind* by ``lead`` points -- kind ``place`` (room category and receptacle
  category: the finest a categorical judge tells apart), ``receptacle`` (receptacle category)
  or ``room`` (room category). A near tie between, say, the kitchen cabinet and the living-room
  shelf means the judge does not know where the object belongs, only that it is not here;
* **another room needs more** (``room_margin``): a target in another kind of room than the
  object's must beat its current place by ``margin + room_margin``;
* **a second opinion agrees** (``agree``): for a judge made of parts (the learned prior: towers
  trained on Housekeep's votes, plus a household knowledge table's credit), the score without the
  knowledge term must also put the target ``agree`` points above the current place and at least
  at ``agree_bar`` -- for every target (``second="always"``) or only for those the table's
  credit lifts (``"knowledge"``; ``"off"``: no second opinion). The towers speak only where
  they were trained: when the target or the current place is a place the towers never saw
  votes for (the judge's ``trained`` part is 0: a ``desk``, a ``nightstand``, a
  ``CounterTop``), their score there is the embedding's extrapolation, not the annotators'
  opinion, and the second opinion has no say (:func:`towers_know`). A judge that reports no
  parts (:func:`reports_parts`) is not second-guessed;
* **the table's places** (``known``): for an object the judge's household knowledge table
  knows by name (the ``named`` part), only a place the table credits may be a target -- the
  towers alone send such an object, when its places are missing from the house, to their most
  popular receptacle (a dumbbell to the kitchen top cabinet);
* **the judge's lead stands**: the writer model chooses only among the candidates within
  ``decision_margin`` points of the best; when no other candidate is that close, the judge's best
  is the decision and no model is asked.

An object with no eligible place is *unsure, left in place*, with the reason. The margin, the
bar, the lead, the room margin and the second opinion are chosen by cross-validation on the
Housekeep train houses (``benchmarks/bench_trust.py cv``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from tidyscene.aeg.detect import THRESHOLD
from tidyscene.judging import Judge, JudgeRequest, ReportsParts
from tidyscene.scene.text import in_words, room_words

#: the activity whose relevance says how much an object is rubbish
RUBBISH = "rubbish to throw away"
#: receptacle-category words that mark a disposal receptacle
DISPOSAL_WORDS = ("trash", "garbage", "recycl", "waste", "rubbish", "litter", "dustbin",
                  "compost")


def is_disposal(category: str) -> bool:
    c = category.lower()
    return any(w in c for w in DISPOSAL_WORDS)


#: Safe-move defaults for the default judge (prior-v8): chosen by cross-validation on train
#: houses only (``benchmarks/bench_trust.py cv --synthetic``); docs/history.md records how.
SAFE_MARGIN = 50.0
TARGET_BAR = 70.0
#: the writer chooses only among candidates this close to the judge's best. Not chosen by the
#: cross-validation: the one writer it could run (SmolLM2-135M) lost to the judge's best at
#: every margin it was given a choice, so the default profile has no writer at all; 10 points
#: keeps a capable writer (GPT-4o ...) to near-ties of the judge.
DECISION_MARGIN = 10.0
#: the lead rule (module docstring): kinds, and the default kind and points
LEAD_KINDS = ("place", "receptacle", "room")
LEAD_KIND = "place"
LEAD = 0.0
#: the other-room margin and the second opinion (module docstring): on for every target
#: (``--second off`` turns it off)
ROOM_MARGIN = 10.0
SECONDS = ("off", "always", "knowledge")
SECOND = "always"
AGREE = 20.0
AGREE_BAR = 30.0
#: the table's places (module docstring): off
KNOWN = False
#: the method's calibration midpoint: above it, the judge rates the object as rubbish
RUBBISH_THRESHOLD = 50.0


@dataclass(frozen=True)
class Rules:
    """The safe-move rules (module docstring) a run plans with; ``Settings.safety`` holds
    them. The field names are the options' (``--margin``, ``--target-bar`` ...); the
    detection threshold a target must clear is the run's own (``Settings.threshold``), given
    to :meth:`accepts` and :func:`eligible_places`."""

    #: a target must score this many points above the object's current place
    margin: float = SAFE_MARGIN
    #: ... and at least this score (absolute)
    target_bar: float = TARGET_BAR
    #: ... and beat the best place of another kind (``lead_kind``: place | receptacle | room)
    #: by this many points, else the judge is unsure where it goes (0: off)
    lead: float = LEAD
    lead_kind: str = LEAD_KIND
    #: ... and, in another kind of room than the object's, beat its place by margin + this
    room_margin: float = ROOM_MARGIN
    #: ... and (a judge made of parts: the prior) have the score without the knowledge table
    #: agree: ``agree`` points above the current place and at least ``agree_bar``, for every
    #: target (always), only the ones the table lifts (knowledge), or not asked (off)
    second: str = SECOND
    agree: float = AGREE
    agree_bar: float = AGREE_BAR
    #: ... and, for an object the household knowledge table knows by name, be a place the
    #: table credits (a judge made of parts)
    known: bool = KNOWN

    def __post_init__(self) -> None:
        if self.lead_kind not in LEAD_KINDS:
            raise ValueError(f"lead_kind must be one of {LEAD_KINDS}, got {self.lead_kind!r}")
        if self.second not in SECONDS:
            raise ValueError(f"second must be one of {SECONDS}, got {self.second!r}")

    @property
    def exhaustive(self) -> bool:
        """Whether the rules may reject places the score rules accept for reasons beyond the
        disposal kind (another room, the second opinion): a caller that scores a prefix of
        the places must then hand over every accepted one."""
        return self.room_margin > 0 or self.second != "off" or self.known

    @property
    def reads_parts(self) -> bool:
        """Whether the rules read the judge's parts (the second opinion, the table's places)."""
        return self.second != "off" or self.known

    def unused(self) -> list[str]:
        """Rules that other rules switch off (their values are then never read)."""
        return (["lead_kind"] if not self.lead else []) + (
            ["agree", "agree_bar"] if self.second == "off" else [])

    def accepts(self, score, here: float, threshold: float = THRESHOLD):
        """The score rules of :func:`eligible_places` at once (clearly better than ``here``,
        not flagged at ``threshold``, at least the bar), for a score or an array of them:
        planning selects with it the places worth handing to :func:`eligible_places`."""
        return ((score >= here + self.margin) & (score > threshold)
                & (score >= self.target_bar))


def reports_parts(judge: Judge) -> bool:
    """Whether ``judge``'s placement judgements carry the parts the second opinion reads
    (``extra["towers"]``, and ``"credit"`` / ``"gate"`` with a knowledge term)."""
    return isinstance(judge, ReportsParts) and "towers" in judge.parts


def towers_know(parts: dict[str, float]) -> bool:
    """The towers were trained on votes for this place (the ``trained`` part; a judge that
    does not report it: yes), so the second opinion may speak of it."""
    return parts.get("trained", 1.0) > 0


def knowledge_led(parts: dict[str, float]) -> bool:
    """The knowledge term lifts this place's score (the gate is open and the table credits it)."""
    return parts.get("gate", 0.0) > 0 and parts.get("credit", 0.0) > 0


def kind_of(lead_kind: str, room: str, category: str) -> tuple[str, ...]:
    """What "a different kind of place" means for the lead rule."""
    return {"place": (room, category), "receptacle": (category,), "room": (room,)}[lead_kind]


_KIND_WORDS = {"place": "kind of place", "receptacle": "kind of receptacle", "room": "room"}


@dataclass
class Eligible:
    """The places a move may go to (best first), or why there are none; ``passed``: the
    places the score rules accepted that a later rule took out, with that rule's reason
    (an explanation names the ones ranked above the chosen target)."""

    places: list[str]
    reason: str | None = None
    passed: dict[str, str] = field(default_factory=dict)


def eligible_places(
    order: Sequence[str],
    scores: dict[str, float],
    here: float,
    category: dict[str, str],
    is_rubbish: Callable[[], bool],
    rules: Rules,
    *,
    threshold: float = THRESHOLD,
    here_name: str = "its current place",
    room: dict[str, str] | None = None,
    here_room: str | None = None,
    parts: dict[str, dict[str, float]] | None = None,
    here_parts: dict[str, float] | None = None,
    pinned: str | None = None,
) -> Eligible:
    """Filter ``order`` (receptacle ids, best first; only the scored ones count) by the rules.

    ``room``: each receptacle's room category (the lead rule reads it; without it every place
    counts as one room). ``threshold``: the run's detection threshold (a target above it is
    not flagged there). ``is_rubbish`` is called at most once, and only when a disposal
    receptacle would otherwise be eligible (it may cost a judge call). The lead is measured
    against the scored places only: a caller that scores a subset must include every place
    within ``lead`` of the eligible ones (:func:`lead_cut`).

    ``here_room``: the object's room category (``room_margin`` reads it). ``parts`` /
    ``here_parts``: the judge's parts per place and of the current place (the second opinion
    reads them; ``None``: not applied). ``pinned``: the receptacle the person said the object
    belongs on, which the disposal rule lets through (the other rules let it through by its
    scores: a pin scores 100 there and 0 elsewhere, in every part)."""
    scored = [r for r in order if r in scores]
    if not scored:
        return Eligible([], "no other place was scored")
    f = _Filter(scores, here, category, rules, here_name, room or {})
    places, why = f.by_score(scored, threshold)
    if why is None and rules.room_margin > 0 and here_room is not None:
        places, why = f.same_room(places, here_room)
    if why is None and rules.second != "off" and parts is not None and here_parts is not None:
        places, why = f.second_opinion(places, parts, here_parts)
    if why is None and rules.known and parts is not None and here_parts is not None \
            and here_parts.get("named", 0.0) > 0:
        places, why = f.known(places, parts)
    if why is None:
        places, why = f.disposal(places, is_rubbish, pinned)
    if why is None and rules.lead > 0:
        why = f.lead(places, scored)
    if why is not None:
        return Eligible([], why)
    return Eligible(places, passed=f.passed)


@dataclass
class _Filter:
    """One object's places through the rules, one method a rule, in the order
    :func:`eligible_places` applies them: each returns the places it keeps and, when none is
    left, the reason (a person reads it). ``passed``: the places a rule after the score
    rules took out, and why."""

    scores: dict[str, float]
    here: float
    category: dict[str, str]
    rules: Rules
    here_name: str
    rooms: dict[str, str]
    passed: dict[str, str] = field(default_factory=dict)

    def where(self, r: str) -> str:
        return f"the {in_words(self.category[r])}" + (
            f" in the {room_words(self.rooms[r])}" if r in self.rooms else "")

    def keep(self, rs: list[str], ok: Callable[[str], bool], why: Callable[[str], str]
             ) -> list[str]:
        kept = []
        for r in rs:
            if ok(r):
                kept.append(r)
            else:
                self.passed.setdefault(r, why(r))
        return kept

    def by_score(self, scored: list[str], threshold: float) -> tuple[list[str], str | None]:
        """Clearly better than here (the margin), not flagged there, at the target bar."""
        scores, here, rules, best = self.scores, self.here, self.rules, scored[0]
        better = [r for r in scored if scores[r] >= here + rules.margin]
        if not better:
            return [], (
                f"no place is clearly better than {self.here_name} (score {here:.0f}): the "
                f"best, the {in_words(self.category[best])}, scores {scores[best]:.0f} (a move "
                f"needs {rules.margin:g} points more{_beyond(here + rules.margin)})")
        unflagged = [r for r in better if scores[r] > threshold]
        if not unflagged:
            return [], (
                f"every clearly better place would still be flagged: the best, the "
                f"{in_words(self.category[best])}, scores {scores[best]:.0f} (<= {threshold:g})")
        unflagged = [r for r in unflagged if scores[r] >= rules.target_bar]
        if not unflagged:
            return [], (
                f"no clearly better place scores {rules.target_bar:g} or more: the best, the "
                f"{in_words(self.category[best])}, scores {scores[best]:.0f}")
        return unflagged, None

    def same_room(self, places: list[str], here_room: str) -> tuple[list[str], str | None]:
        """A place in another room needs ``room_margin`` more."""
        scores, here, rules = self.scores, self.here, self.rules
        need = here + rules.margin + rules.room_margin
        top = places[0]
        why = (f"it is in another room, where a move needs {need:.0f} ({here:.0f} + "
               f"{rules.margin:g} + {rules.room_margin:g} for another room{_beyond(need)})")
        places = self.keep(
            places, lambda r: self.rooms.get(r, here_room) == here_room or scores[r] >= need,
            lambda r: why)
        if places:
            return places, None
        return [], (
            f"every clearly better place is in another room and none scores {need:.0f} "
            f"({here:.0f} + {rules.margin:g} + {rules.room_margin:g} for another room"
            f"{_beyond(need)}): the best, {self.where(top)}, scores {scores[top]:.0f}")

    def second_opinion(self, places: list[str], parts: dict[str, dict[str, float]],
                       here_parts: dict[str, float]) -> tuple[list[str], str | None]:
        """The judge's parts (without the knowledge table) must agree that it is better."""
        rules, here_name = self.rules, self.here_name
        top = places[0]
        needs = ([f"at least {rules.agree_bar:g}"] if rules.agree_bar else []) + [
            f"{rules.agree:g} points more than {here_name}" if rules.agree
            else f"no less than {here_name}"]
        said: dict[float, str] = {}  # one reason per score: a big house repeats a few

        def why(r: str) -> str:
            t = parts[r]["towers"]
            if t not in said:
                said[t] = (f"the judge's parts disagree: without the household knowledge table "
                           f"it scores {t:.0f} against {here_parts['towers']:.0f} for "
                           f"{here_name} (a move needs, without the table too, "
                           f"{' and '.join(needs)})")
            return said[t]

        places = self.keep(places, lambda r: _agrees(parts[r], here_parts, rules), why)
        if places:
            return places, None
        t = parts[top]["towers"]
        return [], (
            f"the judge's parts disagree: {self.where(top)} scores {self.scores[top]:.0f}, but "
            f"without the household knowledge table {t:.0f} against {here_parts['towers']:.0f} "
            f"for {here_name} (a move needs, without the table too, {' and '.join(needs)})")

    def known(self, places: list[str], parts: dict[str, dict[str, float]]
              ) -> tuple[list[str], str | None]:
        """An object the table knows goes only to one of the table's places."""
        top = places[0]
        places = self.keep(places, lambda r: parts[r].get("credit", 0.0) > 0,
                           lambda r: "the household knowledge table, which knows this object, "
                                     "gives it no credit")
        if places:
            return places, None
        return [], (
            "the household knowledge table knows this object, and none of its places for "
            f"it is among the clearly better ones: the best, {self.where(top)} (score "
            f"{self.scores[top]:.0f}), gets no credit from the table")

    def disposal(self, places: list[str], is_rubbish: Callable[[], bool],
                 pinned: str | None = None) -> tuple[list[str], str | None]:
        """A disposal receptacle only for rubbish (``is_rubbish`` asked at most once), or
        the one the person named (``pinned``)."""
        out: list[str] = []
        rubbish: bool | None = None
        for r in places:
            if r != pinned and is_disposal(self.category[r]):
                if rubbish is None:
                    rubbish = is_rubbish()
                if not rubbish:
                    self.passed.setdefault(r, "it is a disposal receptacle, and the judge does "
                                              "not rate the object as rubbish")
                    continue
            out.append(r)
        if out:
            return out, None
        return [], ("only disposal receptacles score clearly higher, and the judge does not "
                    "rate it as rubbish")

    def lead(self, places: list[str], scored: list[str]) -> str | None:
        """The target must beat the best place of another kind by ``lead``."""
        rules, scores = self.rules, self.scores

        def kind(r: str) -> tuple[str, ...]:
            return kind_of(rules.lead_kind, self.rooms.get(r, ""), self.category[r])

        top = places[0]
        rival = next((r for r in scored if kind(r) != kind(top)), None)
        if rival is not None and scores[top] - scores[rival] < rules.lead:
            return (
                f"the judge cannot tell {self.where(top)} (score {scores[top]:.0f}) from "
                f"{self.where(rival)} (score {scores[rival]:.0f}), another "
                f"{_KIND_WORDS[rules.lead_kind]}: a move needs a lead of {rules.lead:g} points")
        return None


def _beyond(need: float) -> str:
    """A reason's note when the score a move needs is above the scale's 100: no place can
    reach it, which a person should not have to work out from the numbers."""
    return ", more than any place can score" if need > 100 else ""


def _agrees(p: dict[str, float], here: dict[str, float], rules: Rules) -> bool:
    """The second opinion on one place (module docstring)."""
    if rules.second == "knowledge" and not knowledge_led(p):
        return True
    if not (towers_know(p) and towers_know(here)):
        return True  # the towers never saw votes for one of the two places: no opinion
    return p["towers"] >= here["towers"] + rules.agree and p["towers"] >= rules.agree_bar


def lead_cut(rules: Rules, here: float) -> float:
    """Every place scoring at least this must be scored for the rules to be exact: the
    eligible ones (>= here + margin and >= bar) and their rivals within the lead."""
    return max(here + rules.margin, rules.target_bar) - rules.lead


def decision_set(places: Sequence[str], scores: dict[str, float], top_k: int,
                 decision_margin: float | None) -> list[str]:
    """The candidates the writer may choose among: the top-k eligible places, cut to those
    within ``decision_margin`` of the best (``None``: all top-k, the paper's decision)."""
    cands = list(places[:top_k])
    if decision_margin is None or not cands:
        return cands
    top = scores[cands[0]]
    return [c for c in cands if top - scores[c] <= decision_margin]


def rubbish_score(judge: Judge, subject_category: str, room_category: str, task: str) -> float:
    """How much the judge rates an object as rubbish (0-100, activity wording, category
    only: the neighbourhood text would colour the answer)."""
    req = JudgeRequest(
        wording="activity", subject_id=RUBBISH, subject_category=RUBBISH, subject_text=RUBBISH,
        place_id=subject_category, place_category=subject_category,
        room_category=room_category, place_text="", task=task,
    )
    return float(judge.rate([req])[0].score)


def unflagged(aeg, moves: list, judge: Judge, threshold: float, task: str) -> tuple[list, list]:
    """``(moves, unsure)``: the moves ``detect`` would not flag once the plan is applied, and
    an :class:`~tidyscene.aeg.results.Unsure` for each move it would.

    The rules already keep targets above the threshold by the placement score; this runs the
    run's own detection on the applied plan, so a judge whose detection wording differs from
    its placement wording (a language model), or a detection that looks beyond one score,
    cannot leave a moved object flagged. Dropping a move changes what the targets hold, so it
    is repeated until none is flagged (each round drops at least one move)."""
    from tidyscene.aeg.apply import apply_plan
    from tidyscene.aeg.detect import detect
    from tidyscene.aeg.results import Plan, Unsure

    moves = list(moves)
    dropped: list = []
    idx = aeg.index()
    while moves:
        applied = apply_plan(Plan(aeg=aeg, judgements=[], moves=moves), share_unmoved=True)
        moved = {m.object: m for m in moves}
        flagged = {j.object: j.score
                   for j in detect(applied, judge, threshold, task=task, objects=moved)
                   if j.misplaced}
        if not flagged:
            break
        for oid, score in flagged.items():
            m = moved[oid]
            dropped.append(Unsure(
                object=oid, receptacle=m.from_, score=m.from_score or 0.0, best=m.to,
                best_score=m.scores.get(m.to),
                reason=f"detection would flag it on the {in_words(idx[m.to].category)} too "
                       f"(score {score:.0f} <= {threshold:g})"))
        moves = [m for m in moves if m.object not in flagged]
    return moves, dropped
