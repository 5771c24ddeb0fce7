"""The placement prior's forward pass in numpy: two small towers over frozen MiniLM embeddings.

``logit(object, room, receptacle) = f(e_object) . g([e_room, e_receptacle]) + b``; the
probability ``sigmoid(logit)`` estimates the fraction of Housekeep annotators who would call the
place correct. Two towers rather than one network over the pair: the place tower runs once per
place and the object tower once per object, so rating every receptacle of a house for every
carriable is one matrix product. Inference needs numpy only (torch is for training).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.special import erf

from tidyscene.errors import InputError

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"
DEFAULT_WEIGHTS = WEIGHTS_DIR / "prior-v1.npz"
#: ``[a, b]`` of the Platt map ``a * logit + b`` (a > 0, so rankings never change).
CALIBRATION = "calibration"
#: Array names, in the order the towers use them.
TOWERS = {
    "obj": ("obj.w1", "obj.b1", "obj.w2", "obj.b2"),
    "place": ("place.w1", "place.b1", "place.w2", "place.b2"),
}


def gelu(x: np.ndarray) -> np.ndarray:
    """Exact (erf) GELU, the one ``torch.nn.GELU()`` uses by default."""
    return 0.5 * x * (1.0 + erf(x / np.sqrt(2.0)))


def _mlp(x: np.ndarray, w1: np.ndarray, b1: np.ndarray, w2: np.ndarray, b2: np.ndarray):
    return gelu(x @ w1.T + b1) @ w2.T + b2


@dataclass(frozen=True)
class PriorModel:
    arrays: dict[str, np.ndarray]
    config: dict

    def object_vectors(self, e_obj: np.ndarray) -> np.ndarray:
        return _mlp(e_obj.astype(np.float64), *(self.arrays[k] for k in TOWERS["obj"]))

    def place_vectors(self, e_room: np.ndarray, e_rec: np.ndarray) -> np.ndarray:
        x = np.concatenate([e_room, e_rec], axis=1).astype(np.float64)
        return _mlp(x, *(self.arrays[k] for k in TOWERS["place"]))

    def calibrate(self, logits: np.ndarray) -> np.ndarray:
        """Monotone map of tower logits to logits of P(place is correct); identity for files
        written before calibration existed."""
        cal = self.arrays.get(CALIBRATION)
        if cal is None:
            return np.asarray(logits, dtype=np.float64)
        return cal[0] * np.asarray(logits, dtype=np.float64) + cal[1]

    def logits(self, e_obj: np.ndarray, e_room: np.ndarray, e_rec: np.ndarray) -> np.ndarray:
        """Row-wise logits for aligned rows (n, 384) each."""
        return np.einsum("nd,nd->n", self.object_vectors(e_obj), self.place_vectors(e_room, e_rec))

    def logit_matrix(self, e_obj: np.ndarray, e_room: np.ndarray, e_rec: np.ndarray):
        """(n_objects, n_places) logits: every object against every (room, receptacle) row."""
        return self.object_vectors(e_obj) @ self.place_vectors(e_room, e_rec).T


def save_model(path: str | Path, arrays: dict[str, np.ndarray], config: dict) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {k: np.asarray(v, dtype=np.float32) for k, v in arrays.items()}
    payload["config_json"] = np.array(json.dumps(config, sort_keys=True))
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, **payload)
    tmp.replace(path)


def load_model(path: str | Path = DEFAULT_WEIGHTS) -> PriorModel:
    file = str(path)
    if not Path(path).exists():
        raise InputError("no such prior weights file (run `tidyscene prior train`)", file=file)
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {k: z[k].astype(np.float64) for k in z.files if k != "config_json"}
            config = json.loads(str(z["config_json"]))
    except (OSError, ValueError, KeyError) as e:
        raise InputError(f"not a prior weights file ({e})", file=file) from None
    missing = [k for t in TOWERS.values() for k in t if k not in arrays]
    if missing:
        raise InputError(f"weights file lacks arrays {missing}", file=file)
    return PriorModel(arrays=arrays, config=config)
