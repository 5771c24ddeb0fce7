"""The vector cache on disk: embeddings kept between runs, stored compactly and updated safely.

A file ``<name>-<model tag>.npz`` in the cache folder holds texts and their vectors. Texts are
stored as one UTF-8 byte string with offsets, not as a NumPy string array: such an array pads
every text to the longest one (four bytes a character), so one 100,000-character preference
text among 36,000 names made a 14.7 GB file. Now a file is the size of what it holds: the
texts' own bytes and 1.5 kB of vector each.

Adding texts is a read-modify-write of the file, so it holds the file's lock
(:func:`tidyscene.outputs.locked`) and merges with what another process wrote meanwhile.
A cache folder that cannot be written is said once per process on stderr -- every run then
embeds everything again, which costs seconds each time -- instead of only being slow.
"""

from __future__ import annotations

import re
import sys
import threading
from pathlib import Path
from typing import Any

import numpy as np

SUFFIX = ".npz"
#: ``<name>-<8 hex digits of the model tag>.npz``: the files :func:`files` counts and clears
_NAME = re.compile(r"^[^.].*-[0-9a-f]{8}\.npz$")

_warned: set[str] = set()
_warn_lock = threading.Lock()


def read(file: Path, dim: int) -> tuple[list[str], np.ndarray]:
    """The texts and vectors (N, dim) of ``file``; nothing for a missing, unreadable or foreign
    file (it is rewritten with what is computed next). Reads the older layout too (a string
    array of texts)."""
    try:
        with np.load(file, allow_pickle=False) as z:
            if "text_bytes" in z:
                blob = z["text_bytes"].tobytes()
                ends = z["text_ends"]
                texts, start = [], 0
                for end in ends.tolist():
                    texts.append(blob[start:end].decode("utf-8"))
                    start = end
            else:
                texts = [str(t) for t in z["texts"]]
            vecs = z["vectors"]
    except FileNotFoundError:
        return [], np.zeros((0, dim), np.float32)
    except PermissionError as e:
        unusable(file.parent, e)
        return [], np.zeros((0, dim), np.float32)
    except (OSError, ValueError, KeyError, UnicodeDecodeError, EOFError):
        return [], np.zeros((0, dim), np.float32)
    if vecs.shape != (len(texts), dim):
        return [], np.zeros((0, dim), np.float32)
    return texts, vecs


def read_npz(file: Path) -> dict[str, np.ndarray]:
    """Every array of an ``.npz`` file, ``np.load``'s values bit for bit
    (``tests/llm/test_vectors.py``): where its members are stored as ``np.savez`` writes them
    (not deflated), each read straight from its place in the file into a new array.

    Why: ``np.load`` reads each member through :mod:`zipfile`, in chunks, checking its CRC.
    The shipped vectors (12 MB, :data:`tidyscene.llm.embeddings.SHIPPED`) are read so by every
    process that embeds a text, 0.015-0.025 s of its start-up, while a stored member is its
    ``.npy`` bytes as they are: one read of the data after its header. (Mapping the file
    instead made the rows slower to gather, twice as slow as from memory read in: every
    episode stacks hundreds of them.) A deflated file or an unusual member is read by
    ``np.load``. Raises what ``np.load`` raises for a file that is not an ``.npz`` (OSError,
    ValueError, :class:`zipfile.BadZipFile`)."""
    import zipfile

    with open(file, "rb") as f, zipfile.ZipFile(f) as z:
        infos = z.infolist()
        if infos and all(i.compress_type == zipfile.ZIP_STORED and not i.flag_bits & 1
                         and i.filename.endswith(".npy") for i in infos):
            read = {i.filename[:-4]: _stored(f, i) for i in infos}
            if all(a is not None for a in read.values()):
                return read  # type: ignore[return-value]
    with np.load(file, allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


def _stored(f: Any, info: Any) -> np.ndarray | None:
    """The array of one stored ``.npy`` member of an open zip file, or None where its layout
    is not the plain one (the caller then reads the file with ``np.load``)."""
    from numpy.lib import format as npf

    f.seek(info.header_offset)
    local = f.read(30)
    if len(local) != 30 or local[:4] != b"PK\x03\x04":
        return None
    # the local header: 30 bytes, the name, the extra field; then the member's bytes
    start = info.header_offset + 30 + int.from_bytes(local[26:28], "little") \
        + int.from_bytes(local[28:30], "little")
    f.seek(start)
    try:
        version = npf.read_magic(f)
        header = {(1, 0): npf.read_array_header_1_0, (2, 0): npf.read_array_header_2_0}
        if version not in header:
            return None
        shape, fortran, dtype = header[version](f)
    except ValueError:
        return None
    count = 1
    for n in shape:
        count *= n
    if dtype.hasobject or f.tell() + count * dtype.itemsize != start + info.file_size:
        return None
    arr = np.fromfile(f, dtype=dtype, count=count)
    if arr.size != count:
        return None
    return arr.reshape(shape, order="F" if fortran else "C")


def _arrays(texts: list[str], vecs: np.ndarray) -> dict[str, Any]:
    raw = [t.encode("utf-8") for t in texts]
    ends = np.cumsum([len(b) for b in raw], dtype=np.int64) if raw else np.zeros(0, np.int64)
    return {"text_bytes": np.frombuffer(b"".join(raw), dtype=np.uint8), "text_ends": ends,
            "vectors": np.asarray(vecs, dtype=np.float32)}


def add(file: Path, new: dict[str, np.ndarray], dim: int) -> None:
    """Keep the ``new`` text -> vector pairs in ``file`` beside what it holds (under its lock,
    merged with what another process added meanwhile). A folder that cannot be written is
    reported once (:func:`unusable`) and the vectors stay in memory."""
    from tidyscene.errors import InputError
    from tidyscene.outputs import locked

    if not new:
        return
    try:
        file.parent.mkdir(parents=True, exist_ok=True)
        with locked(file):
            texts, vecs = read(file, dim)
            have = set(texts)
            extra = [t for t in new if t not in have]
            if not extra:
                return
            every = texts + extra
            stacked = np.concatenate([vecs.astype(np.float32),
                                      np.stack([new[t] for t in extra]).astype(np.float32)])
            write(file, every, stacked)
    except (OSError, InputError) as e:
        unusable(file.parent, e)


def write(file: Path, texts: list[str], vecs: np.ndarray) -> None:
    """``file`` holding exactly these texts and vectors, replaced in one rename (a reader
    sees the old file or the new one, never part of one); InputError when it cannot be
    written."""
    from tidyscene.outputs import atomic_path

    with atomic_path(file, suffix=".tmp" + SUFFIX) as tmp:
        np.savez(tmp, **_arrays(texts, vecs))


def unusable(folder: Path, why: object) -> None:
    """Say once per process and folder that vectors cannot be kept there."""
    key = str(folder)
    with _warn_lock:
        if key in _warned:
            return
        _warned.add(key)
    detail = getattr(why, "strerror", None) or getattr(why, "problem", None) or why
    try:
        sys.stderr.write(
            f"tidyscene: warning: the cache folder {folder} cannot be used ({detail}): "
            "embeddings are computed again on every run, which is much slower; set "
            "TIDYSCENE_CACHE_DIR to a writable folder\n")
        sys.stderr.flush()
    except (AttributeError, OSError, ValueError):
        pass


def files(folder: Path) -> list[Path]:
    """The vector files of a cache folder (what ``cache stats`` counts, ``cache clear``
    removes)."""
    if not folder.is_dir():
        return []
    return sorted(p for p in folder.glob("*" + SUFFIX) if _NAME.match(p.name) and p.is_file())


def stats(folder: Path) -> dict[str, Any]:
    """``{"folder", "files", "texts", "bytes"}`` of the vector files in ``folder``."""
    found = files(folder)
    n = 0
    for f in found:
        try:
            with np.load(f, allow_pickle=False) as z:
                n += int(z["vectors"].shape[0])
        except (OSError, ValueError, KeyError):
            pass
    return {"folder": str(folder), "files": len(found), "texts": n,
            "bytes": sum(f.stat().st_size for f in found)}


def clear(folder: Path) -> int:
    """Remove the vector files of ``folder`` (and their lock files); how many were removed."""
    from tidyscene.errors import InputError
    from tidyscene.outputs import lock_path

    found = files(folder)
    for f in found:
        try:
            f.unlink(missing_ok=True)
            lock_path(f).unlink(missing_ok=True)
        except OSError as e:
            raise InputError(f"cannot remove: {e.strerror or e}", file=str(f)) from None
    return len(found)
