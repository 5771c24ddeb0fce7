"""The benchmarks that write results directories, by name: what merging and reporting need.

Each row names the benchmark's ``aggregate`` (item records -> per-method numbers), its Markdown
report and plot, and what a merged run adds (Housekeep: the ORR data check). ``bench merge`` and
:func:`write_report` read this table instead of branching on benchmark names, so a new
benchmark is its own module (running its items, aggregating them) plus one row here and its
``tidyscene bench NAME`` command. Running stays with each benchmark's command: their options
differ.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tidyscene.bench import housekeep, report, tidybot
from tidyscene.bench.baselines import orr_check
from tidyscene.bench.runs import write_json
from tidyscene.errors import InputError


@dataclass(frozen=True)
class Benchmark:
    name: str
    aggregate: Callable[[list[dict[str, Any]], list[str]], dict[str, Any]]
    markdown: Callable[[dict[str, Any], dict[str, Any]], str]
    plot: Callable[[dict[str, Any], Path], None]
    plot_file: str
    #: what a report adds beyond the aggregate of the items (a run's and a merged run's)
    extras: Callable[[], dict[str, Any]] = field(default=lambda: {})


BENCHMARKS: dict[str, Benchmark] = {
    b.name: b
    for b in (
        Benchmark(
            "housekeep",
            housekeep.aggregate_housekeep,
            report.housekeep_markdown,
            report.plot_housekeep,
            "ndcg.png",
            extras=lambda: {"orr_check": orr_check()},
        ),
        Benchmark(
            "tidybot",
            tidybot.aggregate_tidybot,
            report.tidybot_markdown,
            report.plot_tidybot,
            "accuracy.png",
        ),
    )
}


def benchmark(name: str) -> Benchmark:
    if name not in BENCHMARKS:
        raise InputError(f"unknown benchmark {name!r}; known: {', '.join(BENCHMARKS)}")
    return BENCHMARKS[name]


def write_report(
    out: Path, bench: str, result: dict[str, Any], settings: dict[str, Any]
) -> dict[str, Path]:
    """Write ``results.json``, ``report.md`` and the plot; returns the paths written."""
    b = benchmark(bench)
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "results.json", report.clean({"bench": bench, "settings": settings, **result}))
    (out / "report.md").write_text(b.markdown(result, settings), encoding="utf-8")
    b.plot(result, out / b.plot_file)
    return {"json": out / "results.json", "markdown": out / "report.md", "plot": out / b.plot_file}
