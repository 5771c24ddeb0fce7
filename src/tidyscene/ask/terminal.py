"""The questions at a terminal: numbered options, "somewhere else" by id or by name.

Reading and writing go through two functions (``read(prompt) -> line``, ``write(text)``), so
the same dialogue serves a real terminal (``input`` and stderr: ``--json`` keeps stdout) and a
test. What the person can type:

* a number of the list: that place, or "leave it where it is";
* the last number, "somewhere else": then a receptacle id, or words matched to the scene's
  receptacles (its name, its room, its id) with a confirmation -- one match is confirmed with
  y, several are listed to choose from by number;
* an empty line or a number out of range: told so, and asked again;
* Ctrl-D (end of input): no more questions, the plan uses the answers given so far;
* Ctrl-C: the run stops (exit 130); answers already given are in the household file.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from tidyscene.ask.loop import StopAsking
from tidyscene.ask.questions import LEAVE, Question, label
from tidyscene.scene.model import SceneGraph


def matches(g: SceneGraph, text: str) -> list[str]:
    """Receptacle ids whose id, or name and room in words, contain every word of ``text``."""
    want = [w for w in re.split(r"[\s_\-]+", text.strip().lower()) if w]
    if not want:
        return []
    idx = g.index()
    if text.strip() in idx and idx[text.strip()].type == "receptacle":
        return [text.strip()]
    out = []
    for r in g.receptacles:
        # the id, the name as the scene spells it, and the words the questions show
        words = set(re.split(r"[\s_\-]+", f"{r.id} {r.name} {label(g, r.id)}".lower()))
        if all(w in words for w in want):
            out.append(r.id)
    return out


def terminal_answerer(g: SceneGraph, read: Callable[[str], str],
                      write: Callable[[str], None]):
    """An answerer asking at a terminal (module docstring) about scene ``g`` (answers change
    its preferences, never its receptacles, so the scene given is the one to match against)."""

    def ask_where() -> str | None:
        """"Somewhere else": a receptacle id or words; None: back to the question."""
        while True:
            text = read("receptacle id or name (empty: back to the list): ").strip()
            if not text:
                return None
            found = matches(g, text)
            if not found:
                write(f"no receptacle of this scene matches {text!r}\n")
                continue
            if len(found) == 1:
                rid = found[0]
                if rid == text:
                    return rid
                yes = read(f"the {label(g, rid)} ({rid})? [y/n] ").strip().lower()
                if yes in ("y", "yes"):
                    return rid
                continue
            for i, rid in enumerate(found, 1):
                write(f"  {i}. {label(g, rid)} ({rid})\n")
            pick = read(f"which one [1-{len(found)}] (empty: none of these)? ").strip()
            if pick.isdigit() and 1 <= int(pick) <= len(found):
                return found[int(pick) - 1]
            if pick:
                write(f"no option {pick!r}\n")

    def answer(q: Question) -> str | None:
        n = len(q.options) + 1
        write("\n" + "\n".join(q.lines()) + "\n")
        while True:
            try:
                text = read(f"answer [1-{n}]: ").strip()
            except EOFError:
                write("\nno more questions: planning with the answers given so far\n")
                raise StopAsking from None
            if not text:
                write(f"type a number from 1 to {n}\n")
                continue
            if not text.isdigit() or not 1 <= int(text) <= n:
                write(f"no option {text!r}: type a number from 1 to {n}\n")
                continue
            k = int(text)
            if k < n:
                o = q.options[k - 1]
                return o.receptacle if o.receptacle is not None else LEAVE
            try:
                got = ask_where()
            except EOFError:
                write("\nno more questions: planning with the answers given so far\n")
                raise StopAsking from None
            if got is not None:
                return got
            write("\n".join(q.lines()) + "\n")

    return answer
