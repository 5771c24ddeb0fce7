"""``tidyscene score PLAN --truth TRUTH``: how far a plan can be trusted, against the truth."""

from __future__ import annotations

from pathlib import Path

import typer

from tidyscene.cli.common import JsonOpt, console, print_json, safe


def score_cmd(
    plan_file: Path = typer.Argument(..., metavar="PLAN", help="Plan file (from tidy / plan)."),
    truth: Path = typer.Option(
        ..., "--truth", help="Truth file of the plan's scene (e.g. `graph import ... --truth`)."
    ),
    json_out: bool = JsonOpt,
) -> None:
    """Score a plan: moved objects that were misplaced, correct targets, objects left
    misplaced, and moves to a place the plan's own judge scored lower."""
    from tidyscene.aeg.results import load_plan
    from tidyscene.bench.plan_score import score_plan
    from tidyscene.scene.truth import load_truth

    p = load_plan(plan_file)
    s = score_plan(p, load_truth(truth), str(truth))
    if json_out:
        print_json({**s.as_dict(), "questions": p.questions()})
        return
    from rich.table import Table

    names = {o.id: o.name for o in p.aeg.objects}

    def name(oid: str | None) -> str:
        return safe(names.get(oid, oid)) if oid else "floor"

    t = Table(title=f"{safe(plan_file)} against {safe(truth)}", title_justify="left")
    for col in ("object", "on", "moved to", "correct places", "verdict"):
        t.add_column(col, overflow="fold")
    for r in s.objects:
        t.add_row(
            f"{name(r.object)} [dim]{safe(r.object)}[/dim]",
            name(r.start),
            name(r.to) if r.to else "-",
            ", ".join(dict.fromkeys(name(c) for c in r.correct)) or "(none)",
            safe(r.verdict),
        )
    console.print(t)
    d = s.as_dict()["rates"]

    def pct(x: float | None) -> str:
        return "n/a" if x is None else f"{100 * x:.0f}%"

    console.print(
        f"moved {s.moved} of {s.carriables}: {s.moved_misplaced} "
        f"{'was' if s.moved_misplaced == 1 else 'were'} misplaced "
        f"({pct(d['moved_misplaced'])}), {s.moved_correct} "
        f"{'goes' if s.moved_correct == 1 else 'go'} to a correct place "
        f"({pct(d['moved_correct'])}); misplaced {s.misplaced} before, "
        f"{s.misplaced_after} after; left misplaced {s.left_misplaced} "
        f"({s.unsure} flagged unsure); moves to a place scored lower than the current one: "
        f"{s.worse_moves}"
    )
    if s.unscored:
        shown = ", ".join(safe(o) for o in s.unscored[:8]) + (", ..." if len(s.unscored) > 8
                                                            else "")
        console.print(f"not scored: {len(s.unscored)} carriable(s) of the scene that the truth "
                      f"file does not hold and the plan leaves in place ({shown})")


def register(app: typer.Typer) -> None:
    app.command("score")(score_cmd)
