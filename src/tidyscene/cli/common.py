"""Options and output helpers shared by the command modules."""

from __future__ import annotations

import json
import sys
from typing import Any

import typer
from rich.console import Console

from tidyscene.llm.spec import llm_help

#: Tables and progress go to stderr-free stdout; errors and notes to stderr.
console = Console(highlight=False)
err_console = Console(stderr=True, highlight=False)

JsonOpt = typer.Option(False, "--json", help="Print a machine-readable JSON result.")


def print_json(data: Any) -> None:
    """Print JSON to stdout, nothing else, so ``--json`` output pipes into other tools."""
    sys.stdout.write(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False) + "\n")
    sys.stdout.flush()


# ---------------------------------------------------------------------------- model options
# Shared by every command that talks to a model (added by the llm engineer).
LlmOpt = typer.Option(
    "embedded", "--llm", help=llm_help("Model (a judge-only kind is checked as a judge)")
)
BaseUrlOpt = typer.Option(
    None, "--base-url", help="OpenAI-compatible server URL for openai: (else $OPENAI_BASE_URL)."
)
ConcurrencyOpt = typer.Option(4, "--concurrency", min=1, help="Model requests in flight (servers).")
TimeoutOpt = typer.Option(60.0, "--timeout", min=0.1, help="Seconds per model request.")
CachePathOpt = typer.Option(
    None, "--cache", help="Reply cache file (default: the user cache folder's replies.sqlite)."
)
NoCacheOpt = typer.Option(False, "--no-cache", help="Neither read nor write the reply cache.")


def cache_setting(cache: Any = None, no_cache: bool = False) -> Any:
    """What ``tidyscene.llm.resolve(cache=...)`` takes from ``--cache PATH`` / ``--no-cache``."""
    if no_cache:
        return False
    return cache if cache else True


def print_usage(usage: Any, *, json_mode: bool = False) -> None:
    """One accounting line on stderr at the end of a command that used a model.

    Under ``--json`` the numbers belong in the result's ``"usage"`` (``usage.as_dict()``), so
    stderr stays quiet unless it is a terminal.
    """
    if usage is None or (json_mode and not sys.stderr.isatty()):
        return
    d = usage.as_dict()
    err_console.print(
        f"model usage: {d['calls']} calls, {d['cache_hits']} cache hits, "
        f"{d['prompt_tokens']} prompt tokens, {d['generated_tokens']} generated tokens, "
        f"{d['seconds']:.1f} s"
    )
