"""The segmenter protocol: bring your own open-vocabulary segmentation.

Frames without ``instances.png`` are segmented by a user-supplied object with one method,
``segment(rgb) -> [(mask, label, score), ...]`` (Detic, Grounded-SAM, SAM + CLIP, a
simulator's semantic sensor behind an adapter...). tidyscene ships no weights and downloads
nothing; the command line loads a segmenter as ``--segmenter MODULE:CLASS`` (constructed with
no arguments). Masks of one frame carry no identity across frames: fusion associates them in
3D by label and overlap (see :mod:`tidyscene.perception.merge`).
"""

from __future__ import annotations

import importlib
from typing import Protocol, runtime_checkable

import numpy as np

from tidyscene.errors import InputError

Detection = tuple[np.ndarray, str, float]


@runtime_checkable
class Segmenter(Protocol):
    def segment(self, rgb: np.ndarray) -> list[Detection]:
        """Instance masks of one image.

        ``rgb`` is uint8 (H, W, 3) at the depth image's resolution. Each detection is a
        boolean (H, W) mask, a category label (a word of the house's vocabulary: "mug",
        "table") and a confidence in [0, 1].
        """
        ...


def masks_to_instances(dets: list[Detection], shape: tuple[int, int], min_score: float
                       ) -> tuple[np.ndarray, dict[int, str], int]:
    """Paint detections into a per-frame instance image (ids 1..n), most confident on top.

    Returns the image, the id -> label map and how many detections were dropped (low score,
    empty mask, wrong shape) so the caller can report them.
    """
    inst = np.zeros(shape, dtype=np.int32)
    labels: dict[int, str] = {}
    dropped = 0
    order = sorted(range(len(dets)), key=lambda i: float(dets[i][2]))  # low first, high on top
    for i in order:
        mask, label, score = dets[i]
        m = np.asarray(mask)
        if (m.shape != shape or float(score) < min_score or not str(label).strip()
                or not m.any()):
            dropped += 1
            continue
        inst[m.astype(bool)] = i + 1
        labels[i + 1] = str(label).strip()
    present = set(np.unique(inst).tolist()) - {0}
    dropped += len(set(labels) - present)  # fully covered by more confident masks
    return inst, {k: v for k, v in labels.items() if k in present}, dropped


def load_segmenter(spec: str) -> Segmenter:
    """``"package.module:ClassName"`` -> an instance, with one-line errors for bad specs."""
    mod_name, _, cls_name = spec.partition(":")
    if not mod_name or not cls_name:
        raise InputError(f"--segmenter must be MODULE:CLASS (got {spec!r})")
    try:
        mod = importlib.import_module(mod_name)
    except ImportError as e:
        raise InputError(f"cannot import segmenter module {mod_name!r}: {e}") from None
    cls = getattr(mod, cls_name, None)
    if cls is None:
        raise InputError(f"module {mod_name!r} has no {cls_name!r}")
    seg = cls()
    if not isinstance(seg, Segmenter):
        raise InputError(f"{spec} has no segment(rgb) method")
    return seg
