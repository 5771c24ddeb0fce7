"""The MiniLM vectors that ship with the package: the texts every run of the prior embeds.

Why: on an empty cache a first run used to embed the knowledge table's ~6,300 names and
~1,300 receptacle spellings and the published vocabulary before judging anything (most of a
17 s first run). They are the same for every house, so they are computed once, here, and
shipped (:data:`tidyscene.llm.embeddings.SHIPPED`); a run then computes only its house's own
new texts (its places' phrases, names outside the vocabulary).

What ships (:func:`shipped_texts`): for every knowledge matcher version, the phrases of the
table's object names and aliases, receptacle spellings and rooms; for every published category
(:func:`tidyscene.scene.taxonomy.known_categories`), its phrase, and for the carriables also the
zero-shot question (:func:`tidyscene.prior.texts.query`) the prior asks when it rates the
vocabulary for the grounded explanations.

Rebuild after changing the knowledge table, the additions file, the phrasings or the vocabulary
(``tests/prior/test_shipped_vectors.py`` fails until then)::

    python -m tidyscene.prior.vectors
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from tidyscene.prior.knowledge import MATCHERS, knowledge
from tidyscene.prior.texts import phrase, query


def shipped_texts() -> list[str]:
    """Every text whose vector ships, sorted (module docstring)."""
    from tidyscene.scene.taxonomy import known_categories

    out: set[str] = set()
    for m in MATCHERS:
        kn = knowledge(m)
        out |= {phrase(n) for n in (*kn.names, *kn.rec_kind, *kn.rooms)}
    known = known_categories()
    out |= {phrase(c) for kind in known.values() for c in kind}
    out |= {query(c) for c in known["carriable"]}
    return sorted(out)


def build(path: Path | None = None) -> Path:
    """Compute the shipped texts' vectors with the package's encoder and write them
    (uncompressed: read in milliseconds; random-looking floats hardly compress anyway)."""
    from tidyscene.llm import embeddings

    path = Path(path) if path is not None else embeddings.SHIPPED
    texts = shipped_texts()
    vecs = embeddings.compute(texts)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.stem}.tmp.npz")
    np.savez(tmp, texts=np.array(texts), vectors=vecs.astype(np.float32),
             tag=np.array(embeddings.model_tag()))
    tmp.replace(path)
    return path


def main() -> None:
    path = build(Path(sys.argv[1]) if len(sys.argv) > 1 else None)
    print(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB)")


if __name__ == "__main__":
    main()
