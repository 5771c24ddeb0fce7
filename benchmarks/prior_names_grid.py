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
from prior_grid_common import DevCheck, load_grid, measures

from tidyscene.prior.judge import _sigmoid
from tidyscene.prior.knowledge import knowledge
from tidyscene.prior.model import gate
from tidyscene.prior.train import platt

torch.set_num_threads(1)
OUT = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/prior_names_grid")
OUT.mkdir(parents=True, exist_ok=True)

grid = load_grid(OUT)
cfg, data, tr, ann, objs = grid.cfg, grid.data, grid.tr, grid.data.ann, grid.objs


def house_credits(matcher):
    """(n_train, n_places) credits per house: each house's columns with its own rooms."""
    kn = knowledge(matcher)
    out = []
    for cols, rooms in zip(grid.house_cols, grid.house_rooms, strict=True):
        places = [ann.places[j].split("|", 1) for j in cols]
        out.append(np.array([[kn.term(o, r, c, 0.0, house=rooms) for r, c in places]
                             for o in objs]))
    return out


#: ablations of matcher 3 (``--ablate``): each switches one of its parts off
ABLATIONS = {
    "none": lambda kn: None,
    "rooms": lambda kn: setattr(kn, "rec_by_room", {}),
    "serves": lambda kn: setattr(kn, "serves", {}),
}


def ablate(name):
    """Matcher 3 with part ``name`` off (a fresh table instance; caches cleared)."""
    import tidyscene.prior.knowledge as K
    import tidyscene.prior.places as P  # the place credit reads its constants here

    K._knowledge.cache_clear()
    K.Knowledge.receptacle_match.cache_clear()
    K.Knowledge.receptacle_part.cache_clear()
    K.Knowledge.house.cache_clear()
    P.ABSENT_ROOM, P.PART_UNKNOWN, P.ABSENT_PLACES = P.STAR, P.DECAY**0.5, "first"
    kn = K.knowledge(3)
    for part in name.split("+"):
        if part == "absent":
            P.ABSENT_ROOM = 0.0
        elif part.startswith("absent="):  # the absent-room factor at another value
            P.ABSENT_ROOM = float(part.partition("=")[2])
        elif part.startswith("places="):  # which places the absent-room rule credits
            P.ABSENT_PLACES = part.partition("=")[2]
        elif part == "part":
            P.PART_UNKNOWN = 1.0
        else:
            ABLATIONS[part](kn)
    data._credits.clear()
    return kn


dev = DevCheck()
rows = []
s, w = 0.7, 12.0
VARIANTS = sys.argv[2].split(",") if len(sys.argv) > 2 else ["none"]
for matcher, variant in [(1, "-"), *((3, v) for v in VARIANTS)]:
    if matcher == 3:
        ablate(variant)
    K = data.credits(0.0, matcher)[tr]
    opens = data.opens(s, matcher)[tr]
    g = np.maximum(gate(grid.nn_oof, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi),
                   opens.astype(float))
    sc = grid.base + w * g[:, None] * K
    a, b = platt(sc, grid.correct)
    # the calibration over every annotated place; the measures with each house's own rooms
    top1, f1 = measures(grid, [100 * _sigmoid(a * (grid.base[:, c] + w * g[:, None] * k) + b)
                               for c, k in zip(grid.house_cols, house_credits(matcher),
                                               strict=True)])
    know = np.array([w, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi, s, 0.0, float(matcher)])
    row = dict(matcher=matcher, off=variant, s=s, w=w, cv_top1=round(top1, 4), det_f1=round(f1, 4),
               dev=round(dev.top1(know, a, b), 4), a=round(a, 4), b=round(b, 4),
               opened=int(opens.sum()))
    rows.append(row)
    print(json.dumps(row), flush=True)
(OUT / "grid_names.json").write_text(json.dumps(rows, indent=1))
