"""``tidyscene rank SCENE``: every carriable against every receptacle of the house."""

from __future__ import annotations

from pathlib import Path

import typer

from tidyscene.cli.common import JsonOpt, console, print_json, safe
from tidyscene.cli.household import HouseholdOpt
from tidyscene.cli.method import (
    BaseUrlOpt,
    CacheOpt,
    ConcurrencyOpt,
    ModeOpt,
    PreferencesOpt,
    ThresholdOpt,
    _configure,
    _profile,
    _with_preferences,
)

TOP = 3


def rank_cmd(
    scene: Path = typer.Argument(..., help="Scene graph or AEG (.json[.gz])."),
    llm: str = typer.Option(
        "prior",
        "--llm",
        help="Judge profile (see `tidyscene detect --help`); default the learned prior.",
    ),
    base_url: str | None = BaseUrlOpt,
    concurrency: int = ConcurrencyOpt,
    mode: str = ModeOpt,
    threshold: float = ThresholdOpt,
    cache: bool = CacheOpt,
    preferences: Path | None = PreferencesOpt,
    household: Path | None = HouseholdOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Score every receptacle of the house for every carriable; flag misplaced ones as
    `detect` does. The table shows the 3 best places per object."""
    from tidyscene.aeg.rank import rank
    from tidyscene.cli.household import ask_request, with_memory
    from tidyscene.llm.base import Usage
    from tidyscene.scene.io import load_scene

    choice, s = _configure(False, mode=mode, threshold=threshold)
    g = with_memory(_with_preferences(load_scene(scene), preferences),
                    ask_request(None, None, household))
    usage = Usage()
    prof = _profile(llm, choice, base_url, concurrency, cache, usage)
    res = rank(g, prof.judge, s.threshold, task=s.task)
    if json_out:
        print_json({"objects": [r.as_dict() for r in res], "usage": usage.as_dict()})
        return
    from rich.table import Table

    idx = g.index()
    rooms = g.room_index()

    def where(rid: str) -> str:
        room = rooms.get(idx[rid].room) if idx[rid].room else None
        return f"{safe(rid)} [dim]({safe(room.category) if room else 'no room'})[/dim]"

    t = Table(
        title=f"{safe(scene)}: {sum(r.misplaced for r in res)} of {len(res)} carriables misplaced; "
        f"best {TOP} places each (score 0-100)",
        title_justify="left",
    )
    for col in ("object", "on (score)", "misplaced", *(f"#{i + 1}" for i in range(TOP))):
        t.add_column(col, overflow="fold")
    for r in res:
        best = list(r.scores.items())[:TOP]
        t.add_row(
            safe(r.object),
            f"{where(r.current) if r.current else 'floor'} {r.score:.0f}",
            "[red]yes[/red]" if r.misplaced else "no",
            *(f"{where(rid)} {sc:.0f}" for rid, sc in best),
            *([""] * (TOP - len(best))),
        )
    console.print(t)


def register(app: typer.Typer) -> None:
    app.command("rank")(rank_cmd)
