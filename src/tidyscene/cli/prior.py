"""``tidyscene prior``: train the learned placement prior and evaluate it against Housekeep's."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from tidyscene.cli.common import JsonOpt, console, counts, err_console, print_json, safe

prior_app = typer.Typer(
    help="The learned placement prior: small towers on MiniLM embeddings, Housekeep votes.",
    no_args_is_help=True,
)


def record_path(weights: Path) -> Path:
    """The record that travels with a weights file: same name, ``.json``."""
    return weights.with_suffix(".json")


def read_record(path: Path) -> dict:
    """A training record, or a one-line error naming the file."""
    from tidyscene.errors import InputError

    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise InputError("no such training record", file=str(path)) from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"not a JSON training record ({e})", file=str(path)) from None


@prior_app.command("train")
def train_cmd(
    out: Path = typer.Option(
        Path("prior-v8.npz"),
        "--out",
        help="Weights file to write (its record goes beside it as .json). The shipped file is "
        "src/tidyscene/prior/weights/prior-v8.npz.",
    ),
    seed: int = typer.Option(
        None, "--seed", help="Seed of initialisation and dropout (default 0, or the recipe's)."
    ),
    recipe_file: Path = typer.Option(
        None,
        "--recipe",
        help="A training record (.json) whose settings to train with, to retrain that file: "
        "an older prior's is in docs/history/records/ (docs/history.md). Default: the "
        "shipped prior's recipe.",
    ),
    matcher: int | None = typer.Option(
        None, "--matcher", help="Knowledge matcher version to train with (default: the "
        "recipe's): 1 (the default file's), 2, or 3 (the public vocabularies' names, rooms, the "
        "absent-room rule; docs/names.md)."),
    as_json: bool = JsonOpt,
) -> None:
    """Train on the train-split objects only (settings chosen by cross-validation over them);
    val and test are scored once for the record."""
    from dataclasses import replace

    from rich.progress import Progress

    from tidyscene.errors import InputError, require

    require("train", "tidyscene prior train")  # before minutes of preparing the data
    from tidyscene.prior.data import load_prior_data
    from tidyscene.prior.knowledge import MATCHERS
    from tidyscene.prior.model import save_model
    from tidyscene.prior.train import TrainConfig, check_data, recipe, train

    cfg = TrainConfig()
    if recipe_file is not None:
        record = read_record(recipe_file)
        cfg = recipe(record, str(recipe_file))
    data = load_prior_data()
    if recipe_file is not None:
        check_data(record, data, str(recipe_file))
    if seed is not None:
        cfg = replace(cfg, seed=seed)
    if matcher is not None:
        if matcher not in MATCHERS:
            raise InputError(f"--matcher {matcher}: choose one of "
                             f"{', '.join(map(str, MATCHERS))}")
        cfg = replace(cfg, knowledge_matcher=matcher)
    with Progress(console=err_console, transient=True) as bar:
        task = bar.add_task("training", total=cfg.folds + 1)

        def progress(step: int, total: int, what: str) -> None:
            bar.update(task, completed=step, description=what)

        result = train(data, cfg, progress=progress)
    save_model(out, result.arrays, result.config)
    record = {**result.record, "weights": out.name}
    record_path(out).write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    if as_json:
        print_json(record)
        return
    m = record["orr_map"]
    console.print(
        f"wrote {safe(out)} ({out.stat().st_size / 1024:.0f} KB) and {safe(record_path(out))}: "
        f"ORR mAP train {m['train']:.4f}  val {m['val']:.4f}  test {m['test']:.4f}  "
        f"(train out-of-fold {m['train_out_of_fold']:.4f}; {record['train_seconds']} s)"
    )


@prior_app.command("eval")
def eval_cmd(
    weights: Path = typer.Option(None, "--weights", help="Weights file (default: shipped)."),
    as_json: bool = JsonOpt,
) -> None:
    """Within-room ORR mAP on the test-split objects: prior vs Housekeep's baselines."""
    from rich.table import Table

    from tidyscene.prior.evaluate import evaluate
    from tidyscene.prior.model import DEFAULT_WEIGHTS

    res = evaluate(weights or DEFAULT_WEIGHTS)
    if as_json:
        print_json(res)
        return
    test = {**res["orr_map"], **res["extra"]["orr_map"]}
    val = res["extra"]["val_orr_map"]
    n = res["extra"]["counts"]
    table = Table(title="Within-room ORR mAP (>= 6 votes), Housekeep objects unseen in training")
    table.add_column("scorer")
    table.add_column(f"test ({n['test']['objects']} obj, {n['test']['object_room_pairs']} pairs)")
    table.add_column(f"val ({n['val']['objects']} obj)")
    for name in sorted(test, key=lambda k: -test[k]):
        table.add_row(name, f"{test[name]:.4f}", f"{val[name]:.4f}")
    console.print(table)


@prior_app.command("check")
def check_cmd(
    llm: str = typer.Option(
        "prior", "--llm", help="Judge to check: prior[:WEIGHTS], embedding, random[:SEED]."
    ),
    check_set: str = typer.Option(
        "check",
        "--set",
        help="check (113 objects, evaluation; never tuned on), dev (201 objects in 3 houses, "
        "the development set that chose the knowledge weight), one of the naming sets "
        "(camelcase, freetext, scannet, snake_case, replicacad, mixed, mixed2, mixed3, mixed4, "
        "mixed5, mixed6, mixed7, plain2, plain3, plain4, plain5, plain6, plain7: a house each, "
        "evaluation) or a PATH in either format.",
    ),
    ask: str = typer.Option(
        None, "--ask", help="Also tidy each house (every object on a wrong place) asking at "
        "most K questions, answered with the first place of the set's key: K a number or a "
        "list like 0,1,3,5. Reports, per K, the top place with the answers as preferences "
        "(all objects, and those not asked), the plan's objects on an acceptable place and "
        "each question's effect on the other objects (docs/ask.md).",
    ),
    as_json: bool = JsonOpt,
) -> None:
    """Commonsense check: top-1 of the whole house for everyday objects
    (data/commonsense_check.yaml by default)."""
    from tidyscene.aeg.profiles import make_judge
    from tidyscene.prior.check import load_check, run_check

    ks = counts(ask, "--ask") if ask is not None else None
    check = load_check(check_set)
    if ks is not None:
        _check_asking(llm, check_set, check, ks, as_json)
        return
    res = run_check(make_judge(llm, None, progress=False), check)
    if as_json:
        print_json({"llm": llm, "set": check_set, **res.as_dict()})
        return
    console.print(
        f"{llm}: top place acceptable for {res.passed} of {res.total} everyday objects "
        f"({100 * res.top1:.0f} %)"
    )
    for obj, place in sorted(res.misses.items()):
        console.print(f"  [dim]miss[/dim] {obj} -> {place}")


def _check_asking(llm: str, name: str, check, ks: tuple[int, ...], as_json: bool) -> None:
    """``prior check --ask``: the plain check, then every house tidied at each K
    (:mod:`tidyscene.prior.asking`), as a table or ``--json``."""
    from rich.table import Table

    from tidyscene.aeg.profiles import resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure
    from tidyscene.prior.asking import ask_check
    from tidyscene.prior.check import run_check

    choice, settings = configure(DEFAULT_PRESET)
    profile = resolve_profile(llm, choice=choice, progress=False)
    res = run_check(profile.judge, check)

    def progress(n: int, m: int, house: str, k: int) -> None:
        err_console.print(f"house {n} of {m} ({safe(house)}): K = {k}")

    got = ask_check(check, ks, profile, settings, progress=progress)
    if as_json:
        print_json({"llm": llm, "set": name, **res.as_dict(), **got})
        return

    def pct(n: int, of: int) -> str:
        return f"{n}/{of} {100 * n / of:.1f}%" if of else "-"

    t = Table(title=f"{safe(llm)} on --set {safe(name)}: {check.total} objects in "
              f"{len(check.houses)} house(s), each on a wrong place, answered with the key's "
              "first place", title_justify="left")
    for col in ("K", "asked", "top place right", "not asked", "plan right", "not asked",
                "asked: right before", "others +/-"):
        t.add_column(col)
    for k, d in got["ask"].items():
        t.add_row(k, str(d["questions"]), pct(d["top1"], d["objects"]),
                  pct(d["top1_unasked"], d["unasked"]), pct(d["plan_correct"], d["objects"]),
                  pct(d["plan_correct_unasked"], d["unasked"]),
                  f"{d['asked_right_before']} (plan {d['asked_planned_right']})",
                  f"+{d['others_fixed']}/-{d['others_broken']}")
    console.print(t)
    last = str(max(ks))
    for house, by_k in got["houses"].items():
        for q in by_k[last]["items"]:
            said = ("top place right before" if q["right_before"] else
                    "top place wrong before") + (", plan right" if q["planned_right"] else "")
            effect = "".join(f"; {sign} {', '.join(map(safe, q[key]))}"
                             for sign, key in (("fixed", "fixed"), ("broke", "broke"))
                             if q[key])
            console.print(f"  K={last} {safe(house)}: {safe(q['object'])} -> "
                          f"{safe(q['answer'])} ({said}){effect}")
    console.print(f"plain check: top place acceptable for {res.passed} of {res.total}")


def register(app: typer.Typer) -> None:
    app.add_typer(prior_app, name="prior")
