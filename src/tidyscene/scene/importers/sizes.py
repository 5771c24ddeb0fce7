"""Per-category size priors for sources that give positions only (Housekeep, TidyBot).

Rough household dimensions in metres (x, y, z = width, depth, height), chosen by eye from
common furniture and product sizes; they only have to be good enough for ``near`` and for
drawing a floor plan. Lookup uses the normalised category, then its head noun (last word),
then a default. Every box built from here says so in ``Box.source``.
"""

from __future__ import annotations

from tidyscene.scene.taxonomy import normalise

#: Full (x, y, z) extents of receptacles and fixtures.
FURNITURE: dict[str, tuple[float, float, float]] = {
    "table": (1.4, 0.9, 0.75), "coffee_table": (1.1, 0.6, 0.45), "console_table": (1.2, 0.4, 0.8),
    "counter": (1.5, 0.6, 0.9), "bottom_cabinet": (0.6, 0.6, 0.9), "top_cabinet": (0.6, 0.35, 0.7),
    "cabinet": (0.8, 0.5, 1.0), "shelf": (0.8, 0.35, 1.5), "shelves": (0.8, 0.35, 1.5),
    "bed": (1.6, 2.0, 0.6), "sofa": (2.0, 0.9, 0.85), "couch": (2.0, 0.9, 0.85),
    "sofa_chair": (0.9, 0.9, 0.85), "chair": (0.5, 0.5, 0.9), "office_chair": (0.6, 0.6, 1.0),
    "stool": (0.4, 0.4, 0.6), "bench": (1.2, 0.4, 0.45), "chest": (1.0, 0.5, 0.8),
    "basket": (0.4, 0.3, 0.3), "bathtub": (1.7, 0.8, 0.6), "sink": (0.6, 0.5, 0.9),
    "toilet": (0.4, 0.65, 0.8), "fridge": (0.8, 0.75, 1.8), "dishwasher": (0.6, 0.6, 0.85),
    "oven": (0.6, 0.6, 0.9), "stove": (0.75, 0.65, 0.9), "range_hood": (0.8, 0.5, 0.4),
    "washer": (0.6, 0.6, 0.85), "dryer": (0.6, 0.6, 0.85), "carpet": (1.6, 2.2, 0.02),
    "trash_can": (0.3, 0.3, 0.45), "towel_rack": (0.6, 0.1, 0.1), "shower": (0.9, 0.9, 2.0),
    "door": (0.9, 0.1, 2.0), "window": (1.2, 0.12, 1.2), "mirror": (0.8, 0.05, 1.0),
    "picture": (0.6, 0.03, 0.5), "plant": (0.45, 0.45, 0.9), "floor_lamp": (0.35, 0.35, 1.6),
    "heater": (0.8, 0.12, 0.6), "monitor": (0.55, 0.2, 0.4), "standing_tv": (1.2, 0.3, 0.8),
    "wall_mounted_tv": (1.2, 0.08, 0.7), "guitar": (0.4, 0.15, 1.0), "treadmill": (0.8, 1.8, 1.3),
}
DEFAULT_FURNITURE = (0.8, 0.6, 0.8)

#: Full extents of carriable things (by name, then head noun).
CARRIABLE: dict[str, tuple[float, float, float]] = {
    "plate": (0.22, 0.22, 0.03), "saucer": (0.15, 0.15, 0.02), "bowl": (0.16, 0.16, 0.07),
    "cup": (0.09, 0.09, 0.1), "mug": (0.09, 0.09, 0.1), "glass": (0.08, 0.08, 0.12),
    "bottle": (0.08, 0.08, 0.25), "can": (0.07, 0.07, 0.12), "book": (0.16, 0.24, 0.03),
    "box": (0.2, 0.15, 0.1), "pan": (0.3, 0.3, 0.06), "pot": (0.25, 0.25, 0.15),
    "lid": (0.25, 0.25, 0.03), "lamp": (0.25, 0.25, 0.45), "vase": (0.12, 0.12, 0.3),
    "towel": (0.4, 0.3, 0.05), "sheet": (0.5, 0.4, 0.08), "pillow": (0.5, 0.35, 0.15),
    "cushion": (0.45, 0.45, 0.15), "shoe": (0.3, 0.12, 0.12), "laptop": (0.35, 0.25, 0.03),
    "speaker": (0.12, 0.12, 0.2), "clock": (0.25, 0.06, 0.25), "candle": (0.07, 0.07, 0.1),
    "toy": (0.15, 0.1, 0.15), "figure": (0.08, 0.06, 0.18), "ball": (0.2, 0.2, 0.2),
    "kettle": (0.2, 0.16, 0.25), "coffeemaker": (0.25, 0.3, 0.35), "toaster": (0.3, 0.18, 0.2),
    "plant": (0.2, 0.2, 0.35), "backpack": (0.3, 0.2, 0.45), "bag": (0.35, 0.15, 0.3),
}
DEFAULT_CARRIABLE = (0.15, 0.15, 0.15)


def _lookup(table: dict[str, tuple[float, float, float]], category: str,
            default: tuple[float, float, float]) -> tuple[tuple[float, float, float], str]:
    c = normalise(category)
    if c in table:
        return table[c], f"category {c!r}"
    head = c.rsplit("_", 1)[-1]
    if head in table:
        return table[head], f"head noun {head!r}"
    return default, "default size"


def furniture_size(category: str) -> tuple[tuple[float, float, float], str]:
    """(extent, how it was chosen)."""
    return _lookup(FURNITURE, category, DEFAULT_FURNITURE)


def carriable_size(category: str) -> tuple[tuple[float, float, float], str]:
    return _lookup(CARRIABLE, category, DEFAULT_CARRIABLE)
