"""Training the placement prior: deterministic, CPU, seconds.

Only the train-split objects' votes are seen by the optimiser; the val-split objects choose the
epoch to keep (early stopping on within-room ORR mAP, Housekeep's metric); the test split is
scored once at the end for the record and never steers anything.

Loss: binary cross-entropy of ``sigmoid(logit)`` against the fraction of annotators who ranked
the place as correct. It beat a within-room listwise softmax on val (see the record's notes), is
calibrated (0.5 ~ 5 of 10 votes), and a calibrated probability is what the 0-100 judge needs.
Determinism: one thread, fixed seeds, full-batch updates, no data-order randomness besides the
seeded dropout masks.
"""

from __future__ import annotations

import platform
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from tidyscene.bench.orr import orr_map
from tidyscene.prior.data import PriorData
from tidyscene.prior.model import CALIBRATION, PriorModel


@dataclass(frozen=True)
class TrainConfig:
    hidden: int = 256
    dim: int = 128
    dropout: float = 0.1
    lr: float = 1e-3
    weight_decay: float = 1e-4
    epochs: int = 300
    eval_every: int = 10
    seed: int = 0


@dataclass
class TrainResult:
    arrays: dict[str, np.ndarray]
    config: dict
    record: dict = field(default_factory=dict)


def _towers(cfg: TrainConfig):
    import torch

    def tower(n_in: int):
        return torch.nn.Sequential(
            torch.nn.Dropout(cfg.dropout),
            torch.nn.Linear(n_in, cfg.hidden),
            torch.nn.GELU(),
            torch.nn.Linear(cfg.hidden, cfg.dim),
        )

    return tower(384), tower(768)


def _export(obj_tower, place_tower) -> dict[str, np.ndarray]:
    out = {}
    for prefix, tw in (("obj", obj_tower), ("place", place_tower)):
        out[f"{prefix}.w1"] = tw[1].weight.detach().numpy().copy()
        out[f"{prefix}.b1"] = tw[1].bias.detach().numpy().copy()
        out[f"{prefix}.w2"] = tw[3].weight.detach().numpy().copy()
        out[f"{prefix}.b2"] = tw[3].bias.detach().numpy().copy()
    return out


def platt(
    logits: np.ndarray, correct: np.ndarray, balanced: bool = True, iters: int = 100
) -> tuple[float, float]:
    """Logistic regression of ``correct`` on ``logits`` (Newton steps, deterministic):
    ``(a, b)`` with ``P(correct) = sigmoid(a * logit + b)``. ``balanced`` weights the two
    classes equally, i.e. the map assumes an even prior of correct and wrong places."""
    x = np.asarray(logits, dtype=np.float64).ravel()
    y = np.asarray(correct, dtype=np.float64).ravel()
    sw = np.ones_like(y)
    if balanced:
        sw = np.where(y > 0, 0.5 / max(y.mean(), 1e-12), 0.5 / max(1 - y.mean(), 1e-12))
    X = np.stack([x, np.ones_like(x)], axis=1)
    w = np.array([1.0, 0.0])
    for _ in range(iters):
        p = 0.5 * (1.0 + np.tanh(0.5 * (X @ w)))
        grad = X.T @ (sw * (p - y))
        hess = (X * (sw * p * (1.0 - p))[:, None]).T @ X + 1e-9 * np.eye(2)
        step = np.linalg.solve(hess, grad)
        w = w - step
        if np.abs(step).max() < 1e-12:
            break
    return float(w[0]), float(w[1])


def fit_calibration(model: PriorModel, data: PriorData) -> tuple[float, float]:
    """Platt map fitted on the train-split objects x every annotated room|receptacle pair,
    target "place is correct" (>= 6 of 10 votes, Housekeep's and the benchmark's truth)."""
    from tidyscene.bench.metrics import CORRECT_VOTES

    rows = data.split_rows["train"]
    z = model.logit_matrix(data.e_obj[rows], data.e_room, data.e_rec)
    return platt(z, data.ann.positive_votes[rows] >= CORRECT_VOTES)


def evaluate_split(model: PriorModel, data: PriorData, split: str) -> float:
    rows = data.split_rows[split]
    scores = model.logit_matrix(data.e_obj[rows], data.e_room, data.e_rec)
    return orr_map(data.ann, data.split_objects[split], scores).map


def train(
    data: PriorData,
    cfg: TrainConfig = TrainConfig(),
    progress: Callable[[int, int, float], None] | None = None,
) -> TrainResult:
    """Fit the two towers; keep the epoch with the best val ORR mAP (first one on ties)."""
    import torch

    t0 = time.perf_counter()
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        torch.manual_seed(cfg.seed)
        obj_tower, place_tower = _towers(cfg)
        params = list(obj_tower.parameters()) + list(place_tower.parameters())
        opt = torch.optim.AdamW(params, lr=cfg.lr, weight_decay=cfg.weight_decay)
        tr = data.split_rows["train"]
        e_obj = torch.from_numpy(np.ascontiguousarray(data.e_obj[tr]))
        e_place = torch.from_numpy(np.concatenate([data.e_room, data.e_rec], axis=1))
        target = torch.from_numpy(np.ascontiguousarray(data.vote_frac[tr]))
        best_map, best_epoch, best_arrays = -1.0, 0, None
        for epoch in range(1, cfg.epochs + 1):
            obj_tower.train()
            place_tower.train()
            opt.zero_grad()
            logits = obj_tower(e_obj) @ place_tower(e_place).T
            loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, target)
            loss.backward()
            opt.step()
            if epoch % cfg.eval_every == 0:
                arrays = _export(obj_tower, place_tower)
                val = evaluate_split(PriorModel(_as64(arrays), {}), data, "val")
                if val > best_map:
                    best_map, best_epoch, best_arrays = val, epoch, arrays
                if progress:
                    progress(epoch, cfg.epochs, val)
    finally:
        torch.set_num_threads(threads)
    assert best_arrays is not None
    seconds = time.perf_counter() - t0
    model = PriorModel(_as64(best_arrays), {})
    metrics = {s: round(evaluate_split(model, data, s), 6) for s in ("train", "val", "test")}
    a, b = fit_calibration(model, data)
    best_arrays = {**best_arrays, CALIBRATION: np.array([a, b], dtype=np.float32)}
    config = {"arch": "two-tower-mlp", "embedding": "all-MiniLM-L6-v2", **asdict(cfg)}
    record = {
        "model": config,
        "data": {
            "sha256": data.hashes,
            "train_objects": len(data.split_objects["train"]),
            "val_objects": len(data.split_objects["val"]),
            "test_objects": len(data.split_objects["test"]),
            "excluded_objects": ["guitar"],
            "target": "positive votes / 10 for every (train object, room|receptacle) pair",
            "selection": "epoch with the best val within-room ORR mAP (>= 6 votes)",
        },
        "best_epoch": best_epoch,
        "calibration": {
            "map": "P(correct) = sigmoid(a * logit + b)",
            "a": round(a, 6),
            "b": round(b, 6),
            "fitted_on": "train-split objects x every annotated room|receptacle pair, target "
            ">= 6 of 10 votes, classes weighted equally (balanced Platt)",
        },
        "orr_map": metrics,
        "train_seconds": round(seconds, 1),
        "environment": {
            "torch": torch.__version__,
            "numpy": np.__version__,
            "machine": platform.machine(),
            "python": platform.python_version(),
        },
    }
    return TrainResult(arrays=best_arrays, config=config, record=record)


def _as64(arrays: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    return {k: v.astype(np.float64) for k, v in arrays.items()}
