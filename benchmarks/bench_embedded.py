"""Speed of the embedded backend (SmolLM2-135M via llama.cpp) on this machine.

Measures, side by side in one run and as medians over repeats: prompt reading (tokens/s),
generation (tokens/s), and the per-candidate cost of scoring N candidates after a long shared
prompt with and without prefix KV reuse, and their ratio.

    .venv/bin/python benchmarks/bench_embedded.py [--repeats 3] [--candidates 6] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

from tidyscene.llm import Message
from tidyscene.llm.llamacpp import LlamaCppModel

SCENE = (
    "The kitchen holds a counter with a kettle, a toaster and a fruit bowl; a sink beside a "
    "dish rack; a fridge; a cabinet with plates and glasses; a stove with a frying pan. "
) * 8
CANDIDATES = ["counter", "sink", "dish rack", "fridge", "cabinet", "stove", "shelf", "table"]


def prompt(i: int) -> list[Message]:
    # a different first word per repeat so nothing is reused across repeats
    return [
        Message("system", f"Run {i}. You rate where household objects belong."),
        Message("user", SCENE + "Where should the dirty mug go? Answer with one receptacle."),
    ]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--candidates", type=int, default=6)
    ap.add_argument("--gen-tokens", type=int, default=32)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    t0 = time.perf_counter()
    lm = LlamaCppModel()
    load_s = time.perf_counter() - t0
    cands = CANDIDATES[: args.candidates]
    rows: dict[str, list[float]] = {
        k: [] for k in ("prompt_tok_s", "gen_tok_s", "reuse_ms", "fresh_ms")
    }
    n_prompt = lm.count_tokens(lm.prompt_text(prompt(0)))
    for i in range(args.repeats):
        msgs = prompt(i)
        # prompt reading: one decode of the whole prompt (fresh cache)
        toks = lm._tokens(lm.prompt_text(msgs))
        with lm._lock:
            lm._llm.n_tokens = 0
            t = time.perf_counter()
            lm._eval_prefix(toks, reuse=False)
            rows["prompt_tok_s"].append(len(toks) / (time.perf_counter() - t))
        # generation: the prompt is now cached, so the time is (almost) all generation
        r = lm.generate(msgs, max_tokens=args.gen_tokens)
        rows["gen_tok_s"].append(r.completion_tokens / r.seconds)
        # scoring, alternating order so neither mode always runs on a warmer machine
        modes = (True, False) if i % 2 == 0 else (False, True)
        for reuse in modes:
            with lm._lock:
                lm._llm.n_tokens = 0  # both modes start from an empty cache
            m = [Message("system", f"Score run {i} {reuse}."), *msgs[1:]]
            s = lm.score_detailed(m, cands, reuse_prefix=reuse)
            rows["reuse_ms" if reuse else "fresh_ms"].append(1000 * s.seconds / len(cands))
    med = {k: statistics.median(v) for k, v in rows.items()}
    out = {
        "model": lm.model,
        "load_seconds": round(load_s, 3),
        "prompt_tokens": n_prompt,
        "candidates": len(cands),
        "repeats": args.repeats,
        "median_prompt_tokens_per_s": round(med["prompt_tok_s"], 1),
        "median_generation_tokens_per_s": round(med["gen_tok_s"], 1),
        "median_ms_per_candidate_with_prefix_reuse": round(med["reuse_ms"], 1),
        "median_ms_per_candidate_without_reuse": round(med["fresh_ms"], 1),
        "reuse_speedup": round(med["fresh_ms"] / med["reuse_ms"], 2),
    }
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for k, v in out.items():
            print(f"{k:45s} {v}")


if __name__ == "__main__":
    main()
