"""Writing output files: checked before the work starts, written atomically, never over an input.

Every file a command writes -- scene and plan JSON (optionally gzipped), PNG pictures, HTML
reports, benchmark records -- goes through :func:`atomic_path`: the bytes go to a temporary file
in the target's folder, which replaces the target only once it is complete. A kill or a full
disk mid-write leaves the previous file as it was, never a torn or empty one.

:func:`check_outputs` runs first, before any model is loaded, so that a path that cannot be
written (its parent is a file, it is a folder, the folder is read-only) or that names one of the
command's own inputs (``tidy S -o S``, ``-o X --report X``) is one :class:`InputError` line and
exit 2 instead of a traceback after minutes of work, or a silently destroyed input.
"""

from __future__ import annotations

import contextlib
import gzip
import json
import os
import tempfile
from collections.abc import Iterable, Iterator, Mapping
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
    parent = p if kind == "dir" else p.parent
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


@contextlib.contextmanager
def atomic_path(path: str | Path, suffix: str = ".tmp") -> Iterator[Path]:
    """A temporary path next to ``path``; on success it replaces ``path`` in one rename.

    On any failure the temporary file is removed and ``path`` is untouched; operating-system
    errors (disk full, permissions) become an InputError naming ``path``. ``suffix`` ends the
    temporary name, for writers that pick a format by extension (``.tmp.mp4`` for ffmpeg).
    """
    p = Path(path)
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(dir=p.parent, prefix=f".{p.name}.", suffix=suffix)
    except OSError as e:
        raise InputError(f"cannot write: {e.strerror or e}", file=str(p)) from None
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the usual permissions
        os.replace(tmp, p)
    except OSError as e:
        tmp.unlink(missing_ok=True)
        raise InputError(f"cannot write: {e.strerror or e}", file=str(p)) from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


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


def dump_json(data: Any, path: str | Path, *, indent: int | None = 1, default: Any = None) -> Path:
    """JSON (gzipped when the name ends in ``.gz``), atomically; NaN and infinities refused.

    Indented for reading when the result is small (:data:`INDENT_MAX_BYTES`), compact above.
    """
    p = Path(path)
    try:
        text = json.dumps(data, ensure_ascii=False, allow_nan=False, default=default,
                          separators=(",", ":"))
        if indent is not None and len(text) <= INDENT_MAX_BYTES:
            text = json.dumps(data, indent=indent, ensure_ascii=False, allow_nan=False,
                              default=default)
    except ValueError as e:  # a non-finite number would make a file no JSON reader accepts
        raise InputError(f"cannot write: {e}", file=str(p)) from None
    raw = text.encode("utf-8")
    return write_bytes(p, gzip.compress(raw, mtime=0) if p.suffix == ".gz" else raw)


def save_png(fig: Any, path: str | Path, **savefig: Any) -> Path:
    """A matplotlib figure as PNG at exactly ``path`` (no suffix guessing), atomically."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", **savefig)
    return Path(path)
