"""The prior-v8 grid: the knowledge gate also opens for table matches of strength >= s.

Train objects out of fold (5 folds grouped by head noun; towers trained once per fold, the
knowledge settings varied on top) in the 8 train houses' place sets, and the commonsense dev
set; no val or test vote is read. Criteria (prior-v8.md): 0, out-of-fold detection F1 (pairs:
train object x annotated place of a train house; correct >= 6 votes, misplaced < 6 and >= 1
"misplaced" vote; classes weighted equally; flagged at <= 50); 1, out-of-fold house-level
top-1 (ties averaged); 2, dev top-1 through the judge built from the shipped towers with the
cell's knowledge numbers and calibration.

    TIDYSCENE_THREADS=1 .venv/bin/python benchmarks/prior_gate_grid.py [OUT_DIR]
"""

import json
import sys
from pathlib import Path

import numpy as np
import torch

from tidyscene.bench.annotations import norm_name
from tidyscene.bench.synth import SCENE_METADATA, house_receptacles
from tidyscene.prior.check import DEV_FILE, load_check, run_check
from tidyscene.prior.data import load_prior_data
from tidyscene.prior.judge import PriorJudge, _sigmoid
from tidyscene.prior.model import (
    BLEND,
    CALIBRATION,
    DEFAULT_WEIGHTS,
    KNOWLEDGE,
    PriorModel,
    gate,
    load_model,
)
from tidyscene.prior.train import TrainConfig, oof_towers, platt
from tidyscene.scene.importers.housekeep import room_category

torch.set_num_threads(1)
OUT = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/prior_gate_grid")
OUT.mkdir(parents=True, exist_ok=True)

cfg = TrainConfig()
data = load_prior_data()
ann = data.ann
objs = data.split_objects["train"]
tr = data.split_rows["train"]
cache = OUT / "oof.npz"
try:
    z = np.load(cache)
    oof, nn_oof = z["oof"], z["nn"]
except FileNotFoundError:
    oof, nn_oof = oof_towers(data, cfg, lambda k, n, m: print(m, file=sys.stderr))
    np.savez(cache, oof=oof, nn=nn_oof)
cos = data.cosines(tr)
blend = np.array([oof.mean(), oof.std(), cfg.zeroshot_weight, cos.mean(), cos.std()])
base = PriorModel({BLEND: blend}, {}).blend(oof, cos)
pos = ann.positive_votes[tr]
neg = ann.negative_votes[tr]
correct = pos >= 6
wrongp = (pos < 6) & (neg >= 1)
pidx = {p: j for j, p in enumerate(ann.places)}
houses = [
    "Benevolence_2_int",
    "Pomaria_0_int",
    "Pomaria_2_int",
    "Beechwood_0_int",
    "Pomaria_1_int",
    "Rs_int",
    "Wainscott_0_int",
    "Wainscott_1_int",
]
hcols = []
for h in houses:
    cols = set()
    for r in house_receptacles(SCENE_METADATA / f"{h}.yaml"):
        if r["room"]:
            j = pidx.get(f"{room_category(r['room'])}|{norm_name(r['category'])}")
            if j is not None:
                cols.add(j)
    hcols.append(np.array(sorted(cols)))


def measures(p):  # p: calibrated 0-100, (n_train, n_places)
    top = []
    tp = fp = fn = 0.0
    wc = 1.0 / max(1, sum(correct[:, c].sum() for c in hcols))
    wm = 1.0 / max(1, sum(wrongp[:, c].sum() for c in hcols))
    for c in hcols:
        P = p[:, c]
        C = correct[:, c]
        W = wrongp[:, c]
        for i in range(len(tr)):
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


shipped = load_model(DEFAULT_WEIGHTS)
dev = load_check(DEV_FILE)
rows = []
for matcher in (1, 2):
    K = data.credits(0.0, matcher)[tr]
    for s in (1.0, 0.8, 0.7):
        opens = data.opens(s, matcher)[tr]
        g = np.maximum(
            gate(nn_oof, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi), opens.astype(float)
        )
        for w in (6.0, 8.0, 12.0, 16.0):
            sc = base + w * g[:, None] * K
            a, b = platt(sc, correct)
            p = 100 * _sigmoid(a * sc + b)
            top1, f1 = measures(p)
            know = np.array(
                [w, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi, s, 0.0, float(matcher)]
            )
            arr = {**shipped.arrays, KNOWLEDGE: know, CALIBRATION: np.array([a, b])}
            devr = run_check(PriorJudge(PriorModel(arr, shipped.config)), dev)
            row = dict(
                matcher=matcher,
                s=s,
                w=w,
                cv_top1=round(top1, 4),
                det_f1=round(f1, 4),
                dev=round(devr.top1, 4),
                a=round(a, 4),
                b=round(b, 4),
                opened=int(opens.sum()),
            )
            rows.append(row)
            print(json.dumps(row), flush=True)
(OUT / "grid_gate.json").write_text(json.dumps(rows, indent=1))
