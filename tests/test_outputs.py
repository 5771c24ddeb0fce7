"""The one writer of output files: checked paths, atomic replacement, inputs never overwritten."""

from __future__ import annotations

import os

import pytest

from tidyscene.errors import InputError
from tidyscene.outputs import atomic_path, check_output, check_outputs, dump_json, save_png


def test_failed_write_keeps_the_old_file_and_leaves_no_temp(tmp_path):
    out = tmp_path / "plan.json"
    out.write_text("old")
    with pytest.raises(RuntimeError), atomic_path(out) as tmp:
        tmp.write_text("half a fi")
        raise RuntimeError("killed mid-write")
    assert out.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]


def test_png_failure_mid_save_keeps_the_previous_picture(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = tmp_path / "p.png"
    out.write_bytes(b"previous picture")

    class Broken:
        def savefig(self, path, **kw):
            with open(path, "wb") as f:
                f.write(b"\x89PNG partial")
            raise OSError(28, "No space left on device")

    with pytest.raises(InputError, match="No space left"):
        save_png(Broken(), out)
    assert out.read_bytes() == b"previous picture"
    fig = plt.figure()
    save_png(fig, tmp_path / "bare")  # no suffix: written exactly there, as PNG
    plt.close(fig)
    assert (tmp_path / "bare").read_bytes()[:4] == b"\x89PNG"
    assert not (tmp_path / "bare.png").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bare", "p.png"]


def test_written_files_get_the_usual_permissions(tmp_path):
    dump_json({"a": 1}, tmp_path / "x.json")
    mode = (tmp_path / "x.json").stat().st_mode & 0o777
    mask = os.umask(0)
    os.umask(mask)
    assert mode == 0o666 & ~mask


def _file(p):
    p.write_text("x")
    return p


@pytest.mark.parametrize(
    ("make", "kind", "words"),
    [
        (lambda t: t, "file", "is a folder"),
        (lambda t: _file(t / "f") / "out.json", "file", "is a file"),
        (lambda t: t / "pic.jpg", "png", ".png"),
        (lambda t: _file(t / "f"), "dir", "not a folder"),
        (lambda t: "", "file", "empty"),
    ],
)
def test_check_output_refuses(tmp_path, make, kind, words):
    with pytest.raises(InputError, match=words):
        check_output(make(tmp_path), "-o", kind)


def test_outputs_never_name_an_input_or_each_other(tmp_path):
    scene = tmp_path / "s.json"
    scene.write_text("{}")
    with pytest.raises(InputError, match="overwrite the input"):
        check_outputs({"-o": (tmp_path / "." / "s.json", "file")}, inputs=[scene])
    with pytest.raises(InputError, match="same file"):
        check_outputs({"-o": (tmp_path / "a", "file"), "--report": (tmp_path / "a", "file")})
    check_outputs({"-o": (tmp_path / "new" / "deeper" / "a.json", "file"),
                   "--plot": (None, "png")}, inputs=[scene])


def test_non_finite_numbers_are_refused_not_written(tmp_path):
    with pytest.raises(InputError, match="cannot write"):
        dump_json({"x": float("nan")}, tmp_path / "x.json")
    assert not (tmp_path / "x.json").exists()


def test_plain_data_is_written_as_json_would_write_it(tmp_path):
    import json

    from tidyscene.outputs import INDENT_MAX_BYTES

    # big enough to be written compact (by pydantic-core), with what JSON text can hold
    row = {"id": "caf\u00e9 \u2028 \x1f", "score": 99.99999979571655, "n": -3, "ok": True,
           "none": None, "tiny": 2.5e-07, "big": 1e16, "list": [], "map": {}}
    data = {"rows": [dict(row, i=i) for i in range(INDENT_MAX_BYTES // 100)]}
    for name, got in (("big", data), ("small", {"rows": data["rows"][:3]})):
        dump_json(got, tmp_path / f"{name}.json", plain=True)
        dump_json(got, tmp_path / f"{name}-json.json")
        text = (tmp_path / f"{name}.json").read_text(encoding="utf-8")
        assert json.loads(text) == got
        assert (text == (tmp_path / f"{name}-json.json").read_text(encoding="utf-8")) == (
            name == "small")  # small: json's indented text; big: 2.5e-07 is spelled 0.00000025
    assert "\n" not in (tmp_path / "big.json").read_text()
    # at the line, json's text decides: pydantic-core's bytes (-2e-7) fit, json's (-2e-07) not
    edge = {"x": [-2e-07] * (INDENT_MAX_BYTES * 2 // 13)}
    dump_json(edge, tmp_path / "edge.json", plain=True)
    dump_json(edge, tmp_path / "edge-json.json")
    assert (tmp_path / "edge.json").read_bytes() == (tmp_path / "edge-json.json").read_bytes()
    assert b"\n" not in (tmp_path / "edge.json").read_bytes()
    # non-finite numbers are refused as on json's path; the words in a text are only words
    with pytest.raises(InputError, match="cannot write"):
        dump_json({"x": [1.0, float("-inf")]}, tmp_path / "inf.json", plain=True)
    assert not (tmp_path / "inf.json").exists()
    dump_json({"name": "NaN Infinity"}, tmp_path / "words.json", plain=True)
    assert json.loads((tmp_path / "words.json").read_text()) == {"name": "NaN Infinity"}


# ---------------------------------------------------------------------------- what is at the path
def test_a_symlink_is_written_through_and_the_target_keeps_its_mode(tmp_path):
    from tidyscene.outputs import write_bytes

    real = tmp_path / "store" / "scene.json"
    real.parent.mkdir()
    real.write_text("old")
    real.chmod(0o600)
    link = tmp_path / "scene.json"
    link.symlink_to(real)
    write_bytes(link, b"new")
    assert link.is_symlink() and real.read_bytes() == b"new"
    assert real.stat().st_mode & 0o777 == 0o600
    assert sorted(p.name for p in real.parent.iterdir()) == ["scene.json"]


def test_a_fifo_is_written_into_and_stays_a_fifo(tmp_path):
    import stat
    import threading

    from tidyscene.outputs import write_bytes

    fifo = tmp_path / "out"
    os.mkfifo(fifo)
    got: list[bytes] = []
    t = threading.Thread(target=lambda: got.append(fifo.read_bytes()), daemon=True)
    t.start()
    write_bytes(fifo, b"every byte")
    t.join(timeout=20)
    assert got == [b"every byte"]
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_descriptor_names_are_written_into(tmp_path):
    from tidyscene.outputs import write_target

    link = tmp_path / "stdout"
    link.symlink_to("/proc/self/fd/1")
    assert write_target(link).straight
    assert not write_target(tmp_path / "x.json").straight


def _bump_many(path: str, n: int) -> None:
    from tidyscene.outputs import locked_update

    for _ in range(n):
        locked_update(path, lambda b: str(int(b or b"0") + 1).encode())


def test_locked_update_loses_no_update_across_processes(tmp_path):
    import multiprocessing

    from tidyscene.outputs import lock_path

    counter = tmp_path / "counter"
    ctx = multiprocessing.get_context("spawn")
    procs = [ctx.Process(target=_bump_many, args=(str(counter), 25)) for _ in range(4)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(timeout=300)
    assert [p.exitcode for p in procs] == [0, 0, 0, 0]
    assert counter.read_text() == "100"
    assert lock_path(counter).name == ".counter.lock"


def test_locked_update_that_raises_changes_nothing(tmp_path):
    from tidyscene.outputs import locked_update

    f = tmp_path / "f"
    f.write_bytes(b"kept")

    def fail(old):
        raise ValueError("no")

    with pytest.raises(ValueError):
        locked_update(f, fail)
    assert f.read_bytes() == b"kept"
    assert locked_update(f, lambda old: None) is None and f.read_bytes() == b"kept"
