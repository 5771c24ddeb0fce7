"""What both benchmarks share about methods: names with options, the model, its accounting.

A method is named ``NAME`` or ``NAME:key=value,key=value`` on the command line, e.g.
``ours:context=vanilla`` or ``ours:top_k=1`` for the method's ablations. The model behind
``--llm`` is resolved once per run and shared by every method that needs it, so the reply cache
and the usage counters see one model.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from tidyscene.errors import InputError

#: Ablation switches of the method (issue 4) and the values each takes.
OURS_OPTIONS: dict[str, tuple[str, ...] | type] = {
    "context": ("vanilla", "visual", "textual", "visual+textual", "full"),
    "prompting": ("calibrated", "fixed-example", "random-example", "self-example", "uncalibrated"),
    "retrieval": ("score", "similarity", "random"),
    "mode": ("generate", "likelihood"),
    "top_k": int,
}


@dataclass(frozen=True)
class MethodSpec:
    name: str
    options: tuple[tuple[str, Any], ...] = ()

    @property
    def label(self) -> str:
        if not self.options:
            return self.name
        return self.name + ":" + ",".join(f"{k}={v}" for k, v in self.options)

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
            if allowed is int:
                try:
                    val: Any = int(value)
                except ValueError:
                    raise InputError(f"method option {key} must be an integer") from None
                if val < 1:
                    raise InputError(f"method option {key} must be >= 1")
            else:
                assert isinstance(allowed, tuple)
                if value not in allowed:
                    raise InputError(f"method option {key}={value!r}: one of {', '.join(allowed)}")
                val = value
            opts.append((key, val))
    return MethodSpec(name, tuple(sorted(opts)))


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
    """The ``--llm`` profile (writer + judge), built lazily and shared by every method.

    Baselines that need no model never load one. All profiles of one run share one ``Usage``
    so a method's cost is the difference of its counters before and after each item.
    """

    spec: str
    seed: int = 0
    progress: bool = True
    _profiles: dict[tuple, Any] = field(default_factory=dict)
    _usage: Any = None

    def profile(self, mode: str | None = None, prompting: str | None = None) -> Any:
        key = (mode, prompting)
        if key not in self._profiles:
            from tidyscene.aeg.profiles import resolve_profile
            from tidyscene.llm.base import Usage

            if self._usage is None:
                self._usage = Usage()
            kw: dict[str, Any] = {}
            if mode:
                kw["mode"] = mode
            if prompting:
                kw["prompting"] = prompting
            self._profiles[key] = resolve_profile(
                self.spec, usage=self._usage, progress=False, **kw
            )
        return self._profiles[key]

    @property
    def lm(self) -> Any:
        return self.profile().lm

    @property
    def can_generate(self) -> bool:
        return bool(getattr(self.lm, "can_generate", False))

    def judge(self, mode: str | None = None, prompting: str | None = None) -> Any:
        return self.profile(mode, prompting).judge

    def usage(self) -> dict[str, Any]:
        return dict(self._usage.as_dict()) if self._usage is not None else {}


def usage_delta(before: dict[str, Any], after: dict[str, Any]) -> dict[str, Any]:
    out = {}
    for k, v in after.items():
        if isinstance(v, int | float) and not isinstance(v, bool):
            d = v - before.get(k, 0)
            out[k] = round(d, 3) if isinstance(d, float) else d
    return out


def plan_each(aeg: Any, todo: list[Any], judge: Any, lm: Any, **kw: Any):
    """``aeg.plan`` one object at a time, so one failed decision costs one object.

    If the method gives up on an object (ModelReplyError), that object scores as a failure (no
    ranking: NDCG 0; TidyBot: wrong) and the rest of the scene is still planned. Returns
    ``(moves, failed object ids, ids whose decision was unreadable and fell back to the
    top-scored candidate)`` -- the method marks those moves with ``UNREADABLE_DECISION``.
    """
    from tidyscene.aeg import plan as plan_mod
    from tidyscene.errors import ModelReplyError

    marker = getattr(plan_mod, "UNREADABLE_DECISION", None)
    moves, failed = [], []
    for m in todo:
        try:
            moves.extend(plan_mod.plan(aeg, [m], judge, lm, **kw))
        except ModelReplyError:
            failed.append(m.object)
    fallbacks = [mv.object for mv in moves if marker is not None and mv.analysis == marker]
    return moves, failed, fallbacks
