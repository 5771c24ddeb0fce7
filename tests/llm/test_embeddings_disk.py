"""Embeddings kept on disk: a later process reads them back and need not load MiniLM."""

import numpy as np
import pytest

from tidyscene.llm import embeddings, vectors

pytestmark = pytest.mark.model


@pytest.fixture()
def fresh(tmp_path, monkeypatch):
    """An empty cache folder and an empty per-process memo (a new process, as far as the
    module can tell)."""
    monkeypatch.setenv("TIDYSCENE_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(embeddings, "_memo", {})
    return tmp_path


def _no_model(monkeypatch):
    def fail():
        raise AssertionError("the model was loaded")

    monkeypatch.setattr(embeddings, "_encoder", fail)


def test_a_later_process_reads_them_back_without_the_model(fresh, monkeypatch):
    texts = ["my grandmother's coffee mug", "Where do you keep the grandmother's coffee mug?"]
    with embeddings.kept_on_disk("unit"):
        first = embeddings.embed(texts)
    [file] = fresh.glob("unit-*.npz")
    monkeypatch.setattr(embeddings, "_memo", {})
    _no_model(monkeypatch)
    with embeddings.kept_on_disk("unit"):
        again = embeddings.embed(texts)
    assert np.array_equal(first, again)
    before = file.stat().st_mtime_ns
    with embeddings.kept_on_disk("unit"):
        embeddings.embed(texts[:1])
    assert file.stat().st_mtime_ns == before  # nothing new: not rewritten


def test_new_texts_are_added_and_nested_blocks_keep_their_own(fresh, monkeypatch):
    with embeddings.kept_on_disk("outer"):
        embeddings.embed(["the kitchen of mine"])
        with embeddings.kept_on_disk("inner"):
            embeddings.embed(["the bathroom of mine"])
        embeddings.embed(["the bedroom of mine"])
    with embeddings.kept_on_disk("outer"):
        embeddings.embed(["the kitchen of mine", "the garage of mine"])

    def texts(name):
        [f] = fresh.glob(f"{name}-*.npz")
        return vectors.read(f, embeddings.DIM)[0]

    assert texts("outer") == ["the kitchen of mine", "the bedroom of mine", "the garage of mine"]
    assert texts("inner") == ["the bathroom of mine"]


def test_a_damaged_file_is_ignored_and_rewritten(fresh):
    with embeddings.kept_on_disk("unit"):
        good = embeddings.embed(["the sofa of mine"])
    [file] = fresh.glob("unit-*.npz")
    file.write_bytes(b"not a numpy file")
    embeddings._memo.clear()
    with embeddings.kept_on_disk("unit"):
        assert np.array_equal(embeddings.embed(["the sofa of mine"]), good)
    assert vectors.read(file, embeddings.DIM)[0] == ["the sofa of mine"]


def test_shipped_texts_come_from_the_package_and_are_not_kept(fresh, monkeypatch):
    """A shipped text (a knowledge table name) is read from the package's file, never computed
    nor copied into the cache."""
    assert embeddings.shipped("coffee mug")
    _no_model(monkeypatch)
    with embeddings.kept_on_disk("unit", ["coffee mug"]):
        v = embeddings.embed(["coffee mug"])
    assert v.shape == (1, embeddings.DIM) and abs(float(v[0] @ v[0]) - 1) < 1e-5
    assert not list(fresh.glob("unit-*.npz"))


def test_a_fixed_list_is_written_even_when_already_in_memory(fresh):
    # in this process's memo, outside any block
    first = embeddings.embed(["the lamp of mine", "the rug of mine"])
    got = embeddings.embed_kept("table", ["the lamp of mine", "the rug of mine"])
    assert np.array_equal(got, first)
    [f] = fresh.glob("table-*.npz")
    assert vectors.read(f, embeddings.DIM)[0] == ["the lamp of mine", "the rug of mine"]


def test_prepare_computes_a_set_once_per_folder_and_as_each_text_alone(fresh, tmp_path,
                                                                       monkeypatch):
    """prepare: a second process with the sharing folder reads the vectors the first
    computed (no model), bit for bit what it would compute itself; texts it lacks are
    computed and left there too."""
    share = tmp_path / "share"
    share.mkdir()
    texts = ["In the den of mine, in the bed of mine.", "sofa of mine in the den of mine",
             "lamp"]  # the last one ships with the package
    assert embeddings.prepare(texts, share) == 2
    first = embeddings.embed(texts)
    alone = np.stack([embeddings.compute([t])[0] for t in texts[:2]])
    assert np.array_equal(first[:2], alone)
    assert embeddings.prepare(texts, share) == 0  # in the memo
    monkeypatch.setattr(embeddings, "_memo", {})
    real = embeddings._encoder()
    _no_model(monkeypatch)
    assert embeddings.prepare(texts, share) == 0  # read from the folder
    assert np.array_equal(embeddings.embed(texts), first)
    monkeypatch.setattr(embeddings, "_memo", {})
    monkeypatch.setattr(embeddings, "_encoder", lambda: real)
    more = [*texts, "rug of mine in the den of mine"]
    assert embeddings.prepare(more, share) == 1  # only the new one
    assert len(list(share.glob("prepared-*.npz"))) == 2
    assert embeddings.prepare(["a chair of mine"], tmp_path / "gone") == 1  # unwritable
