"""What is at an output path is respected, and parallel updates are all kept: the console script.

Special files are made here, in the test's own folder (FIFOs, symlinks, a device node where the
test may make one), never the system's ``/dev`` entries.
"""

from __future__ import annotations

import json
import os
import stat
import subprocess
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from hostile import EXAMPLE, EXE, env_for, run_process

pytestmark = pytest.mark.timeout(600)


def _scene(d: Path, name: str = "scene.json") -> Path:
    p = d / name
    p.write_bytes(EXAMPLE.read_bytes())
    return p


def _carriables(scene: Path) -> list[str]:
    data = json.loads(scene.read_text(encoding="utf-8"))
    return [o["id"] for o in data["objects"] if o["type"] == "carriable"]


def _corrections(scene: Path) -> dict[str, str]:
    data = json.loads(scene.read_text(encoding="utf-8"))
    ex = (data.get("preferences") or {}).get("examples", [])
    return {e["object_id"]: e["receptacle"] for e in ex if e.get("source") == "correction"}


def _no_temp_files(d: Path) -> None:
    assert not [p.name for p in d.iterdir() if p.name.endswith(".tmp")]


class FifoReader:
    """Reads a FIFO in a thread, as ``cat fifo`` would; a hard link to the FIFO lets the test
    end a reader whose writer never came (the path itself may have been replaced)."""

    def __init__(self, fifo: Path):
        self.fifo = fifo
        self.spare = fifo.with_name(fifo.name + ".spare")
        os.mkfifo(fifo)
        os.link(fifo, self.spare)
        self.data = b""
        self.thread = threading.Thread(target=self._read, daemon=True)
        self.thread.start()

    def _read(self) -> None:
        with open(self.spare, "rb") as f:
            self.data = f.read()

    def finish(self) -> bytes:
        self.thread.join(timeout=20)
        if self.thread.is_alive():  # nobody wrote: give the reader its end of file
            os.close(os.open(self.spare, os.O_WRONLY | os.O_NONBLOCK))
            self.thread.join(timeout=20)
        return self.data


def test_fifo_output_gets_every_byte_and_stays_a_fifo(tmp_path):
    s = _scene(tmp_path)
    reader = FifoReader(tmp_path / "out.fifo")
    r = run_process(["graph", "relate", s, "-o", reader.fifo], env_for(tmp_path), tmp_path)
    got = reader.finish()
    assert r.code == 0, r.err
    assert stat.S_ISFIFO(os.lstat(reader.fifo).st_mode), "the FIFO was replaced"
    assert json.loads(got)["format"] == "tidyscene.scene"
    _no_temp_files(tmp_path)


def test_fifo_reader_sees_the_end_when_the_command_fails(tmp_path):
    s = tmp_path / "scene.json"
    data = json.loads(EXAMPLE.read_text())
    data["version"] = 99
    s.write_text(json.dumps(data))
    reader = FifoReader(tmp_path / "out.fifo")
    r = run_process(["graph", "relate", s, "-o", reader.fifo], env_for(tmp_path), tmp_path)
    assert r.code == 2 and "Traceback" not in r.err, r.err
    assert reader.finish() == b""
    assert stat.S_ISFIFO(os.lstat(reader.fifo).st_mode)


def test_symlink_output_updates_its_target_and_stays_a_link(tmp_path):
    s = _scene(tmp_path)
    (tmp_path / "real").mkdir()
    target = tmp_path / "real" / "related.json"
    target.write_text("old")
    target.chmod(0o600)
    link = tmp_path / "related.json"
    link.symlink_to(target)
    r = run_process(["graph", "relate", s, "-o", link], env_for(tmp_path), tmp_path)
    assert r.code == 0, r.err
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert json.loads(target.read_text())["format"] == "tidyscene.scene"
    assert stat.S_IMODE(target.stat().st_mode) == 0o600
    _no_temp_files(tmp_path)
    _no_temp_files(tmp_path / "real")


def test_descriptor_output_is_written_into_not_replaced(tmp_path):
    """``-o /dev/stdout`` is a link into /proc; this link in the test's folder is the same."""
    s = _scene(tmp_path)
    link = tmp_path / "stdout"
    link.symlink_to("/proc/self/fd/1")
    r = run_process(["graph", "relate", s, "-o", link], env_for(tmp_path), tmp_path)
    assert r.code == 0, r.err
    assert link.is_symlink() and os.readlink(link) == "/proc/self/fd/1"
    text = r.out
    doc, end = json.JSONDecoder().raw_decode(text)
    assert doc["format"] == "tidyscene.scene"
    assert "wrote" in text[end:]  # the command's own summary follows on the same stream
    _no_temp_files(tmp_path)


def test_stdout_redirected_to_a_file_is_written_into_not_replaced(tmp_path):
    """``tidyscene ... -o /dev/stdout > out.txt``: the shell's file gets the scene and the
    summary after it; renaming over it would cut the redirection off from the file."""
    s = _scene(tmp_path)
    link = tmp_path / "stdout"
    link.symlink_to("/proc/self/fd/1")
    out = tmp_path / "out.txt"
    with open(out, "wb") as f:
        inode = os.fstat(f.fileno()).st_ino
        p = subprocess.run([str(EXE), "graph", "relate", str(s), "-o", str(link)], stdout=f,
                           stderr=subprocess.PIPE, text=True, env=env_for(tmp_path),
                           cwd=tmp_path, timeout=600)
    assert p.returncode == 0, p.stderr
    assert out.stat().st_ino == inode, "the redirected file was replaced"
    text = out.read_text(encoding="utf-8")
    doc, end = json.JSONDecoder().raw_decode(text)
    assert doc["format"] == "tidyscene.scene" and "wrote" in text[end:]
    _no_temp_files(tmp_path)


def test_device_output_is_written_into_not_replaced(tmp_path):
    """A null device made in the test's folder (root may make device nodes; others skip)."""
    dev = tmp_path / "null"
    try:
        os.mknod(dev, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
        with open(dev, "wb") as f:  # a folder mounted nodev refuses to open it
            f.write(b"x")
    except OSError as e:
        pytest.skip(f"cannot make a device node here: {e}")
    s = _scene(tmp_path)
    r = run_process(["graph", "relate", s, "-o", dev], env_for(tmp_path), tmp_path)
    assert r.code == 0, r.err
    assert stat.S_ISCHR(os.lstat(dev).st_mode), "the device was replaced by a file"
    _no_temp_files(tmp_path)


def test_prefer_keeps_a_private_scene_private(tmp_path):
    s = _scene(tmp_path)
    s.chmod(0o600)
    obj = _carriables(s)[0]
    r = run_process(["prefer", s, obj, "bed_1_2"], env_for(tmp_path), tmp_path)
    assert r.code == 0, r.err
    assert stat.S_IMODE(s.stat().st_mode) == 0o600
    assert _corrections(s) == {obj: "bed_1_2"}


def test_prefer_on_a_symlinked_scene_teaches_the_linked_file(tmp_path):
    (tmp_path / "store").mkdir()
    real = _scene(tmp_path / "store")
    link = tmp_path / "scene.json"
    link.symlink_to(real)
    obj = _carriables(real)[0]
    r = run_process(["prefer", link, obj, "bed_1_2"], env_for(tmp_path), tmp_path)
    assert r.code == 0, r.err
    assert link.is_symlink()
    assert _corrections(real) == {obj: "bed_1_2"}


def test_six_parallel_prefers_keep_all_six_corrections(tmp_path):
    s = _scene(tmp_path)
    objs = _carriables(s)[:6]
    env = env_for(tmp_path)

    def teach(obj: str) -> subprocess.CompletedProcess:
        return subprocess.run([str(EXE), "prefer", str(s), obj, "bed_1_2"], capture_output=True,
                              text=True, env=env, cwd=tmp_path, timeout=600)

    with ThreadPoolExecutor(max_workers=6) as pool:
        done = list(pool.map(teach, objs))
    assert all(p.returncode == 0 for p in done), [p.stderr for p in done]
    assert _corrections(s) == dict.fromkeys(objs, "bed_1_2")
    _no_temp_files(tmp_path)
