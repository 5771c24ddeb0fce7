"""``tidyscene bench``: the TidyBot and Housekeep benchmarks, merging shards, the data check."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from tidyscene.aeg.detect import THRESHOLD
from tidyscene.aeg.settings import OPTIONS
from tidyscene.cli.common import JsonOpt, RayOpt, counts, err_console, print_json, safe
from tidyscene.cli.options import LlmOpt, llm_option

bench_app = typer.Typer(
    help="Benchmarks: TidyBot placement accuracy, Housekeep NDCG@k and misplacement F1.",
    no_args_is_help=True,
)

#: the cost study compares two ways of spending a language model's tokens: it needs one
CostLlmOpt = llm_option("embedded")
OutOpt = typer.Option(
    None,
    "--out",
    help="Results directory (default results/<bench>-<time>/); an existing one is resumed.",
)
ShardOpt = typer.Option(None, "--shard", help="Run part i of n (1-based), e.g. 2/4.")
MethodsOpt = typer.Option(
    None,
    "--methods",
    help="Methods, comma separated or repeated; ablations as ours:context=vanilla,top_k=1.",
)
QuietOpt = typer.Option(False, "--quiet", help="No progress bars.")


def _finish(bench: str, out: Path, result: dict, settings: dict, as_json: bool) -> None:
    from tidyscene.bench.registry import write_report
    from tidyscene.bench.report import clean

    paths = write_report(out, bench, result, settings)
    if as_json:
        print_json(
            clean({"methods": result["methods"], "notes": result.get("notes", []), "out": str(out)})
        )
        return
    import sys

    sys.stdout.write(paths["markdown"].read_text(encoding="utf-8"))
    sys.stdout.flush()
    err_console.print(
        f"results: {safe(out)} (report.md, results.json, {safe(paths['plot'].name)}, "
        "items.jsonl)"
    )


@bench_app.command("tidybot")
def tidybot_cmd(
    llm: str = LlmOpt,
    limit: int = typer.Option(None, "--limit", min=1, help="Only the first N scenarios."),
    methods: list[str] = MethodsOpt,
    seed: int = typer.Option(0, "--seed"),
    scenarios: Path = typer.Option(None, "--scenarios", help="A TidyBot scenarios.yml."),
    out: Path = OutOpt,
    shard: str = ShardOpt,
    quiet: bool = QuietOpt,
    ray: str | None = RayOpt,
    as_json: bool = JsonOpt,
) -> None:
    """TidyBot: place the unseen objects of each scenario; accuracy overall and per criterion."""
    from tidyscene.bench import tidybot
    from tidyscene.bench.methods import parse_methods
    from tidyscene.bench.runs import default_out, parse_shard
    from tidyscene.paths import TIDYBOT_SCENARIOS

    specs = parse_methods(methods, tidybot.METHODS, tidybot.METHODS)
    out = out or default_out("tidybot")
    result = tidybot.run_tidybot(
        methods=specs,
        llm=llm,
        out=out,
        limit=limit,
        shard=parse_shard(shard),
        seed=seed,
        scenarios_path=scenarios or TIDYBOT_SCENARIOS,
        progress=not quiet,
        ray=ray,
    )
    _finish("tidybot", out, result, _settings(out), as_json)


def _settings(out: Path) -> dict:
    from tidyscene.bench.runs import RUN_FILE, read_run

    return read_run(out / RUN_FILE)["settings"]


@bench_app.command("housekeep")
def housekeep_cmd(
    episodes: list[Path] = typer.Option(
        None,
        "--episodes",
        help="Housekeep episode files (.json.gz); default: the bundled train + val files.",
    ),
    llm: str = LlmOpt,
    scenes: int = typer.Option(None, "--scenes", min=1, help="Only the first N files (houses)."),
    per_scene: int = typer.Option(
        2, "--episodes-per-scene", min=1, help="Episodes sampled (seeded) per house."
    ),
    messy: int = typer.Option(0, "--messy", min=0, help="Messy scenes generated per house."),
    seed: int = typer.Option(0, "--seed"),
    methods: list[str] = MethodsOpt,
    gain: str = typer.Option(
        "binary", "--gain", help="NDCG gain: binary (1 when >= 6 of 10 votes) or votes (graded)."
    ),
    threshold: float = typer.Option(
        THRESHOLD, "--threshold", help=OPTIONS["threshold"].help
    ),
    objects: str = typer.Option(
        "all",
        "--objects",
        help="Judge only carriables of this Housekeep object split: all | train | val | test "
        "(test = unseen by the learned prior and by Housekeep's trained baselines).",
    ),
    out: Path = OutOpt,
    shard: str = ShardOpt,
    quiet: bool = QuietOpt,
    ray: str | None = RayOpt,
    as_json: bool = JsonOpt,
    more: list[Path] = typer.Argument(None, help="More episode files (``--episodes A B C``)."),
) -> None:
    """Housekeep: NDCG@1..8 of the 8-best receptacles and misplacement accuracy / P / R / F1."""
    from tidyscene.bench import housekeep
    from tidyscene.bench.episodes import bundled_episode_files
    from tidyscene.bench.methods import parse_methods
    from tidyscene.bench.registry import benchmark
    from tidyscene.bench.runs import default_out, parse_shard
    from tidyscene.cli.common import check_finite
    from tidyscene.errors import InputError

    check_finite("--threshold", threshold, low=0.0, high=100.0)
    if gain not in ("votes", "binary"):
        raise InputError(f"--gain {gain!r}: use votes or binary")
    specs = parse_methods(methods, housekeep.METHODS, housekeep.default_methods())
    if more and not episodes:
        raise InputError("episode files are given with --episodes FILE...")
    files = [*episodes, *(more or [])] if episodes else bundled_episode_files()
    out = out or default_out("housekeep")
    result = housekeep.run_housekeep(
        files=files,
        methods=specs,
        llm=llm,
        out=out,
        scenes=scenes,
        per_scene=per_scene,
        messy=messy,
        seed=seed,
        shard=parse_shard(shard),
        gain=gain,
        threshold=threshold,
        progress=not quiet,
        objects=objects,
        ray=ray,
    )
    result.update(benchmark("housekeep").extras())
    _finish("housekeep", out, result, _settings(out), as_json)


@bench_app.command("merge")
def merge_cmd(
    dirs: list[Path] = typer.Argument(..., help="Results directories of the shards."),
    output: Path = typer.Option(..., "-o", "--output", help="Directory for the merged report."),
    as_json: bool = JsonOpt,
) -> None:
    """Join the results of ``--shard i/n`` runs into one report (same numbers as one run)."""
    from tidyscene.bench.merge import merge
    from tidyscene.outputs import check_outputs

    check_outputs({"-o": (output, "dir")}, inputs=dirs)
    bench, settings, result = merge([str(d) for d in dirs], output)
    _finish(bench, output, result, settings, as_json)


@bench_app.command("orr")
def orr_cmd(
    split: str = typer.Option("test", "--split", help="Object split: train, val or test."),
    as_json: bool = JsonOpt,
) -> None:
    """Data check: Housekeep's within-room ORR mAP of its own three score tensors."""
    from tidyscene.bench.baselines import orr_check

    res = orr_check(split)
    if as_json:
        print_json({"split": split, "orr_map": res})
        return
    from tidyscene.cli.common import console

    for k, v in res.items():
        console.print(f"{k:12s} {v:.3f}")
    console.print("(Housekeep reports 0.81 for roberta-cm and 0.76 for glove-cm on test objects)")


@bench_app.command("cost")
def cost_cmd(
    episodes: Path = typer.Option(..., "--episodes", help="A Housekeep episode file (.json.gz)."),
    episode: int = typer.Option(0, "--episode", min=0, help="Episode number in the file."),
    llm: str = CostLlmOpt,
    fast_llm: str = typer.Option(
        None, "--fast-llm", help="Profile of the fast arm (default: --llm), e.g. prior+embedded."
    ),
    repeats: int = typer.Option(1, "--repeats", min=1, help="Runs of each arm; medians."),
    rooms: int = typer.Option(None, "--rooms", min=1, help="Bound the house to N rooms."),
    hierarchical: bool = typer.Option(
        False, "--hierarchical", help="Fast arm scores rooms first (measured: worse NDCG)."
    ),
    quiet: bool = QuietOpt,
    ray: str | None = RayOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Cost of tidying one house: paper-faithful generate vs fast mode, cold caches, NDCG@3."""
    from tidyscene.bench.cost import run_cost

    res = run_cost(
        episodes,
        episode,
        llm=llm,
        fast_llm=fast_llm,
        repeats=repeats,
        rooms=rooms,
        hierarchical=hierarchical,
        progress=not quiet,
        ray=ray,
    )
    if as_json:
        print_json(res["result"])
        return
    _print_cost(res)


def _print_cost(res: dict[str, Any]) -> None:
    from rich.table import Table

    from tidyscene.bench.cost import ARMS, KEYS
    from tidyscene.cli.common import console

    r, d = res["result"], res["detail"]
    t = Table(
        title=(
            f"cost of tidying {d['scene']} ({d['rooms']} rooms, {d['receptacles']} receptacles, "
            f"{d['carriables']} carriables); medians of {d['repeats']} cold-cache run(s)"
        ),
        title_justify="left",
    )
    t.add_column("mode")
    t.add_column("judge")
    for k in KEYS:
        t.add_column(k, justify="right")
    for arm in ARMS:
        judge = d["runs"][arm][0]["judge"]
        t.add_row(arm, judge, *("-" if r[arm][k] is None else str(r[arm][k]) for k in KEYS))
    console.print(t)
    console.print(
        f"ratio generate/fast: tokens {r['ratio']['tokens']}x, seconds {r['ratio']['seconds']}x"
    )
    for arm in ARMS:
        run = d["runs"][arm][0]
        stages = ", ".join(
            f"{k}: {int(v.get('calls', 0))} calls / "
            f"{int(v.get('prompt_tokens', 0) + v.get('generated_tokens', 0))} tok / "
            f"{v.get('seconds', 0):.1f} s"
            for k, v in run["by_stage"].items()
        )
        console.print(
            f"[dim]{arm}: detected {run['detected']} misplaced ({run['detected_true']} of "
            f"{run['truly_misplaced']} truly misplaced); {stages}[/dim]"
        )


def _ask_files(files: list[Path] | None, split: str) -> list[Path]:
    """The episode files given, else the shipped houses of ``split`` (``train+synthetic``
    adds the five synthetic train houses of :mod:`tidyscene.bench.synth`)."""
    from tidyscene.errors import InputError
    from tidyscene.paths import HOUSEKEEP_DIR

    if files:
        return list(files)
    if split not in ("train", "val", "train+synthetic"):
        raise InputError(f"--split {split!r}: choose train, val or train+synthetic")
    base = split.split("+")[0]
    out = sorted((HOUSEKEEP_DIR / "episodes").glob(f"{base}__*.json.gz"))
    if split == "train+synthetic":
        from tidyscene.bench.annotations import load_annotations, load_splits
        from tidyscene.bench.orr import split_objects
        from tidyscene.bench.synth import write_synthetic
        from tidyscene.paths import cache_dir

        out += write_synthetic(cache_dir() / "synth_episodes",
                               split_objects(load_splits().objects["train"]),
                               load_annotations(), 100)
    return out


def _print_ask(res: dict, title: str) -> None:
    """The arms of a ``bench ask`` result as one table, then each paired difference's line."""
    from rich.table import Table

    from tidyscene.cli.common import console

    t = Table(title=title, title_justify="left")
    for col in ("arm", "questions", "fixed", "correct moves", "worse", "moved though correct",
                "of which broken", "net (fixed - broken)", "in a correct place after"):
        t.add_column(col, justify="right")

    def pct(x):
        return "n/a" if x is None else f"{100 * x:.1f} %"

    rows = [(f"K={kk}", d) for kk, d in res["k"].items()]
    rows += [(f"{r} (K=1)", d) for r, d in res["compare"].items() if r != "value"]
    rows += [(f"{r}, paired (K=1)", d) for r, d in res.get("paired", {}).items()]
    for name, d in rows:
        t.add_row(name, str(d["questions_asked"]), f"{pct(d['fixed_share'])} ({d['fixed']}/"
                  f"{d['misplaced']})", f"{pct(d['correct_share'])} ({d['moved_correct']}/"
                  f"{d['moved']})", str(d["worse"]), str(d["moved_already_correct"]),
                  str(d["broken"]), f"{d['net']:+d}", f"{pct(d['correct_after_share'])} "
                  f"({d['correct_after']}/{d['objects']})")
    console.print(t)

    def diff(name: str, f: dict) -> str:
        return (f"{name} {f['total']:+d} (95 % bootstrap {f['ci95'][0]:+d}..{f['ci95'][1]:+d}; "
                f"better in {f['better']} episodes, worse in {f['worse']}, sign test p "
                f"{f['sign_p']:.2g})")

    for r, d in res.get("paired_diff", {}).items():
        console.print(f"value - {r}, same memory, {d['episodes']} episodes: "
                      f"{diff('net (fixed - broken)', d['net'])}; {diff('fixed', d['fixed'])}; "
                      f"{diff('broken', d['broken'])}; wrong moves "
                      f"{d['wrong_moves']['total']:+d}")


@bench_app.command("ask")
def ask_cmd(
    episodes: list[Path] = typer.Option(
        None, "--episodes", help="Housekeep episode files, one per house (repeat); default: "
        "the shipped houses of --split."),
    split: str = typer.Option("train", "--split", help="train, val or train+synthetic."),
    per_house: int = typer.Option(100, "--episodes-per-house", min=1,
                                  help="Seeded episodes per house (bench_trust's sample)."),
    start: int = typer.Option(0, "--episodes-from", min=0, help="Each house's episodes from "
                              "this position of the seeded order on (0: the first)."),
    k: str = typer.Option("0,1,2,3,5", "--k", help="Questions per episode, one arm each."),
    compare: str = typer.Option("list,random,naive", "--compare",
                                help="Rules compared with the value rule at K=1 ('' none)."),
    move_lead: float = typer.Option(None, "--move-lead", help="Design: a planned move "
                                    "leading by fewer points is open (docs/ask.md)."),
    later: float = typer.Option(None, "--later", help="Design: weight of later scenes."),
    spread: float = typer.Option(None, "--spread", help="Design: weight of the other open "
                                 "objects an answer is expected to settle."),
    calibrated: bool = typer.Option(None, "--calibrated/--first-design", help="Design: u "
                                    "from the calibration, or the first design's u."),
    save_weight: float = typer.Option(None, "--save-weight", help="Design: what keeping a "
                                      "correct object from a wrong move is worth against a "
                                      "fix."),
    calibration: str = typer.Option(None, "--calibration", help="Design: the question "
                                    "rule's weights (ask/weights/NAME.json, e.g. ask-v2)."),
    paired: bool = typer.Option(False, "--paired", help="The rules of --compare against the "
                                "value rule at K=1 from the same memory (the value rule's), "
                                "episode by episode, instead of with memories of their own: "
                                "per-episode differences."),
    llm: str = LlmOpt,
    seed: int = typer.Option(0, "--seed"),
    out: Path = OutOpt,
    shard: str = ShardOpt,
    plot: Path = typer.Option(None, "--plot", help="Also draw fixed share against questions "
                              "(PNG; default OUT/ask.png)."),
    quiet: bool = QuietOpt,
    ray: str | None = RayOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Asking: each house's episodes in order, one household memory per house, answers from
    each episode's truth, at most K questions per episode; fixed and correct shares per K."""
    from dataclasses import replace

    from tidyscene.ask.questions import AskParams
    from tidyscene.bench.ask import plot_curve, run_ask
    from tidyscene.bench.runs import default_out, parse_shard, write_json
    from tidyscene.outputs import check_outputs

    files = _ask_files(episodes, split)
    out = out or default_out("ask")
    plot = plot or out / "ask.png"
    check_outputs({"--out": (out, "dir"), "--plot": (plot, "png")}, inputs=files)
    design = {"move_lead": move_lead, "later": later, "spread": spread,
              "calibrated": calibrated, "save_weight": save_weight, "calibration": calibration}
    params = replace(AskParams(), **{k: v for k, v in design.items() if v is not None})
    if params.calibrated:
        from tidyscene.ask.questions import load_calibration

        load_calibration(params.calibration)  # an unknown name: one line, before any episode
    rules = tuple(r.strip() for r in compare.split(",") if r.strip())
    res = run_ask(files=files, out=out, per_house=per_house, ks=counts(k, "--k"),
                  compared=rules, llm=llm, seed=seed, params=params, progress=not quiet,
                  shard=parse_shard(shard), ray=ray, paired=paired, start=start)
    res["out"] = str(out)
    write_json(out / "results.json", res)
    from tidyscene.bench.runs import read_items

    # the latest record of each arm's episode, of this run's houses (a folder may hold more)
    houses = {Path(f).name.split(".")[0] for f in files}
    latest = {(r["method_key"], r["item"]): r for r in read_items(out)
              if r.get("house") in houses}
    plot_curve(res, plot, list(latest.values()))
    if as_json:
        print_json(res)
        return
    _print_ask(res, f"bench ask: {len(files)} house(s), {per_house} episodes each")
    err_console.print(f"results: {safe(out)} (results.json, items.jsonl, {safe(plot.name)})")


def register(app: typer.Typer) -> None:
    app.add_typer(bench_app, name="bench")
