"""Writing output files: checked before the work starts, written atomically, never over an input.

Every file a command writes -- scene and plan JSON (optionally gzipped), PNG pictures, HTML
reports, benchmark records -- goes through :func:`atomic_path`: the bytes go to a temporary file
in the target's folder, which replaces the target only once it is complete. A kill or a full
disk mid-write leaves the previous file as it was, never a torn or empty one.

:func:`check_outputs` runs first, before any model is loaded, so that a path that cannot be
written (its parent is a file, it is a folder, the folder is read-only) or that names one of the
command's own inputs (``tidy S -o S``, ``-o X --report X``) is one :class:`InputError` line and
exit 2 instead of a traceback after minutes of work, or a silently destroyed input.

What is at the path is respected (:func:`write_target`):

* a **symlink** is written through: its target gets the new bytes and the link stays a link
  (``prefer`` on a linked scene teaches the linked file);
* an existing regular file keeps its **mode** (a private ``0600`` scene stays private) and, when
  the writer may, its owner;
* a **FIFO, character device or file descriptor** (``/dev/null``, ``/dev/stdout``,
  ``/proc/self/fd/N``) is never renamed over -- that replaced the system's ``/dev/null`` with a
  regular file when run as root. It is written straight into, opened for appending as a shell's
  ``>>`` does, once the whole output is ready in a temporary file elsewhere: a reader of the
  FIFO gets every byte, ``-o /dev/stdout`` pipes the file on, ``-o /dev/null`` discards it.
  Writing rather than refusing with exit 2 is chosen because these names are how people say
  "send it down this pipe" or "throw it away", and every such target can take the bytes
  without anything at the path being replaced. Since the bytes are complete before the special
  file is opened, a failed command sends nothing (a waiting FIFO reader just sees the end).

Read-modify-write of a file another process may be changing at the same time (a scene that
``prefer`` teaches, a household file, a cache) holds :func:`locked` around the read and the
write, or calls :func:`locked_update`; six parallel ``prefer`` runs on one scene then keep all
six corrections instead of the last writer's copy of an old read.
"""

from __future__ import annotations

import contextlib
import fcntl
import gzip
import json
import os
import re
import shutil
import stat
import sys
import tempfile
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tidyscene.errors import InputError

#: Output kinds whose writer infers nothing from the name, except PNG (checked: matplotlib
#: would otherwise pick a format from the suffix, or append ``.png`` to a bare name).
PNG_SUFFIXES = ("", ".png")


def _where(flag: str | None, path: Path) -> str:
    return f"{flag} {path}" if flag else str(path)


def check_output(path: str | Path, flag: str | None = None, kind: str = "file") -> Path:
    """``path`` can be written as a ``kind`` file ('file', 'png' or 'dir'); else InputError."""
    raw = str(path)
    if not raw.strip():
        raise InputError("empty output path; give a file name", file=flag)
    p = Path(path)
    where = _where(flag, p)
    if kind == "dir":
        if p.exists() and not p.is_dir():
            raise InputError("exists and is not a folder", file=where)
    else:
        if p.is_dir() or raw.endswith(("/", os.sep)):
            raise InputError("is a folder; give a file name", file=where)
        if kind == "png" and p.suffix.lower() not in PNG_SUFFIXES:
            raise InputError(f"a PNG picture is written here; use a .png name (got {p.suffix!r})",
                             file=where)
    if kind != "dir":
        target = write_target(p)
        if target.straight:  # a FIFO, device or descriptor: written into, never replaced
            if not os.access(target.path, os.W_OK):
                raise InputError("cannot be written (no permission)", file=where)
            return p
        # through a symlink, the rename happens in its target's folder
        through_link = target.path != Path(os.path.abspath(p))
        parent = target.path.parent if through_link else p.parent
    else:
        parent = p
    existing = parent
    while not existing.exists():
        if existing.is_symlink():
            raise InputError(f"{existing} is a broken link", file=where)
        nxt = existing.parent
        if nxt == existing:
            break
        existing = nxt
    if existing.exists() and not existing.is_dir():
        raise InputError(f"{existing} is a file, not a folder", file=where)
    if existing.exists() and not os.access(existing, os.W_OK | os.X_OK):
        raise InputError(f"folder {existing} is not writable", file=where)
    return p


def _same(a: Path, b: Path) -> bool:
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
    except OSError:
        pass
    return a.resolve() == b.resolve()


def check_outputs(
    outputs: Mapping[str, tuple[str | Path | None, str]],
    inputs: Iterable[str | Path | None] = (),
) -> None:
    """Check every output (``flag -> (path, kind)``; None paths skipped) before the work.

    Outputs must be writable, distinct from each other, and none may be one of ``inputs``:
    a command never destroys a file it reads.
    """
    seen: list[tuple[str, Path]] = []
    ins = [Path(i) for i in inputs if i is not None and str(i)]
    for flag, (path, kind) in outputs.items():
        if path is None:
            continue
        p = check_output(path, flag, kind)
        for i in ins:
            if _same(p, i):
                raise InputError(f"would overwrite the input file {i}; choose another name",
                                 file=_where(flag, p))
        for other_flag, other in seen:
            if _same(p, other):
                raise InputError(f"{other_flag} names the same file; choose two names",
                                 file=_where(flag, p))
        seen.append((flag, p))


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@dataclass(frozen=True)
class Target:
    """Where the bytes for a named output really go.

    ``path`` is the file to replace (a symlink's final target) or, when ``straight``, the name
    to open and write into (a FIFO, device or file descriptor: never renamed over). ``mode``
    and ``owner`` are those of the regular file being replaced, kept by the writer.
    """

    path: Path
    straight: bool = False
    mode: int | None = None
    owner: tuple[int, int] | None = None


def write_target(path: str | Path) -> Target:
    """What writing ``path`` means, given what is there now (see the module docstring)."""
    p = Path(path)
    if _descriptor(p)[0]:
        return Target(p, straight=True)
    real = Path(os.path.realpath(p))
    try:
        st = os.stat(real)
    except FileNotFoundError:
        return Target(real)
    except OSError:
        return Target(real)  # the write itself reports what is wrong
    if stat.S_ISREG(st.st_mode):
        return Target(real, mode=stat.S_IMODE(st.st_mode), owner=(st.st_uid, st.st_gid))
    if stat.S_ISDIR(st.st_mode):
        return Target(real)  # check_output refuses it; a rename onto a folder fails anyway
    return Target(real, straight=True)


_FD = re.compile(r"^/proc/([^/]+)/fd/(\d+)$")


def _descriptor(p: Path) -> tuple[bool, int | None]:
    """Whether ``p`` or a link on its way names an open file descriptor (``/dev/stdout``,
    ``/dev/fd/N``, ``/proc/self/fd/N``), and which of this process's own, if it is one.

    Such a name may end at a regular file -- the one the shell opened for ``> out.txt`` --
    and replacing that file would cut the shell's redirection off from what is written.
    """
    hop = os.path.abspath(p)
    for _ in range(40):  # the kernel's own limit on links followed
        where = os.path.join(os.path.realpath(os.path.dirname(hop)), os.path.basename(hop))
        m = _FD.match(where)
        if m:
            own = m.group(1) in ("self", "thread-self", str(os.getpid()))
            return True, int(m.group(2)) if own else None
        if not os.path.islink(hop):
            return False, None
        hop = os.path.normpath(os.path.join(os.path.dirname(hop), os.readlink(hop)))
    return False, None


def _write_straight(tmp: Path, target: Path) -> None:
    """Copy the finished ``tmp`` into a FIFO, device or descriptor, never replacing it.

    One of this process's own descriptors (``-o /dev/stdout``) is written through a copy of
    that descriptor, so the bytes land where the stream is now, in order with what the command
    prints on it; anything else is opened for appending."""
    _, own = _descriptor(target)
    if own is not None:
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(Exception):
                stream.flush()
        fd = os.dup(own)
    else:
        fd = os.open(target, os.O_WRONLY | os.O_APPEND)
    with open(fd, "wb") as out, open(tmp, "rb") as src:
        shutil.copyfileobj(src, out, 1 << 20)


def _end_fifo(target: Path) -> None:
    """After a failure, a reader already waiting on a FIFO sees the end instead of hanging
    (without a reader there is nothing to tell, and a non-blocking open says so)."""
    with contextlib.suppress(OSError):
        if stat.S_ISFIFO(os.stat(target).st_mode):
            os.close(os.open(target, os.O_WRONLY | os.O_NONBLOCK))


@contextlib.contextmanager
def atomic_path(path: str | Path, suffix: str = ".tmp") -> Iterator[Path]:
    """A temporary path next to ``path``'s real target; on success it replaces the target in
    one rename (a symlink's target, keeping its mode), or for a FIFO, device or descriptor is
    copied straight into it.

    On any failure the temporary file is removed and ``path`` is untouched; operating-system
    errors (disk full, permissions) become an InputError naming ``path``. ``suffix`` ends the
    temporary name, for writers that pick a format by extension (``.tmp.mp4`` for ffmpeg).
    """
    p = Path(path)
    target = write_target(p)
    try:
        if target.straight:  # the folder of /dev/null is no place for a temporary file
            fd, name = tempfile.mkstemp(prefix=f".{p.name}.", suffix=suffix)
        else:
            target.path.parent.mkdir(parents=True, exist_ok=True)
            fd, name = tempfile.mkstemp(dir=target.path.parent, prefix=f".{target.path.name}.",
                                        suffix=suffix)
    except OSError as e:
        raise InputError(f"cannot write: {e.strerror or e}", file=str(p)) from None
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        if target.straight:
            _write_straight(tmp, target.path)
            tmp.unlink(missing_ok=True)
            return
        if target.mode is None:
            os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the usual permissions
        else:
            if target.owner is not None and hasattr(os, "chown"):
                with contextlib.suppress(OSError):  # only root (or the owner) may
                    os.chown(tmp, *target.owner)
            os.chmod(tmp, target.mode)
        os.replace(tmp, target.path)
    except OSError as e:
        tmp.unlink(missing_ok=True)
        if target.straight:
            _end_fifo(target.path)
        raise InputError(f"cannot write: {e.strerror or e}", file=str(p)) from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        if target.straight:
            _end_fifo(target.path)
        raise


def lock_path(path: str | Path) -> Path:
    """The lock file of ``path``: beside its real target, so two names of one file (a symlink
    and its target) share one lock; hidden, and left in place (removing a lock file another
    process may be about to take is itself a race)."""
    real = Path(os.path.realpath(path))
    return real.parent / f".{real.name}.lock"


@contextlib.contextmanager
def locked(path: str | Path) -> Iterator[Path]:
    """An exclusive lock (``fcntl.flock``) for one read-modify-write of ``path``.

    Every process that changes ``path`` by reading it, changing what it read and writing it
    back holds this around both, so no update is lost to a write based on an older read.
    Writes stay atomic (readers that do not lock still see a whole old or a whole new file).
    Not re-entrant: a process holding the lock must not take it again for the same file. A
    FIFO, device or descriptor is not locked (there is nothing there to read back).
    """
    p = Path(path)
    if write_target(p).straight:
        yield p
        return
    lock = lock_path(p)
    try:
        lock.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o666 & ~_umask())
    except OSError as e:
        raise InputError(f"cannot lock for update ({lock.name}): {e.strerror or e}",
                         file=str(p)) from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield p
    finally:
        os.close(fd)  # closing the only descriptor releases the lock


def locked_update(path: str | Path, fn: Callable[[bytes | None], bytes | None]) -> bytes | None:
    """Under :func:`locked`: ``fn(current bytes, or None when there is no file)`` and, unless
    it returns None (nothing to change), its bytes written atomically. Returns what ``fn``
    returned. ``fn`` may raise to leave the file as it was."""
    with locked(path):
        p = Path(path)
        try:
            old = p.read_bytes() if p.exists() else None
        except OSError as e:
            raise InputError(f"cannot read: {e.strerror or e}", file=str(p)) from None
        new = fn(old)
        if new is not None:
            write_bytes(p, new)
        return new


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` atomically (and durably: flushed to disk before the rename)."""
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    return Path(path)


def write_text(path: str | Path, text: str) -> Path:
    return write_bytes(path, text.encode("utf-8"))


#: Above this size a JSON file is written without indentation: Python's indenting encoder is
#: pure Python (the compact one is C), and a 10k-object plan spent seconds on the spaces.
INDENT_MAX_BYTES = 2_000_000


def dump_json(data: Any, path: str | Path, *, indent: int | None = 1, default: Any = None,
              plain: bool = False) -> Path:
    """JSON (gzipped when the name ends in ``.gz``), atomically; NaN and infinities refused.

    Indented for reading when the result is small (:data:`INDENT_MAX_BYTES`), compact above.
    ``plain``: ``data`` holds JSON types only (a pydantic ``model_dump(mode="json")``), so the
    compact form is written by pydantic-core's encoder (:func:`_compact`), the same text in a
    fifth of the time of json's for a big file.
    """
    p = Path(path)
    raw = _compact(data) if plain and default is None else None
    if raw is None or (indent is not None and len(raw) <= INDENT_MAX_BYTES):
        try:
            # json's compact text decides the size. pydantic-core's bytes are at most one
            # character a number shorter (json's ``-2e-07`` is its ``-2e-7``; a number takes 4
            # characters or more), so bytes under half the limit are under it in json's text too
            small = raw is not None and 2 * len(raw) <= INDENT_MAX_BYTES
            text = "" if small else json.dumps(data, ensure_ascii=False, allow_nan=False,
                                               default=default, separators=(",", ":"))
            if indent is not None and len(text) <= INDENT_MAX_BYTES:
                text = json.dumps(data, indent=indent, ensure_ascii=False, allow_nan=False,
                                  default=default)
        except ValueError as e:  # a non-finite number would make a file no JSON reader accepts
            raise InputError(f"cannot write: {e}", file=str(p)) from None
        raw = text.encode("utf-8")
    return write_bytes(p, gzip.compress(raw, mtime=0) if p.suffix == ".gz" else raw)


def _compact(data: Any) -> bytes | None:
    """``data`` as compact UTF-8 JSON by pydantic-core (a 10k-object house's 51 MB plan: 0.24 s
    against json's 0.9-1.4 s; the same bytes but for how a float below 1e-4 is spelled, the
    same numbers), or None where json's encoder must decide: pydantic-core spells a non-finite
    number ``NaN`` / ``Infinity``, which json refuses (so does this writer), and a text holding
    those words sends the data there too."""
    import pydantic_core

    raw = pydantic_core.to_json(data, inf_nan_mode="constants")
    return None if b"NaN" in raw or b"Infinity" in raw else raw


#: zlib level of the PNGs: 2 encodes a 10k-object house's floor plan (5 Mpx) in half the
#: time of the default 6 (0.41 s against 0.78 s), for a file 3 % bigger; the pixels are the same
PNG_COMPRESS_LEVEL = 2


def save_png(fig: Any, path: str | Path, **savefig: Any) -> Path:
    """A matplotlib figure as PNG at exactly ``path`` (no suffix guessing), atomically."""
    pil = {"compress_level": PNG_COMPRESS_LEVEL, **savefig.pop("pil_kwargs", {})}
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", pil_kwargs=pil, **savefig)
    return Path(path)
