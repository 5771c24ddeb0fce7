"""The vector cache's storage: compact, merged under a lock, read back exactly."""

import numpy as np

from tidyscene.llm import vectors

DIM = 4


def _vec(i: int) -> np.ndarray:
    return np.full(DIM, float(i), np.float32)


def test_a_long_text_costs_its_own_bytes_not_every_texts(tmp_path):
    f = tmp_path / "unit-0123abcd.npz"
    texts = {f"name {i}": _vec(i) for i in range(1000)}
    texts["x" * 100_000] = _vec(-1)
    vectors.add(f, texts, DIM)
    # a string array would pad all 1001 texts to 100,000 characters: 400 MB
    assert f.stat().st_size < 200_000
    got, vecs = vectors.read(f, DIM)
    assert got == list(texts) and np.array_equal(vecs[5], _vec(5))


def test_adding_merges_with_what_another_writer_kept(tmp_path):
    f = tmp_path / "unit-0123abcd.npz"
    vectors.add(f, {"kitchen": _vec(1)}, DIM)
    vectors.add(f, {"garage": _vec(2), "kitchen": _vec(9)}, DIM)  # kitchen kept as it was
    got, vecs = vectors.read(f, DIM)
    assert got == ["kitchen", "garage"] and vecs[0][0] == 1.0
    assert vectors.stats(tmp_path) == {"folder": str(tmp_path), "files": 1, "texts": 2,
                                       "bytes": f.stat().st_size}
    assert vectors.clear(tmp_path) == 1 and not f.exists()


def test_an_unusable_folder_is_said_once(tmp_path, capsys):
    (tmp_path / "afile").write_text("x")
    f = tmp_path / "afile" / "cache" / "unit-0123abcd.npz"
    vectors._warned.clear()
    vectors.add(f, {"a": _vec(1)}, DIM)
    vectors.add(f, {"b": _vec(2)}, DIM)
    err = capsys.readouterr().err
    assert err.count("cannot be used") == 1 and "TIDYSCENE_CACHE_DIR" in err


def _same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(
        a[k].dtype == b[k].dtype and a[k].shape == b[k].shape and np.array_equal(a[k], b[k])
        for k in a)


def test_read_npz_reads_stored_members_with_np_load_s_values(tmp_path):
    rng = np.random.default_rng(0)
    arrays = {"vectors": rng.standard_normal((50, 7)).astype(np.float32),
              "texts": np.array(["kitchen", "bed", "x" * 30, ""]), "tag": np.array("model 1"),
              "fortran": np.asfortranarray(rng.standard_normal((3, 5))),
              "empty": np.zeros((0, 4), np.int64), "ids": np.arange(11, dtype=">i4")}
    f = tmp_path / "a.npz"
    np.savez(f, **arrays)
    got = vectors.read_npz(f)
    with np.load(f) as z:
        assert _same(got, {k: z[k] for k in z.files})
    assert all(a.flags.aligned for a in got.values())
    assert str(got["tag"]) == "model 1" and got["texts"].tolist()[2] == "x" * 30


def test_read_npz_reads_a_deflated_file_with_np_load(tmp_path):
    f = tmp_path / "c.npz"
    np.savez_compressed(f, v=np.arange(12.0).reshape(3, 4))
    got = vectors.read_npz(f)
    assert np.array_equal(got["v"], np.arange(12.0).reshape(3, 4))


def test_read_npz_gives_the_shipped_vectors_as_np_load_does():
    from tidyscene.llm.embeddings import SHIPPED, _shipped

    with np.load(SHIPPED) as z:
        want = {k: z[k] for k in z.files}
    assert _same(vectors.read_npz(SHIPPED), want)
    rows, vecs = _shipped()
    assert rows == {str(t): i for i, t in enumerate(want["texts"])}
    assert np.array_equal(vecs, want["vectors"])
