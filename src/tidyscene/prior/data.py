"""The prior's training data: Housekeep annotations as embedding matrices and vote targets."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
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

    def cosines(self, rows: np.ndarray) -> np.ndarray:
        """(len(rows), n_places) zero-shot cosines of those objects against every place."""
        assert self.e_query is not None and self.e_answer is not None
        return self.e_query[rows].astype(np.float64) @ self.e_answer.T.astype(np.float64)


def load_prior_data(
    annotations: str | Path = ANNOTATIONS_FILE, splits: str | Path = SPLITS_FILE
) -> PriorData:
    from tidyscene.llm.embeddings import embed

    ann = load_annotations(annotations)
    sp = load_splits(splits)
    objs = {k: split_objects(sp.objects[k]) for k in ("train", "val", "test")}
    return PriorData(
        ann=ann,
        split_objects=objs,
        split_rows={k: ann.rows(v) for k, v in objs.items()},
        e_obj=embed([phrase(o) for o in ann.objects]),
        e_room=embed([phrase(r) for r in ann.place_rooms]),
        e_rec=embed([phrase(c) for c in ann.place_receptacles]),
        vote_frac=ann.positive_votes.astype(np.float32) / 10.0,
        hashes={"annotations.json": sha256(annotations), "annotation_splits.yaml": sha256(splits)},
        e_query=embed([query(o) for o in ann.objects]),
        e_answer=embed(
            [answer(r, c) for r, c in zip(ann.place_rooms, ann.place_receptacles, strict=True)]
        ),
    )
