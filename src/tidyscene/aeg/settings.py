"""What the pipeline does, apart from which models do it: one settings object and its presets.

Two things are chosen for a run, and they are kept apart:

* the **profile** (:mod:`tidyscene.aeg.profiles`): which model writes (``--llm``) and how a
  language-model judge scores (``--mode``, ``--prompting``);
* the **settings** (:class:`Settings`): what the stages do -- the AEG ``context``, the
  ``retrieval`` of candidates, ``top_k``, the detection ``threshold``, the ``task`` ...

A :class:`Preset` names a consistent choice of both. ``full`` is the method as the paper runs
it (every node analysed, areas, semantic edges, affordance update; a language-model judge
writes its score). ``fast`` keeps the method's flow but spends model tokens only where they
change the answer: lazy, capped local analysis of the nodes the decision prompts read
(``context="lazy"``), a language-model judge reading digit likelihoods on compact, id-free
prompts (``mode="likelihood"``, ``prompting="compact"``) and short decisions (docs/fast.md).
An option a preset decides is refused if given another value, never silently ignored, and a
plan records only the settings that ran (:meth:`Settings.record`).

:data:`OPTIONS` is the one table of the options users set: the CLI's ``--context``,
``--retrieval`` ... and the benchmarks' ``ours:key=value`` options read it.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

from tidyscene.aeg.detect import THRESHOLD
from tidyscene.aeg.enhance import CONTEXTS, LAZY_TOKENS
from tidyscene.aeg.results import RANKING_SIZE
from tidyscene.aeg.safety import DECISION_MARGIN, LEAD_KINDS, SECONDS, Rules
from tidyscene.aeg.scoring import MODES, PROMPTINGS
from tidyscene.errors import InputError
from tidyscene.judging import TASK

#: the preset a run uses unless told otherwise (the CLI's ``--fast`` picks ``fast``)
DEFAULT_PRESET = "full"
#: ``--mode``: ``auto`` lets the profile pick (see :func:`tidyscene.aeg.profiles.effective`).
MODE_CHOICES = ("auto", *MODES)
#: how planning finds the decision's candidates (:mod:`tidyscene.aeg.plan`)
RETRIEVALS = ("score", "similarity", "random", "hierarchical")
#: receptacles given to the decision prompt
TOP_K = 3
#: generation cap of the decision reply
DECIDE_TOKENS = 120
#: the option names that are safe-move rules: the fields of ``Settings.safety``
RULES = tuple(f.name for f in fields(Rules))


@dataclass(frozen=True)
class Settings:
    """What the stages do. The defaults are the ``full`` preset; see :data:`PRESETS`."""

    #: the AEG: vanilla | visual | textual | visual+textual | full | lazy (see ``enhance``)
    context: str = "full"
    #: how the decision's candidates are found: score | similarity | random | hierarchical
    retrieval: str = "score"
    top_k: int = TOP_K
    threshold: float = THRESHOLD
    task: str = TASK
    #: seed of ``retrieval="random"`` (nothing else reads it)
    seed: int = 0
    #: generation cap of the decision reply
    decide_tokens: int = DECIDE_TOKENS
    #: generation caps (carriable, other node) of the lazy local analysis (context="lazy")
    lazy_tokens: tuple[int, int] = LAZY_TOKENS
    #: hierarchical retrieval: the best rooms whose receptacles are scored, and more rooms
    #: until at least ``min_scored`` receptacles are
    rooms: int = 2
    min_scored: int = RANKING_SIZE
    #: the safe-move rules (:class:`tidyscene.aeg.safety.Rules`, chosen by cross-validation
    #: on the train houses): a target must be clearly better than the object's current place,
    #: else it is left in place as unsure; None = the paper's planner (every flagged object
    #: moves). Their fields are options of their own (``margin``, ``target_bar`` ...)
    safety: Rules | None = Rules()
    #: the writer chooses only among the candidates within this many points of the judge's
    #: best (None: among all top-k, the paper's decision)
    decision_margin: float | None = DECISION_MARGIN
    #: store every receptacle's score in each move, not only its ranking's and candidates'
    #: (a plan then grows with moves x receptacles)
    all_scores: bool = False

    @classmethod
    def full(cls) -> Settings:
        """The ``full`` preset's settings (the defaults)."""
        return PRESETS["full"].settings

    @classmethod
    def fast(cls) -> Settings:
        """The ``fast`` preset's settings (with ``resolve_profile(spec, preset="fast")``)."""
        return PRESETS["fast"].settings

    def values(self) -> dict[str, Any]:
        """Every setting by its option name, the safe-move rules flattened in (without rules:
        ``margin`` None), in field order."""
        out: dict[str, Any] = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name == "safety":
                out.update(asdict(v) if v is not None else {"margin": None})
            else:
                out[f.name] = v
        return out

    def given(self, **values: Any) -> Settings:
        """These settings with ``values`` (option names, the rules' among them) in place of
        theirs; a rule given to settings without rules turns the rules on (defaults for the
        rest). A choice no stage takes is an InputError."""
        _check_choices({**self.values(), **values})
        rules = {k: values.pop(k) for k in RULES if k in values}
        out = replace(self, **values)
        if rules:
            out = replace(out, safety=replace(out.safety or Rules(), **rules))
        return out

    def check(self) -> None:
        """Refuse values no stage takes, and values of options the other settings never read."""
        v = self.values()
        _check_choices(v)
        for name in ("top_k", "decide_tokens", "rooms", "min_scored"):
            if v[name] < 1:
                raise InputError(f"--{name.replace('_', '-')} must be >= 1 (got {v[name]})")
        for name in ("margin", "decision_margin", "target_bar", "lead", "room_margin", "agree",
                     "agree_bar"):
            x = v.get(name)
            if x is not None and not x >= 0:
                raise InputError(f"--{name.replace('_', '-')} must be >= 0 (got {x})")
        if not (math.isfinite(self.threshold) and 0 <= self.threshold <= 100):
            # NaN compares false with every score: it would flag nothing, silently
            raise InputError(
                f"--threshold must be a finite number from 0 to 100 (got {self.threshold})"
            )
        if min(self.lazy_tokens) < 1:
            raise InputError(f"lazy_tokens must be >= 1 (got {self.lazy_tokens})")
        default = Settings().values()
        for name in _unused(self):
            if v[name] != default[name]:
                raise InputError(f"{name}={v[name]!r} is not used {_USED_BY[name]}")

    def record(self) -> dict[str, Any]:
        """The settings as a plan records them: only those the run read."""
        skip = set(_unused(self))
        out = {k: v for k, v in self.values().items() if k not in skip}
        if "lazy_tokens" in out:
            out["lazy_tokens"] = list(out["lazy_tokens"])
        return out


def _check_choices(values: dict[str, Any]) -> None:
    for name, allowed in (("context", CONTEXTS), ("retrieval", RETRIEVALS),
                          ("lead_kind", LEAD_KINDS), ("second", SECONDS)):
        if name in values and values[name] not in allowed:
            raise InputError(f"--{name} {values[name]!r}: choose one of {', '.join(allowed)}")


#: options that only one value of another option reads
_USED_BY = {
    "lead_kind": "unless margin is set and lead > 0",
    "agree": "unless margin is set and second is not off",
    "agree_bar": "unless margin is set and second is not off",
    "seed": "unless retrieval=random",
    "lazy_tokens": "unless context=lazy",
    "rooms": "unless retrieval=hierarchical",
    "min_scored": "unless retrieval=hierarchical",
}


def _unused(s: Settings) -> list[str]:
    out = []
    if s.retrieval != "random":
        out.append("seed")
    if s.context != "lazy":
        out.append("lazy_tokens")
    if s.retrieval != "hierarchical":
        out += ["rooms", "min_scored"]
    if s.safety is not None:
        out += s.safety.unused()
    return out


@dataclass(frozen=True)
class Preset:
    """A consistent choice of settings and of how a language-model judge scores."""

    name: str
    settings: Settings
    #: what ``--mode auto`` gives a language-model judge under this preset
    auto_mode: str
    #: the scorer prompt the preset fixes (None: the user's ``--prompting``)
    prompting: str | None = None
    #: the ``--mode`` values the preset takes
    modes: tuple[str, ...] = MODE_CHOICES
    #: settings the preset decides; another value is refused
    fixed: tuple[str, ...] = ()
    help: str = ""


PRESETS: dict[str, Preset] = {
    "full": Preset(
        "full",
        Settings(),
        auto_mode="generate",
        help="the method as the paper runs it: every node analysed, areas, semantic edges, "
        "affordance update; a language-model judge writes its score",
    ),
    "fast": Preset(
        "fast",
        Settings(context="lazy", decide_tokens=32),
        auto_mode="likelihood",
        prompting="compact",
        modes=("auto", "likelihood"),
        fixed=("context", "decide_tokens", "lazy_tokens"),
        help="lazy, capped analysis of the nodes the decisions read; a language-model judge "
        "reads digit likelihoods on compact prompts; short decisions (docs/fast.md)",
    ),
}


@dataclass(frozen=True)
class JudgeChoice:
    """How a language-model judge scores (the profile's half of a preset)."""

    mode: str = "auto"
    prompting: str = "calibrated"
    #: what ``mode="auto"`` means for a language-model judge
    auto_mode: str = "generate"


def configure(
    preset: str = "full",
    *,
    mode: str | None = None,
    prompting: str | None = None,
    unsafe: bool | None = False,
    **given: Any,
) -> tuple[JudgeChoice, Settings]:
    """The judge choice and settings of ``preset`` with the options the user gave.

    ``None`` means "not given". An option the preset fixes, given another value, is an
    InputError: e.g. ``--fast --context full`` (fast analyses lazily) or ``--fast --mode
    generate`` (fast reads digit likelihoods). ``unsafe``: the paper's planner (no safe-move
    rules, no decision margin); a rule or decision margin given with it is an InputError.
    """
    given = {k: v for k, v in given.items() if v is not None}
    off = [k for k in (*RULES, "decision_margin") if k in given]
    if unsafe and off:
        flags = [f"--{k.replace('_', '-')}" for k in (*RULES, "decision_margin")]
        raise InputError(f"--unsafe turns the safe moves off: drop {', '.join(flags[:-1])} "
                         f"and {flags[-1]}")
    if preset not in PRESETS:
        raise InputError(f"preset {preset!r}: choose one of {', '.join(PRESETS)}")
    p = PRESETS[preset]
    values = p.settings.values()
    unknown = set(given) - set(values) - set(RULES)
    if unknown:
        raise TypeError(f"unknown settings: {', '.join(sorted(unknown))}")
    for k, v in given.items():
        if k in p.fixed and v != values[k]:
            raise InputError(
                f"--{k.replace('_', '-')} {v}: the {preset} preset uses "
                f"{k}={values[k]!r} ({p.help})"
            )
    mode = mode or "auto"
    if mode not in MODE_CHOICES:
        raise InputError(f"--mode {mode!r}: choose one of {', '.join(MODE_CHOICES)}")
    if mode not in p.modes:
        raise InputError(f"--mode {mode}: the {preset} preset takes {' or '.join(p.modes)}")
    if prompting is not None and prompting not in PROMPTINGS:
        raise InputError(f"--prompting {prompting!r}: choose one of {', '.join(PROMPTINGS)}")
    if p.prompting is not None and prompting not in (None, p.prompting):
        raise InputError(
            f"--prompting {prompting}: the {preset} preset scores with the {p.prompting} prompt"
        )
    choice = JudgeChoice(mode, prompting or p.prompting or "calibrated", p.auto_mode)
    lm_mode = p.auto_mode if mode == "auto" else mode
    if choice.prompting == "compact" and lm_mode != "likelihood":
        raise InputError("--prompting compact is read by digit likelihoods: add --mode likelihood")
    s = p.settings.given(**given)
    s.check()
    return choice, (replace(s, safety=None, decision_margin=None) if unsafe else s)


@dataclass(frozen=True)
class Option:
    """One user option: the CLI flag ``--NAME`` and the benchmark option ``ours:NAME=…``.

    The name is a field of :class:`Settings` or of its safe-move :class:`Rules`, or one of
    what :func:`configure_options` reads itself (``mode``, ``prompting``, ``fast``,
    ``unsafe``). ``switch``: a flag that is off unless given (``--fast``), not a value."""

    name: str
    kind: type
    choices: tuple[str, ...] | None
    help: str
    switch: bool = False

    @property
    def flag(self) -> str:
        return "--" + self.name.replace("_", "-")

    @property
    def text(self) -> str:
        """The help with the option's default, read from the presets' settings: the full
        preset's, and the fast preset's where it differs."""
        if self.switch:
            return self.help
        full, fast = _default("full", self.name), _default("fast", self.name)
        said = f"{self.help} Default {_said(full)}"
        return said + (f"; {_said(fast)} with --fast." if fast != full else ".")


def _default(preset: str, name: str) -> Any:
    p = PRESETS[preset]
    given = {"mode": "auto", "prompting": p.prompting or JudgeChoice().prompting}
    return {**p.settings.values(), **given}[name]


def _said(value: Any) -> str:
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, float):
        return f"{value:g}"
    return "none" if value is None else str(value)


def configure_options(given: dict[str, Any]) -> tuple[JudgeChoice, Settings]:
    """:func:`configure` from options by name (:data:`OPTIONS`; None or absent: not given):
    ``fast`` picks the fast preset; ``unsafe`` turns the safe moves and the decision margin
    off (the paper's planner)."""
    given = dict(given)
    unknown = set(given) - set(OPTIONS)
    if unknown:
        raise TypeError(f"unknown options: {', '.join(sorted(unknown))}")
    return configure("fast" if given.pop("fast", None) else DEFAULT_PRESET, **given)


_SAFE = "Safe moves, chosen on the train houses"
_PARTS = "Safe moves, a judge made of parts (the prior)"

#: Every option a user sets for the method, with its values: the one place the CLI and the
#: benchmarks' ``ours:…`` options come from. ``fast`` selects the fast preset.
OPTIONS: dict[str, Option] = {
    o.name: o
    for o in (
        Option(
            "mode",
            str,
            MODE_CHOICES,
            "Judge: auto (embedded: the learned prior scores, SmolLM2 writes and decides -- the "
            "measured best; other specs: generate, or likelihood with --fast) | generate (the "
            "paper: the model writes a score) | likelihood (expected score from the model's "
            "digit probabilities).",
        ),
        Option(
            "prompting",
            str,
            PROMPTINGS,
            "Scorer prompt of a language-model judge: "
            + " | ".join(PROMPTINGS)
            + " (compact: the fast preset's id-free prompt, likelihood mode only).",
        ),
        Option("context", str, CONTEXTS, "AEG context: " + " | ".join(CONTEXTS) + "."),
        Option(
            "retrieval",
            str,
            RETRIEVALS,
            "Candidates by: " + " | ".join(RETRIEVALS) + " (hierarchical: rooms first, needs "
            "the compact likelihood judge).",
        ),
        Option("top_k", int, None, "Receptacles given to the decision prompt."),
        Option("threshold", float, None, "Misplaced when score <= this."),
        Option(
            "fast",
            bool,
            None,
            "The fast preset (docs/fast.md): lazy, capped analysis of the nodes the decisions "
            "read; a language-model judge reads digit likelihoods on compact prompts with "
            "prefix reuse; short decisions.",
            switch=True,
        ),
        Option(
            "margin",
            float,
            None,
            f"{_SAFE}: a target must score this many points above the object's current place, "
            "else it stays (unsure).",
        ),
        Option("target_bar", float, None, f"{_SAFE}: a target must also score at least this."),
        Option(
            "lead",
            float,
            None,
            f"{_SAFE}: the target must beat the best place of another kind (--lead-kind) by "
            "this many points, else the judge is unsure (0: off).",
        ),
        Option(
            "lead_kind",
            str,
            LEAD_KINDS,
            "What --lead compares with: the best place of another " + " | ".join(LEAD_KINDS)
            + " (place: room and receptacle category).",
        ),
        Option(
            "room_margin",
            float,
            None,
            f"{_SAFE}: a target in another kind of room than the object's must beat its "
            "current place by --margin plus this.",
        ),
        Option(
            "second",
            str,
            SECONDS,
            f"{_PARTS}, chosen on the train houses: the score without the household knowledge "
            "table must agree too (--agree, --agree-bar), for " + " | ".join(SECONDS)
            + " targets (knowledge: those the table lifts).",
        ),
        Option(
            "agree",
            float,
            None,
            "With --second: the score without the knowledge table must put the target this "
            "many points above the current place.",
        ),
        Option("agree_bar", float, None, "With --second: ... and at least this there."),
        Option(
            "known",
            bool,
            None,
            f"{_PARTS}: an object the household knowledge table knows by name goes only to a "
            "place the table credits, else it stays (unsure).",
        ),
        Option(
            "decision_margin",
            float,
            None,
            "The writer chooses only among candidates within this many points of the judge's "
            "best; otherwise the judge's best stands.",
        ),
        Option(
            "unsafe",
            bool,
            None,
            "The paper's planner: every flagged object moves to the decision's choice (no "
            "safe-move margin, no decision margin).",
            switch=True,
        ),
        Option(
            "all_scores",
            bool,
            None,
            "Keep every receptacle's score in each move (a bigger plan); by default a move "
            "keeps the scores of its ranking and candidates.",
            switch=True,
        ),
    )
}
