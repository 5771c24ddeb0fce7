"""``--ask`` / ``--answers`` / ``--household`` and ``household show|forget`` from the command
line, in-process (one prior load for the module). The interactive terminal is tested in a
real terminal by ``test_ask_terminal.py``."""

import json
from pathlib import Path

import pytest

from tidyscene.cli import run_captured

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "examples" / "merom_1_ep0.json"
TRUTH = ROOT / "examples" / "merom_1_ep0.truth.json"
pytestmark = pytest.mark.model


def one_error(r, *words):
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


def test_ask_without_a_terminal_or_answers_is_one_line(tmp_path):
    # pytest's stdin is no terminal
    one_error(run_captured(["tidy", SCENE, "-o", tmp_path / "p.json", "--ask", "1"]),
              "--ask needs a terminal", "--answers")
    one_error(run_captured(["tidy", SCENE, "-o", tmp_path / "p.json", "--answers", TRUTH]),
              "give --ask too")
    assert not (tmp_path / "p.json").exists()


def test_bad_answers_and_household_files_name_file_and_field(tmp_path):
    a = tmp_path / "answers.yml"
    a.write_text("chopping_board_1: the moon\n")
    one_error(run_captured(["tidy", SCENE, "-o", tmp_path / "p.json", "--ask", "1",
                            "--answers", a]), str(a), "$.chopping_board_1", "the moon")
    h = tmp_path / "home.yml"
    h.write_text("answers:\n  - {object: mug, receptacle: 3, receptacle_category: shelf}\n")
    one_error(run_captured(["tidy", SCENE, "-o", tmp_path / "p.json", "--household", h]),
              str(h), "$.answers[0].receptacle")
    one_error(run_captured(["household", "show", h]), str(h), "$.answers[0].receptacle")
    one_error(run_captured(["household", "show", tmp_path / "none.yml"]), "no such file")


def test_answers_from_truth_teach_the_household_and_the_next_tidy(tmp_path):
    h = tmp_path / "home.yml"
    plan = tmp_path / "p.json"
    r = run_captured(["tidy", SCENE, "-o", plan, "--ask", "2", "--answers", TRUTH,
                      "--household", h, "--json"])
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    q = out["questions"]
    assert q["asked"] == 2 and q["answered"] == 2
    items = out["usage"]["questions"]["items"]
    assert len(items) == 2 and all(i["why"] for i in items)
    s = run_captured(["score", plan, "--truth", TRUTH, "--json"])
    assert s.returncode == 0, s.stderr
    assert json.loads(s.stdout)["questions"] == q
    shown = json.loads(run_captured(["household", "show", h, "--json"]).stdout)
    learned = {a["object_id"]: a for a in shown["answers"]}
    assert set(learned) == {i["object"] for i in items}
    # the next tidy-up of the house reads the memory: those objects are not asked again
    r2 = run_captured(["tidy", SCENE, "-o", tmp_path / "p2.json", "--ask", "1",
                       "--answers", TRUTH, "--household", h, "--json"])
    again = json.loads(r2.stdout)["usage"]["questions"]["items"]
    assert not {i["object"] for i in again} & set(learned)
    # plan and rank read it too; rank with it scores a learned object's place 100
    first = shown["answers"][0]
    rk = json.loads(run_captured(["rank", SCENE, "--household", h, "--json"]).stdout)
    row = next(o for o in rk["objects"] if o["object"] == first["object_id"])
    assert row["scores"][first["receptacle"]] == 100
    # forget undoes it; forgetting what it does not know is one line
    f = run_captured(["household", "forget", h, first["object"], "--json"])
    assert f.returncode == 0, f.stderr
    assert first["object"] not in {a["object"] for a in json.loads(
        run_captured(["household", "show", h, "--json"]).stdout)["answers"]}
    one_error(run_captured(["household", "forget", h, "unicorn"]), str(h), "unicorn")
    # a plan without questions reports zeros
    r3 = run_captured(["tidy", SCENE, "-o", tmp_path / "p3.json", "--json"])
    assert json.loads(r3.stdout)["questions"] == {"asked": 0, "answered": 0, "leave": 0}
