"""How categories become the short texts the prior embeds.

Training (Housekeep's ``coffee_table``) and use (a scene graph's ``coffee_table`` or
``Coffee table``) must produce the same phrase, or the frozen embeddings differ and the
learned towers see inputs they were never trained on. The zero-shot term's question and answer
templates are data (``data/phrasings.yaml``).
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

from tidyscene.datafiles import load_yaml_file

_SUFFIX = re.compile(r"[_\s]\d+$")
PHRASINGS_FILE = Path(__file__).resolve().parent / "data" / "phrasings.yaml"


@lru_cache(maxsize=65536)  # pure, and called per request: houses repeat words
def phrase(category: str) -> str:
    """``"bottom_cabinet"`` -> ``"bottom cabinet"``; instance suffixes (``kitchen_0``) dropped."""
    text = _SUFFIX.sub("", str(category).strip())
    return " ".join(text.replace("_", " ").replace("-", " ").lower().split())


@lru_cache(maxsize=1)
def _phrasings() -> dict[str, str]:
    return load_yaml_file(PHRASINGS_FILE)


@lru_cache(maxsize=65536)  # pure, and called per request: houses repeat words
def query(obj: str) -> str:
    """The zero-shot question about an object: ``Where do you keep the coffee mug?``."""
    return _phrasings()["query"].format(object=phrase(obj))


@lru_cache(maxsize=65536)  # pure, and called per request: houses repeat words
def answer(room: str, receptacle: str) -> str:
    """The zero-shot answer naming a place: ``In the kitchen, in the top cabinet.``."""
    return _phrasings()["answer"].format(room=phrase(room), receptacle=phrase(receptacle))
