"""Any OpenAI-compatible chat server (OpenAI, vLLM, Ollama, llama.cpp's server, LM Studio).

The SDK's own retries are switched off so that retries, backoff and the final error message are
ours: a bounded number of attempts with exponential backoff on 429, 5xx, timeouts and refused
connections, then one line that says which URL failed and why. A semaphore bounds calls in
flight (``--concurrency``), whatever the caller's thread count.

Scoring uses the logprobs of a one-token reply (``top_logprobs``), so it is exact only for
candidates that are a single token (digits, yes / no, letters) — which is what the likelihood
mode asks. Servers that return no logprobs get ``supports_scoring = False`` and ``score`` says so.
"""

from __future__ import annotations

import base64
import math
import mimetypes
import os
import random
import threading
import time
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

from tidyscene.errors import InputError, ModelReplyError, ModelUnavailable
from tidyscene.llm.base import LanguageModel, Message, Reply, Scored

DEFAULT_BASE_URL = "https://api.openai.com/v1"
LOCAL_HOSTS = {"localhost", "127.0.0.1", "::1", "0.0.0.0", "host.docker.internal"}
TOP_LOGPROBS = 20  # the most OpenAI's API allows


def image_url(image: str) -> str:
    """A data URL for a file path (or the data URL / http URL itself)."""
    if image.startswith(("data:", "http://", "https://")):
        return image
    path = Path(image)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise InputError(f"cannot read image: {e.strerror}", file=str(path)) from None
    mime = mimetypes.guess_type(path.name)[0] or "image/png"
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def to_openai_messages(messages: list[Message]) -> list[dict[str, Any]]:
    out: list[dict[str, Any]] = []
    for m in messages:
        if m.images:
            parts: list[dict[str, Any]] = [{"type": "text", "text": m.content}]
            parts += [{"type": "image_url", "image_url": {"url": image_url(i)}} for i in m.images]
            out.append({"role": m.role, "content": parts})
        else:
            out.append({"role": m.role, "content": m.content})
    return out


class OpenAIModel(LanguageModel):
    backend = "openai"
    can_generate = True
    supports_images = True  # the server decides; a text-only server answers with an error

    @classmethod
    def from_spec(cls, arg: str | None, **options: Any) -> OpenAIModel:
        return cls(arg or "", **options)

    def __init__(
        self,
        model: str,
        *,
        base_url: str | None = None,
        api_key: str | None = None,
        concurrency: int = 4,
        timeout: float = 60.0,
        retries: int = 3,
        backoff: float = 0.5,
    ):
        import openai

        self.model = model
        self.base_url = (base_url or os.environ.get("OPENAI_BASE_URL") or DEFAULT_BASE_URL).rstrip(
            "/"
        )
        parsed = urlparse(self.base_url)
        if parsed.scheme not in ("http", "https") or not parsed.netloc:
            raise InputError(f"--base-url {self.base_url!r} is not an http(s) URL")
        key = api_key or os.environ.get("OPENAI_API_KEY")
        if not key:
            if (parsed.hostname or "") in LOCAL_HOSTS:
                key = "sk-no-key-needed-for-a-local-server"
            else:
                raise ModelUnavailable(f"OPENAI_API_KEY is not set (needed for {self.base_url})")
        self.concurrency = max(1, int(concurrency))
        self.timeout = float(timeout)
        self.retries = max(0, int(retries))
        self.backoff = float(backoff)
        self._sem = threading.BoundedSemaphore(self.concurrency)
        self._client = openai.OpenAI(
            base_url=self.base_url, api_key=key, timeout=self.timeout, max_retries=0
        )
        self._scoring: bool | None = None
        self._scoring_lock = threading.Lock()

    # ----------------------------------------------------------------- calls with retries
    def _call(self, what: str, **kwargs: Any):
        with self._sem:  # a slot is held through the retries: --concurrency bounds load
            return self._attempts(what, kwargs)

    def _attempts(self, what: str, kwargs: dict[str, Any]):
        import openai

        last: Exception | None = None
        deadline = time.monotonic() + self.timeout  # the whole call, retries included
        attempts = 0
        for attempt in range(self.retries + 1):
            if attempt:
                delay = self.backoff * (2 ** (attempt - 1)) * (0.75 + 0.5 * random.random())
                if time.monotonic() + delay >= deadline:
                    break
                time.sleep(delay)
            left = deadline - time.monotonic()
            if left <= 0:
                break
            attempts += 1
            try:
                resp = self._client.chat.completions.create(
                    model=self.model, timeout=left, **kwargs
                )
            except (ValueError, openai.APIResponseValidationError) as e:  # JSONDecodeError too
                raise ModelUnavailable(
                    f"{self.base_url} answered the {what} request with a body that is not an "
                    f"OpenAI chat reply ({type(e).__name__}); is --base-url the API's /v1 URL?"
                ) from None
            except openai.AuthenticationError:
                raise ModelUnavailable(
                    f"{self.base_url} rejected the API key (HTTP 401); check OPENAI_API_KEY"
                ) from None
            except openai.PermissionDeniedError:
                raise ModelUnavailable(f"{self.base_url} refused access (HTTP 403)") from None
            except openai.NotFoundError:
                raise ModelUnavailable(
                    f"{self.base_url} has no model {self.model!r} or no chat endpoint (HTTP 404)"
                ) from None
            except openai.RateLimitError as e:
                last = e
            except openai.APIStatusError as e:
                if "logprobs" in kwargs and "logprob" in _short(e).lower():
                    # a server that cannot give logprobs says so; asking again will not help
                    raise ModelUnavailable(
                        f"{self.base_url} refused the logprobs request (HTTP {e.status_code}): "
                        f"{_short(e)}"
                    ) from None
                if e.status_code >= 500:
                    last = e
                    continue
                raise ModelUnavailable(
                    f"{self.base_url} refused the {what} request (HTTP {e.status_code}): "
                    f"{_short(e)}"
                ) from None
            except (openai.APITimeoutError, openai.APIConnectionError) as e:
                last = e
            else:
                return self._checked(resp, what)
        raise ModelUnavailable(
            f"{self.base_url} failed after {attempts} attempt(s) within {self.timeout:g} s: "
            f"{_describe(last)}"
        )

    def _checked(self, resp: Any, what: str) -> Any:
        """The reply has the shape of a chat completion: a list of choices with a message.

        The SDK builds its objects without validating them, so an HTML page or ``{"foo": 1}``
        served with status 200 would otherwise read as an empty answer.
        """
        choices = getattr(resp, "choices", None)
        problem = None
        if isinstance(resp, str | bytes):
            problem = f"text ({str(resp)[:40]!r}...)"
        elif not isinstance(choices, list) or not choices:
            problem = "a JSON body without choices"
        else:
            msg = getattr(choices[0], "message", None)
            content = getattr(msg, "content", None)
            if msg is None or not (content is None or isinstance(content, str)):
                problem = "a choice without a text message"
        usage = getattr(resp, "usage", None) if problem is None else None
        for name in ("prompt_tokens", "completion_tokens", "total_tokens"):
            n = getattr(usage, name, None) if usage is not None else None
            if n is not None and (isinstance(n, bool) or not isinstance(n, int) or n < 0):
                problem = f"usage.{name} = {n!r} (a count of tokens is a whole number >= 0)"
                break
        if problem is not None:
            raise ModelUnavailable(
                f"{self.base_url} answered the {what} request with {problem}, not an OpenAI "
                "chat reply; is --base-url the API's /v1 URL?"
            )
        return resp

    # ----------------------------------------------------------------- protocol
    def generate(
        self,
        messages: list[Message],
        *,
        max_tokens: int = 256,
        temperature: float = 0.0,
        stop: list[str] | None = None,
    ) -> Reply:
        t0 = time.perf_counter()
        kw: dict[str, Any] = {
            "messages": to_openai_messages(messages),
            "max_tokens": max_tokens,
            "temperature": temperature,
        }
        if stop:
            kw["stop"] = stop
        if temperature == 0:
            kw["seed"] = 0
        resp = self._call("chat", **kw)
        text = resp.choices[0].message.content or ""
        usage = getattr(resp, "usage", None)
        return Reply(
            text=text.strip(),
            backend=self.backend,
            model=self.model,
            prompt_tokens=int(getattr(usage, "prompt_tokens", 0) or 0),
            completion_tokens=int(getattr(usage, "completion_tokens", 0) or 0),
            seconds=time.perf_counter() - t0,
        )

    def _top_logprobs(self, messages: list[Message]) -> tuple[dict[str, float], int] | None:
        resp = self._call(
            "logprobs",
            messages=to_openai_messages(messages),
            max_tokens=1,
            temperature=0.0,
            logprobs=True,
            top_logprobs=TOP_LOGPROBS,
        )
        choice = resp.choices[0]
        content = getattr(getattr(choice, "logprobs", None), "content", None)
        if not content:
            return None
        table: dict[str, float] = {}
        try:
            first = content[0]
            for alt in [*(getattr(first, "top_logprobs", None) or []), first]:
                tok, lp = alt.token, float(alt.logprob)
                if not isinstance(tok, str) or math.isnan(lp) or lp > 1e-6:
                    raise ValueError(f"token {tok!r} with log-probability {lp}")
                table[tok] = max(table.get(tok, -math.inf), lp)
        except (AttributeError, TypeError, ValueError, IndexError) as e:
            raise ModelUnavailable(
                f"{self.base_url} sent logprobs that are not OpenAI's shape ({e})"
            ) from None
        prompt_tokens = int(getattr(getattr(resp, "usage", None), "prompt_tokens", 0) or 0)
        return table, prompt_tokens

    @property
    def supports_scoring(self) -> bool:
        """Whether the server returns logprobs; asked once (one 1-token call) and remembered."""
        with self._scoring_lock:
            if self._scoring is None:
                try:
                    got = self._top_logprobs([Message("user", "Say yes.")])
                except ModelUnavailable as e:
                    if "refused the logprobs request" not in str(e):
                        raise
                    got = None
                self._scoring = got is not None
            return self._scoring

    def next_token_logprobs_detailed(self, messages: list[Message], options: list[str]) -> Scored:
        """Log-probability of each option as the reply's first token.

        Options missing from the server's top 20 share the probability mass the top 20 leave,
        an estimate that never ranks them above a listed option.
        """
        t0 = time.perf_counter()
        try:
            got = self._top_logprobs(messages)
        except ModelUnavailable as e:
            if "refused the logprobs request" not in str(e):
                raise
            got = None
        if got is None:
            self._scoring = False
            raise ModelUnavailable(
                f"{self.base_url} returns no logprobs for {self.model!r}, so it cannot score "
                "candidates; use a generate-mode judge with this server"
            )
        table, prompt_tokens = got
        norm: dict[str, float] = {}
        for tok, lp in table.items():
            k = tok.strip()
            norm[k] = _logaddexp(norm.get(k, -math.inf), lp)
        found = {o: norm[o.strip()] for o in options if o.strip() in norm}
        if not found:
            # the reply starts with none of the options ("banana"): scores read from it would
            # be the same guess for every option, so it is an unreadable reply, not a score
            seen = ", ".join(repr(t) for t in sorted(table, key=lambda t: -table[t])[:3])
            raise ModelReplyError(
                f"{self.model!r} at {self.base_url} starts its reply with none of the "
                f"{len(options)} options (its likeliest first tokens: {seen})"
            )
        missing = [o for o in options if o not in found]
        if missing:
            listed = sum(math.exp(v) for v in table.values())
            floor = min(table.values())
            rest = max(1.0 - listed, 1e-12) / len(missing)
            for o in missing:
                found[o] = min(math.log(rest), floor)
        return Scored(
            values=tuple(found[o] for o in options),
            backend=self.backend,
            model=self.model,
            prompt_tokens=prompt_tokens,
            seconds=time.perf_counter() - t0,
        )

    def score_detailed(self, messages: list[Message], candidates: list[str]) -> Scored:
        """Chat servers give no likelihood of a given continuation; first-token logprobs it is."""
        return self.next_token_logprobs_detailed(messages, candidates)

    def list_models(self) -> list[str]:
        """Model ids the server offers (used by ``llm check`` to explain a wrong model name)."""
        import openai

        try:
            return [m.id for m in self._client.models.list()]
        except openai.APIError as e:
            raise ModelUnavailable(f"{self.base_url}: cannot list models: {_describe(e)}") from None


def _logaddexp(a: float, b: float) -> float:
    if a == -math.inf:
        return b
    if b == -math.inf:
        return a
    m = max(a, b)
    return m + math.log(math.exp(a - m) + math.exp(b - m))


def _short(e: Exception) -> str:
    body = getattr(e, "body", None)
    if isinstance(body, dict):
        msg = body.get("message") or (body.get("error") or {}).get("message")
        if msg:
            return str(msg).splitlines()[0][:200]
    return str(e).splitlines()[0][:200]


def _describe(e: Exception | None) -> str:
    import openai

    if e is None:
        return "timed out"
    if isinstance(e, openai.APITimeoutError):
        return "timed out"
    if isinstance(e, openai.APIConnectionError):
        cause = e.__cause__ or e.__context__
        return f"cannot connect ({type(cause).__name__ if cause else 'connection error'})"
    if isinstance(e, openai.APIStatusError):
        return f"HTTP {e.status_code}: {_short(e)}"
    return _short(e)
