"""Running hostile cases through the installed ``tidyscene`` console script, in parallel.

Each :class:`Case` gets its own folder, writes its inputs there, names the files whose bytes
must survive the command (``keep``), and states the exit code and the words its one error line
must hold. The console script is the one next to the test interpreter (what ``make`` installs);
``PYTHONPATH`` puts this checkout's ``src`` first, so it runs the code under test even from a
shared virtualenv.

The HTTP server here is the hostile peer itself -- a server answering 200 with HTML, with
``{"foo": 1}``, with a reply that never holds a digit -- not a stand-in for a real one.
"""

from __future__ import annotations

import contextlib
import http.server
import json
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
EXE = Path(sys.executable).parent / "tidyscene"
EXAMPLE = ROOT / "examples" / "merom_1_ep0.json"
EPISODES = SRC / "tidyscene" / "data" / "housekeep" / "episodes" / "val__Merom_1_int.json.gz"


def env_for(case_dir: Path, extra: dict[str, str] | None = None) -> dict[str, str]:
    env = {
        **os.environ,
        "PYTHONPATH": str(SRC) + os.pathsep + os.environ.get("PYTHONPATH", ""),
        "TIDYSCENE_CACHE_DIR": str(case_dir / "cache"),
        "TIDYSCENE_THREADS": "1",
        "OMP_NUM_THREADS": "1",
        "HF_HUB_OFFLINE": "1",
        "COLUMNS": "200",
    }
    for k in ("TIDYSCENE_TIMEOUT",):
        env.pop(k, None)
    env.update(extra or {})
    return env


@dataclass
class Result:
    code: int
    out: str
    err: str
    seconds: float
    before: dict[str, bytes | None] = field(default_factory=dict)
    after: dict[str, bytes | None] = field(default_factory=dict)
    leftovers: list[str] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass
class Case:
    """One hostile run: ``prepare(dir, base)`` writes inputs and returns the arguments."""

    name: str
    cause: str
    prepare: Callable[[Path, dict[str, Any]], list[str]]
    code: int = 2
    needles: tuple[str, ...] = ()
    keep: tuple[str, ...] = ()
    env: dict[str, str] = field(default_factory=dict)
    check: Callable[[Result, Path], None] | None = None
    run: Callable[[list[str], dict[str, str], Path], Result] | None = None
    timeout: float = 600.0  # generous: a loaded shared machine runs a cold tidy for minutes


def snapshot(case_dir: Path, names: tuple[str, ...]) -> dict[str, bytes | None]:
    out: dict[str, bytes | None] = {}
    for n in names:
        p = case_dir / n
        out[n] = p.read_bytes() if p.is_file() else None
    return out


def run_process(args: list[str], env: dict[str, str], cwd: Path, timeout: float = 600.0) -> Result:
    t0 = time.monotonic()
    p = subprocess.run([str(EXE), *args], capture_output=True, text=True, env=env, cwd=cwd,
                       timeout=timeout, errors="replace")
    return Result(p.returncode, p.stdout, p.stderr, time.monotonic() - t0)


def run_case(case: Case, base: dict[str, Any], root: Path) -> Result:
    d = root / case.name
    d.mkdir(parents=True, exist_ok=True)
    args = [str(a) for a in case.prepare(d, base)]
    before = snapshot(d, case.keep)
    env = env_for(d, case.env)
    runner = case.run or (lambda a, e, c: run_process(a, e, c, case.timeout))
    try:
        res = runner(args, env, d)
    except subprocess.TimeoutExpired as e:  # this case fails, the others still report
        res = Result(-9, "", f"timed out after {e.timeout} s", case.timeout)
    res.before, res.after = before, snapshot(d, case.keep)
    res.leftovers = sorted(str(p.relative_to(d)) for p in d.rglob(".*.tmp"))
    return res


def run_all(cases: list[Case], base: dict[str, Any], root: Path, workers: int = 4
            ) -> dict[str, Result]:
    """Every case at once on a few threads: the processes, not Python, do the work."""
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {c.name: pool.submit(run_case, c, base, root) for c in cases}
        return {name: f.result() for name, f in futures.items()}


def error_lines(err: str) -> list[str]:
    """What a user sees on stderr: progress bars redraw with ``\\r``, so keep the last redraw."""
    return [ln.rsplit("\r", 1)[-1] for ln in err.split("\n") if ln.rsplit("\r", 1)[-1].strip()]


def assert_case(case: Case, res: Result) -> None:
    where = f"{case.name}: exit {res.code}\n--- stderr\n{res.err[-3000:]}\n--- stdout\n" \
            f"{res.out[-1500:]}"
    assert "Traceback" not in res.err, where
    assert res.code == case.code, where
    if case.code != 0:
        lines = error_lines(res.err)
        assert len(lines) == 1, where
        line = lines[0].lower()
        assert "error" in line or "interrupted" in line, where
        for n in case.needles:
            assert n.lower() in line, f"{n!r} not in the error line\n{where}"
        assert all(ch == "\t" or ord(ch) >= 32 for ch in lines[0]), where
        assert res.out == "", where
    for name in case.keep:
        assert res.after[name] == res.before[name], f"{case.name}: {name} was changed\n{where}"
    assert not res.leftovers, f"{case.name}: temporary files left: {res.leftovers}"


# ---------------------------------------------------------------------------- hostile server
def chat_reply(content: str, logprob_tokens: list[tuple[str, float]] | None = None) -> bytes:
    choice: dict[str, Any] = {"index": 0, "finish_reason": "stop",
                              "message": {"role": "assistant", "content": content}}
    if logprob_tokens:
        first, lp = logprob_tokens[0]
        choice["logprobs"] = {"content": [{
            "token": first, "logprob": lp, "bytes": None,
            "top_logprobs": [{"token": t, "logprob": v, "bytes": None}
                             for t, v in logprob_tokens]}]}
    body = {"id": "x", "object": "chat.completion", "created": 0, "model": "m",
            "choices": [choice], "usage": {"prompt_tokens": 5, "completion_tokens": 2,
                                           "total_tokens": 7}}
    return json.dumps(body).encode()


#: path prefix -> (content type, body, seconds to wait first)
ROUTES: dict[str, tuple[str, bytes, float]] = {
    "/html": ("text/html", b"<html><body>Welcome to nginx!</body></html>", 0.0),
    "/foo": ("application/json", b'{"foo": 1}', 0.0),
    "/notjson": ("application/json", b"this is not json", 0.0),
    "/banana": ("application/json",
                chat_reply("banana banana banana", [("banana", -0.01), ("ban", -5.0)]), 0.0),
    "/markup": ("application/json", chat_reply("[/] [/bold] \x1b[2J\x1b[31mready\x07"), 0.0),
    "/badlogprobs": ("application/json",
                     json.dumps({"id": "x", "object": "chat.completion", "created": 0,
                                 "model": "m", "choices": [{
                                     "index": 0, "finish_reason": "stop",
                                     "message": {"role": "assistant", "content": "5"},
                                     "logprobs": {"content": [{
                                         "token": "5", "logprob": "high", "bytes": None,
                                         "top_logprobs": []}]}}]}).encode(), 0.0),
    "/slow": ("application/json", chat_reply("ready"), 5.0),
}


@contextlib.contextmanager
def hostile_server() -> Iterator[str]:
    """``http://127.0.0.1:PORT``; ``<url>/html/v1`` etc. answer as :data:`ROUTES` says."""

    class Handler(http.server.BaseHTTPRequestHandler):
        def log_message(self, *args: Any) -> None:
            pass

        def _answer(self) -> None:
            n = int(self.headers.get("Content-Length", 0) or 0)
            if n:
                self.rfile.read(n)
            prefix = "/" + self.path.strip("/").split("/", 1)[0]
            ctype, body, wait = ROUTES.get(prefix, ("text/plain", b"no route", 0.0))
            if wait:
                time.sleep(wait)
            try:
                self.send_response(200)
                self.send_header("Content-Type", ctype)
                self.send_header("Content-Length", str(len(body)))
                self.end_headers()
                self.wfile.write(body)
            except (BrokenPipeError, ConnectionResetError):
                pass

        do_GET = _answer
        do_POST = _answer

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    httpd.daemon_threads = True
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()


# ---------------------------------------------------------------------------- special runners
def interrupt_after_first_item(args: list[str], env: dict[str, str], cwd: Path) -> Result:
    """Ctrl-C (SIGINT) once the run has finished its first item, as a user would press it."""
    t0 = time.monotonic()
    p = subprocess.Popen([str(EXE), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=env, cwd=cwd)
    items = cwd / "out" / "items.jsonl"
    deadline = time.monotonic() + 500
    while time.monotonic() < deadline and p.poll() is None:
        if items.exists() and items.stat().st_size > 0:
            break
        time.sleep(0.05)
    sent = p.poll() is None
    if sent:
        p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=300)
    return Result(p.returncode, out, err, time.monotonic() - t0, extra={"sent": sent})


def closed_stdout(args: list[str], env: dict[str, str], cwd: Path) -> Result:
    """``tidyscene ... | head -0``: the reader is gone before the command writes."""
    t0 = time.monotonic()
    r, w = os.pipe()
    os.close(r)
    try:
        p = subprocess.run([str(EXE), *args], stdout=w, stderr=subprocess.PIPE, text=True,
                           env=env, cwd=cwd, timeout=600)
    finally:
        os.close(w)
    return Result(p.returncode, "", p.stderr, time.monotonic() - t0)
