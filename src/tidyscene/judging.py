"""The judge protocol: anything that rates how well a place suits a subject, 0-100.

Detection (is this carriable on a good receptacle?), planning (how good is each receptacle for
it?) and the activity heatmap (how relevant is each object to "make coffee"?) all ask the same
question with different wording, so they share one protocol. Language-model judges (generate or
likelihood mode), the embedding similarity judge, the seeded random judge and the learned prior
all implement it; the pipeline never knows which one it has.

The calibration points are the method's: 100 perfect, 50 hard to judge / only under special
conditions, 0 wrong and must move / unsuitable. Detection flags score <= threshold (50).

This module sits below every package that judges or asks a judge (``aeg``, ``prior``,
``prefs``, ``bench``) and imports none of them: the one place the judge types are defined.

Where the judges are, one module each:

* :mod:`tidyscene.aeg.scoring` -- the method's own: ``LMJudge`` (a language model, generate or
  likelihood mode), ``EmbeddingJudge`` (MiniLM similarity) and ``RandomJudge`` (seeded);
* :mod:`tidyscene.prior.judge` -- ``PriorJudge``, the learned prior (the default);
* :mod:`tidyscene.prefs.judge` -- ``PreferenceJudge``, the household's examples over any
  judge;
* :mod:`tidyscene.bench.baselines` -- ``HousekeepJudge``, Housekeep's published score tensors
  (a benchmark baseline).

Beyond :class:`Judge`, a judge may declare optional abilities, each a small protocol below
that callers test with ``isinstance``: :class:`ReportsParts` (the parts of each score, which
the safe-move rules' second opinion reads), :class:`RatesPlacesAtOnce` (every place of the
house for a subject in one vectorised call), :class:`KnowsPlaces` (a household knowledge
table explanations quote) and :class:`AsksAModel` (a language model behind it). A wrapper
(``PreferenceJudge``) forwards those of the judge it wraps. Two more are the prior's alone,
because a wrapper that changes scores cannot forward them: :class:`ReportsPartsAtOnce` (the
parts of every place at once: the second opinion over a house of thousands of receptacles)
and :class:`ScoresPlacements` (scores without a Judgement each: explanations rate the
vocabulary against every place).
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol, runtime_checkable

Wording = Literal["detect", "place", "activity"]
#: the task every prompt states unless told otherwise
TASK = "tidy the house"


@dataclass(frozen=True)
class JudgeRequest:
    """One (subject, place) question with everything any judge may use.

    Structured fields (categories) serve judges that look things up or embed short texts (the
    prior, Housekeep's tensors); the ``*_text`` fields are the templated or model-written
    descriptions that language-model judges read.
    """

    wording: Wording
    subject_id: str  # carriable id, or the activity text for wording="activity"
    subject_category: str  # e.g. "coffee_mug"; the activity text for "activity"
    subject_text: str  # affordance / description of the subject
    place_id: str  # receptacle (or object, for activity) id
    place_category: str  # e.g. "counter"
    room_category: str  # e.g. "kitchen"
    place_text: str  # affordance / neighbourhood description of the place
    place_holds: tuple[str, ...] = ()  # categories of the carriables already on it
    area_name: str | None = None
    task: str = TASK
    # the household's preferences, for judges that read prompts (empty: none given)
    kept_here: tuple[str, ...] = ()  # example objects the person keeps on this place, in words
    rules: tuple[str, ...] = ()  # the person's rules in words
    # the room categories of the house the place is in (empty: not known); the prior's
    # household knowledge reads them to send an object whose usual room the house lacks to
    # its usual kind of receptacle wherever that stands
    house_rooms: tuple[str, ...] = ()
    # the (room category, receptacle category) pairs of the house's receptacles (empty: not
    # known); the prior's household knowledge reads them for the rooms furnished as a room the
    # house lacks (an open-plan kitchen with a sofa and a coffee table is its sitting room)
    house_places: frozenset[tuple[str, str]] = frozenset()


@dataclass
class Judgement:
    score: float  # 0..100
    analysis: str | None = None
    # provenance of the model reply behind it, if any (see scene.model.Provenance)
    prompt_id: str | None = None
    cache_key: str | None = None
    extra: dict[str, float] = field(default_factory=dict)


@runtime_checkable
class Judge(Protocol):
    name: str  # e.g. "embedded/likelihood", "embedding", "random", "prior"

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        """Rate every request; order is kept. Batching and prefix reuse are the judge's job."""
        ...


@runtime_checkable
class ReportsParts(Protocol):
    """Each placement judgement carries the parts of its score in ``extra``, named here (the
    prior: ``towers``, the score without its knowledge table, and ``credit``, ``gate``,
    ``named`` of the table); ``()``: none."""

    parts: tuple[str, ...]


#: a place of the house as a place table reads it: (id, room category, receptacle category)
Place = tuple[str, str, str]


class PlaceScores(Protocol):
    """Every place's score (0-100, in the order the places were given) for one subject."""

    def key(self, subject_id: str, subject_category: str) -> Hashable:
        """Subjects with the same key get the same scores (the prior: the category)."""
        ...

    def __call__(self, subject_id: str, subject_category: str) -> Any:
        """The scores, an array over the places, equal to what ``rate`` gives per pair."""
        ...


@runtime_checkable
class RatesPlacesAtOnce(Protocol):
    """A judge that rates every place of a house for a subject in one vectorised call."""

    def place_table(self, places: Sequence[Place], house_rooms: tuple[str, ...],
                    house_places: frozenset[tuple[str, str]] = frozenset(),
                    ) -> PlaceScores | None:
        """The table over ``places`` of a house with these room categories and (room,
        receptacle) categories (what the pairs' requests carry: :attr:`JudgeRequest.house_rooms`,
        :attr:`JudgeRequest.house_places`); None when this judge cannot
        tabulate them (e.g. it reads more of each place than its categories)."""
        ...


@runtime_checkable
class ReportsPartsAtOnce(Protocol):
    """A judge that reports the parts of its score (:class:`ReportsParts`) for every place
    of a house for a subject in one vectorised call: ``place_parts(places, house_rooms)``
    gives ``(subject id, category) -> {part: array over the places}``, equal to the
    ``extra`` parts ``rate`` reports per pair (``house_rooms``: what the pairs' requests
    carry); None when this judge cannot tabulate them."""

    def place_parts(self, places: Sequence[Place], house_rooms: tuple[str, ...],
                    house_places: frozenset[tuple[str, str]] = frozenset()) -> Any | None:
        ...


@runtime_checkable
class EmbedsPlaces(Protocol):
    """A judge that embeds texts of the places it rates (MiniLM phrases of a room and a
    receptacle), the same for every subject: ``place_texts(places)`` names those of
    ``places``, so a caller that rates a house's places over many runs embeds them together
    once (:func:`tidyscene.llm.embeddings.prepare`) instead of as each request first needs
    them."""

    def place_texts(self, places: Sequence[Place]) -> list[str]:
        ...


@runtime_checkable
class ScoresPlacements(Protocol):
    """A judge that gives the scores of many placement requests without a Judgement each
    (an array, equal to the ``score`` of each judgement ``rate`` returns)."""

    def placement_scores(self, requests: list[JudgeRequest]) -> Any:
        ...


@runtime_checkable
class KnowsPlaces(Protocol):
    """A judge with a household knowledge table: where it says an object category goes."""

    def table_places(self, category: str, house_rooms: tuple[str, ...] = ()) -> Any | None:
        """The table's entry for ``category`` (in a house with these rooms) where it speaks
        for the judge (kind, whether the name matched exactly, its places best first), else
        None."""
        ...

    def table_credit(self, category: str, room_category: str, receptacle_category: str,
                     house_rooms: tuple[str, ...] = (),
                     house_places: frozenset[tuple[str, str]] = frozenset()) -> float:
        """The table's credit (0-1) for one place (of a house with these rooms)."""
        ...

    def table_match(self, category: str, room_category: str, receptacle_category: str,
                    house_rooms: tuple[str, ...] = (),
                    house_places: frozenset[tuple[str, str]] = frozenset(),
                    ) -> tuple[int, str] | None:
        """Which of the table's places credits this place, and how; None: no credit."""
        ...


@runtime_checkable
class AsksAModel(Protocol):
    """A judge that asks a language model (``lm``; None: none): every question costs a call."""

    lm: Any
