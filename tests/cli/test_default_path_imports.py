"""The default path (the learned prior) never imports torch, sentence-transformers or
transformers: a new house's names are embedded by the numpy MiniLM."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"
HEAVY = {"torch", "sentence_transformers", "transformers", "llama_cpp"}
#: the CLI run in a process that, at exit, writes the modules it imported to stderr
WRAPPER = (
    "import atexit, sys\n"
    "atexit.register(lambda: sys.stderr.write('\\nMODULES ' + ' '.join(sorted(sys.modules))"
    " + '\\n'))\n"
    "from tidyscene.cli import main\n"
    "main(sys.argv[1:])\n"
)


def run(tmp_path, *args):
    env = {**os.environ, "TIDYSCENE_CACHE_DIR": str(tmp_path / "cache"), "HF_HUB_OFFLINE": "1"}
    p = subprocess.run([sys.executable, "-c", WRAPPER, *map(str, args)], capture_output=True,
                       text=True, env=env, timeout=600)
    assert p.returncode == 0, p.stderr[-2000:]
    line = next(x for x in p.stderr.splitlines() if x.startswith("MODULES "))
    full = set(line.split()[1:])
    return p, full | {m.split(".")[0] for m in full}  # the modules and their top-level packages


@pytest.mark.model
def test_rank_on_an_empty_cache_imports_no_torch(tmp_path):
    p, mods = run(tmp_path, "rank", DEMO, "--json")
    assert json.loads(p.stdout)["objects"]
    # the house's own texts were embedded in this process (the cache was empty) ...
    assert "tokenizers" in mods and "tidyscene.llm.minilm" in mods
    # ... without any of the heavy runtimes
    assert not mods & HEAVY, sorted(mods & HEAVY)


@pytest.mark.model
@pytest.mark.slow
def test_tidy_detect_plan_import_no_torch(tmp_path):
    out = tmp_path / "plan.json"
    for args in (("detect", DEMO, "--json"),
                 ("tidy", DEMO, "-o", out, "--report", tmp_path / "r.html",
                  "--plot", tmp_path / "p.png"),
                 ("plan", DEMO, "-o", tmp_path / "plan2.json")):
        _, mods = run(tmp_path, *args)
        assert not mods & HEAVY, (args[0], sorted(mods & HEAVY))
