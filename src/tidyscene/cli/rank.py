"""``tidyscene rank SCENE``: every carriable against every receptacle of the house."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from tidyscene.aeg.settings import configure_options
from tidyscene.cli.common import JsonOpt, console, print_json, safe
from tidyscene.cli.household import AskOptions, ask_options
from tidyscene.cli.options import (
    ModelOptions,
    PreferencesOpt,
    method_options,
    model_options,
    with_preferences_file,
)

TOP = 3


@method_options("mode", "threshold")
@model_options()
@ask_options("household")
def rank_cmd(
    scene: Path = typer.Argument(..., help="Scene graph or AEG (.json[.gz])."),
    preferences: Path | None = PreferencesOpt,
    json_out: bool = JsonOpt,
    *,
    models: ModelOptions,
    given: dict[str, Any],
    asks: AskOptions,
) -> None:
    """Score every receptacle of the house for every carriable; flag misplaced ones as
    `detect` does. The table shows the 3 best places per object."""
    from tidyscene.aeg.rank import rank
    from tidyscene.cli.household import with_memory
    from tidyscene.llm.base import Usage
    from tidyscene.scene.io import load_scene

    choice, s = configure_options(given)
    g = with_memory(with_preferences_file(load_scene(scene), preferences),
                    asks.request())
    usage = Usage()
    prof = models.profile(choice, usage)
    res = rank(g, prof.judge, s.threshold, task=s.task)
    if json_out:
        print_json({"objects": [r.as_dict() for r in res], "usage": usage.as_dict()})
        return
    from rich.table import Table

    from tidyscene.cli.method import place_words
    from tidyscene.scene.text import in_words

    idx = g.index()
    rooms = {r.id: r.category for r in g.rooms}

    def where(rid: str) -> str:
        """A place as the moves table names it: its name and room in words, and its id."""
        return place_words(idx, rooms, rid)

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
            f"{safe(in_words(idx[r.object].category))} [dim]{safe(r.object)}[/dim]",
            f"{where(r.current) if r.current else 'floor'} {r.score:.0f}",
            "[red]yes[/red]" if r.misplaced else "no",
            *(f"{where(rid)} {sc:.0f}" for rid, sc in best),
            *([""] * (TOP - len(best))),
        )
    console.print(t)


def register(app: typer.Typer) -> None:
    app.command("rank")(rank_cmd)
