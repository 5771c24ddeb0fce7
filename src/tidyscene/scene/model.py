"""The scene graph: the one data model every stage reads and returns.

A plain scene graph (rooms, objects, geometric relations, areas) and the affordance-enhanced
graph (AEG) are the same type: enhancement only fills the optional fields (affordances, area
names, room context, semantic relations, provenance). Keeping one type means every stage --
import, enhance, detect, plan, apply, plot -- composes without adapters.

Coordinates are metres, z up. A box is oriented by a yaw about z, which is all that household
furniture and objects resting on it need.
"""

from __future__ import annotations

import copy
import math
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    field_validator,
)

FORMAT = "tidyscene.scene"
#: 2 added ``preferences``; version 1 files are migrated on load (scene/migrate.py)
VERSION = 2

RearrangementType = Literal["carriable", "receptacle", "other"]
REARRANGEMENT_TYPES: tuple[str, ...] = ("carriable", "receptacle", "other")


def a_kind(kind: str) -> str:
    """The rearrangement type with its article, for sentences: 'a carriable', 'a receptacle',
    and for ``other`` what it means ('neither a carriable nor a receptacle'), not 'a other'."""
    return "neither a carriable nor a receptacle" if kind == "other" else f"a {kind}"


GeometricKind = Literal["near", "on", "support"]
RelationKind = Literal["near", "on", "support", "semantic"]
RELATION_KINDS: tuple[str, ...] = ("near", "on", "support", "semantic")
#: Coordinates and sizes beyond 100 km are unit mistakes (or hostile), and would overflow
#: the float arithmetic of layouts and pictures; ids and categories beyond 256 characters
#: are not names (a 1M-character category took a plot 105 s).
MAX_METRES = 1e5
MAX_NAME = 256
#: The room category the pipeline gives a place outside every room. It is a placeholder, not a
#: room of the house: a reading that takes a house's rooms from its places must skip it, or a
#: Housekeep house with one receptacle outside its rooms reads like another naming convention.
NO_ROOM = "house"


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_assignment=False)


def _real_number(v: Any) -> Any:
    """A coordinate is a JSON number: pydantic's lax mode would read ``true`` as 1 and the
    string ``"3"`` as 3.0, so a hand-written scene's typo became a position without a word."""
    if type(v) is float or type(v) is int:  # what JSON gives, told without the ABC check
        return v
    import numbers

    # numbers.Real: also NumPy's scalars (float32 from perception); a bool is an int in Python
    if not isinstance(v, numbers.Real) or isinstance(v, bool) or type(v).__name__ == "bool_":
        raise ValueError(f"must be a number (got {type(v).__name__} {v!r:.40})")
    return v


Real = Annotated[float, BeforeValidator(_real_number)]


#: Characters that print as nothing or move the text around: zero-width spaces and joiners,
#: bidirectional controls, soft hyphens, BOMs (Unicode category Cf) and control characters
#: (Cc). In an id they make two ids that print identically but differ.
_INVISIBLE = frozenset(("Cc", "Cf", "Co", "Cs", "Zl", "Zp"))


def _visible_id(v: str) -> str:
    import unicodedata

    if not v.strip():
        raise ValueError("must not be empty or only spaces")
    if v != v.strip():
        raise ValueError(f"must not start or end with spaces (got {v!r})")
    for ch in v:
        if unicodedata.category(ch) in _INVISIBLE:
            raise ValueError(f"holds the invisible character U+{ord(ch):04X} "
                             f"({unicodedata.name(ch, 'unnamed')}), which makes ids that look "
                             f"alike but differ (got {v!r:.60})")
    return v


def _named(v: str) -> str:
    if not v.strip():
        raise ValueError("must not be empty or only spaces")
    return v


Id = Annotated[str, Field(min_length=1, max_length=MAX_NAME), AfterValidator(_visible_id)]
Name = Annotated[str, Field(min_length=1, max_length=MAX_NAME), AfterValidator(_named)]


class Box(_Model):
    """An oriented box: ``extent`` is the full size along the box's own x, y, z axes."""

    center: tuple[Real, Real, Real]
    extent: tuple[Real, Real, Real]
    yaw: Real = 0.0
    source: str = Field(
        "measured",
        description="'measured', or 'estimated: <how>' when the extent is a guess (e.g. a "
        "per-category prior because the data had positions only).",
    )

    @field_validator("center", "extent")
    @classmethod
    def _finite(cls, v: tuple[float, float, float]) -> tuple[float, float, float]:
        for x in v:
            if not math.isfinite(x):
                raise ValueError(f"must be finite numbers (got {x})")
            if abs(x) > MAX_METRES:
                raise ValueError(f"must be within +-{MAX_METRES:g} m (got {x:g})")
        return v

    @field_validator("extent")
    @classmethod
    def _non_negative(cls, v: tuple[float, float, float]) -> tuple[float, float, float]:
        for x in v:
            if x < 0:
                raise ValueError(f"extents must be >= 0 (got {x})")
        return v

    @field_validator("yaw")
    @classmethod
    def _finite_yaw(cls, v: float) -> float:
        if not math.isfinite(v):
            raise ValueError(f"must be a finite number (got {v})")
        return v

    @property
    def bottom(self) -> float:
        return self.center[2] - self.extent[2] / 2

    @property
    def top(self) -> float:
        return self.center[2] + self.extent[2] / 2


class Affordance(_Model):
    """What the language model said a node is for in *this* house.

    Receptacles and "other" objects get all four local fields; carriables get ``geometry``
    (geometry & functionality) and ``fine_category`` only. ``updated`` is the rewrite with the
    room's global context and semantic edges (never for carriables).
    """

    geometry: str | None = None
    relationship: str | None = None
    usage: str | None = None
    fine_category: str | None = None
    updated: str | None = None

    def text(self) -> str:
        """The affordance as one paragraph, preferring the context-aware rewrite."""
        if self.updated:
            return self.updated
        parts = [
            ("Geometry", self.geometry),
            ("Relationships", self.relationship),
            ("Usage", self.usage),
            ("Fine-grained category", self.fine_category),
        ]
        return " ".join(f"{k}: {v.strip()}" for k, v in parts if v)


class Room(_Model):
    id: Id
    category: Name = Field(description="e.g. 'kitchen', 'living_room'")
    context: str | None = Field(None, description="global context: the room's areas, in words")


class SceneObject(_Model):
    id: Id
    category: Name
    room: str | None = None
    type: RearrangementType
    box: Box | None = None
    keyframe: str | None = Field(None, description="path of the image that shows it best")
    attributes: dict[str, Any] = Field(default_factory=dict)
    affordance: Affordance | None = None

    @property
    def name(self) -> str:
        """A readable name for prompts: the category with spaces."""
        return self.category.replace("_", " ")


class Relation(_Model):
    """A directed edge.

    ``on``: source rests on (or inside) target. ``support``: source supports target -- the
    other direction of the same contact; the loader completes missing halves so both are always
    present. ``near``: stored in both directions. ``semantic``: a functional link the model
    proposed, with its ``text``.
    """

    kind: RelationKind
    source: str
    target: str
    text: str | None = None


class Area(_Model):
    id: Id
    room: str
    members: list[str]
    name: str | None = None
    description: str | None = None
    keyframe: str | None = None


class Provenance(_Model):
    """Where one model reply the pipeline used came from, so every answer can be traced."""

    stage: str
    subject: str | None = None
    prompt_id: str
    backend: str
    model: str
    cache_key: str
    reply: str | None = None


PreferenceSource = Literal["example", "correction"]


class Placement(_Model):
    """One thing the user said: this object (and objects like it) belongs on that receptacle.

    ``object`` is the object in words -- what judges compare other objects with -- so an example
    need not be an object of the scene ("toy car" -> ``storage_box``). When it *is* one,
    ``object_id`` names it: that object is then context, never a candidate to move, unless it
    lies somewhere else than the user said (then it is moved there).
    """

    object: str = Field(min_length=1, description="the object in words, e.g. 'toy car'")
    receptacle: str = Field(min_length=1, description="id of a receptacle of this scene")
    object_id: str | None = Field(None, description="the scene object this example is, if any")
    source: PreferenceSource = Field(
        "example",
        description="'example' (given with the scene, e.g. TidyBot's seen placements) or "
        "'correction' (taught with `tidyscene prefer`; kept across re-imports)",
    )

    @field_validator("object")
    @classmethod
    def _words(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("must name the object in words")
        return v.strip()


class Preferences(_Model):
    """The household's own way: example placements and, optionally, rules in words."""

    examples: list[Placement] = Field(default_factory=list)
    rules: list[str] = Field(default_factory=list, description="e.g. 'toys go in the box'")

    @field_validator("rules")
    @classmethod
    def _rules(cls, v: list[str]) -> list[str]:
        for r in v:
            if not r.strip():
                raise ValueError("a rule must not be empty")
        return [r.strip() for r in v]

    def __bool__(self) -> bool:
        return bool(self.examples or self.rules)


class SceneGraph(_Model):
    format: Literal["tidyscene.scene"] = FORMAT
    version: int = VERSION
    name: str | None = None
    source: dict[str, Any] = Field(default_factory=dict)
    rooms: list[Room] = Field(default_factory=list)
    objects: list[SceneObject] = Field(default_factory=list)
    relations: list[Relation] = Field(default_factory=list)
    areas: list[Area] = Field(default_factory=list)
    provenance: list[Provenance] = Field(default_factory=list)
    preferences: Preferences = Field(default_factory=Preferences)
    meta: dict[str, Any] = Field(default_factory=dict)

    def deep_copy(self) -> SceneGraph:
        """What ``model_copy(deep=True)`` gives, about 5x faster: the stages copy the whole
        graph once each (enhance, apply), and ``copy.deepcopy``'s memo bookkeeping over
        every string and float of a 10k-object house took seconds. Models are copied field by
        field; strings, numbers and tuples of them are shared (immutable), anything else is
        deep-copied."""
        return _deep(self)

    # ---- read-only views; stages build new graphs instead of mutating -------------------

    # Views are rebuilt on each call (graphs hold hundreds of nodes); callers in loops keep
    # the dict. A cache on the instance would go stale through ``model_copy(update=...)``.
    def index(self) -> dict[str, SceneObject]:
        return {o.id: o for o in self.objects}

    def room_index(self) -> dict[str, Room]:
        return {r.id: r for r in self.rooms}

    def obj(self, oid: str) -> SceneObject:
        for o in self.objects:
            if o.id == oid:
                return o
        raise KeyError(oid)

    def of_type(self, kind: str) -> list[SceneObject]:
        return [o for o in self.objects if o.type == kind]

    @property
    def carriables(self) -> list[SceneObject]:
        return self.of_type("carriable")

    @property
    def receptacles(self) -> list[SceneObject]:
        return self.of_type("receptacle")

    def targets(self, oid: str, kind: str) -> list[str]:
        """Ids ``t`` with an edge ``oid -kind-> t``, in file order."""
        return [r.target for r in self.relations if r.kind == kind and r.source == oid]

    def support_of(self, oid: str) -> str | None:
        """The object ``oid`` rests on (its current receptacle), if any."""
        on = self.targets(oid, "on")
        return on[0] if on else None

    def area_of(self, oid: str) -> Area | None:
        for a in self.areas:
            if oid in a.members:
                return a
        return None

    @property
    def is_enhanced(self) -> bool:
        return any(o.affordance is not None for o in self.objects)

    def counts(self) -> dict[str, Any]:
        """The summary ``graph check --json`` prints."""
        return {
            "rooms": len(self.rooms),
            "objects": {t: len(self.of_type(t)) for t in REARRANGEMENT_TYPES},
            "relations": {
                k: sum(1 for r in self.relations if r.kind == k) for k in ("near", "on", "support")
            },
            "areas": len(self.areas),
        }


_ATOMS = (str, int, float, bool, type(None))


def _deep(x: Any) -> Any:
    """A deep copy of a model tree (see :meth:`SceneGraph.deep_copy`)."""
    t = type(x)
    if t in _ATOMS:
        return x
    if t is list:
        return [v if type(v) in _ATOMS else _deep(v) for v in x]
    if t is tuple and all(type(v) in _ATOMS for v in x):
        return x
    if t is dict:
        return {k: v if type(v) in _ATOMS else _deep(v) for k, v in x.items()}
    if isinstance(x, BaseModel):
        # what pydantic's __copy__ sets, without copy.copy's dispatch per attribute
        c = object.__new__(t)
        d = dict(x.__dict__)
        for k, v in d.items():
            if type(v) not in _ATOMS:
                d[k] = _deep(v)
        object.__setattr__(c, "__dict__", d)
        object.__setattr__(c, "__pydantic_fields_set__", set(x.__pydantic_fields_set__))
        for attr in ("__pydantic_extra__", "__pydantic_private__"):
            v = getattr(x, attr)
            object.__setattr__(c, attr, None if v is None else copy.deepcopy(v))
        return c
    return copy.deepcopy(x)
