"""How categories become the short phrases the prior embeds.

Training (Housekeep's ``coffee_table``) and use (a scene graph's ``coffee_table`` or
``Coffee table``) must produce the same phrase, or the frozen embeddings differ and the
learned towers see inputs they were never trained on.
"""

from __future__ import annotations

import re

_SUFFIX = re.compile(r"[_\s]\d+$")


def phrase(category: str) -> str:
    """``"bottom_cabinet"`` -> ``"bottom cabinet"``; instance suffixes (``kitchen_0``) dropped."""
    text = _SUFFIX.sub("", str(category).strip())
    return " ".join(text.replace("_", " ").replace("-", " ").lower().split())
