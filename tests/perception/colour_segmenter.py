"""A tiny real segmenter for the synthetic renders: colour thresholds + connected components.

It exists to drive the pipeline's segmenter path (frames without instances.png) with
something that actually looks at pixels, the way a user's Detic or SAM + CLIP adapter would.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from synth import COLOURS

CATEGORIES = ("table", "shelf", "counter", "mug", "book", "laptop")


class ColourSegmenter:
    def segment(self, rgb: np.ndarray) -> list[tuple[np.ndarray, str, float]]:
        px = rgb.astype(np.float64)
        s = px.sum(-1, keepdims=True)
        chroma = px / np.maximum(s, 1)
        out = []
        for cat in CATEGORIES:
            ref = np.asarray(COLOURS[cat], float)
            rchroma = ref / ref.sum()
            bright = s[..., 0] / ref.sum()
            m = (np.abs(chroma - rchroma).max(-1) < 0.02) & (bright > 0.55) & (bright < 1.05)
            lab, n = ndimage.label(m)
            for k in range(1, n + 1):
                mask = lab == k
                if mask.sum() >= 3:
                    out.append((mask, cat, 0.9))
        return out
