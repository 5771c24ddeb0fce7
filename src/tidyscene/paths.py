"""Where bundled data and per-user state live."""

from __future__ import annotations

import os
from pathlib import Path

#: Benchmark data shipped inside the package (see data/README.md for provenance and licences).
DATA_DIR = Path(__file__).resolve().parent / "data"
HOUSEKEEP_DIR = DATA_DIR / "housekeep"
TIDYBOT_SCENARIOS = DATA_DIR / "tidybot" / "scenarios.yml"
OVMM_CAT_MAP = DATA_DIR / "ovmm" / "home-robot_example_cat_map.json"


def cache_dir() -> Path:
    """The model-reply cache folder: ``$TIDYSCENE_CACHE_DIR`` or ``~/.cache/tidyscene``."""
    env = os.environ.get("TIDYSCENE_CACHE_DIR")
    base = Path(env) if env else Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    return base if env else base / "tidyscene"
