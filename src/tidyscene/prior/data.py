"""The prior's training data: Housekeep annotations as embedding matrices and vote targets,
plus the household knowledge table's credit for every (object, place) pair."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tidyscene.bench.annotations import (
    ANNOTATIONS_FILE,
    SPLITS_FILE,
    Annotations,
    load_annotations,
    load_splits,
)
from tidyscene.bench.orr import split_objects
from tidyscene.prior.knowledge import KNOWLEDGE_FILE, OTHER_ROOM, Knowledge, knowledge
from tidyscene.prior.model import PriorModel
from tidyscene.prior.reading import table
from tidyscene.prior.texts import answer, phrase, query


def sha256(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@dataclass(frozen=True)
class PriorData:
    ann: Annotations
    split_objects: dict[str, list[str]]  # as Housekeep evaluates them (guitar dropped)
    split_rows: dict[str, np.ndarray]  # rows into ann.objects
    e_obj: np.ndarray  # (n_objects, 384), rows of ann.objects
    e_room: np.ndarray  # (n_places, 384), rows of ann.places
    e_rec: np.ndarray  # (n_places, 384)
    vote_frac: np.ndarray  # (n_objects, n_places) positive votes / 10
    hashes: dict[str, str]
    e_query: np.ndarray | None = None  # (n_objects, 384) "Where do you keep the X?"
    e_answer: np.ndarray | None = None  # (n_places, 384) "In the ROOM, in the RECEPTACLE."
    know: np.ndarray | None = None  # (n_objects, n_places) credits K at the table's OTHER_ROOM
    exact: np.ndarray | None = None  # (n_objects,) the table knows the object by name
    _credits: dict[tuple[float, int], np.ndarray] = field(
        default_factory=dict, repr=False, compare=False
    )

    def credits(self, other_room: float, matcher: int = 1) -> np.ndarray:
        """(n_objects, n_places) knowledge-table credits ``K`` with ``other_room`` as the
        factor of the right kind in another room (:meth:`Knowledge.place_credit`), as matcher
        version ``matcher`` matches the objects."""
        assert self.know is not None
        if other_room == OTHER_ROOM and matcher == 1:
            return self.know
        if (other_room, matcher) not in self._credits:
            self._credits[other_room, matcher] = _credit_matrix(
                self.ann, table(matcher), other_room
            )
        return self._credits[other_room, matcher]

    def named(self, matcher: int = 1) -> np.ndarray:
        """(n_objects,) whether the table knows each object by name, as matcher ``matcher``
        matches (the knowledge gate's exact flags)."""
        assert self.exact is not None
        if matcher == 1:
            return self.exact
        return _named(self.ann, table(matcher))

    def opens(self, strength: float, matcher: int = 1) -> np.ndarray:
        """(n_objects,) whether the table matches each object at least ``strength`` strongly
        (the knowledge gate's flags, :meth:`Knowledge.opens`; strength 1 reads the cached
        :meth:`named`)."""
        if strength >= 1.0:
            return self.named(matcher)
        kn = table(matcher)
        return np.array([kn.opens(o, strength) for o in self.ann.objects])

    def cosines(self, rows: np.ndarray) -> np.ndarray:
        """(len(rows), n_places) zero-shot cosines of those objects against every place."""
        assert self.e_query is not None and self.e_answer is not None
        return self.e_query[rows].astype(np.float64) @ self.e_answer.T.astype(np.float64)

    def prior_scores(
        self, model: PriorModel, rows: np.ndarray, matcher: int | None = None
    ) -> np.ndarray:
        """(len(rows), n_places) blended scores of a model (zero-shot and knowledge terms
        included when it uses them), before calibration; the table read by ``matcher`` (the
        file's own when None, as in training; ``model.knowledge_reading`` as the judge reads
        it)."""
        m = model.knowledge_matcher if matcher is None else matcher
        cos = self.cosines(rows) if model.uses_zeroshot else None
        know = (
            self.credits(model.knowledge_other_room, m)[rows]
            if model.uses_knowledge and self.know is not None
            else None
        )
        exact = self.named(m)[rows] if self.exact is not None else None
        return model.logit_matrix(self.e_obj[rows], self.e_room, self.e_rec, cos, know, exact)


def load_prior_data(
    annotations: str | Path = ANNOTATIONS_FILE, splits: str | Path = SPLITS_FILE
) -> PriorData:
    from tidyscene.llm.embeddings import embed

    ann = load_annotations(annotations)
    sp = load_splits(splits)
    objs = {k: split_objects(sp.objects[k]) for k in ("train", "val", "test")}
    kn = knowledge()
    return PriorData(
        ann=ann,
        split_objects=objs,
        split_rows={k: ann.rows(v) for k, v in objs.items()},
        e_obj=embed([phrase(o) for o in ann.objects]),
        e_room=embed([phrase(r) for r in ann.place_rooms]),
        e_rec=embed([phrase(c) for c in ann.place_receptacles]),
        vote_frac=ann.positive_votes.astype(np.float32) / 10.0,
        hashes={
            "annotations.json": sha256(annotations),
            "annotation_splits.yaml": sha256(splits),
            "household_knowledge.yaml": sha256(KNOWLEDGE_FILE),
        },
        e_query=embed([query(o) for o in ann.objects]),
        e_answer=embed(
            [answer(r, c) for r, c in zip(ann.place_rooms, ann.place_receptacles, strict=True)]
        ),
        know=_credit_matrix(ann, kn),
        exact=_named(ann, kn),
    )


def _credit_matrix(
    ann: Annotations, kn: Knowledge, other_room: float = OTHER_ROOM
) -> np.ndarray:
    """(n_objects, n_places) the table's credit ``K`` of every annotated object at every
    annotated place, as ``kn`` matches the objects."""
    places = list(zip(ann.place_rooms, ann.place_receptacles, strict=True))
    return np.array([[kn.term(o, r, c, other_room) for r, c in places] for o in ann.objects])


def _named(ann: Annotations, kn: Knowledge) -> np.ndarray:
    """(n_objects,) whether ``kn`` knows each annotated object by name."""
    return np.array([kn.named(o) for o in ann.objects])
