"""The nesting count that guards the JSON parser, counted in chunks (bounded memory)."""

import random

from tidyscene.scene import io


def _reference(text: str) -> int:
    depth = deepest = 0
    for ch in text:
        depth += ch in "[{"
        depth -= ch in "]}"
        deepest = max(deepest, depth)
    return deepest


def test_chunked_count_equals_the_whole_text_count(monkeypatch):
    rng = random.Random(0)
    monkeypatch.setattr(io, "_DEPTH_CHUNK", 7)  # chunk edges everywhere
    for _ in range(200):
        text = "".join(rng.choice('[]{}a," ') for _ in range(rng.randint(0, 60)))
        assert io._bracket_depth(text) == _reference(text), text
    assert io._bracket_depth("[" * 100 + "]" * 100) == 100
