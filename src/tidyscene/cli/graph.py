"""``tidyscene graph ...``: check scene-graph files and import them from other datasets."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path

import typer

from tidyscene.cli.common import JsonOpt, check_positive, console, err_console, print_json, safe
from tidyscene.scene.relations import NEAR_DISTANCE

graph_app = typer.Typer(
    help="Scene-graph files: validate, summarise, import from datasets.",
    no_args_is_help=True,
)


class ImportKind(StrEnum):
    housekeep = "housekeep"
    tidybot = "tidybot"
    conceptgraphs = "conceptgraphs"


@graph_app.command("check")
def check(
    file: Path = typer.Argument(..., help="Scene graph (.json or .json.gz)."),
    json_out: bool = JsonOpt,
) -> None:
    """Validate a scene-graph file (fields, references, and whether it can be a house: no
    object resting on itself or on two things, nothing on a carriable, metres not
    millimetres), summarise what it holds, warn about what will tidy badly."""
    from tidyscene.scene.io import load_scene
    from tidyscene.scene.lint import scene_warnings
    from tidyscene.scene.plausible import check_plausible

    g = check_plausible(load_scene(file), str(file))
    counts = g.counts()
    warnings = scene_warnings(g)
    if json_out:
        print_json({**counts, "warnings": [w.as_dict() for w in warnings]})
        return
    from rich.table import Table

    t = Table(title=f"{safe(file)} ({safe(g.name or 'unnamed')}): valid", title_justify="left")
    t.add_column("what")
    t.add_column("count", justify="right")
    t.add_row("rooms", str(counts["rooms"]))
    for k, v in counts["objects"].items():
        t.add_row(f"objects: {k}", str(v))
    for k, v in counts["relations"].items():
        t.add_row(f"relations: {k}", str(v))
    semantic = sum(1 for r in g.relations if r.kind == "semantic")
    if semantic:
        t.add_row("relations: semantic", str(semantic))
    t.add_row("areas", str(counts["areas"]))
    console.print(t)
    for w in warnings:
        err_console.print("[yellow]warning:[/yellow] " + safe(w.line(str(file))), soft_wrap=True)


@graph_app.command("relate")
def relate_cmd(
    file: Path = typer.Argument(..., help="Scene graph with boxes (.json or .json.gz)."),
    out: Path = typer.Option(..., "-o", "--output", help="Scene graph to write."),
    near: float = typer.Option(NEAR_DISTANCE, "--near", help="near when boxes are closer (m)."),
    json_out: bool = JsonOpt,
) -> None:
    """Derive near / on / support relations from the objects' boxes (semantic edges kept)."""
    from tidyscene.outputs import check_outputs
    from tidyscene.scene.io import load_scene, save_scene
    from tidyscene.scene.lint import scene_warnings
    from tidyscene.scene.relations import relate

    check_positive("--near", near)
    check_outputs({"-o": (out, "file")}, inputs=[file])
    g = relate(load_scene(file), near_threshold=near)
    save_scene(g, out)
    counts = g.counts()
    warnings = scene_warnings(g)
    if json_out:
        print_json({"output": str(out), **counts, "warnings": [w.as_dict() for w in warnings]})
        return
    r = counts["relations"]
    console.print(
        f"wrote {safe(out)}: {r['on']} on, {r['support']} support, {r['near']} near relations"
    )
    for w in warnings:
        err_console.print("[yellow]warning:[/yellow] " + safe(w.line(str(out))), soft_wrap=True)


@graph_app.command("categories")
def categories_cmd(
    kind: str | None = typer.Option(
        None, "--type", help="Only this kind: carriable | receptacle | other | room."
    ),
    check_file: Path | None = typer.Option(
        None, "--check", help="A scene graph: how the judge's household knowledge table reads "
        "each of its names (exact, alias, sub-phrase, embedding, none), to which kind, how "
        "strongly."),
    json_out: bool = JsonOpt,
) -> None:
    """The known categories (the taxonomy's and the learned prior's vocabulary), by kind; with
    --check SCENE, what the default judge's household knowledge makes of that scene's names."""
    from tidyscene.errors import InputError
    from tidyscene.scene.taxonomy import known_categories

    if check_file is not None:
        _check_names(check_file, kind, json_out)
        return

    known = known_categories()
    if kind is not None and kind not in known:
        raise InputError(f"--type {kind!r}: choose one of {', '.join(known)}")
    shown = {k: list(v) for k, v in known.items() if kind is None or k == kind}
    if json_out:
        print_json(shown)
        return
    for k, names in shown.items():
        console.print(f"[bold]{k}[/bold] ({len(names)}): " + safe(", ".join(names)),
                      soft_wrap=True)


def _check_names(file: Path, kind: str | None, json_out: bool) -> None:
    """``graph categories --check``: one row per room, carriable and receptacle."""
    from tidyscene.errors import InputError
    from tidyscene.prior.model import DEFAULT_WEIGHTS, load_model
    from tidyscene.prior.names import scene_names, summary
    from tidyscene.prior.reading import table
    from tidyscene.scene.io import load_scene

    types = ("room", "carriable", "receptacle")
    if kind is not None and kind not in types:
        raise InputError(f"--type {kind!r} with --check: choose one of {', '.join(types)}")
    g = load_scene(file)
    matcher = load_model(DEFAULT_WEIGHTS).knowledge_reading
    rows = [m for m in scene_names(g, table(matcher)) if kind is None or m.type == kind]
    counts = summary(rows)
    if json_out:
        print_json({"file": str(file), "matcher": matcher, "names": [m.as_dict() for m in rows],
                    "summary": counts})
        return
    from rich.table import Table

    t = Table(title=f"{safe(file)}: the household knowledge table (matcher {matcher})",
              title_justify="left")
    for col in ("id", "type", "category", "room", "matched", "kind", "strength"):
        t.add_column(col, justify="right" if col == "strength" else "left", overflow="fold")
    for m in rows:
        how = m.how + (f" ({', '.join(m.modifiers)})" if m.modifiers else "")
        t.add_row(safe(m.id), m.type, safe(m.category), safe(m.room), how, m.kind or "-",
                  f"{m.strength:.2f}")
    console.print(t)
    for typ, c in counts.items():
        weak = c["names"] - c["full"]
        console.print(f"{typ}: {c['full']} of {c['names']} names at full strength"
                      + (f"; {weak} weaker or unknown (judged by their meaning alone where "
                         "nothing matches)" if weak else ""))


@graph_app.command("import")
def import_(
    kind: ImportKind = typer.Argument(..., help="Source format."),
    src: Path = typer.Argument(..., help="Source file (episodes .json.gz, scenarios .yml, "
                                         "ConceptGraphs .json)."),
    out: Path = typer.Option(..., "-o", "--output", help="Scene graph to write (.json[.gz])."),
    truth: Path | None = typer.Option(None, "--truth",
                                      help="Also write the ground truth here (benchmarks)."),
    episode: int | None = typer.Option(None, "--episode", help="housekeep: episode index."),
    scenario: int | None = typer.Option(None, "--scenario",
                                        help="tidybot: scenario index (0-based)."),
    areas: bool = typer.Option(True, "--areas/--no-areas",
                               help="Compute areas by spectral clustering."),
    near: float = typer.Option(NEAR_DISTANCE, "--near", help="near when boxes are closer (m)."),
) -> None:
    """Convert a dataset scene into a tidyscene scene graph."""
    from tidyscene.errors import InputError
    from tidyscene.outputs import check_outputs, locked
    from tidyscene.scene.io import save_scene
    from tidyscene.scene.truth import save_truth

    check_positive("--near", near)
    check_outputs({"-o": (out, "file"), "--truth": (truth, "file")}, inputs=[src])
    t = None
    if kind is ImportKind.housekeep:
        if episode is None:
            raise InputError("housekeep needs --episode N")
        from tidyscene.scene.importers.housekeep import import_episode

        g, t = import_episode(src, episode, near_threshold=near)
    elif kind is ImportKind.tidybot:
        if scenario is None:
            raise InputError("tidybot needs --scenario N")
        from tidyscene.scene.importers.tidybot import import_scenario

        g, t = import_scenario(src, scenario, near_threshold=near)
    else:
        from tidyscene.scene.importers.conceptgraphs import import_file

        g = import_file(src, near_threshold=near)
    if truth is not None and t is None:
        raise InputError(f"{kind.value} files carry no ground truth; drop --truth")
    if areas:
        from tidyscene.scene.hierarchy import build_areas

        g = build_areas(g)
    with locked(out):  # a re-import reads the file it replaces: one process at a time
        if out.is_file():  # a re-import: what the user taught that file is kept
            from tidyscene.prefs.store import carry_corrections
            from tidyscene.scene.io import load_scene

            try:
                old = load_scene(out)
            except InputError as e:
                raise InputError(f"exists and is not a readable scene file ({e.problem}); "
                                 "remove it or choose another output", file=str(out)) from None
            g = carry_corrections(old, g, str(out))
        save_scene(g, out)
    if truth is not None and t is not None:
        save_truth(t, truth)
    c = g.counts()
    err_console.print(
        f"wrote {safe(out)}: {c['rooms']} rooms, {sum(c['objects'].values())} objects "
        f"({c['objects']['carriable']} carriable), {len(g.relations)} relations, "
        f"{c['areas']} areas" + (f"; truth -> {safe(truth)}" if truth else "")
    )


def register(app: typer.Typer) -> None:
    app.add_typer(graph_app, name="graph")
