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
