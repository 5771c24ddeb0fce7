import json
import subprocess
import sys
from pathlib import Path

from tidyscene.paths import HOUSEKEEP_DIR, TIDYBOT_SCENARIOS
from tidyscene.scene.io import load_scene
from tidyscene.scene.truth import load_truth

EXE = Path(sys.executable).parent / "tidyscene"
ROOT = Path(__file__).resolve().parents[2]


def run(*args):
    return subprocess.run([str(EXE), *map(str, args)], capture_output=True, text=True,
                          timeout=120)


def test_check_json_exact_keys():
    res = run("graph", "check", ROOT / "examples" / "merom_1_ep0.json", "--json")
    assert res.returncode == 0, res.stderr
    got = json.loads(res.stdout)
    warnings = got.pop("warnings")
    assert got == load_scene(ROOT / "examples" / "merom_1_ep0.json").counts()
    assert list(got) == ["rooms", "objects", "relations", "areas"]
    # the house's trash cans: Housekeep's annotations never name them, but the judge's
    # household knowledge table does, so they are no unknown category
    assert warnings == []
    assert list(got["objects"]) == ["carriable", "receptacle", "other"]
    assert list(got["relations"]) == ["near", "on", "support"]
    assert got["objects"]["carriable"] == 9 and got["relations"]["on"] == 9


def test_check_table():
    res = run("graph", "check", ROOT / "examples" / "merom_1_ep0.json")
    assert res.returncode == 0 and "valid" in res.stdout and "carriable" in res.stdout


def test_import_housekeep_and_check(tmp_path):
    src = HOUSEKEEP_DIR / "episodes" / "val__Ihlen_1_int.json.gz"
    out, truth = tmp_path / "s.json", tmp_path / "t.json"
    res = run("graph", "import", "housekeep", src, "--episode", 3, "-o", out, "--truth", truth)
    assert res.returncode == 0, res.stderr
    g = load_scene(out)
    assert g.areas and load_truth(truth).scene == g.name
    res = run("graph", "check", out, "--json")
    assert json.loads(res.stdout)["areas"] == len(g.areas)
    res = run("graph", "import", "housekeep", src, "--episode", 3, "-o", out, "--no-areas")
    assert load_scene(out).areas == []


def test_import_tidybot(tmp_path):
    out, truth = tmp_path / "s.json", tmp_path / "t.json"
    res = run("graph", "import", "tidybot", TIDYBOT_SCENARIOS, "--scenario", 5, "-o", out,
              "--truth", truth)
    assert res.returncode == 0, res.stderr
    assert load_truth(truth).items and load_scene(out).name == "tidybot_5"


def test_import_needs_episode(tmp_path):
    src = HOUSEKEEP_DIR / "episodes" / "val__Ihlen_1_int.json.gz"
    res = run("graph", "import", "housekeep", src, "-o", tmp_path / "s.json")
    assert res.returncode == 2 and "--episode" in res.stderr and "Traceback" not in res.stderr
