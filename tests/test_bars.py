"""Progress bars are drawn on every terminal, also one that reports no size, never in a pipe."""

import fcntl
import io
import os
import pty
import re
import struct
import sys
import termios

import pytest
from tqdm import tqdm

from tidyscene.bars import FALLBACK_COLUMNS, FALLBACK_LINES, bar_options, terminal_size


def _drawn(stream, master: int | None, monkeypatch) -> str:
    monkeypatch.setattr(sys, "stderr", stream)
    with tqdm(total=3, desc="embedding things", **bar_options()) as bar:
        for _ in range(3):
            bar.update(1)
    stream.flush()
    if master is None:
        return stream.getvalue()
    os.set_blocking(master, False)
    try:
        return os.read(master, 65536).decode("utf-8", "replace")
    except BlockingIOError:
        return ""


@pytest.mark.parametrize("size", [None, (100, 30)])
def test_a_bar_is_drawn_on_a_terminal_with_or_without_a_size(size, monkeypatch):
    monkeypatch.delenv("COLUMNS", raising=False)
    monkeypatch.delenv("LINES", raising=False)
    master, slave = pty.openpty()
    if size is not None:
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", size[1], size[0], 0, 0))
    stream = open(slave, "w", encoding="utf-8", closefd=True)  # noqa: SIM115
    try:
        assert terminal_size(stream) == (size or (0, 0))
        monkeypatch.setattr(sys, "stderr", stream)
        opts = bar_options()
        if size is None:  # tqdm would read 0 columns and 0 lines and draw nothing
            assert (opts["ncols"], opts["nrows"]) == (FALLBACK_COLUMNS, FALLBACK_LINES)
        else:
            assert opts["dynamic_ncols"] and "ncols" not in opts
        text = _drawn(stream, master, monkeypatch)
    finally:
        stream.close()
        os.close(master)
    assert re.search(r"embedding things:\s+\d+%\|.*\| \d/3", text), text  # drawn, with its count


def test_columns_and_lines_from_the_environment_on_a_sizeless_terminal(monkeypatch):
    monkeypatch.setenv("COLUMNS", "132")
    monkeypatch.setenv("LINES", "x")  # unusable: the fallback
    master, slave = pty.openpty()
    with open(slave, "w", encoding="utf-8") as stream:
        monkeypatch.setattr(sys, "stderr", stream)
        opts = bar_options()
    os.close(master)
    assert (opts["ncols"], opts["nrows"]) == (132, FALLBACK_LINES)


def test_no_bar_in_a_pipe(monkeypatch):
    assert _drawn(io.StringIO(), None, monkeypatch) == ""
