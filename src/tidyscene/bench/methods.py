"""What both benchmarks share about methods: names with options, the model, its accounting.

A method is named ``NAME`` or ``NAME:key=value,key=value`` on the command line, e.g.
``ours:context=vanilla`` or ``ours:top_k=1`` for the method's ablations and ``ours:fast=1`` for
the fast preset. ``ours`` is :func:`tidyscene.aeg.pipeline.tidy` with the settings and judge
choice of :func:`ours_config`, so plain ``ours`` is exactly what ``tidyscene tidy`` runs by
default. The model behind ``--llm`` is resolved once per run and shared by every method that
needs it, so the reply cache and the usage counters see one model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from tidyscene.aeg.settings import OPTIONS, JudgeChoice, Settings, configure_options
from tidyscene.errors import InputError

#: The method's options a benchmark takes (``ours:key=value``): every option of the one table,
#: with its values (choices, or the type of its value).
OURS_OPTIONS: dict[str, tuple[str, ...] | type] = {
    k: (o.choices or o.kind) for k, o in OPTIONS.items()
}
_TRUE, _FALSE = ("1", "true", "yes"), ("0", "false", "no")


@dataclass(frozen=True)
class MethodSpec:
    name: str
    options: tuple[tuple[str, Any], ...] = ()

    @property
    def label(self) -> str:
        if not self.options:
            return self.name
        return self.name + ":" + ",".join(
            f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in self.options)

    def opt(self, key: str, default: Any = None) -> Any:
        return dict(self.options).get(key, default)


def parse_method(text: str, known: tuple[str, ...]) -> MethodSpec:
    name, _, rest = text.strip().partition(":")
    name = name.strip()
    if name not in known:
        raise InputError(f"unknown method {name!r}; known: {', '.join(known)}")
    opts: list[tuple[str, Any]] = []
    if rest:
        if name != "ours":
            raise InputError(f"method {name!r} takes no options (got {text!r})")
        for part in rest.split(","):
            key, eq, value = part.partition("=")
            key, value = key.strip().replace("-", "_"), value.strip()
            if not eq or key not in OURS_OPTIONS:
                raise InputError(
                    f"method option {part!r}: expected one of "
                    + ", ".join(f"{k}=…" for k in OURS_OPTIONS)
                )
            allowed = OURS_OPTIONS[key]
            if allowed is bool:
                if value.lower() not in _TRUE + _FALSE:
                    raise InputError(f"method option {key} is 1 or 0 (got {value!r})")
                val = 1 if value.lower() in _TRUE else 0
            elif allowed is int:
                try:
                    val: Any = int(value)
                except ValueError:
                    raise InputError(f"method option {key} must be an integer") from None
                if val < 1:
                    raise InputError(f"method option {key} must be >= 1")
            elif allowed is float:
                try:
                    val = float(value)
                except ValueError:
                    raise InputError(f"method option {key} must be a number") from None
                if not math.isfinite(val):
                    raise InputError(f"method option {key} must be a finite number")
            else:
                assert isinstance(allowed, tuple)
                if value not in allowed:
                    raise InputError(f"method option {key}={value!r}: one of {', '.join(allowed)}")
                val = value
            opts.append((key, val))
    spec = MethodSpec(name, tuple(sorted(opts)))
    if name == "ours":
        ours_config(spec)  # refuse what the preset does not take, before anything runs
    return spec


def ours_config(spec: MethodSpec, threshold: float | None = None) -> tuple[JudgeChoice, Settings]:
    """The judge choice and settings ``ours`` runs with for this method spec; ``threshold``
    (the benchmark's) unless the spec sets its own."""
    o: dict[str, Any] = {"threshold": threshold}
    for k, v in spec.options:
        o[k] = bool(v) if OPTIONS[k].kind is bool else v
    return configure_options(o)


def parse_methods(texts: list[str] | None, known: tuple[str, ...], default: tuple[str, ...]):
    items: list[str] = []
    for t in texts or list(default):
        # "--methods a,b" and "--methods a --methods b" both work; options use ":" and "=",
        # so a comma only separates methods when what follows it is not "key=value"
        for part in _split_methods(t):
            items.append(part)
    specs = [parse_method(t, known) for t in items]
    labels = [s.label for s in specs]
    if len(set(labels)) != len(labels):
        raise InputError("a method is listed twice")
    return specs


def _split_methods(text: str) -> list[str]:
    out: list[str] = []
    for piece in text.split(","):
        piece = piece.strip()
        if not piece:
            continue
        if out and "=" in piece and ":" not in piece:
            out[-1] += "," + piece  # an option of the previous method
        else:
            out.append(piece)
    return out


def no_text_note(spec: str) -> str:
    """What a report says when ``ours`` ran with a spec that cannot write text."""
    return (
        f"ours with --llm {spec}: the spec cannot write text, so affordances come from the node "
        "templates alone and the decision is the judge's best receptacle"
    )


@dataclass
class ModelEnv:
    """The ``--llm`` profiles (writer + judge), built lazily and shared by every method.

    Baselines that need no model never load one. All profiles of one run share one ``Usage``
    so a method's cost is the difference of its counters before and after each item.
    """

    spec: str
    seed: int = 0
    progress: bool = True
    _profiles: dict[JudgeChoice, Any] = field(default_factory=dict)
    _usage: Any = None

    def profile(self, choice: JudgeChoice | None = None) -> Any:
        choice = choice or JudgeChoice()
        if choice not in self._profiles:
            from tidyscene.aeg.profiles import resolve_profile
            from tidyscene.llm.base import Usage

            if self._usage is None:
                self._usage = Usage()
            self._profiles[choice] = resolve_profile(
                self.spec, choice=choice, usage=self._usage, progress=False
            )
        return self._profiles[choice]

    @property
    def lm(self) -> Any:
        return self.profile().lm

    @property
    def can_generate(self) -> bool:
        """Whether the profile's writer writes text. A spec of one judge-only kind (``prior``,
        ``embedding``, ``random``) has none (:class:`tidyscene.aeg.profiles.NoTextModel`), so
        that is told from the spec, loading no model: a run on Ray asks this in the driver
        after its last result, where building the profile would load the judge (the prior's
        weights) for nothing."""
        if not self._profiles:
            from tidyscene.llm.spec import split_combination

            try:
                parts = split_combination(self.spec)
            except InputError:  # not a spec of the table: the profile says what it says
                parts = []
            if len(parts) == 1 and parts[0].backend.judge_only:
                return False
        return bool(self.lm.can_generate)

    def judge(self, choice: JudgeChoice | None = None) -> Any:
        return self.profile(choice).judge

    def usage(self) -> dict[str, Any]:
        return dict(self._usage.as_dict()) if self._usage is not None else {}


def usage_delta(before: dict[str, Any], after: dict[str, Any]) -> dict[str, Any]:
    out = {}
    for k, v in after.items():
        if isinstance(v, int | float) and not isinstance(v, bool):
            d = v - before.get(k, 0)
            out[k] = round(d, 3) if isinstance(d, float) else d
    return out


def run_ours(
    g: Any,
    env: ModelEnv,
    spec: MethodSpec,
    objects: list[str],
    *,
    threshold: float | None = None,
    detect: bool = True,
):
    """``ours`` on one scene: :func:`tidyscene.aeg.pipeline.tidy` planning ``objects`` (the
    benchmark's truth).

    Returns ``(plan, the judge, failed ids, ids whose decision was unreadable and took the
    top-scored candidate)``; a failed object scores as a failure (no ranking: NDCG 0;
    TidyBot: wrong) and the rest of the scene is still planned.
    """
    from tidyscene.aeg.pipeline import tidy

    choice, settings = ours_config(spec, threshold)
    prof = env.profile(choice)
    p = tidy(g, prof, settings, objects=objects, detect=detect, progress=env.progress)
    fallbacks = [m.object for m in p.moves if m.decided_by == "fallback"]
    return p, prof.judge, list(p.usage.get("failed_objects", [])), fallbacks


_worker_envs: dict[tuple[str, int], ModelEnv] = {}


def worker_env(spec: str, seed: int) -> ModelEnv:
    """The model environment of a Ray worker process: made by its first task and kept for the
    next ones, so a worker loads its model once, as a run without Ray does."""
    key = (spec, seed)
    if key not in _worker_envs:
        _worker_envs[key] = ModelEnv(spec, seed=seed, progress=False)
    return _worker_envs[key]
