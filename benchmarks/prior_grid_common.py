"""What the prior's knowledge-term grids (``prior_gate_grid.py``, ``prior_names_grid.py``)
share: the train objects' out-of-fold tower scores (5 folds grouped by head noun, towers
trained once and kept in ``OUT/oof.npz``), their blend, the truth per (train object, place),
the 8 train houses' place sets and rooms, and the two house-level measures. No val or test
vote is read.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tidyscene.bench.annotations import norm_name
from tidyscene.bench.synth import SCENE_METADATA, house_receptacles
from tidyscene.prior.check import DEV_FILE, load_check, run_check
from tidyscene.prior.data import PriorData, load_prior_data
from tidyscene.prior.judge import PriorJudge
from tidyscene.prior.model import (
    BLEND,
    CALIBRATION,
    DEFAULT_WEIGHTS,
    KNOWLEDGE,
    PriorModel,
    load_model,
)
from tidyscene.prior.train import TrainConfig, oof_towers
from tidyscene.scene.importers.housekeep import room_category

#: the train houses whose receptacles make the place sets (3 with episodes, 5 synthetic)
HOUSES = (
    "Benevolence_2_int",
    "Pomaria_0_int",
    "Pomaria_2_int",
    "Beechwood_0_int",
    "Pomaria_1_int",
    "Rs_int",
    "Wainscott_0_int",
    "Wainscott_1_int",
)


@dataclass
class Grid:
    cfg: TrainConfig
    data: PriorData
    tr: np.ndarray  # the train objects' rows
    nn_oof: np.ndarray  # each train object's nearest train-object cosine, out of fold
    base: np.ndarray  # the blended out-of-fold score, (n_train, n_places)
    correct: np.ndarray  # >= 6 of 10 votes
    wrong: np.ndarray  # < 6 votes and at least one "misplaced" vote
    house_cols: list[np.ndarray]  # each house's places (columns of ann.places)
    house_rooms: list[tuple[str, ...]]  # each house's room categories

    @property
    def objs(self) -> list[str]:
        return self.data.split_objects["train"]


def load_grid(out: Path) -> Grid:
    """The grids' shared inputs; the out-of-fold towers are read from ``out/oof.npz`` or
    trained (and kept there)."""
    cfg = TrainConfig()
    data = load_prior_data()
    ann = data.ann
    tr = data.split_rows["train"]
    cache = out / "oof.npz"
    try:
        z = np.load(cache)
        oof, nn_oof = z["oof"], z["nn"]
    except FileNotFoundError:
        oof, nn_oof = oof_towers(data, cfg, lambda k, n, m: print(m, file=sys.stderr))
        np.savez(cache, oof=oof, nn=nn_oof)
    cos = data.cosines(tr)
    blend = np.array([oof.mean(), oof.std(), cfg.zeroshot_weight, cos.mean(), cos.std()])
    base = PriorModel({BLEND: blend}, {}).blend(oof, cos)
    pos, neg = ann.positive_votes[tr], ann.negative_votes[tr]
    pidx = {p: j for j, p in enumerate(ann.places)}
    cols_of, rooms_of = [], []
    for h in HOUSES:
        cols, rooms = set(), set()
        for r in house_receptacles(SCENE_METADATA / f"{h}.yaml"):
            if r["room"]:
                rooms.add(room_category(r["room"]))
                j = pidx.get(f"{room_category(r['room'])}|{norm_name(r['category'])}")
                if j is not None:
                    cols.add(j)
        cols_of.append(np.array(sorted(cols)))
        rooms_of.append(tuple(sorted(rooms)))
    return Grid(cfg, data, tr, nn_oof, base, pos >= 6, (pos < 6) & (neg >= 1), cols_of,
                rooms_of)


def measures(grid: Grid, per_house: list[np.ndarray]) -> tuple[float, float]:
    """House-level top-1 (ties averaged) and detection F1 (flagged at <= 50; classes weighted
    equally) of calibrated 0-100 scores, ``per_house[i]``: (n_train, the house's places)."""
    top = []
    tp = fp = fn = 0.0
    cols = grid.house_cols
    wc = 1.0 / max(1, sum(grid.correct[:, c].sum() for c in cols))
    wm = 1.0 / max(1, sum(grid.wrong[:, c].sum() for c in cols))
    for c, P in zip(cols, per_house, strict=True):
        C = grid.correct[:, c]
        W = grid.wrong[:, c]
        for i in range(len(grid.tr)):
            if not C[i].any():
                continue
            m = P[i].max()
            tie = P[i] == m
            top.append(C[i][tie].mean())
        flag = P <= 50
        tp += (flag & W).sum() * wm
        fn += (~flag & W).sum() * wm
        fp += (flag & C).sum() * wc
    f1 = 2 * tp / (2 * tp + fp + fn)
    return float(np.mean(top)), float(f1)


class DevCheck:
    """Dev top-1 of the judge built from the shipped towers with a cell's knowledge numbers
    and calibration."""

    def __init__(self):
        self.shipped = load_model(DEFAULT_WEIGHTS)
        self.dev = load_check(DEV_FILE)

    def top1(self, know: np.ndarray, a: float, b: float) -> float:
        arr = {**self.shipped.arrays, KNOWLEDGE: know, CALIBRATION: np.array([a, b])}
        return run_check(PriorJudge(PriorModel(arr, self.shipped.config)), self.dev).top1
