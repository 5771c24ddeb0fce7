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
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol, runtime_checkable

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
