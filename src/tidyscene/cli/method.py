"""The method's commands: ``enhance``, ``detect``, ``plan``, ``tidy``, ``apply``, ``heatmap``.

Thin: options are parsed here, the work is in :mod:`tidyscene.aeg`. Every command that calls a
model shows progress on stderr and ends with the usage line (calls, cache hits, tokens); the
reply cache keeps every finished call, so an interrupted run resumes where it stopped.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import typer

from tidyscene.aeg.settings import configure_options
from tidyscene.cli.common import (
    BatchOutOpt,
    JsonOpt,
    RayOpt,
    console,
    err_console,
    print_json,
    safe,
)
from tidyscene.cli.household import AskOptions, ask_options
from tidyscene.cli.options import (
    PLANNING,
    TIDYING,
    ModelOptions,
    PreferencesOpt,
    llm_option,
    method_options,
    model_options,
    with_preferences_file,
)


def _usage_line(usage) -> None:
    u = usage.as_dict()
    err_console.print(
        f"[dim]model calls {u['calls']} (cache hits {u['cache_hits']}), "
        f"prompt tokens {u['prompt_tokens']}, generated {u['generated_tokens']}, "
        f"model time {u['seconds']:.1f} s[/dim]"
    )


def _load_aeg(path: Path):
    """The scene (or AEG) a method command acts on: valid, and plausible as a house
    (:mod:`tidyscene.scene.plausible`), before any model is asked about it."""
    from tidyscene.scene.io import load_scene
    from tidyscene.scene.plausible import check_plausible

    return check_plausible(load_scene(path), str(path))


def first_sentence(text: str | None) -> str:
    """The table shows whole sentences only (a cut one would say something untrue); the full
    text is in the plan file, the report and ``--json``."""
    import re

    if not text:
        return ""
    m = re.match(r"(.+?[.!?])(\s|$)", text.strip(), re.S)
    return m.group(1) if m else text.strip()


def _names(g) -> dict[str, str]:
    """Node names as every text shown spells them (:func:`tidyscene.scene.text.in_words`)."""
    from tidyscene.scene.text import in_words

    return {o.id: in_words(o.category) for o in g.objects}


def _misplaced_table(judgements, g, title: str):
    from rich.table import Table

    names = _names(g)
    t = Table(title=title, title_justify="left")
    for col, j in (
        ("object", "left"),
        ("on", "left"),
        ("score", "right"),
        ("misplaced", "left"),
        ("analysis", "left"),
    ):
        t.add_column(col, justify=j, overflow="fold")
    for m in judgements:
        on = names.get(m.receptacle, "floor") if m.receptacle else "floor"
        # a judge without words (the prior) still gets its reason: the score and the verdict
        why = m.analysis or (f"scores {m.score:.0f} on the {on}: "
                             + ("flagged as misplaced." if m.misplaced else "it may stay."))
        t.add_row(
            f"{safe(names.get(m.object, m.object))} [dim]{safe(m.object)}[/dim]",
            safe(on),
            f"{m.score:.0f}",
            "[red]yes[/red]" if m.misplaced else "no",
            safe(first_sentence(why)),
        )
    return t


def place_words(idx: dict, rooms: dict[str, str], rid: str) -> str:
    """A receptacle for a table cell: its name, its room and its id (two shelves differ)."""
    from tidyscene.scene.text import in_words, room_words

    o = idx.get(rid)
    if o is None:
        return safe(rid)
    room = f" in the {room_words(rooms[o.room])}" if o.room in rooms else ""
    return f"{safe(in_words(o.category) + room)} [dim]{safe(rid)}[/dim]"


def _moves_table(moves, g, title: str = "moves"):
    from rich.table import Table

    names = _names(g)
    idx, rooms = g.index(), {r.id: r.category for r in g.rooms}
    t = Table(title=title, title_justify="left")
    for col in ("object", "from", "to", "next best", "analysis"):
        t.add_column(col, overflow="fold")
    for mv in moves:
        t.add_row(
            f"{safe(names.get(mv.object, mv.object))} [dim]{safe(mv.object)}[/dim]",
            safe(names.get(mv.from_, "floor") if mv.from_ else "floor"),
            f"[green]{safe(names.get(mv.to, mv.to))}[/green] [dim]{safe(mv.to)}[/dim]",
            "; ".join(f"{place_words(idx, rooms, r)} ({mv.scores[r]:.0f})" if r in mv.scores
                      else place_words(idx, rooms, r) for r in mv.ranking[1:4]),
            safe(first_sentence(mv.analysis)),
        )
    return t


def _unsure_table(unsure, g):
    from rich.table import Table

    names = _names(g)
    t = Table(title="unsure, left in place", title_justify="left")
    for col in ("object", "stays on", "why"):
        t.add_column(col, overflow="fold")
    for u in unsure:
        t.add_row(
            f"{safe(names.get(u.object, u.object))} [dim]{safe(u.object)}[/dim]",
            safe(names.get(u.receptacle, "floor") if u.receptacle else "floor"),
            safe(u.reason),
        )
    return t


@method_options("context", "fast")
@model_options(llm_option("embedded"))  # enhance exists to have a language model write the AEG
def enhance_cmd(
    scene: Path = typer.Argument(..., help="Scene graph (.json[.gz])."),
    out: Path = typer.Option(..., "-o", "--output", help="AEG file to write."),
    json_out: bool = JsonOpt,
    *,
    models: ModelOptions,
    given: dict[str, Any],
) -> None:
    """Build the affordance-enhanced graph (AEG) of a scene."""
    from tidyscene.aeg.enhance import analyse_lazily, enhance
    from tidyscene.llm.base import Usage
    from tidyscene.llm.cache import stage
    from tidyscene.outputs import check_outputs
    from tidyscene.scene.io import save_scene

    choice, s = configure_options(given)
    check_outputs({"-o": (out, "file")}, inputs=[scene])
    g = _load_aeg(scene)
    usage = Usage()
    prof = models.profile(choice, usage)
    with stage("enhance"):
        aeg = enhance(g, prof.lm, context=s.context)
        if s.context == "lazy":  # the nodes a plan can read: carriables and receptacles
            ids = [o.id for o in aeg.objects if o.type in ("carriable", "receptacle")]
            analyse_lazily(aeg, prof.lm, ids, max_tokens=s.lazy_tokens)
    save_scene(aeg, out)
    info = {
        "output": str(out),
        "affordances": sum(1 for o in aeg.objects if o.affordance is not None),
        "areas_named": sum(1 for a in aeg.areas if a.name),
        "semantic_edges": sum(1 for r in aeg.relations if r.kind == "semantic"),
        "replies": len(aeg.provenance),
        "aeg": aeg.meta.get("aeg", {}),
        "usage": usage.as_dict(),
    }
    if json_out:
        print_json(info)
        return
    console.print(
        f"wrote {safe(out)}: {info['affordances']} affordances, {info['areas_named']} named "
        f"areas, {info['semantic_edges']} semantic edges ({safe(info['aeg'].get('affordances'))})"
    )
    _usage_line(usage)


@method_options("mode", "threshold", "prompting", "fast")
@model_options()
def detect_cmd(
    aeg_file: Path = typer.Argument(..., metavar="AEG", help="AEG (or plain scene) file."),
    json_out: bool = JsonOpt,
    *,
    models: ModelOptions,
    given: dict[str, Any],
) -> None:
    """Judge every carriable on its current receptacle; misplaced ones first."""
    from tidyscene.aeg.detect import detect
    from tidyscene.llm.base import Usage
    from tidyscene.llm.cache import stage

    choice, s = configure_options(given)
    g = _load_aeg(aeg_file)
    usage = Usage()
    prof = models.profile(choice, usage)
    with stage("detect"):
        res = detect(g, prof.judge, s.threshold, task=s.task)
    if json_out:
        print_json(
            {
                "misplaced": [
                    {"object": m.object, "receptacle": m.receptacle, "score": m.score}
                    for m in res
                    if m.misplaced
                ],
                "judgements": [m.model_dump(mode="json") for m in res],
                "usage": usage.as_dict(),
            }
        )
        return
    console.print(
        _misplaced_table(
            res,
            g,
            f"{safe(aeg_file)}: {sum(m.misplaced for m in res)} of {len(res)} carriables "
            "misplaced",
        )
    )
    _usage_line(usage)


@method_options(*PLANNING)
@model_options()
@ask_options()
def plan_cmd(
    aeg_file: Path = typer.Argument(..., metavar="AEG", help="AEG (or plain scene) file."),
    out: Path | None = typer.Option(None, "-o", "--output", help="Plan file to write."),
    preferences: Path | None = PreferencesOpt,
    json_out: bool = JsonOpt,
    *,
    models: ModelOptions,
    given: dict[str, Any],
    asks: AskOptions,
) -> None:
    """Detect, then plan a target receptacle for every misplaced carriable of an AEG."""
    from tidyscene.cli.household import with_memory
    from tidyscene.outputs import check_outputs

    configured = configure_options(given)
    check_outputs({"-o": (out, "file"), **asks.outputs()},
                  inputs=[aeg_file, preferences, asks.answers])
    req = asks.request()
    g = with_memory(with_preferences_file(_load_aeg(aeg_file), preferences), req)
    _run(g, models, configured, _Outputs(out, json_out), enhance_first=False, ask=req)


@method_options(*TIDYING)
@model_options()
@ask_options()
def tidy_cmd(
    scene: list[Path] = typer.Argument(
        ..., help="Scene graph (.json[.gz]); several with --out DIR."),
    out: Path = typer.Option(None, "-o", "--output", help="Plan file to write."),
    report: Path | None = typer.Option(None, "--report", help="Also write an HTML report."),
    plot: Path | None = typer.Option(None, "--plot", help="Also draw the plan (PNG)."),
    preferences: Path | None = PreferencesOpt,
    batch_out: Path | None = BatchOutOpt,
    ray: str | None = RayOpt,
    json_out: bool = JsonOpt,
    *,
    models: ModelOptions,
    given: dict[str, Any],
    asks: AskOptions,
) -> None:
    """Tidy the house: enhance, detect misplaced objects, plan where each should go. Objects
    with no clearly better place stay where they are (unsure); every text shown is checked.
    Many houses: ``tidy SCENE... --out DIR [--ray]`` writes DIR/NAME.plan.json for each.
    With --ask N it first asks about the objects it is least sure of."""
    from tidyscene.cli.household import with_memory
    from tidyscene.outputs import check_outputs

    configured = configure_options(given)
    if batch_out is not None or len(scene) > 1 or ray is not None:
        from tidyscene.cli.batch import single_options, tidy_batch

        if asks.given:
            from tidyscene.errors import InputError

            raise InputError("--ask, --answers and --household take one scene (one house): "
                             "run tidy once per scene")

        single_options("scene", len(scene), batch_out, ray, output=out, report=report,
                       plot=plot)
        choice, s = configured
        return tidy_batch(scene, batch_out, llm=models.llm, choice=choice, settings=s,
                          base_url=models.base_url, concurrency=models.concurrency,
                          cache=models.cache, preferences=preferences, ray=ray,
                          json_out=json_out)
    if out is None:
        from tidyscene.errors import InputError

        raise InputError("give -o FILE for the plan (or --out DIR for several scenes)")
    scene = scene[0]
    check_outputs(
        {"-o": (out, "file"), "--report": (report, "file"), "--plot": (plot, "png"),
         **asks.outputs()},
        inputs=[scene, preferences, asks.answers],
    )
    req = asks.request()
    t0 = time.perf_counter()
    g = with_memory(with_preferences_file(_load_aeg(scene), preferences), req)
    _run(g, models, configured, _Outputs(out, json_out, report, plot), enhance_first=True,
         seconds={"load": time.perf_counter() - t0}, ask=req)


@dataclass(frozen=True)
class _Outputs:
    """What a planning command writes and prints."""

    plan: Path | None
    json: bool
    report: Path | None = None
    plot: Path | None = None


def _run(g, models: ModelOptions, configured, outs: _Outputs, *, enhance_first: bool,
         seconds: dict[str, float] | None = None, ask=None):
    """``seconds``: wall times measured before (loading the scene); ``--json`` prints them
    with those of writing the outputs (``output_seconds``; the stages' are in ``usage``).
    ``ask``: the checked ``--ask`` / ``--answers`` / ``--household`` options."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.results import save_plan
    from tidyscene.llm.base import Usage
    from tidyscene.llm.embeddings import disk_key, kept_on_disk

    choice, s = configured
    asking = None
    if ask is not None and ask.asks:
        from tidyscene.cli.household import asking_for

        asking = asking_for(g, ask)  # an answers file is checked before any model loads
    usage = Usage()
    prof = models.profile(choice, usage)
    if not enhance_first and s.context != "lazy" and not g.is_enhanced and not g.meta.get("aeg"):
        err_console.print(
            "[yellow]note:[/yellow] the graph is not enhanced; judges read the "
            "templated sentences (run `tidyscene enhance` first for the AEG)"
        )
        g = g.model_copy(update={"meta": {**g.meta, "aeg": {"context": "vanilla"}}})
    # the house's own texts (categories, places) are embedded again by every run of the same
    # house: kept on disk, a re-run need not load the embedding model at all
    cats = sorted({o.category for o in g.objects} | {r.category for r in g.rooms})
    with kept_on_disk(f"house-{disk_key(prof.judge.name, *cats)}"):
        if asking is not None:
            from tidyscene.ask.loop import tidy_asking

            p = tidy_asking(g, prof, s, asking, usage=usage)
        else:
            p = tidy(g, prof, s, usage=usage)
    seconds = dict(seconds or {})
    aside = None
    if outs.plot is not None and (outs.plan is not None or outs.report is not None):
        from tidyscene.viz.floorplan import PlotAside

        aside = PlotAside(p, outs.plot)  # drawn by a second process while these are written
    t0 = time.perf_counter()
    if outs.plan is not None:
        save_plan(p, outs.plan)
        seconds["plan"] = time.perf_counter() - t0
    extras = {}
    if outs.report is not None or (outs.plot is not None and aside is None):
        extras = _pictures(p, outs.report, outs.plot if aside is None else None, seconds)
    if aside is not None:
        extras["plot"] = str(aside.wait(seconds))
    if outs.json:
        print_json({**p.summary(), **extras,
                    "output_seconds": {k: round(v, 3) for k, v in seconds.items()}})
        return
    n = len(p.judgements)
    console.print(
        _misplaced_table(
            p.judgements,
            p.aeg,
            f"{len(p.misplaced)} of {n} carriables misplaced "
            f"(score <= {s.threshold:g}, judge {safe(p.settings['judge'])})",
        )
    )
    console.print(_moves_table(p.moves, p.aeg))
    if p.unsure:
        console.print(_unsure_table(p.unsure, p.aeg))
    if asking is not None:
        from tidyscene.cli.household import questions_line

        console.print(questions_line(p.usage["questions"], ask))
    if outs.plan is not None:
        console.print(f"wrote {safe(outs.plan)}")
    for k, v in extras.items():
        console.print(f"wrote {safe(v)} ({k})")
    _usage_line(usage)
    wall = p.usage.get("wall_seconds", {})
    err_console.print(f"[dim]wall time {wall.get('total', 0):.1f} s[/dim]")


def _pictures(p, report: Path | None, plot: Path | None,
              seconds: dict[str, float] | None = None) -> dict[str, str]:
    from tidyscene.viz.floorplan import plot_plan
    from tidyscene.viz.layout import build_view
    from tidyscene.viz.report import write_report

    seconds = {} if seconds is None else seconds
    got: dict[str, str] = {}
    view = None  # the plan projected to the floor: once for both pictures
    if report is not None:
        t0 = time.perf_counter()
        view = build_view(p)
        got["report"] = str(write_report(p, report, view=view))
        seconds["report"] = time.perf_counter() - t0
    if plot is not None:
        t0 = time.perf_counter()
        got["plot"] = str(plot_plan(p, plot, view=view if view is not None else build_view(p)))
        seconds["plot"] = time.perf_counter() - t0
    return got


def apply_cmd(
    plan_file: Path = typer.Argument(..., metavar="PLAN", help="Plan file (from tidy / plan)."),
    out: Path = typer.Option(..., "-o", "--output", help="Tidied scene graph to write."),
    json_out: bool = JsonOpt,
) -> None:
    """Write the tidied scene graph: every planned move done."""
    from tidyscene.aeg.apply import apply_plan
    from tidyscene.aeg.results import load_plan
    from tidyscene.outputs import check_outputs
    from tidyscene.scene.io import save_scene

    check_outputs({"-o": (out, "file")}, inputs=[plan_file])
    p = load_plan(plan_file)
    g = apply_plan(p)
    save_scene(g, out)
    if json_out:
        print_json({"output": str(out), "moves": len(p.moves)})
        return
    console.print(f"wrote {safe(out)}: {len(p.moves)} objects moved")


@method_options("mode", "prompting")
@model_options()
def heatmap_cmd(
    aeg_file: Path = typer.Argument(..., metavar="AEG", help="AEG (or plain scene) file."),
    activity: str = typer.Option(..., "--activity", help='A human activity, e.g. "make coffee".'),
    out: Path = typer.Option(..., "-o", "--output", help="Picture to write (PNG)."),
    top: int = typer.Option(10, "--top", min=1, help="Rows of the table."),
    json_out: bool = JsonOpt,
    *,
    models: ModelOptions,
    given: dict[str, Any],
) -> None:
    """Relevance of every object of the house to an activity, as a floor-plan heatmap."""
    from tidyscene.aeg.heatmap import relevance
    from tidyscene.errors import InputError
    from tidyscene.llm.base import Usage
    from tidyscene.llm.cache import stage
    from tidyscene.viz.floorplan import heat_scale, plot_heatmap

    if not activity.strip():
        raise InputError("--activity is empty")
    from tidyscene.outputs import check_outputs

    choice, _ = configure_options(given)
    check_outputs({"-o": (out, "png")}, inputs=[aeg_file])
    g = _load_aeg(aeg_file)
    usage = Usage()
    prof = models.profile(choice, usage)
    with stage("heatmap"):
        scores = relevance(g, activity, prof.judge)
    path = Path(plot_heatmap(g, scores, out, title=f"relevance to: {activity}"))
    ranked = sorted(scores.items(), key=lambda kv: (-kv[1], kv[0]))
    if json_out:
        print_json(
            {
                "activity": activity,
                "output": str(path),
                "scores": dict(ranked),
                "scale": list(heat_scale(scores)),
                "usage": usage.as_dict(),
            }
        )
        return
    from rich.table import Table

    names = _names(g)
    t = Table(title=f"most relevant to {safe(repr(activity))}", title_justify="left")
    t.add_column("object")
    t.add_column("score", justify="right")
    for oid, sc in ranked[:top]:
        t.add_row(f"{safe(names.get(oid, oid))} [dim]{safe(oid)}[/dim]", f"{sc:.0f}")
    console.print(t)
    console.print(f"wrote {safe(path)}")
    _usage_line(usage)


def register(app: typer.Typer) -> None:
    app.command("enhance")(enhance_cmd)
    app.command("detect")(detect_cmd)
    app.command("plan")(plan_cmd)
    app.command("tidy")(tidy_cmd)
    app.command("apply")(apply_cmd)
    app.command("heatmap")(heatmap_cmd)
