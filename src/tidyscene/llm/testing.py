"""Real peers for tests: llama-cpp-python's OpenAI-compatible server on loopback, and a tiny
HTTP front that fails on purpose before passing requests through.

These are not mocks: the server is the same program a user would point ``--base-url`` at, with
the embedded GGUF loaded; the flaky front forwards real bytes to it.
"""

from __future__ import annotations

import contextlib
import http.server
import os
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class LocalServer:
    base_url: str  # ends in /v1
    port: int
    model: str  # the model id the server answers to
    process: subprocess.Popen
    log: Path

    def kill(self) -> None:
        """Kill the server outright, as a crash would."""
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait(timeout=10)


@contextlib.contextmanager
def local_server(
    model_path: str | Path | None = None,
    *,
    logits_all: bool = True,
    n_ctx: int = 2048,
    ready_timeout: float = 120.0,
    extra_args: tuple[str, ...] = (),
) -> Iterator[LocalServer]:
    """Start ``python -m llama_cpp.server`` on 127.0.0.1 with a GGUF (default: the embedded one);
    wait until ``/v1/models`` answers; kill it on exit.

    ``logits_all=False`` gives a server that cannot return logprobs.
    """
    from tidyscene.llm.llamacpp import embedded_model_path

    path = Path(model_path) if model_path else embedded_model_path()
    port = free_port()
    alias = "smollm2"
    log = Path(os.environ.get("TMPDIR", "/tmp")) / f"tidyscene-llama-server-{port}.log"
    cmd = [
        sys.executable, "-m", "llama_cpp.server",
        "--model", str(path), "--model_alias", alias,
        "--host", "127.0.0.1", "--port", str(port),
        "--n_ctx", str(n_ctx), "--n_threads", "2",
        "--logits_all", "true" if logits_all else "false",
        *extra_args,
    ]  # fmt: skip
    env = dict(os.environ, HF_HUB_OFFLINE="1")
    with open(log, "wb") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=env)
    server = LocalServer(f"http://127.0.0.1:{port}/v1", port, alias, proc, log)
    try:
        _wait_ready(server, ready_timeout)
        yield server
    finally:
        if proc.poll() is None:
            proc.terminate()
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=10)
        with contextlib.suppress(OSError):
            log.unlink()


def _wait_ready(server: LocalServer, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if server.process.poll() is not None:
            tail = server.log.read_text(errors="replace")[-800:]
            raise RuntimeError(f"llama_cpp.server exited with {server.process.returncode}: {tail}")
        try:
            with urllib.request.urlopen(f"{server.base_url}/models", timeout=2) as r:
                if r.status == 200:
                    return
        except (urllib.error.URLError, ConnectionError, TimeoutError):
            pass
        time.sleep(0.3)
    raise RuntimeError(f"llama_cpp.server did not answer within {timeout:.0f} s")


# ---------------------------------------------------------------------------- a flaky front
@dataclass
class FlakyFront:
    """Answers the first ``failures`` POSTs with ``status``, then forwards to ``upstream``."""

    base_url: str
    failures: int
    status: int
    seen: list[int] = field(default_factory=list)  # status codes answered, in order

    @property
    def forwarded(self) -> int:
        return sum(1 for s in self.seen if s == 200)


@contextlib.contextmanager
def flaky_front(upstream: str, *, failures: int = 2, status: int = 500) -> Iterator[FlakyFront]:
    """A loopback HTTP server in a thread that fails ``failures`` times, then proxies."""
    port = free_port()
    front = FlakyFront(f"http://127.0.0.1:{port}/v1", failures, status)
    lock = threading.Lock()
    origin = upstream.rsplit("/v1", 1)[0]

    class Handler(http.server.BaseHTTPRequestHandler):
        def log_message(self, *args) -> None:  # keep test output clean
            pass

        def _forward(self, body: bytes | None) -> None:
            req = urllib.request.Request(
                origin + self.path, data=body, method=self.command,
                headers={"Content-Type": self.headers.get("Content-Type", "application/json")},
            )  # fmt: skip
            try:
                with urllib.request.urlopen(req, timeout=120) as r:
                    code, data = r.status, r.read()
            except urllib.error.HTTPError as e:
                code, data = e.code, e.read()
            with lock:  # before the reply: the client may read ``seen`` as soon as it has it
                front.seen.append(code)
            self.send_response(code)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(data)))
            self.end_headers()
            self.wfile.write(data)

        def do_GET(self) -> None:
            self._forward(None)

        def do_POST(self) -> None:
            body = self.rfile.read(int(self.headers.get("Content-Length", 0)))
            with lock:
                fail = sum(1 for s in front.seen if s == front.status) < front.failures
                if fail:
                    front.seen.append(front.status)
            if fail:
                data = b'{"error": {"message": "injected failure", "type": "server_error"}}'
                self.send_response(front.status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                if front.status == 429:
                    self.send_header("Retry-After", "0")
                self.end_headers()
                self.wfile.write(data)
                return
            self._forward(body)

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", port), Handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield front
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=5)
