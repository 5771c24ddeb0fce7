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
from prior_grid_common import DevCheck, load_grid, measures

from tidyscene.prior.judge import _sigmoid
from tidyscene.prior.model import gate
from tidyscene.prior.train import platt

torch.set_num_threads(1)
OUT = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/prior_gate_grid")
OUT.mkdir(parents=True, exist_ok=True)

grid = load_grid(OUT)
cfg, data, tr = grid.cfg, grid.data, grid.tr
dev = DevCheck()
rows = []
for matcher in (1, 2):
    K = data.credits(0.0, matcher)[tr]
    for s in (1.0, 0.8, 0.7):
        opens = data.opens(s, matcher)[tr]
        g = np.maximum(
            gate(grid.nn_oof, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi), opens.astype(float)
        )
        for w in (6.0, 8.0, 12.0, 16.0):
            sc = grid.base + w * g[:, None] * K
            a, b = platt(sc, grid.correct)
            p = 100 * _sigmoid(a * sc + b)
            top1, f1 = measures(grid, [p[:, c] for c in grid.house_cols])
            know = np.array(
                [w, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi, s, 0.0, float(matcher)]
            )
            row = dict(
                matcher=matcher,
                s=s,
                w=w,
                cv_top1=round(top1, 4),
                det_f1=round(f1, 4),
                dev=round(dev.top1(know, a, b), 4),
                a=round(a, 4),
                b=round(b, 4),
                opened=int(opens.sum()),
            )
            rows.append(row)
            print(json.dumps(row), flush=True)
(OUT / "grid_gate.json").write_text(json.dumps(rows, indent=1))
