"""Benchmark reports: the Markdown tables and PNG plots of each benchmark's results
(:func:`tidyscene.bench.registry.write_report` writes them with the JSON).

The paper's own numbers are printed beside ours (attributed, with the model they used) so a
reader never mistakes one for the other.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from tidyscene.bench.scenarios import CRITERIA

#: Li, Yu, She et al. 2024, "LLM-enhanced Scene Graph Learning for Household Rearrangement"
#: (GPT-4V), on their own multi-room benchmark; TidyBot numbers from the same paper.
PAPER_HOUSEKEEP = {
    "ours (paper, GPT-4V)": {
        "ndcg": {"1": 0.648, "8": 0.696},
        "misplacement": {"accuracy": 0.829, "recall": 0.880, "precision": 0.908, "f1": 0.894},
    },
    "Housekeep (paper)": {
        "ndcg": {"1": 0.265, "8": 0.351},
        "misplacement": {"accuracy": 0.637, "recall": 0.707, "precision": 0.831, "f1": 0.764},
    },
    "Random (paper)": {"ndcg": {"1": 0.181, "8": 0.295}},
}
PAPER_TIDYBOT = {"ours (paper, GPT-4V)": 0.914, "TidyBot (paper, GPT-4V)": 0.907}


def _f(x: Any, nd: int = 3) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    return f"{x:.{nd}f}"


def housekeep_markdown(result: dict[str, Any], settings: dict[str, Any]) -> str:
    ks = [str(k) for k in range(1, 9)]
    head = "| method | " + " | ".join(f"NDCG@{k}" for k in ks)
    head += " | acc | recall | prec | F1 | objects | judged | calls | tokens |"
    sep = "|" + "---|" * (len(ks) + 9)
    rows = [head, sep]
    for name, m in result["methods"].items():
        mp = m["misplacement"]
        u = m.get("usage", {})
        tokens = u.get("prompt_tokens", 0) + u.get("generated_tokens", 0)
        judged = sum(m["counts"]["judged"].values())
        rows.append(
            f"| {name} | "
            + " | ".join(_f(m["ndcg"].get(k)) for k in ks)
            + f" | {_f(mp['accuracy'])} | {_f(mp['recall'])} | {_f(mp['precision'])} | "
            f"{_f(mp['f1'])} | {m['counts']['ranked_objects']} | {judged} | "
            f"{u.get('calls', 0)} | {tokens} |"
        )
    split_rows = [
        "| method | episodes acc / rec / prec / F1 | messy acc / rec / prec / F1 |",
        "|---|---|---|",
    ]
    for name, m in result["methods"].items():
        e, x = m["misplacement_episodes"], m.get("misplacement_messy")
        fmt = lambda d: " / ".join(_f(d[k]) for k in ("accuracy", "recall", "precision", "f1"))  # noqa: E731
        split_rows.append(f"| {name} | {fmt(e)} | {fmt(x) if x else '–'} |")
    alt_rows: list[str] = []
    alt_key = next(
        (
            k
            for k in ("ndcg_binary", "ndcg_votes")
            if result["methods"] and all(k in m for m in result["methods"].values())
        ),
        None,
    )
    if alt_key:
        what = "binary gain (1 when >= 6 votes)" if alt_key == "ndcg_binary" else "vote gain"
        alt_rows = [
            f"NDCG@k with the {what}:",
            "",
            "| method | " + " | ".join(f"NDCG@{k}" for k in ks) + " |",
            "|" + "---|" * (len(ks) + 1),
        ]
        for name, m in result["methods"].items():
            alt_rows.append(f"| {name} | " + " | ".join(_f(m[alt_key].get(k)) for k in ks) + " |")
        alt_rows.append("")
    paper = [
        "| paper (their benchmark) | NDCG@1 | NDCG@8 | acc | recall | prec | F1 |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, m in PAPER_HOUSEKEEP.items():
        mp = m.get("misplacement", {})
        paper.append(
            f"| {name} | {_f(m['ndcg'].get('1'))} | {_f(m['ndcg'].get('8'))} | "
            + " | ".join(_f(mp.get(k)) for k in ("accuracy", "recall", "precision", "f1"))
            + " |"
        )
    lines = [
        "# Housekeep benchmark",
        "",
        _settings_line(settings),
        "",
        f"NDCG@k with the {_gain_text(settings)}; misplacement over the episodes' start "
        "states and the generated messy scenes together:",
        "",
        *rows,
        "",
        *alt_rows,
        "Misplacement (positive = misplaced) by source:",
        "",
        *split_rows,
        "",
        *_notes(result),
        "For reference, the paper's numbers (Li, Yu, She et al. 2024, GPT-4V, on their own "
        "multi-room benchmark, not Housekeep's scenes):",
        "",
        *paper,
        "",
    ]
    if result.get("orr_check"):
        lines += ["Data check — within-room ORR mAP on Housekeep's test objects (>= 6 votes):", ""]
        lines += [f"- {k}: {_f(v)}" for k, v in result["orr_check"].items()]
        lines += ["", "(Housekeep reports 0.81 for RoBERTa+CM and 0.76 for GloVe+CM.)", ""]
    return "\n".join(lines)


def _halves_line(settings: dict[str, Any]) -> str:
    """What the even/odd split means for this run's scenarios file: the designs were chosen on
    the even-numbered scenarios of the bundled file only, so for any other file the halves are
    just halves (saying otherwise would be untrue of the user's own scenarios)."""
    from tidyscene.bench.tidybot import file_tag
    from tidyscene.paths import TIDYBOT_SCENARIOS

    tag = settings.get("scenarios_file")
    if tag is not None and tag == file_tag(TIDYBOT_SCENARIOS):
        return "By half (designs are chosen on the even-numbered scenarios; odd ones are held out):"
    name = tag.split("@")[0] if isinstance(tag, str) else "this scenarios file"
    return (f"By half (even- and odd-numbered scenarios of {name}; no design was chosen on "
            "them):")


def tidybot_markdown(result: dict[str, Any], settings: dict[str, Any]) -> str:
    head = "| method | accuracy | " + " | ".join(CRITERIA) + " | scenarios | calls | tokens |"
    rows = [head, "|" + "---|" * (len(CRITERIA) + 5)]
    for name, m in result["methods"].items():
        u = m.get("usage", {})
        tokens = u.get("prompt_tokens", 0) + u.get("generated_tokens", 0)
        rows.append(
            f"| {name} | {_f(m['accuracy'])} | "
            + " | ".join(_f(m["by_criterion"].get(c)) for c in CRITERIA)
            + f" | {m['scenarios']} | {u.get('calls', 0)} | {tokens} |"
        )
    halves = ["| method | even | odd |", "|---|---|---|"]
    for name, m in result["methods"].items():
        h = m.get("by_half") or {}
        halves.append(f"| {name} | " + " | ".join(
            _f(h[k]["accuracy"]) if k in h else "-" for k in ("even", "odd")) + " |")
    paper = [f"- {k}: {v:.3f}" for k, v in PAPER_TIDYBOT.items()]
    return "\n".join(
        [
            "# TidyBot benchmark",
            "",
            _settings_line(settings),
            "",
            "Accuracy = exact receptacle match per scenario, averaged over scenarios; per "
            "criterion the objects of the scenarios with that tag are pooled.",
            "",
            *rows,
            "",
            _halves_line(settings),
            "",
            *halves,
            "",
            *_notes(result),
            "The paper's averages over criteria (Li, Yu, She et al. 2024, GPT-4V):",
            "",
            *paper,
            "",
        ]
    )


def _gain_text(settings: dict[str, Any]) -> str:
    if settings.get("gain") == "binary":
        return "binary gain (1 when >= 6 of 10 annotators voted the place correct)"
    return "vote gain (number of the 10 annotators who voted the place correct)"


def _settings_line(settings: dict[str, Any]) -> str:
    keep = {k: v for k, v in settings.items() if k not in ("files", "scenarios", "methods")}
    return "Settings: " + ", ".join(f"`{k}={v}`" for k, v in keep.items())


def _notes(result: dict[str, Any]) -> list[str]:
    notes = list(result.get("notes") or [])
    for name, m in result.get("methods", {}).items():
        n = m.get("unreadable_decisions") or m.get("counts", {}).get("unreadable_decisions")
        if n:
            notes.append(
                f"{name}: {n} decision(s) the model never answered readably (after a re-ask) "
                "count as failures (NDCG 0 / wrong receptacle)"
            )
        f = m.get("decision_fallbacks") or m.get("counts", {}).get("decision_fallbacks")
        if f:
            notes.append(
                f"{name}: {f} decision(s) were unreadable after a re-ask and took the "
                "top-scored candidate (the method's fallback)"
            )
    return [*(f"> {n}" for n in notes), ""] if notes else []


def plot_housekeep(result: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    ks = list(range(1, 9))
    for name, m in result["methods"].items():
        ys = [m["ndcg"].get(str(k)) for k in ks]
        ax.plot(ks, ys, marker="o", label=name)
    ax.set_xlabel("k")
    ax.set_ylabel("NDCG@k")
    ax.set_ylim(0, 1)
    ax.set_title("Housekeep: NDCG@k of the 8-best receptacles")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_tidybot(result: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    names = list(result["methods"])
    groups = ["overall", *CRITERIA]
    fig, ax = plt.subplots(figsize=(9, 4.5), dpi=120)
    width = 0.8 / max(1, len(names))
    x = np.arange(len(groups))
    for i, name in enumerate(names):
        m = result["methods"][name]
        ys = [m["accuracy"]] + [m["by_criterion"].get(c, float("nan")) for c in CRITERIA]
        ax.bar(x + i * width - 0.4 + width / 2, ys, width, label=name)
    ax.set_xticks(x, groups, fontsize=8)
    ax.set_ylim(0, 1)
    ax.set_ylabel("accuracy")
    ax.set_title("TidyBot: placement accuracy by sorting criterion")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def clean(x: Any) -> Any:
    """NaN -> None, recursively, so the JSON is valid JSON (no bare NaN)."""
    if isinstance(x, float) and math.isnan(x):
        return None
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [clean(v) for v in x]
    return x
