"""The placement prior's forward pass in numpy: small towers over frozen MiniLM embeddings.

``tower(object, room, receptacle) = f(e_object) . g([e_room, e_receptacle])``; ``sigmoid`` of it
estimates the fraction of Housekeep annotators who would call the place correct. Two towers
rather than one network over the pair: the place tower runs once per place and the object tower
once per object, so rating every receptacle of a house for every carriable is one matrix
product. Inference needs numpy only (torch is for training).

A weights file holds an *ensemble* (members ``m0.``, ``m1.``, ... each a pair of towers; the
tower logit is the members' mean, computed as one dot product of concatenated vectors; a file
with one unprefixed pair loads too) and a *blend* with a zero-shot term: ``score = (tower -
t_mu) / t_sd + w * (cos - c_mu) / c_sd``, where ``cos`` is the MiniLM cosine of "Where do you
keep the OBJECT?" and "In the ROOM, in the RECEPTACLE." (:mod:`tidyscene.prior.texts`). A
*knowledge* term follows: ``score += w_k * gate(nn) * K``, where ``K`` in [0, 1] is the
household knowledge table's credit for the place (:mod:`tidyscene.prior.knowledge`) and
``gate(nn) = clip((g_hi - nn) / (g_hi - g_lo), 0, 1)`` of ``nn``, the object's largest MiniLM
cosine to a train object (stored in the file): the table leads where the annotations have seen
nothing like the object. ``knowledge`` holds three to six numbers: ``[w_k, g_lo, g_hi]``; a
fourth, ``open``, the table match strength from which the gate is fully open however close a
train object is ("oat milk" is within cosine 0.61 of a train object, and with the term shut the
towers put it on a garage shelf; 1 means exact names and aliases only, the default file's is
0.7); a fifth, ``other_room``, the credit factor of the right receptacle kind in another room
(the table's constant 0.5 when absent; the default file's is 0); a sixth, the knowledge matcher
version the file was trained with (1 when absent; version 2 is head-aware,
:mod:`tidyscene.prior.knowledge`). The calibration then maps ``score`` to the logit of
P(correct). Files without the blend or the knowledge term load unchanged. docs/history.md
records which file version added which part and why.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tidyscene.errors import InputError
from tidyscene.special import erf

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"
DEFAULT_WEIGHTS = WEIGHTS_DIR / "prior-v8.npz"
#: ``[a, b]`` of the Platt map ``a * logit + b`` (a > 0, so rankings never change).
CALIBRATION = "calibration"
#: ``[t_mu, t_sd, w, c_mu, c_sd]`` of the zero-shot blend (module docstring).
BLEND = "blend"
#: ``[w_k, g_lo, g_hi]``, ``[w_k, g_lo, g_hi, exact]``, ``[w_k, g_lo, g_hi, exact,
#: other_room]`` or ``[..., other_room, matcher]`` of the knowledge term (module docstring).
KNOWLEDGE = "knowledge"
#: ``other_room`` of files that store none: the table's constant when they were trained
#: (:data:`tidyscene.prior.knowledge.OTHER_ROOM`; a test keeps the two equal).
LEGACY_OTHER_ROOM = 0.5
#: (n_train_objects, 384) MiniLM vectors of the train objects' phrases (the gate's ``nn``).
KNOWLEDGE_TRAIN = "knowledge.train_obj"
#: Array names (after a member's prefix), in the order the towers use them.
TOWERS = {
    "obj": ("obj.w1", "obj.b1", "obj.w2", "obj.b2"),
    "place": ("place.w1", "place.b1", "place.w2", "place.b2"),
}


def gelu(x: np.ndarray) -> np.ndarray:
    """Exact (erf) GELU, the one ``torch.nn.GELU()`` uses by default."""
    return 0.5 * x * (1.0 + erf(x / np.sqrt(2.0)))


def _mlp(x: np.ndarray, w1: np.ndarray, b1: np.ndarray, w2: np.ndarray, b2: np.ndarray):
    return gelu(x @ w1.T + b1) @ w2.T + b2


def gate(nn: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """``clip((hi - nn) / (hi - lo), 0, 1)``: how far an object is from every train object."""
    return np.clip((hi - np.asarray(nn, dtype=np.float64)) / (hi - lo), 0.0, 1.0)


def member_prefixes(arrays: dict[str, np.ndarray]) -> list[str]:
    """``[""]`` for a v1 file, ``["m0.", "m1.", ...]`` for an ensemble."""
    tail = TOWERS["obj"][0]
    return sorted(k[: -len(tail)] for k in arrays if k.endswith(tail))


@dataclass(frozen=True)
class PriorModel:
    arrays: dict[str, np.ndarray]
    config: dict

    @property
    def members(self) -> list[str]:
        return member_prefixes(self.arrays)

    @property
    def uses_zeroshot(self) -> bool:
        b = self.arrays.get(BLEND)
        return b is not None and float(b[2]) != 0.0

    @property
    def uses_knowledge(self) -> bool:
        k = self.arrays.get(KNOWLEDGE)
        return k is not None and float(k[0]) != 0.0

    @property
    def knowledge_exact(self) -> bool:
        """Whether a table match opens the gate (:attr:`knowledge_open` above 0)."""
        return self.knowledge_open > 0.0

    @property
    def knowledge_open(self) -> float:
        """The table's match strength from which the gate opens whatever train object is near
        (the fourth number of ``knowledge``): 1, where only an exact name or alias reaches it;
        0 (or no fourth number): never."""
        k = self.arrays.get(KNOWLEDGE)
        return float(k[3]) if k is not None and len(k) > 3 else 0.0

    @property
    def knowledge_other_room(self) -> float:
        """Credit factor of the right receptacle kind in another room (the fifth number of
        ``knowledge``; :data:`LEGACY_OTHER_ROOM` when absent)."""
        k = self.arrays.get(KNOWLEDGE)
        return float(k[4]) if k is not None and len(k) > 4 else LEGACY_OTHER_ROOM

    @property
    def knowledge_matcher(self) -> int:
        """The knowledge matcher version the file was trained with (a sixth number of
        ``knowledge``; 1 when absent; :mod:`tidyscene.prior.knowledge`)."""
        k = self.arrays.get(KNOWLEDGE)
        return int(round(float(k[5]))) if k is not None and len(k) > 5 else 1

    @property
    def knowledge_reading(self) -> int:
        """How the judge reads the table for this file: a matcher-1 file (prior-v8) through
        reading 4, matcher 1 for the names its weights were trained on and matcher 3 for every
        other name (:mod:`tidyscene.prior.reading`); a file of another matcher by its own."""
        m = self.knowledge_matcher
        return 4 if m == 1 else m

    def knowledge_gate(self, e_obj: np.ndarray, exact: np.ndarray | None = None) -> np.ndarray:
        """Per object: 1 where no train object is similar (cosine <= g_lo), 0 from g_hi up; with
        :attr:`knowledge_exact`, also 1 where ``exact`` (the table matches the object at least
        :attr:`knowledge_open` strongly: :meth:`tidyscene.prior.knowledge.Knowledge.opens`)."""
        lo, hi = (float(x) for x in self.arrays[KNOWLEDGE][1:3])
        nn = (np.asarray(e_obj, dtype=np.float64) @ self.arrays[KNOWLEDGE_TRAIN].T).max(axis=1)
        g = gate(nn, lo, hi)
        if self.knowledge_exact:
            if exact is None:
                raise ValueError("this prior's gate opens on exact table matches: flags needed")
            g = np.maximum(g, np.asarray(exact, dtype=np.float64))
        return g

    def add_knowledge(self, score: np.ndarray, k: np.ndarray, gate_: np.ndarray) -> np.ndarray:
        """``score + w_k * gate * K`` (``gate`` broadcasts against ``K``)."""
        return np.asarray(score, dtype=np.float64) + float(self.arrays[KNOWLEDGE][0]) * gate_ * k

    def object_vectors(self, e_obj: np.ndarray) -> np.ndarray:
        """Members' object vectors side by side, scaled by 1/K (so a dot product with
        :meth:`place_vectors` is the members' mean logit)."""
        x = e_obj.astype(np.float64)
        ms = self.members
        parts = [_mlp(x, *(self.arrays[p + k] for k in TOWERS["obj"])) for p in ms]
        return np.concatenate(parts, axis=1) / len(ms)

    def place_vectors(self, e_room: np.ndarray, e_rec: np.ndarray) -> np.ndarray:
        x = np.concatenate([e_room, e_rec], axis=1).astype(np.float64)
        parts = [_mlp(x, *(self.arrays[p + k] for k in TOWERS["place"])) for p in self.members]
        return np.concatenate(parts, axis=1)

    def blend(self, tower: np.ndarray, cos: np.ndarray | None) -> np.ndarray:
        """Tower logits combined with the zero-shot cosines (identity without a blend)."""
        b = self.arrays.get(BLEND)
        tower = np.asarray(tower, dtype=np.float64)
        if b is None:
            return tower
        out = (tower - b[0]) / b[1]
        if float(b[2]) != 0.0:
            if cos is None:
                raise ValueError("this prior blends a zero-shot term: cosines are needed")
            out = out + b[2] * (np.asarray(cos, dtype=np.float64) - b[3]) / b[4]
        return out

    def calibrate(self, logits: np.ndarray) -> np.ndarray:
        """Monotone map of blended scores to logits of P(place is correct); identity for files
        written before calibration existed."""
        cal = self.arrays.get(CALIBRATION)
        if cal is None:
            return np.asarray(logits, dtype=np.float64)
        return cal[0] * np.asarray(logits, dtype=np.float64) + cal[1]

    def tower_matrix(self, e_obj: np.ndarray, e_room: np.ndarray, e_rec: np.ndarray):
        """(n_objects, n_places) tower logits: every object against every (room, rec) row."""
        return self.object_vectors(e_obj) @ self.place_vectors(e_room, e_rec).T

    def logit_matrix(
        self,
        e_obj: np.ndarray,
        e_room: np.ndarray,
        e_rec: np.ndarray,
        cos: np.ndarray | None = None,
        know: np.ndarray | None = None,
        exact: np.ndarray | None = None,
    ) -> np.ndarray:
        """(n_objects, n_places) blended scores (before calibration); ``cos`` is the
        (n_objects, n_places) zero-shot cosine matrix, needed when the model blends one;
        ``know`` the knowledge credits ``K`` of the same shape, needed when it uses them;
        ``exact`` per object, whether the table matches it at least :attr:`knowledge_open`
        strongly."""
        out = self.blend(self.tower_matrix(e_obj, e_room, e_rec), cos)
        if self.uses_knowledge:
            if know is None:
                raise ValueError("this prior adds a knowledge term: credits are needed")
            out = self.add_knowledge(out, know, self.knowledge_gate(e_obj, exact)[:, None])
        return out


def save_model(path: str | Path, arrays: dict[str, np.ndarray], config: dict) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {k: np.asarray(v, dtype=np.float32) for k, v in arrays.items()}
    payload["config_json"] = np.array(json.dumps(config, sort_keys=True))
    tmp = path.with_name(path.name + ".tmp.npz")
    # stored, not deflated: the weights are float32 noise (deflate saves 7 %), and every
    # process that loads the prior would inflate the 7.4 MB again (0.05-0.1 s of each run)
    np.savez(tmp, **payload)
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
    prefixes = member_prefixes(arrays) or [""]
    missing = [p + k for p in prefixes for t in TOWERS.values() for k in t if p + k not in arrays]
    if missing:
        raise InputError(f"weights file lacks arrays {missing}", file=file)
    return PriorModel(arrays=arrays, config=config)
