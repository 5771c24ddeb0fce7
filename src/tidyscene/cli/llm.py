"""``tidyscene llm check`` and ``tidyscene cache stats|clear``: is the model there, what is kept."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from tidyscene.cli.common import JsonOpt, console, print_json, safe
from tidyscene.cli.options import BaseUrlOpt, TimeoutOpt, llm_option

#: the reply cache file. ``--cache`` is a switch elsewhere (``--cache/--no-cache``: reuse
#: replies); here the old spelling ``--cache PATH`` still names the file, hidden
CacheFileOpt = typer.Option(
    None, "--file", help="Reply cache file (default: the user cache folder's replies.sqlite)."
)
OldCacheFileOpt = typer.Option(None, "--cache", hidden=True, help="The same as --file.")


llm_app = typer.Typer(help="Language-model backends.", no_args_is_help=True)
cache_app = typer.Typer(help="The model-reply cache.", no_args_is_help=True)

CHECK_PROMPT = "Reply with one word: ready"


@llm_app.command("check")
def check(
    llm: str = llm_option("embedded", "Model (a judge-only kind is checked as a judge)"),
    base_url: str | None = BaseUrlOpt,
    timeout: float | None = TimeoutOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Send one tiny prompt (never cached) and show the reply and how long it took."""
    from tidyscene.llm import Message, check_timeout, default_timeout, parse_spec, resolve

    timeout = default_timeout() if timeout is None else check_timeout(timeout)
    t0 = time.perf_counter()
    s = parse_spec(llm)
    if s.backend.judge_only:  # not a language model: show that the judge rates
        backend, model, reply = s.kind, *_rate_once(s)
    else:
        lm = resolve(llm, base_url=base_url, timeout=timeout, cache=False, concurrency=1)
        backend, model = lm.backend, lm.model
        reply = lm.generate([Message("user", CHECK_PROMPT)], max_tokens=8).text
        if not reply.strip():  # ``content: null`` or only spaces: nothing a stage could read
            from tidyscene.errors import ModelUnavailable

            raise ModelUnavailable(
                f"{backend} {model} answered with no text (asked to reply 'ready'); every "
                "stage would read nothing from it")
    seconds = round(time.perf_counter() - t0, 3)
    if json_out:
        print_json({"backend": backend, "model": model, "reply": reply, "seconds": seconds})
        return
    console.print(f"[bold]{safe(backend)}[/] {safe(model)}: {safe(repr(reply))}  "
                  f"({seconds:.2f} s)")


def _rate_once(spec) -> tuple[str, str]:
    """``(judge name, what it said)`` for one placement question to a judge-only kind."""
    from tidyscene.judging import JudgeRequest

    judge = spec.backend.build(spec.arg)
    req = JudgeRequest(
        wording="place",
        subject_id="cup",
        subject_category="cup",
        subject_text="a cup",
        place_id="cabinet",
        place_category="cabinet",
        room_category="kitchen",
        place_text="a cabinet in the kitchen",
    )
    [j] = judge.rate([req])
    return judge.name, f"score(cup on a kitchen cabinet)={j.score:.1f}"


def _store(cache: Path | None):
    from tidyscene.llm.cache import ReplyCache

    return ReplyCache(cache)


def _cache_file(file: Path | None, old: Path | None) -> Path | None:
    """The file ``--file`` (or the old ``--cache``) names; it must exist."""
    from tidyscene.errors import InputError

    if file is not None and old is not None and file != old:
        raise InputError(f"--file {file} and --cache {old}: give one cache file")
    cache = file if file is not None else old
    if cache is not None and not cache.exists():
        raise _missing(cache)
    return cache


@cache_app.command("stats")
def stats(file: Path | None = CacheFileOpt, json_out: bool = JsonOpt,
          old: Path | None = OldCacheFileOpt) -> None:
    """How many replies are kept, by backend and model, and what they cost to get; and the
    embedding vectors kept beside them (the cache folder's vector files)."""
    from tidyscene.llm import vectors
    from tidyscene.paths import cache_dir

    cache = _cache_file(file, old)
    st = _store(cache).stats()
    st["vectors"] = vectors.stats(cache_dir())
    if json_out:
        print_json(st)
        return
    from rich.table import Table

    v = st["vectors"]
    console.print(
        f"{safe(st['path'])}: {st['entries']} replies, {st['prompt_tokens']} prompt tokens, "
        f"{st['completion_tokens']} generated tokens, {st['model_seconds']:.1f} s of model "
        f"time, {st['bytes'] / 1e6:.2f} MB"
    )
    console.print(f"{safe(v['folder'])}: {v['texts']} embedding vectors in {v['files']} "
                  f"file(s), {v['bytes'] / 1e6:.2f} MB")
    if st["by_model"]:
        table = Table("backend", "model", "verb", "entries")
        for row in st["by_model"]:
            table.add_row(safe(row["backend"]), safe(row["model"]), safe(row["verb"]),
                          str(row["entries"]))
        console.print(table)


@cache_app.command("clear")
def clear(file: Path | None = CacheFileOpt, json_out: bool = JsonOpt,
          old: Path | None = OldCacheFileOpt) -> None:
    """Delete every kept reply and the kept embedding vectors (the cache folder's vector
    files: they are computed again when next needed)."""
    from tidyscene.llm import vectors
    from tidyscene.llm.cache import CacheCorrupt, ReplyCache
    from tidyscene.paths import cache_dir

    cache = _cache_file(file, old)
    try:
        store = _store(cache)
        store.check()
        n, path, reset = store.clear(), store.path, False
    except CacheCorrupt:  # a damaged file cannot be emptied row by row: remove it
        n, path, reset = 0, ReplyCache.reset(cache), True
        _store(path).close()  # a fresh, empty cache in its place
    folder = cache_dir()
    files = vectors.clear(folder)
    if json_out:
        print_json({"path": str(path), "removed": n, "reset": reset,
                    "vectors": {"folder": str(folder), "removed_files": files}})
        return
    if reset:
        console.print(f"removed the damaged cache file {safe(path)}; it starts empty")
    else:
        console.print(f"removed {n} replies from {safe(path)}")
    console.print(f"removed {files} embedding vector file(s) from {safe(folder)}")


def _missing(path: Path):
    from tidyscene.errors import InputError

    return InputError("no such cache file", file=str(path))


def register(app: typer.Typer) -> None:
    app.add_typer(llm_app, name="llm")
    app.add_typer(cache_app, name="cache")
