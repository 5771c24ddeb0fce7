"""Options and output helpers shared by the command modules."""

from __future__ import annotations

import json
import sys
from typing import Any

import typer
from rich.console import Console

#: Tables and progress go to stderr-free stdout; errors and notes to stderr.
console = Console(highlight=False)
err_console = Console(stderr=True, highlight=False)

JsonOpt = typer.Option(False, "--json", help="Print a machine-readable JSON result.")


def print_json(data: Any) -> None:
    """Print JSON to stdout, nothing else, so ``--json`` output pipes into other tools."""
    sys.stdout.write(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False) + "\n")
    sys.stdout.flush()
