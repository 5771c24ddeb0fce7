"""prior-v9's selection: matcher 3 (the public vocabularies' names, rooms that serve as others,
room-aware receptacle kinds, the absent-room rule) against prior-v8's matcher 1, every other
setting as prior-v8 (s 0.7, w_k 12, other_room 0).

As ``prior_gate_grid.py``: train objects out of fold (5 folds grouped by head noun) in the 8
train houses' place sets, and the commonsense dev set; no val or test vote is read. The
calibration is fitted over every annotated place (as training does, no house known); the
house-level measures read each train house's own rooms, so the absent-room rule is in them.
Criteria (docs/history/rules/names-matcher-3.md): 0, out-of-fold detection F1 within 0.01
of prior-v8's; 1, out-of-fold house-level top-1 within 0.03 of prior-v8's; 2, dev top-1 not
lower.

    TIDYSCENE_THREADS=1 .venv/bin/python benchmarks/prior_names_grid.py [OUT_DIR]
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
from tidyscene.prior.knowledge import knowledge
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
OUT = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/prior_names_grid")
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
hcols, hrooms = [], []
for h in houses:
    cols, rooms = set(), set()
    for r in house_receptacles(SCENE_METADATA / f"{h}.yaml"):
        if r["room"]:
            rooms.add(room_category(r["room"]))
            j = pidx.get(f"{room_category(r['room'])}|{norm_name(r['category'])}")
            if j is not None:
                cols.add(j)
    hcols.append(np.array(sorted(cols)))
    hrooms.append(tuple(sorted(rooms)))


def house_credits(matcher):
    """(n_train, n_places) credits per house: each house's columns with its own rooms."""
    kn = knowledge(matcher)
    out = []
    for cols, rooms in zip(hcols, hrooms, strict=True):
        places = [ann.places[j].split("|", 1) for j in cols]
        out.append(np.array([[kn.term(o, r, c, 0.0, house=rooms) for r, c in places]
                             for o in objs]))
    return out


def measures(score, a, b, per_house):  # per_house: list of (n_train, len(cols)) credits
    top = []
    tp = fp = fn = 0.0
    wc = 1.0 / max(1, sum(correct[:, c].sum() for c in hcols))
    wm = 1.0 / max(1, sum(wrongp[:, c].sum() for c in hcols))
    for c, add in zip(hcols, per_house, strict=True):
        P = 100 * _sigmoid(a * score(c, add) + b)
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


#: ablations of matcher 3 (``--ablate``): each switches one of its parts off
ABLATIONS = {
    "none": lambda kn: None,
    "rooms": lambda kn: setattr(kn, "rec_by_room", {}),
    "serves": lambda kn: setattr(kn, "serves", {}),
}


def ablate(name):
    """Matcher 3 with part ``name`` off (a fresh table instance; caches cleared)."""
    import tidyscene.prior.knowledge as K

    K._knowledge.cache_clear()
    K.Knowledge.receptacle_match.cache_clear()
    K.Knowledge.receptacle_part.cache_clear()
    K.Knowledge.house.cache_clear()
    K.ABSENT_ROOM, K.PART_UNKNOWN, K.ABSENT_PLACES = K.STAR, K.DECAY**0.5, "first"
    kn = K.knowledge(3)
    for part in name.split("+"):
        if part == "absent":
            K.ABSENT_ROOM = 0.0
        elif part.startswith("absent="):  # the absent-room factor at another value
            K.ABSENT_ROOM = float(part.partition("=")[2])
        elif part.startswith("places="):  # which places the absent-room rule credits
            K.ABSENT_PLACES = part.partition("=")[2]
        elif part == "part":
            K.PART_UNKNOWN = 1.0
        else:
            ABLATIONS[part](kn)
    data._credits.clear()
    return kn


shipped = load_model(DEFAULT_WEIGHTS)
dev = load_check(DEV_FILE)
rows = []
s, w = 0.7, 12.0
VARIANTS = sys.argv[2].split(",") if len(sys.argv) > 2 else ["none"]
for matcher, variant in [(1, "-"), *((3, v) for v in VARIANTS)]:
    if matcher == 3:
        ablate(variant)
    K = data.credits(0.0, matcher)[tr]
    opens = data.opens(s, matcher)[tr]
    g = np.maximum(gate(nn_oof, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi), opens.astype(float))
    sc = base + w * g[:, None] * K
    a, b = platt(sc, correct)
    per_house = house_credits(matcher)
    top1, f1 = measures(lambda c, k, g=g: base[:, c] + w * g[:, None] * k, a, b,
                        per_house)
    know = np.array([w, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi, s, 0.0, float(matcher)])
    arr = {**shipped.arrays, KNOWLEDGE: know, CALIBRATION: np.array([a, b])}
    devr = run_check(PriorJudge(PriorModel(arr, shipped.config)), dev)
    row = dict(matcher=matcher, off=variant, s=s, w=w, cv_top1=round(top1, 4), det_f1=round(f1, 4),
               dev=round(devr.top1, 4), a=round(a, 4), b=round(b, 4), opened=int(opens.sum()))
    rows.append(row)
    print(json.dumps(row), flush=True)
(OUT / "grid_names.json").write_text(json.dumps(rows, indent=1))
