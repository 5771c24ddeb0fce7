"""The numpy MiniLM gives sentence-transformers' vectors within float rounding."""

import random

import numpy as np
import pytest

from tidyscene.llm import embeddings
from tidyscene.llm.minilm import MiniLM
from tidyscene.prior.texts import answer, phrase, query
from tidyscene.scene.taxonomy import known_categories

pytestmark = pytest.mark.model


def _texts() -> list[str]:
    """A few hundred texts of the kinds the package embeds (names, the zero-shot question and
    answer) and a few that exercise the tokenizer (case, accents, spaces, punctuation, empty,
    longer than the 256 tokens sentence-transformers keeps)."""
    known = known_categories()
    rng = random.Random(0)
    objs = rng.sample(known["carriable"], 250)
    recs = list(known["receptacle"])
    rooms = list(known["room"])
    out = [phrase(c) for c in objs + recs + rooms]
    out += [query(c) for c in objs[:80]]
    out += [answer(rng.choice(rooms), r) for r in recs[:40]]
    out += ["", "  Coffee   MUG  ", "crème brûlée", "Señor's café-au-lait!", "x" * 120,
            "tidy the house", " ".join(["kitchen drawer"] * 200)]
    return out


@pytest.fixture(scope="module")
def both():
    pytest.importorskip("torch")
    st = pytest.importorskip("sentence_transformers")
    texts = _texts()
    ref = st.SentenceTransformer(str(embeddings.model_dir()), device="cpu").encode(
        texts, batch_size=64, normalize_embeddings=True, convert_to_numpy=True,
        show_progress_bar=False)
    return texts, ref, MiniLM(embeddings.model_dir()).encode(texts)


def test_same_vectors_as_sentence_transformers(both):
    texts, ref, got = both
    assert len(texts) > 300
    assert got.shape == ref.shape == (len(texts), embeddings.DIM)
    assert got.dtype == np.float32
    err = np.abs(got - ref).max(axis=1)
    assert err.max() < 2e-6, f"{texts[int(err.argmax())]!r} differs by {err.max():.2e}"
    np.testing.assert_allclose(np.linalg.norm(got, axis=1), 1.0, atol=1e-6)


def test_nearest_neighbours_agree(both):
    """What the judge reads off the vectors: every text's nearest other text is the same."""
    _, ref, got = both
    s_ref, s_got = ref @ ref.T, got @ got.T
    np.fill_diagonal(s_ref, -2)
    np.fill_diagonal(s_got, -2)
    assert np.abs(s_ref - s_got).max() < 4e-6
    top2 = np.sort(s_ref, axis=1)[:, -2:]
    clear = (top2[:, 1] - top2[:, 0]) > 1e-5  # ties within rounding may go either way
    assert (s_ref.argmax(1) == s_got.argmax(1))[clear].all()


def test_order_and_batching_do_not_change_a_vector():
    enc = MiniLM(embeddings.model_dir())
    texts = ["coffee mug", "Where do you keep the coffee mug?", "rug", "a very long " * 20]
    alone = np.stack([enc.encode([t])[0] for t in texts])
    together = enc.encode(texts[::-1], batch_size=3)[::-1]
    np.testing.assert_allclose(alone, together, atol=1e-6)
    assert enc.encode([]).shape == (0, embeddings.DIM)


def test_the_weights_read_in_place_are_load_files():
    """read_safetensors (memory-mapped views) gives safetensors' own load_file arrays."""
    from tidyscene.llm.minilm import read_safetensors

    st = pytest.importorskip("safetensors.numpy")
    path = embeddings.model_dir() / "model.safetensors"
    want, got = st.load_file(str(path)), read_safetensors(path)
    assert sorted(got) == sorted(want)
    for k, v in want.items():
        assert got[k].dtype == v.dtype and got[k].shape == v.shape
        assert np.array_equal(got[k], v)


def test_unpadded_vectors_are_each_texts_own():
    """encode_unpadded: a text's vector is the one it gets alone, whatever it is computed
    with (different sets and orders give the same bits), and encode's within rounding."""
    enc = MiniLM(embeddings.model_dir())
    texts = [answer(r, c) for r in ("bedroom", "kitchen", "home_office")
             for c in ("bed", "table", "bottom_cabinet", "top_cabinet_no_top")]
    texts += ["lamp", "set-top box", "Where do you keep the lamp?", ""]
    alone = np.stack([enc.encode([t])[0] for t in texts])
    assert np.array_equal(enc.encode_unpadded(texts), alone)
    rng = random.Random(1)
    for _ in range(5):
        some = rng.sample(range(len(texts)), 7)
        got = enc.encode_unpadded([texts[i] for i in some], batch_size=3)
        assert np.array_equal(got, alone[some])
    padded = enc.encode(texts)
    assert not np.array_equal(padded, alone)  # padding moves the last bits ...
    np.testing.assert_allclose(padded, alone, atol=1e-6)  # ... and no more
    assert enc.encode_unpadded([]).shape == (0, embeddings.DIM)
