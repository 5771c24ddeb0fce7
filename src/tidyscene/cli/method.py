"""The method's commands: ``enhance``, ``detect``, ``plan``, ``tidy``, ``apply``, ``heatmap``.

Thin: options are parsed here, the work is in :mod:`tidyscene.aeg`. Every command that calls a
model shows progress on stderr and ends with the usage line (calls, cache hits, tokens); the
reply cache keeps every finished call, so an interrupted run resumes where it stopped.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import typer

from tidyscene.aeg.detect import THRESHOLD
from tidyscene.aeg.profiles import DEFAULT_LLM
from tidyscene.aeg.settings import OPTIONS, TOP_K
from tidyscene.cli.common import (
    BatchOutOpt,
    JsonOpt,
    RayOpt,
    console,
    err_console,
    print_json,
    safe,
)
from tidyscene.cli.household import AnswersOpt, AskOpt, HouseholdOpt
from tidyscene.llm.spec import llm_help

LlmOpt = typer.Option(
    DEFAULT_LLM,
    "--llm",
    help=llm_help() + " Default prior: the learned prior judges and decides, no language "
    "model (the measured best); --llm embedded adds SmolLM2 writing the AEG.",
)
#: enhance exists to have a language model write the AEG: its default is one
EnhanceLlmOpt = typer.Option("embedded", "--llm", help=llm_help())
MarginOpt = typer.Option(None, "--margin", help=OPTIONS["margin"].help)
TargetBarOpt = typer.Option(None, "--target-bar", help=OPTIONS["target_bar"].help)
DecisionMarginOpt = typer.Option(None, "--decision-margin", help=OPTIONS["decision_margin"].help)
LeadOpt = typer.Option(None, "--lead", help=OPTIONS["lead"].help)
LeadKindOpt = typer.Option(None, "--lead-kind", help=OPTIONS["lead_kind"].help)
RoomMarginOpt = typer.Option(None, "--room-margin", help=OPTIONS["room_margin"].help)
SecondOpt = typer.Option(None, "--second", help=OPTIONS["second"].help)
AgreeOpt = typer.Option(None, "--agree", help=OPTIONS["agree"].help)
AgreeBarOpt = typer.Option(None, "--agree-bar", help=OPTIONS["agree_bar"].help)
KnownOpt = typer.Option(None, "--known/--no-known", help=OPTIONS["known"].help)
UnsafeOpt = typer.Option(
    False,
    "--unsafe",
    help="The paper's planner: every flagged object moves to the decision's choice (no safe-move "
    "margin, no decision margin).",
)
BaseUrlOpt = typer.Option(None, "--base-url", help="OpenAI-compatible server URL (openai:).")
ConcurrencyOpt = typer.Option(4, "--concurrency", min=1, help="Requests in flight (servers).")
# the method's options: values and help from the one table (tidyscene.aeg.settings.OPTIONS);
# None = not given, so a preset can tell a given option from its own default
ModeOpt = typer.Option("auto", "--mode", help=OPTIONS["mode"].help)
ThresholdOpt = typer.Option(
    None, "--threshold", help=OPTIONS["threshold"].help + f" Default {THRESHOLD:g}."
)
TopKOpt = typer.Option(None, "--top-k", help=OPTIONS["top_k"].help + f" Default {TOP_K}.")
ContextOpt = typer.Option(None, "--context", help=OPTIONS["context"].help)
PromptingOpt = typer.Option(None, "--prompting", help=OPTIONS["prompting"].help)
RetrievalOpt = typer.Option(None, "--retrieval", help=OPTIONS["retrieval"].help + " Default score.")
CacheOpt = typer.Option(True, "--cache/--no-cache", help="Reuse and keep model replies.")
AllScoresOpt = typer.Option(
    False, "--all-scores", help="Keep every receptacle's score in each move (a bigger plan); "
    "by default a move keeps the scores of its ranking and candidates."
)
FastOpt = typer.Option(
    False,
    "--fast",
    help="The fast preset (docs/fast.md): lazy, capped analysis of the nodes the decisions "
    "read; a language-model judge reads digit likelihoods on compact prompts with prefix "
    "reuse; short decisions.",
)
PreferencesOpt = typer.Option(
    None,
    "--preferences",
    help="The household's own way (YAML or JSON): example placements {object, receptacle id} "
    "and rules, added to the scene's own preferences (see the README).",
)


def _with_preferences(g, path: Path | None):
    if path is None:
        return g
    from tidyscene.prefs.store import add_preferences, load_preferences

    return add_preferences(g, load_preferences(path), str(path))


def _configure(fast: bool, **given: Any):
    """The preset's judge choice and settings with the options given; ``unsafe=True`` turns
    the safe-move and decision margins off (the paper's planner)."""
    from dataclasses import replace

    from tidyscene.aeg.settings import configure

    unsafe = given.pop("unsafe", False)
    margins = ("margin", "target_bar", "decision_margin", "lead", "lead_kind", "room_margin",
               "second", "agree", "agree_bar", "known")
    if unsafe and any(given.get(k) is not None for k in margins):
        from tidyscene.errors import InputError

        raise InputError("--unsafe turns the safe moves off: drop --margin, --target-bar, "
                         "--lead, --lead-kind, --room-margin, --second, --agree, --agree-bar, "
                         "--known and --decision-margin")
    choice, s = configure("fast" if fast else "full", **given)
    return choice, (replace(s, safety=None, decision_margin=None) if unsafe else s)


def _profile(llm: str, choice, base_url, concurrency: int, cache: bool, usage):
    from tidyscene.aeg.profiles import resolve_profile

    return resolve_profile(
        llm,
        choice=choice,
        base_url=base_url,
        concurrency=concurrency,
        cache=cache,
        usage=usage,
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
    return {o.id: o.name for o in g.objects}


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


def _place_words(idx: dict, rooms: dict[str, str], rid: str) -> str:
    """A receptacle for a table cell: its name, its room and its id (two shelves differ)."""
    from tidyscene.scene.text import room_words

    o = idx.get(rid)
    if o is None:
        return safe(rid)
    room = f" in the {room_words(rooms[o.room])}" if o.room in rooms else ""
    return f"{safe(o.name + room)} [dim]{safe(rid)}[/dim]"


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
            "; ".join(f"{_place_words(idx, rooms, r)} ({mv.scores[r]:.0f})" if r in mv.scores
                      else _place_words(idx, rooms, r) for r in mv.ranking[1:4]),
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


def enhance_cmd(
    scene: Path = typer.Argument(..., help="Scene graph (.json[.gz])."),
    out: Path = typer.Option(..., "-o", "--output", help="AEG file to write."),
    llm: str = EnhanceLlmOpt,
    base_url: str | None = BaseUrlOpt,
    concurrency: int = ConcurrencyOpt,
    context: str = ContextOpt,
    cache: bool = CacheOpt,
    fast: bool = FastOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Build the affordance-enhanced graph (AEG) of a scene."""
    from tidyscene.aeg.enhance import analyse_lazily, enhance
    from tidyscene.llm.base import Usage
    from tidyscene.llm.cache import stage
    from tidyscene.outputs import check_outputs
    from tidyscene.scene.io import save_scene

    choice, s = _configure(fast, context=context)
    check_outputs({"-o": (out, "file")}, inputs=[scene])
    g = _load_aeg(scene)
    usage = Usage()
    prof = _profile(llm, choice, base_url, concurrency, cache, usage)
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


def detect_cmd(
    aeg_file: Path = typer.Argument(..., metavar="AEG", help="AEG (or plain scene) file."),
    llm: str = LlmOpt,
    base_url: str | None = BaseUrlOpt,
    concurrency: int = ConcurrencyOpt,
    mode: str = ModeOpt,
    threshold: float = ThresholdOpt,
    prompting: str = PromptingOpt,
    cache: bool = CacheOpt,
    fast: bool = FastOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Judge every carriable on its current receptacle; misplaced ones first."""
    from tidyscene.aeg.detect import detect
    from tidyscene.llm.base import Usage
    from tidyscene.llm.cache import stage

    choice, s = _configure(fast, mode=mode, prompting=prompting, threshold=threshold)
    g = _load_aeg(aeg_file)
    usage = Usage()
    prof = _profile(llm, choice, base_url, concurrency, cache, usage)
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


def plan_cmd(
    aeg_file: Path = typer.Argument(..., metavar="AEG", help="AEG (or plain scene) file."),
    out: Path | None = typer.Option(None, "-o", "--output", help="Plan file to write."),
    llm: str = LlmOpt,
    base_url: str | None = BaseUrlOpt,
    concurrency: int = ConcurrencyOpt,
    mode: str = ModeOpt,
    threshold: float = ThresholdOpt,
    top_k: int = TopKOpt,
    prompting: str = PromptingOpt,
    retrieval: str = RetrievalOpt,
    margin: float | None = MarginOpt,
    target_bar: float | None = TargetBarOpt,
    decision_margin: float | None = DecisionMarginOpt,
    lead: float | None = LeadOpt,
    lead_kind: str | None = LeadKindOpt,
    room_margin: float | None = RoomMarginOpt,
    second: str | None = SecondOpt,
    agree: float | None = AgreeOpt,
    agree_bar: float | None = AgreeBarOpt,
    known: bool | None = KnownOpt,
    unsafe: bool = UnsafeOpt,
    cache: bool = CacheOpt,
    fast: bool = FastOpt,
    preferences: Path | None = PreferencesOpt,
    all_scores: bool = AllScoresOpt,
    ask: int | None = AskOpt,
    answers: Path | None = AnswersOpt,
    household: Path | None = HouseholdOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Detect, then plan a target receptacle for every misplaced carriable of an AEG."""
    from tidyscene.cli.household import ask_request, with_memory
    from tidyscene.outputs import check_outputs

    choice, s = _configure(
        fast,
        mode=mode,
        prompting=prompting,
        threshold=threshold,
        top_k=top_k,
        retrieval=retrieval,
        margin=margin,
        target_bar=target_bar,
        decision_margin=decision_margin,
        lead=lead,
        lead_kind=lead_kind,
        room_margin=room_margin,
        second=second,
        agree=agree,
        agree_bar=agree_bar,
        known=known,
        unsafe=unsafe,
        all_scores=all_scores or None,
    )
    check_outputs({"-o": (out, "file"), "--household": (household, "file")},
                  inputs=[aeg_file, preferences, answers])
    req = ask_request(ask, answers, household)
    g = with_memory(_with_preferences(_load_aeg(aeg_file), preferences), req)
    _run(
        g,
        llm,
        choice,
        s,
        out,
        base_url,
        concurrency,
        cache,
        json_out,
        None,
        None,
        enhance_first=False,
        ask=req,
    )


def tidy_cmd(
    scene: list[Path] = typer.Argument(
        ..., help="Scene graph (.json[.gz]); several with --out DIR."),
    out: Path = typer.Option(None, "-o", "--output", help="Plan file to write."),
    llm: str = LlmOpt,
    base_url: str | None = BaseUrlOpt,
    concurrency: int = ConcurrencyOpt,
    mode: str = ModeOpt,
    threshold: float = ThresholdOpt,
    top_k: int = TopKOpt,
    context: str = ContextOpt,
    prompting: str = PromptingOpt,
    retrieval: str = RetrievalOpt,
    margin: float | None = MarginOpt,
    target_bar: float | None = TargetBarOpt,
    decision_margin: float | None = DecisionMarginOpt,
    lead: float | None = LeadOpt,
    lead_kind: str | None = LeadKindOpt,
    room_margin: float | None = RoomMarginOpt,
    second: str | None = SecondOpt,
    agree: float | None = AgreeOpt,
    agree_bar: float | None = AgreeBarOpt,
    known: bool | None = KnownOpt,
    unsafe: bool = UnsafeOpt,
    cache: bool = CacheOpt,
    report: Path | None = typer.Option(None, "--report", help="Also write an HTML report."),
    plot: Path | None = typer.Option(None, "--plot", help="Also draw the plan (PNG)."),
    fast: bool = FastOpt,
    preferences: Path | None = PreferencesOpt,
    all_scores: bool = AllScoresOpt,
    batch_out: Path | None = BatchOutOpt,
    ray: str | None = RayOpt,
    ask: int | None = AskOpt,
    answers: Path | None = AnswersOpt,
    household: Path | None = HouseholdOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Tidy the house: enhance, detect misplaced objects, plan where each should go. Objects
    with no clearly better place stay where they are (unsure); every text shown is checked.
    Many houses: ``tidy SCENE... --out DIR [--ray]`` writes DIR/NAME.plan.json for each.
    With --ask N it first asks about the objects it is least sure of."""
    from tidyscene.cli.household import ask_request, with_memory
    from tidyscene.outputs import check_outputs

    choice, s = _configure(
        fast,
        mode=mode,
        prompting=prompting,
        threshold=threshold,
        top_k=top_k,
        retrieval=retrieval,
        context=context,
        margin=margin,
        target_bar=target_bar,
        decision_margin=decision_margin,
        lead=lead,
        lead_kind=lead_kind,
        room_margin=room_margin,
        second=second,
        agree=agree,
        agree_bar=agree_bar,
        known=known,
        unsafe=unsafe,
        all_scores=all_scores or None,
    )
    if batch_out is not None or len(scene) > 1 or ray is not None:
        from tidyscene.cli.batch import single_options, tidy_batch

        if ask is not None or answers is not None or household is not None:
            from tidyscene.errors import InputError

            raise InputError("--ask, --answers and --household take one scene (one house): "
                             "run tidy once per scene")

        single_options("scene", len(scene), batch_out, ray, output=out, report=report,
                       plot=plot)
        return tidy_batch(scene, batch_out, llm=llm, choice=choice, settings=s,
                          base_url=base_url, concurrency=concurrency, cache=cache,
                          preferences=preferences, ray=ray, json_out=json_out)
    if out is None:
        from tidyscene.errors import InputError

        raise InputError("give -o FILE for the plan (or --out DIR for several scenes)")
    scene = scene[0]
    check_outputs(
        {"-o": (out, "file"), "--report": (report, "file"), "--plot": (plot, "png"),
         "--household": (household, "file")},
        inputs=[scene, preferences, answers],
    )
    req = ask_request(ask, answers, household)
    t0 = time.perf_counter()
    g = with_memory(_with_preferences(_load_aeg(scene), preferences), req)
    _run(
        g,
        llm,
        choice,
        s,
        out,
        base_url,
        concurrency,
        cache,
        json_out,
        report,
        plot,
        enhance_first=True,
        seconds={"load": time.perf_counter() - t0},
        ask=req,
    )


def _run(
    g, llm, choice, s, out, base_url, concurrency, cache, json_out, report, plot, enhance_first,
    seconds: dict[str, float] | None = None, ask=None,
):
    """``seconds``: wall times measured before (loading the scene); ``--json`` prints them
    with those of writing the outputs (``output_seconds``; the stages' are in ``usage``).
    ``ask``: the checked ``--ask`` / ``--answers`` / ``--household`` options."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.results import save_plan
    from tidyscene.llm.base import Usage
    from tidyscene.llm.embeddings import disk_key, kept_on_disk

    asking = None
    if ask is not None and ask.asks:
        from tidyscene.cli.household import asking_for

        asking = asking_for(g, ask)  # an answers file is checked before any model loads
    usage = Usage()
    prof = _profile(llm, choice, base_url, concurrency, cache, usage)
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
    t0 = time.perf_counter()
    if out is not None:
        save_plan(p, out)
        seconds["plan"] = time.perf_counter() - t0
    extras = {}
    if report is not None or plot is not None:
        extras = _pictures(p, report, plot, seconds)
    if json_out:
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
    if out is not None:
        console.print(f"wrote {safe(out)}")
    for k, v in extras.items():
        console.print(f"wrote {safe(v)} ({k})")
    _usage_line(usage)
    wall = p.usage.get("wall_seconds", {})
    err_console.print(f"[dim]wall time {wall.get('total', 0):.1f} s[/dim]")


def _pictures(p, report: Path | None, plot: Path | None,
              seconds: dict[str, float] | None = None) -> dict[str, str]:
    from tidyscene.viz.floorplan import plot_plan
    from tidyscene.viz.report import write_report

    seconds = {} if seconds is None else seconds
    got: dict[str, str] = {}
    if report is not None:
        t0 = time.perf_counter()
        got["report"] = str(write_report(p, report))
        seconds["report"] = time.perf_counter() - t0
    if plot is not None:
        t0 = time.perf_counter()
        got["plot"] = str(plot_plan(p, plot))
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


def heatmap_cmd(
    aeg_file: Path = typer.Argument(..., metavar="AEG", help="AEG (or plain scene) file."),
    activity: str = typer.Option(..., "--activity", help='A human activity, e.g. "make coffee".'),
    out: Path = typer.Option(..., "-o", "--output", help="Picture to write (PNG)."),
    llm: str = LlmOpt,
    base_url: str | None = BaseUrlOpt,
    concurrency: int = ConcurrencyOpt,
    mode: str = ModeOpt,
    prompting: str = PromptingOpt,
    cache: bool = CacheOpt,
    top: int = typer.Option(10, "--top", min=1, help="Rows of the table."),
    json_out: bool = JsonOpt,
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

    choice, _ = _configure(False, mode=mode, prompting=prompting)
    check_outputs({"-o": (out, "png")}, inputs=[aeg_file])
    g = _load_aeg(aeg_file)
    usage = Usage()
    prof = _profile(llm, choice, base_url, concurrency, cache, usage)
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
