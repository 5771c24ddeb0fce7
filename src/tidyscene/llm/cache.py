"""The reply cache and the accounting, as one wrapper around any backend.

Why a wrapper (as lm-evaluation-harness's CachingLM): backends stay small and every backend gets
the same guarantees. The store is SQLite in WAL mode with one connection per thread and a busy
timeout, so threads and processes can write at once; every reply is committed the moment it
arrives, so a crash or Ctrl-C loses at most the calls in flight and a rerun of the same work
makes zero model calls.

Keys are sha256 over everything that changes the answer: verb, backend, model, parameters,
messages (images by content hash) and candidates.
"""

from __future__ import annotations

import contextlib
import contextvars
import hashlib
import json
import sqlite3
import threading
import time
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import Any

from tidyscene.errors import InputError
from tidyscene.llm.base import LanguageModel, Message, Reply, Scored, Usage

SCHEMA = """
CREATE TABLE IF NOT EXISTS replies (
    key TEXT PRIMARY KEY,
    verb TEXT NOT NULL,
    backend TEXT NOT NULL,
    model TEXT NOT NULL,
    request TEXT NOT NULL,
    reply TEXT NOT NULL,
    prompt_tokens INTEGER NOT NULL,
    completion_tokens INTEGER NOT NULL,
    seconds REAL NOT NULL,
    created REAL NOT NULL
)
"""


def default_cache_path() -> Path:
    from tidyscene.paths import cache_dir

    return cache_dir() / "replies.sqlite"


# ---------------------------------------------------------------------------- keys
def image_digest(image: str) -> str:
    """Content hash of an image given as a file path or a data URL."""
    if image.startswith("data:"):
        return hashlib.sha256(image.encode("utf-8")).hexdigest()
    path = Path(image)
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError as e:
        raise InputError(f"cannot read image: {e.strerror}", file=str(path)) from None


def request_of(verb: str, backend: str, model: str, messages: list[Message], **params: Any):
    return {
        "verb": verb,
        "backend": backend,
        "model": model,
        "params": params,
        "messages": [
            {"role": m.role, "content": m.content, "images": [image_digest(i) for i in m.images]}
            for m in messages
        ],
    }


def key_of(request: dict[str, Any]) -> str:
    blob = json.dumps(request, sort_keys=True, ensure_ascii=False, separators=(",", ":"))
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()


# ---------------------------------------------------------------------------- the store
class CacheCorrupt(InputError):
    """The cache file is damaged (a torn disk page, not a database); ``cache clear`` resets it."""

    def __init__(self, path: Path, detail: object):
        super().__init__(
            f"the reply cache is damaged ({detail}); `tidyscene cache clear` resets it",
            file=str(path),
        )


_checked: set[str] = set()
_checked_lock = threading.Lock()


def _files(path: Path) -> list[Path]:
    return [path, Path(f"{path}-wal"), Path(f"{path}-shm"), Path(f"{path}-journal")]


class ReplyCache:
    """SQLite store of replies; safe for many threads and processes.

    A damaged file (a page overwritten, a file that is not SQLite) is reported as
    :class:`CacheCorrupt` -- one line naming the file -- when it is first opened in a process
    (``PRAGMA quick_check`` reads every page once) and by any later operation, and
    :meth:`reset` removes it whatever state it is in, so the user can always start afresh.
    """

    def __init__(self, path: str | Path | None = None, *, busy_timeout_ms: int = 60_000):
        self.path = Path(path) if path is not None else default_cache_path()
        self.busy_timeout_ms = busy_timeout_ms
        self._local = threading.local()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise InputError(f"cannot open the reply cache: {e.strerror or e}",
                             file=str(self.path)) from None
        with self._guard():
            self._conn()
        key = str(self.path.resolve())
        with _checked_lock:
            fresh = key not in _checked
            _checked.add(key)
        if fresh:  # once per file and process: a damaged page is found before it is needed
            try:
                self.check()
            except CacheCorrupt:
                with _checked_lock:
                    _checked.discard(key)
                raise

    @contextlib.contextmanager
    def _guard(self) -> Iterator[None]:
        """SQLite's errors as one-line InputErrors naming the cache file."""
        try:
            yield
        except sqlite3.DatabaseError as e:
            msg = str(e)
            if isinstance(e, sqlite3.OperationalError) and "malformed" not in msg:
                raise InputError(f"cannot use the reply cache: {msg}", file=str(self.path)) \
                    from None
            raise CacheCorrupt(self.path, msg) from None

    @staticmethod
    def reset(path: str | Path | None = None) -> Path:
        """Delete the cache file and its journals, however damaged; the next use recreates it."""
        p = Path(path) if path is not None else default_cache_path()
        for f in _files(p):
            try:
                f.unlink(missing_ok=True)
            except OSError as e:
                raise InputError(f"cannot remove: {e.strerror or e}", file=str(f)) from None
        return p

    def check(self) -> None:
        """Read every page (``PRAGMA quick_check``); CacheCorrupt when any is damaged."""
        with self._guard():
            rows = self._conn().execute("PRAGMA quick_check").fetchall()
        problems = [r[0] for r in rows if r and r[0] != "ok"]
        if problems:
            raise CacheCorrupt(self.path, problems[0])

    def _conn(self) -> sqlite3.Connection:
        conn = getattr(self._local, "conn", None)
        if conn is None:
            conn = sqlite3.connect(
                self.path, timeout=self.busy_timeout_ms / 1000, isolation_level=None
            )
            conn.execute(f"PRAGMA busy_timeout={int(self.busy_timeout_ms)}")
            conn.execute("PRAGMA journal_mode=WAL")
            conn.execute("PRAGMA synchronous=NORMAL")
            conn.execute(SCHEMA)
            self._local.conn = conn
        return conn

    def get(self, key: str) -> dict[str, Any] | None:
        with self._guard():
            row = (
                self._conn()
                .execute(
                    "SELECT reply, prompt_tokens, completion_tokens, seconds FROM replies "
                    "WHERE key=?",
                    (key,),
                )
                .fetchone()
            )
        if row is None:
            return None
        try:
            reply = json.loads(row[0])
        except (TypeError, ValueError, RecursionError):
            raise CacheCorrupt(self.path, f"an unreadable reply under key {key[:12]}") from None
        return {
            "reply": reply,
            "prompt_tokens": row[1],
            "completion_tokens": row[2],
            "seconds": row[3],
        }

    def put(
        self,
        key: str,
        request: dict[str, Any],
        reply: Any,
        *,
        prompt_tokens: int,
        completion_tokens: int,
        seconds: float,
    ) -> None:
        # autocommit (isolation_level=None): the row is durable when execute() returns
        with self._guard():
            self._put(key, request, reply, prompt_tokens, completion_tokens, seconds)

    def _put(self, key, request, reply, prompt_tokens, completion_tokens, seconds) -> None:
        self._conn().execute(
            "INSERT OR REPLACE INTO replies VALUES (?,?,?,?,?,?,?,?,?,?)",
            (
                key,
                request["verb"],
                request["backend"],
                request["model"],
                json.dumps(request, ensure_ascii=False),
                json.dumps(reply, ensure_ascii=False),
                int(prompt_tokens),
                int(completion_tokens),
                float(seconds),
                time.time(),
            ),
        )

    def rows_since(self, created: float) -> list[tuple]:
        """Every row written at or after ``created`` (a ``time.time()``), as stored.

        How a Ray worker on another host hands the replies it added to the driver's cache
        (their files cannot be one: WAL needs shared memory, see :mod:`tidyscene.scale`)."""
        with self._guard():
            return self._conn().execute(
                "SELECT * FROM replies WHERE created >= ? ORDER BY key", (created,)
            ).fetchall()

    def add_rows(self, rows: list[tuple]) -> int:
        """Store rows from :meth:`rows_since` of another file; a key already here is kept."""
        with self._guard():
            c = self._conn()
            before = c.total_changes
            c.executemany("INSERT OR IGNORE INTO replies VALUES (?,?,?,?,?,?,?,?,?,?)",
                          [tuple(r) for r in rows])
            return c.total_changes - before

    def stats(self) -> dict[str, Any]:
        self.check()
        with self._guard():
            return self._stats()

    def _stats(self) -> dict[str, Any]:
        c = self._conn()
        n, pt, ct, secs = c.execute(
            "SELECT COUNT(*), COALESCE(SUM(prompt_tokens),0), COALESCE(SUM(completion_tokens),0),"
            " COALESCE(SUM(seconds),0) FROM replies"
        ).fetchone()
        by = c.execute(
            "SELECT backend, model, verb, COUNT(*) FROM replies GROUP BY backend, model, verb"
            " ORDER BY backend, model, verb"
        ).fetchall()
        size = sum(
            p.stat().st_size
            for p in (self.path, Path(f"{self.path}-wal"), Path(f"{self.path}-shm"))
            if p.exists()
        )
        return {
            "path": str(self.path),
            "entries": n,
            "prompt_tokens": pt,
            "completion_tokens": ct,
            "model_seconds": round(secs, 3),
            "bytes": size,
            "by_model": [{"backend": b, "model": m, "verb": v, "entries": k} for b, m, v, k in by],
        }

    def clear(self) -> int:
        with self._guard():
            return self._clear()

    def _clear(self) -> int:
        c = self._conn()
        n = c.execute("SELECT COUNT(*) FROM replies").fetchone()[0]
        c.execute("DELETE FROM replies")
        c.execute("PRAGMA wal_checkpoint(TRUNCATE)")
        c.execute("VACUUM")
        return n

    def close(self) -> None:
        conn = getattr(self._local, "conn", None)
        if conn is not None:
            conn.close()
            self._local.conn = None


# ---------------------------------------------------------------------------- accounting
_stage: contextvars.ContextVar[str | None] = contextvars.ContextVar("tidyscene_stage", default=None)
_usage_lock = threading.Lock()


@contextlib.contextmanager
def stage(name: str) -> Iterator[None]:
    """Attribute the model calls made inside the block to ``name`` in ``Usage.by_stage``."""
    token = _stage.set(name)
    try:
        yield
    finally:
        _stage.reset(token)


def record(
    usage: Usage, *, hit: bool, prompt_tokens: int = 0, generated: int = 0, seconds: float = 0.0
) -> None:
    with _usage_lock:
        rows = [usage.__dict__]
        name = _stage.get()
        if name:
            usage.by_stage.setdefault(
                name,
                {
                    "calls": 0,
                    "cache_hits": 0,
                    "prompt_tokens": 0,
                    "generated_tokens": 0,
                    "seconds": 0.0,
                },
            )
            rows.append(usage.by_stage[name])
        for row in rows:
            if hit:
                row["cache_hits"] += 1
            else:
                row["calls"] += 1
                row["prompt_tokens"] += prompt_tokens
                row["generated_tokens"] += generated
                row["seconds"] += seconds


# ---------------------------------------------------------------------------- the wrapper
class CachedModel(LanguageModel):
    """Any backend with the reply cache (optional) and the accounting in front of it.

    ``cache=None`` keeps accounting only (``--no-cache``). Identical calls made at the same
    time in this process wait for the first instead of asking the model twice.
    """

    def __init__(self, inner: LanguageModel, cache: ReplyCache | None, usage: Usage | None = None):
        self.inner = inner
        self.cache = cache
        self.usage = usage if usage is not None else Usage()
        self._key_locks: dict[str, threading.Lock] = {}
        self._key_locks_guard = threading.Lock()

    # attributes of the protocol come from the backend
    @property
    def backend(self) -> str:
        return self.inner.backend

    @property
    def model(self) -> str:
        return self.inner.model

    @property
    def can_generate(self) -> bool:
        return self.inner.can_generate

    @property
    def supports_images(self) -> bool:
        return self.inner.supports_images

    @property
    def supports_scoring(self) -> bool:
        return self.inner.supports_scoring

    @property
    def concurrency(self) -> int:
        return self.inner.concurrency

    def __getattr__(self, name: str) -> Any:  # prompt_text, count_tokens, ... of the backend
        if name == "inner":
            raise AttributeError(name)
        return getattr(self.inner, name)

    @contextlib.contextmanager
    def _once(self, key: str) -> Iterator[None]:
        with self._key_locks_guard:
            lock = self._key_locks.setdefault(key, threading.Lock())
        with lock:
            yield

    # ------------------------------------------------------------------ generate
    def generate(
        self,
        messages: list[Message],
        *,
        max_tokens: int = 256,
        temperature: float = 0.0,
        stop: list[str] | None = None,
    ) -> Reply:
        req = request_of(
            "generate",
            self.backend,
            self.model,
            messages,
            max_tokens=max_tokens,
            temperature=temperature,
            stop=list(stop or []),
        )
        key = key_of(req)
        with self._once(key):
            hit = self.cache.get(key) if self.cache else None
            if hit is not None:
                record(self.usage, hit=True)
                return Reply(
                    text=hit["reply"]["text"],
                    backend=self.backend,
                    model=self.model,
                    prompt_tokens=hit["prompt_tokens"],
                    completion_tokens=hit["completion_tokens"],
                    seconds=hit["seconds"],
                    cached=True,
                    cache_key=key,
                )
            t0 = time.perf_counter()
            reply = self.inner.generate(
                messages, max_tokens=max_tokens, temperature=temperature, stop=stop
            )
            secs = reply.seconds or (time.perf_counter() - t0)
            record(
                self.usage,
                hit=False,
                prompt_tokens=reply.prompt_tokens,
                generated=reply.completion_tokens,
                seconds=secs,
            )
            if self.cache:
                self.cache.put(
                    key,
                    req,
                    {"text": reply.text},
                    prompt_tokens=reply.prompt_tokens,
                    completion_tokens=reply.completion_tokens,
                    seconds=secs,
                )
            return replace(reply, seconds=secs, cached=False, cache_key=key)

    # ------------------------------------------------------------------ scoring
    def _scored(self, verb: str, messages: list[Message], items: list[str]) -> Scored:
        req = request_of(verb, self.backend, self.model, messages, candidates=list(items))
        key = key_of(req)
        with self._once(key):
            hit = self.cache.get(key) if self.cache else None
            if hit is not None:
                record(self.usage, hit=True)
                return Scored(
                    values=tuple(float(v) for v in hit["reply"]["values"]),
                    backend=self.backend,
                    model=self.model,
                    prompt_tokens=hit["prompt_tokens"],
                    seconds=hit["seconds"],
                    cached=True,
                    cache_key=key,
                )
            t0 = time.perf_counter()
            res = detailed(self.inner, verb, messages, items)
            secs = res.seconds or (time.perf_counter() - t0)
            record(self.usage, hit=False, prompt_tokens=res.prompt_tokens, seconds=secs)
            if self.cache:
                self.cache.put(
                    key,
                    req,
                    {"values": list(res.values)},
                    prompt_tokens=res.prompt_tokens,
                    completion_tokens=0,
                    seconds=secs,
                )
            return replace(res, seconds=secs, cached=False, cache_key=key)

    def score_detailed(self, messages: list[Message], candidates: list[str]) -> Scored:
        return self._scored("score", messages, candidates)

    def next_token_logprobs_detailed(self, messages: list[Message], options: list[str]) -> Scored:
        return self._scored("next_token_logprobs", messages, options)


def detailed(lm: LanguageModel, verb: str, messages: list[Message], items: list[str]) -> Scored:
    """``lm.score_detailed`` or ``lm.next_token_logprobs_detailed`` (``verb`` names which)."""
    if verb == "score":
        return lm.score_detailed(messages, items)
    if verb == "next_token_logprobs":
        return lm.next_token_logprobs_detailed(messages, items)
    raise ValueError(f"unknown scoring verb {verb!r}")
