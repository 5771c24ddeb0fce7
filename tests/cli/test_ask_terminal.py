"""``tidy --ask`` in a real terminal: tmux runs the console script in a pseudo-terminal, keys
are sent with ``send-keys`` and the screen read with ``capture-pane``. Good answers, an empty
line, out-of-range numbers, an unknown receptacle, words matched with a confirmation, Ctrl-D
(no more questions: the plan is made) and Ctrl-C (exit 130, the answers given so far kept in
the household file)."""

import os
import shutil
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "examples" / "merom_1_ep0.json"
pytestmark = [
    pytest.mark.slow, pytest.mark.model, pytest.mark.timeout(1800),
    pytest.mark.skipif(shutil.which("tmux") is None, reason="tmux is not installed"),
]
TIDYSCENE = Path(sys.executable).with_name("tidyscene")


class Pane:
    def __init__(self, tmp: Path, args: list[str]):
        self.name = f"ask-{uuid.uuid4().hex[:8]}"
        env = f"PYTHONPATH={os.environ.get('PYTHONPATH', '')} TIDYSCENE_CACHE_DIR={tmp / 'c'}"
        cmd = " ".join([str(TIDYSCENE), *map(str, args)])
        script = f"cd {tmp} && {env} {cmd}; echo EXIT=$?; sleep 600"
        subprocess.run(["tmux", "new-session", "-d", "-s", self.name, "-x", "220", "-y", "60",
                        "bash", "-c", script], check=True)

    def screen(self) -> str:
        """What the terminal shows, its history included; the blank rows below the cursor cut
        off, so the text only grows as the program writes."""
        return subprocess.run(["tmux", "capture-pane", "-p", "-J", "-S", "-3000", "-t",
                               self.name], capture_output=True, text=True).stdout.rstrip()

    def wait(self, text: str, after: int = 0, timeout: float = 900) -> str:
        """Wait until ``text`` appears on the screen after its first ``after`` characters."""
        t0 = time.time()
        while time.time() - t0 < timeout:
            s = self.screen()
            if text in s[after:]:
                return s
            if "EXIT=" in s[after:] and text != "EXIT=":
                break
            time.sleep(0.5)
        pytest.fail(f"{text!r} never appeared; the screen:\n{self.screen()}")

    def send(self, *keys: str) -> int:
        at = len(self.screen())
        subprocess.run(["tmux", "send-keys", "-t", self.name, *keys], check=True)
        return at

    def close(self) -> None:
        subprocess.run(["tmux", "kill-session", "-t", self.name], capture_output=True)


@pytest.fixture
def pane_of(tmp_path):
    panes = []

    def make(*args):
        p = Pane(tmp_path, list(args))
        panes.append(p)
        return p

    yield make
    for p in panes:
        p.close()


def test_answers_mistakes_and_ctrl_c_keep_what_was_said(tmp_path, pane_of):
    home = tmp_path / "home.yml"
    p = pane_of("tidy", SCENE, "-o", tmp_path / "plan.json", "--ask", "3", "--household", home)
    s = p.wait("answer [1-")
    assert "Where does the" in s and "It is on the" in s and "leave it where it is" in s
    n = int(s.split("answer [1-")[-1].split("]")[0])
    at = p.send("Enter")  # empty input
    p.wait(f"type a number from 1 to {n}", at)
    at = p.send(str(n + 3), "Enter")  # out of range
    p.wait(f"no option '{n + 3}'", at)
    at = p.send("0", "Enter")
    p.wait("no option '0'", at)
    at = p.send(str(n), "Enter")  # somewhere else: an unknown id, then words to confirm
    p.wait("receptacle id or name", at)
    at = p.send("no_such_receptacle_9", "Enter")
    p.wait("no receptacle of this scene matches 'no_such_receptacle_9'", at)
    at = p.send("bathroom sink", "Enter")
    s = p.wait("? [y/n]", at)
    assert "sink in the bathroom" in s[at:]
    at = p.send("y", "Enter")
    p.wait("answer [1-", at)  # the second question
    kept = yaml.safe_load(home.read_text())["answers"]
    assert [a["receptacle_category"] for a in kept] == ["sink"]  # written at once
    at = p.send("C-c")
    s = p.wait("EXIT=", at)
    assert "EXIT=130" in s[at:] and "interrupted" in s[at:]
    assert "Traceback" not in s
    assert yaml.safe_load(home.read_text())["answers"] == kept  # the answer survives
    assert not (tmp_path / "plan.json").exists()


def test_a_good_answer_then_ctrl_d_plans_with_the_answers_so_far(tmp_path, pane_of):
    home = tmp_path / "home.yml"
    p = pane_of("tidy", SCENE, "-o", tmp_path / "plan.json", "--ask", "3", "--household", home)
    s = p.wait("answer [1-")
    first = s.split("Where does the ")[-1].split(" go?")[0]
    at = p.send("1", "Enter")  # the judge's best place
    s = p.wait("answer [1-", at)
    assert first not in s[at:].split("Where does the ")[-1].split(" go?")[0]
    at = p.send("C-d")
    s = p.wait("EXIT=", at)
    assert "no more questions" in s[at:] and "EXIT=0" in s[at:]
    assert "asked 1 question(s): 1 answered" in s[at:]
    assert (tmp_path / "plan.json").exists()
    assert len(yaml.safe_load(home.read_text())["answers"]) == 1
