"""Training the placement prior (the shipped prior-v8): deterministic, CPU, about a minute.

Only the **train**-split objects' votes are ever seen: by the optimiser, by the blend's
standardisation and by the calibration. Every design choice (epochs, ensemble size, the
zero-shot weight and phrasing, the loss) was made by 5-fold cross-validation over the train
objects, grouped by head noun (``master_chef_can`` and ``tomato_soup_can`` on the same side), and
is a constant of :class:`TrainConfig`; val and test objects are scored once at the end, for the
record (docs/history.md has the tables of what was tried). The knowledge term's weight and
gate alone were chosen by two criteria: Housekeep CV within 0.03 of the best, then the
commonsense *development* set (``data/commonsense_dev.yaml``).

Steps:

1. out-of-fold tower logits for every train object (the ensemble trained without its fold);
2. the blend's statistics and the Platt calibration fitted on those out-of-fold scores (with the
   knowledge term gated by each object's nearest *other-fold* train object), so the
   0-100 score is calibrated for objects the towers have *not* seen (what a judge meets);
3. the ensemble (``members`` seeds) trained on all train objects: the shipped towers.

Loss: binary cross-entropy of ``sigmoid(tower)`` against the fraction of annotators who ranked the
place correct, over every (train object, annotated room|receptacle) pair, full batch. House-level
listwise losses (softmax over a house's places, other rooms' places as negatives) were measured
and did not beat it (the table). Determinism: one thread, fixed seeds, full-batch updates.
"""

from __future__ import annotations

import platform
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, fields

import numpy as np

from tidyscene.bench.orr import orr_map
from tidyscene.errors import InputError
from tidyscene.prior.data import PriorData, sha256
from tidyscene.prior.knowledge import ADDITIONS_FILE, NAMES_FILE, VOCABULARY_DIR
from tidyscene.prior.model import (
    BLEND,
    CALIBRATION,
    KNOWLEDGE,
    KNOWLEDGE_TRAIN,
    LEGACY_OTHER_ROOM,
    PriorModel,
    gate,
)


@dataclass(frozen=True)
class TrainConfig:
    hidden: int = 256
    dim: int = 128
    dropout: float = 0.1
    lr: float = 1e-3
    weight_decay: float = 1e-4
    epochs: int = 75  # CV: best of 25..300 for every seed
    members: int = 5  # seeds seed .. seed + members - 1, logits averaged
    zeroshot_weight: float = 0.2  # CV rule: largest weight within 0.01 of the best top-1
    # Housekeep CV within 0.03 of the best, then best commonsense-dev top-1, both through the
    # judge's calibrated, unrounded scores; the gate is a hard one, on below nearest-train-object
    # cos 0.6
    knowledge_weight: float = 12.0
    knowledge_gate_lo: float = 0.6 - 1e-6  # term full where nearest train object cos <= lo
    knowledge_gate_hi: float = 0.6  # ... and off from hi up
    # the gate also opens for objects the table knows well (same rule, wider grid)
    knowledge_exact: bool = True
    # ... at this table match strength and up (1: exact names and aliases only; 0.7: sub-phrase
    # matches such as stick_of_butter -> butter too; the same rule plus a train detection
    # criterion)
    knowledge_open: float = 0.7
    # the right receptacle kind in another room earns no credit (the table's constant is 0.5;
    # same rule)
    knowledge_other_room: float = 0.0
    # the knowledge matcher version (prior/knowledge.py); 1 is the default's, and a file trained
    # with another stores it as a sixth number of ``knowledge`` (3: the public vocabularies'
    # names, rooms, the absent-room rule; docs/names.md)
    knowledge_matcher: int = 1
    folds: int = 5
    seed: int = 0


#: The architecture :func:`train` builds (the ``model.arch`` of the records it writes).
ARCH = "two-tower-mlp-ensemble+zeroshot+knowledge"
#: Settings a record written before they existed does not name, and the value they had then:
#: the gate opened on exact names only, the other-room credit was the table's constant, and the
#: matcher was version 1.
UNNAMED = {
    "knowledge_exact": False,
    "knowledge_open": 1.0,
    "knowledge_other_room": LEGACY_OTHER_ROOM,
    "knowledge_matcher": 1,
}


def recipe(record: dict, file: str = "record") -> TrainConfig:
    """The settings a weights file was trained with, from its training record (the ``.json``
    beside it, ``model`` section), so that ``tidyscene prior train --recipe RECORD`` retrains it.
    A record of another architecture than :data:`ARCH` is refused: this trainer cannot make it."""
    model = record.get("model") if isinstance(record, dict) else None
    if not isinstance(model, dict):
        raise InputError("not a prior training record: no 'model' section", file=file,
                         path="$.model")
    if model.get("arch") != ARCH:
        raise InputError(
            f"trained as {model.get('arch')!r}, which this trainer does not build ({ARCH!r}); "
            "get the file from git (docs/history.md)", file=file, path="$.model.arch")
    given = {}
    for f in fields(TrainConfig):
        if f.name in model:
            given[f.name] = model[f.name]
        elif f.name in UNNAMED:
            given[f.name] = UNNAMED[f.name]
        else:
            raise InputError(f"the record names no {f.name!r}", file=file,
                             path=f"$.model.{f.name}")
    return TrainConfig(**given)


def check_data(record: dict, data: PriorData, file: str = "record") -> None:
    """Refuse to retrain a record on other data than it names: the result would be another
    file under the same name. Each data file the record hashes must hash the same here."""
    want = (record.get("data") or {}).get("sha256") or {}
    have = hashes(data, recipe(record, file).knowledge_matcher)
    for name, sha in sorted(want.items()):
        if have.get(name) != sha:
            raise InputError(
                f"trained on another {name} (sha256 {str(sha)[:12]}..., here "
                f"{str(have.get(name))[:12]}...); retrain in the commit that shipped it "
                "(docs/history.md)", file=file, path=f"$.data.sha256.{name}")


@dataclass
class TrainResult:
    arrays: dict[str, np.ndarray]
    config: dict
    record: dict = field(default_factory=dict)


def _torch():
    """torch, which only training needs (the ``train`` extra; judging runs in numpy)."""
    from tidyscene.errors import require

    require("train", "training the prior")
    import torch

    return torch


def _towers(cfg: TrainConfig):
    torch = _torch()

    def tower(n_in: int):
        return torch.nn.Sequential(
            torch.nn.Dropout(cfg.dropout),
            torch.nn.Linear(n_in, cfg.hidden),
            torch.nn.GELU(),
            torch.nn.Linear(cfg.hidden, cfg.dim),
        )

    return tower(384), tower(768)


def _export(obj_tower, place_tower, prefix: str = "") -> dict[str, np.ndarray]:
    out = {}
    for name, tw in (("obj", obj_tower), ("place", place_tower)):
        out[f"{prefix}{name}.w1"] = tw[1].weight.detach().numpy().copy()
        out[f"{prefix}{name}.b1"] = tw[1].bias.detach().numpy().copy()
        out[f"{prefix}{name}.w2"] = tw[3].weight.detach().numpy().copy()
        out[f"{prefix}{name}.b2"] = tw[3].bias.detach().numpy().copy()
    return out


def platt(
    logits: np.ndarray, correct: np.ndarray, balanced: bool = True, iters: int = 100
) -> tuple[float, float]:
    """Logistic regression of ``correct`` on ``logits`` (Newton steps, deterministic):
    ``(a, b)`` with ``P(correct) = sigmoid(a * logit + b)``. ``balanced`` weights the two
    classes equally, i.e. the map assumes an even prior of correct and wrong places.

    Each Newton step is halved until the weighted log-loss does not rise: a full step from
    ``(1, 0)`` overshoots when the scores span many logits (a knowledge weight of 12 sent an
    undamped fit to ``a = 9e12``, a step function that ties every credited place at 100)."""
    x = np.asarray(logits, dtype=np.float64).ravel()
    y = np.asarray(correct, dtype=np.float64).ravel()
    sw = np.ones_like(y)
    if balanced:
        sw = np.where(y > 0, 0.5 / max(y.mean(), 1e-12), 0.5 / max(1 - y.mean(), 1e-12))
    X = np.stack([x, np.ones_like(x)], axis=1)

    def loss(w: np.ndarray) -> float:
        z = X @ w
        return float(np.sum(sw * (np.logaddexp(0.0, z) - y * z)))

    w = np.array([1.0, 0.0])
    cur = loss(w)
    for _ in range(iters):
        p = 0.5 * (1.0 + np.tanh(0.5 * (X @ w)))
        grad = X.T @ (sw * (p - y))
        hess = (X * (sw * p * (1.0 - p))[:, None]).T @ X + 1e-9 * np.eye(2)
        step = np.linalg.solve(hess, grad)
        t, new = 1.0, loss(w - step)
        while t > 1e-6 and new > cur:
            t *= 0.5
            new = loss(w - t * step)
        w, cur = w - t * step, new
        if np.abs(t * step).max() < 1e-12:
            break
    return float(w[0]), float(w[1])


def head_noun(obj: str) -> str:
    """The CV group of an object: its last word (``tomato_soup_can`` -> ``can``)."""
    return obj.replace("-", "_").split("_")[-1]


def object_folds(objects: list[str], k: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Grouped k-fold over object positions: no head noun on both sides of a split."""
    from sklearn.model_selection import GroupKFold

    groups = np.array([head_noun(o) for o in objects])
    return [(a, b) for a, b in GroupKFold(n_splits=k).split(objects, groups=groups)]


def _fit_member(data: PriorData, rows: np.ndarray, cfg: TrainConfig, seed: int, prefix: str):
    """One pair of towers on the votes of ``rows`` (train objects only), full batch."""
    torch = _torch()

    torch.manual_seed(seed)
    obj_tower, place_tower = _towers(cfg)
    params = list(obj_tower.parameters()) + list(place_tower.parameters())
    opt = torch.optim.AdamW(params, lr=cfg.lr, weight_decay=cfg.weight_decay)
    e_obj = torch.from_numpy(np.ascontiguousarray(data.e_obj[rows]))
    e_place = torch.from_numpy(np.concatenate([data.e_room, data.e_rec], axis=1))
    target = torch.from_numpy(np.ascontiguousarray(data.vote_frac[rows]))
    for _ in range(cfg.epochs):
        obj_tower.train()
        place_tower.train()
        opt.zero_grad()
        logits = obj_tower(e_obj) @ place_tower(e_place).T
        loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, target)
        loss.backward()
        opt.step()
    return _export(obj_tower, place_tower, prefix)


def _fit_ensemble(data: PriorData, rows: np.ndarray, cfg: TrainConfig) -> dict[str, np.ndarray]:
    arrays: dict[str, np.ndarray] = {}
    for m in range(cfg.members):
        arrays.update(_fit_member(data, rows, cfg, cfg.seed + m, f"m{m}."))
    return arrays


def evaluate_split(model: PriorModel, data: PriorData, split: str) -> float:
    """Within-room ORR mAP of the model's blended scores on one object split."""
    rows = data.split_rows[split]
    return orr_map(data.ann, data.split_objects[split], data.prior_scores(model, rows)).map


def hashes(data: PriorData, matcher: int) -> dict[str, str]:
    """The data files' sha256, with the knowledge files the matcher reads beyond the table:
    the additions (matcher 2 and up), the names file and each vocabulary (matcher 3)."""
    if matcher == 1:
        return data.hashes
    out = {**data.hashes, ADDITIONS_FILE.name: sha256(ADDITIONS_FILE)}
    if matcher >= 3:
        out[NAMES_FILE.name] = sha256(NAMES_FILE)
        for f in sorted(VOCABULARY_DIR.glob("*.yaml")):
            out[f"{VOCABULARY_DIR.name}/{f.name}"] = sha256(f)
    return out


def oof_towers(
    data: PriorData,
    cfg: TrainConfig,
    progress: Callable[[int, int, str], None] | None = None,
    steps: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Out-of-fold tower logits of the train objects (train objects x places; each fold's
    ensemble trained without it) and each train object's largest cosine to the other folds'
    objects (what an unseen object meets: the knowledge gate's input). The towers do not
    depend on the knowledge settings, so a grid over them trains these once
    (``benchmarks/prior_gate_grid.py``)."""
    objs = data.split_objects["train"]
    tr = data.split_rows["train"]
    oof = np.zeros((len(tr), len(data.ann.places)))
    nn_oof = np.zeros(len(tr))
    e_tr = data.e_obj[tr].astype(np.float64)
    for k, (a, b) in enumerate(object_folds(objs, cfg.folds)):
        nn_oof[b] = (e_tr[b] @ e_tr[a].T).max(axis=1)
        if progress:
            progress(k, steps or cfg.folds, f"cross-validation fold {k + 1}/{cfg.folds}")
        fold = PriorModel(
            {k2: v.astype(np.float64) for k2, v in _fit_ensemble(data, tr[a], cfg).items()}, {}
        )
        oof[b] = fold.tower_matrix(data.e_obj[tr[b]], data.e_room, data.e_rec)
    return oof, nn_oof


def train(
    data: PriorData,
    cfg: TrainConfig = TrainConfig(),
    progress: Callable[[int, int, str], None] | None = None,
) -> TrainResult:
    """Out-of-fold scores -> blend statistics and calibration -> the shipped ensemble."""
    torch = _torch()

    from tidyscene.bench.metrics import CORRECT_VOTES

    t0 = time.perf_counter()
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    steps = cfg.folds + 1
    try:
        objs = data.split_objects["train"]
        tr = data.split_rows["train"]
        oof, nn_oof = oof_towers(data, cfg, progress, steps)
        cos = data.cosines(tr)
        blend = np.array(
            [oof.mean(), oof.std(), cfg.zeroshot_weight, cos.mean(), cos.std()], dtype=np.float64
        )
        scores_oof = PriorModel({BLEND: blend}, {}).blend(oof, cos)
        know = np.array(
            [
                cfg.knowledge_weight,
                cfg.knowledge_gate_lo,
                cfg.knowledge_gate_hi,
                cfg.knowledge_open if cfg.knowledge_exact else 0.0,
                cfg.knowledge_other_room,
                *([float(cfg.knowledge_matcher)] if cfg.knowledge_matcher != 1 else []),
            ],
            dtype=np.float64,
        )
        if cfg.knowledge_weight:
            assert data.know is not None
            g = gate(nn_oof, cfg.knowledge_gate_lo, cfg.knowledge_gate_hi)
            if cfg.knowledge_exact:
                assert data.exact is not None
                g = np.maximum(g, data.opens(cfg.knowledge_open, cfg.knowledge_matcher)[tr]
                               .astype(np.float64))
            k_tr = data.credits(cfg.knowledge_other_room, cfg.knowledge_matcher)[tr]
            scores_oof = scores_oof + cfg.knowledge_weight * g[:, None] * k_tr
        correct = data.ann.positive_votes[tr] >= CORRECT_VOTES
        a_cal, b_cal = platt(scores_oof, correct)
        cv_map = orr_map(data.ann, objs, scores_oof).map
        if progress:
            progress(cfg.folds, steps, "final ensemble")
        arrays = _fit_ensemble(data, tr, cfg)
    finally:
        torch.set_num_threads(threads)
    arrays = {
        **arrays,
        BLEND: blend.astype(np.float32),
        KNOWLEDGE: know.astype(np.float32),
        KNOWLEDGE_TRAIN: data.e_obj[tr].astype(np.float32),
        CALIBRATION: np.array([a_cal, b_cal], dtype=np.float32),
    }
    seconds = time.perf_counter() - t0
    model = PriorModel({k: v.astype(np.float64) for k, v in arrays.items()}, {})
    metrics = {s: round(evaluate_split(model, data, s), 6) for s in ("train", "val", "test")}
    config = {
        "arch": ARCH,
        "embedding": "all-MiniLM-L6-v2",
        **asdict(cfg),
    }
    fit = {"blend": blend, "calibration": (a_cal, b_cal), "orr_map": metrics,
           "train_out_of_fold": cv_map, "seconds": seconds}
    record = training_record(data, cfg, config, fit, torch.__version__)
    return TrainResult(arrays=arrays, config=config, record=record)


def training_record(data: PriorData, cfg: TrainConfig, config: dict, fit: dict,
                    torch_version: str) -> dict:
    """The record written beside the weights (``.json``): the settings (``model``, which
    :func:`recipe` reads back), the data's hashes, and what was fitted -- the blend, the
    knowledge term, the calibration -- with the ORR mAP of each split and the environment."""
    return {
        "model": config,
        "data": {
            "sha256": hashes(data, cfg.knowledge_matcher),
            "train_objects": len(data.split_objects["train"]),
            "val_objects": len(data.split_objects["val"]),
            "test_objects": len(data.split_objects["test"]),
            "excluded_objects": ["guitar"],
            "target": "positive votes / 10 for every (train object, room|receptacle) pair",
            "selection": "every setting by 5-fold CV over train objects grouped by head noun; "
            "val and test objects never steer anything",
        },
        "blend": {
            "score": "(tower - t_mu) / t_sd + w * (cos - c_mu) / c_sd",
            "t_mu": round(float(fit["blend"][0]), 6),
            "t_sd": round(float(fit["blend"][1]), 6),
            "w": cfg.zeroshot_weight,
            "c_mu": round(float(fit["blend"][3]), 6),
            "c_sd": round(float(fit["blend"][4]), 6),
            "fitted_on": "out-of-fold tower logits and cosines of the train objects",
        },
        "knowledge": {
            "score": "+= w_k * clip((g_hi - nn) / (g_hi - g_lo), 0, 1) * K",
            "w_k": cfg.knowledge_weight,
            "g_lo": cfg.knowledge_gate_lo,
            "g_hi": cfg.knowledge_gate_hi,
            "exact": cfg.knowledge_exact,
            **({"open": cfg.knowledge_open} if cfg.knowledge_open != 1.0 else {}),
            "other_room": cfg.knowledge_other_room,
            **({"matcher": cfg.knowledge_matcher} if cfg.knowledge_matcher != 1 else {}),
            "K": "household_knowledge.yaml credit of the place (match strength x place rank)",
            "nn": "largest MiniLM cosine of the object's phrase to a train object "
            "(out of fold for the calibration)",
        },
        "calibration": {
            "map": "P(correct) = sigmoid(a * score + b)",
            "a": round(fit["calibration"][0], 6),
            "b": round(fit["calibration"][1], 6),
            "fitted_on": "out-of-fold scores of the train objects x every annotated "
            "room|receptacle pair, target >= 6 of 10 votes, classes weighted equally",
        },
        "orr_map": {**fit["orr_map"], "train_out_of_fold": round(fit["train_out_of_fold"], 6)},
        "train_seconds": round(fit["seconds"], 1),
        "environment": {
            "torch": torch_version,
            "numpy": np.__version__,
            "machine": platform.machine(),
            "python": platform.python_version(),
        },
    }
