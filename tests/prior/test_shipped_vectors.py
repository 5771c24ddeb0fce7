"""The shipped MiniLM vectors: complete for the current tables, the encoder's own, and what
lets a first run on an empty cache embed only the house's new texts."""

import random
from pathlib import Path

import numpy as np
import pytest

from tidyscene.llm import embeddings
from tidyscene.prior.texts import answer, phrase, query
from tidyscene.prior.vectors import shipped_texts

pytestmark = pytest.mark.model
DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


def _load():
    with np.load(embeddings.SHIPPED, allow_pickle=False) as z:
        return [str(t) for t in z["texts"]], z["vectors"], str(z["tag"])


def test_the_shipped_file_holds_exactly_the_shipped_texts():
    texts, vecs, tag = _load()
    assert tag == embeddings.model_tag()
    want = shipped_texts()
    missing, extra = sorted(set(want) - set(texts)), sorted(set(texts) - set(want))
    assert not missing and not extra, (
        f"{len(missing)} texts missing (e.g. {missing[:3]}), {len(extra)} no longer used "
        f"(e.g. {extra[:3]}): rebuild with `python -m tidyscene.prior.vectors`")
    assert vecs.shape == (len(texts), embeddings.DIM) and vecs.dtype == np.float32


def test_shipped_vectors_are_the_encoders():
    texts, vecs, _ = _load()
    rows = random.Random(0).sample(range(len(texts)), 200)
    got = embeddings.compute([texts[i] for i in rows])
    np.testing.assert_allclose(got, vecs[rows], atol=2e-6)


def test_a_first_run_embeds_only_the_house_s_own_texts(tmp_path, monkeypatch):
    """rank and the grounded explanations of the demo house on an empty cache, in a fresh
    memo: every text the model computes names one of the house's categories."""
    from tidyscene.aeg.explain import Grounding, vocabulary_for
    from tidyscene.aeg.rank import rank
    from tidyscene.prior.judge import PriorJudge
    from tidyscene.scene.io import load_scene

    monkeypatch.setenv("TIDYSCENE_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(embeddings, "_memo", {})
    computed: list[str] = []
    real = embeddings._encoder()

    class Counting:
        def encode(self, texts, batch_size=64):
            computed.extend(texts)
            return real.encode(texts, batch_size)

    monkeypatch.setattr(embeddings, "_encoder", lambda: Counting())
    g = load_scene(DEMO)
    judge = PriorJudge()
    assert rank(g, judge, 50.0)
    vocab, words = vocabulary_for(judge)
    grounding = Grounding(g, judge, vocabulary=vocab, vocabulary_words=words)
    assert any(grounding.typical(r) for r in g.receptacles)
    rooms = {r.id: r.category for r in g.rooms}
    house = {phrase(o.category) for o in g.objects} | {phrase(c) for c in rooms.values()}
    house |= {query(o.category) for o in g.objects}
    house |= {answer(rooms.get(o.room, o.room or "house"), o.category) for o in g.objects}
    assert computed, "nothing was computed: the house's places are new texts"
    assert set(computed) <= house, sorted(set(computed) - house)[:5]
    assert len(computed) < 0.1 * len(shipped_texts())
