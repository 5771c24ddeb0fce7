"""The options commands share, made once: the method's and the models'.

The method's options come from :data:`tidyscene.aeg.settings.OPTIONS` (flag, type, help, and
the default read from the presets' settings): a command names the ones it takes with
:func:`method_options` and receives them as one dict ``given`` (option name -> value, None:
not given), which :func:`tidyscene.aeg.settings.configure_options` turns into the judge choice
and the settings. :func:`model_options` hands ``--llm``, ``--base-url``, ``--concurrency`` and
``--cache/--no-cache`` over as one :class:`ModelOptions`. A new option is a row of ``OPTIONS``
and a field of the settings; no command spells it out.
"""

from __future__ import annotations

import functools
import inspect
import typing
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import typer

from tidyscene.aeg.profiles import DEFAULT_LLM
from tidyscene.aeg.settings import OPTIONS, JudgeChoice
from tidyscene.llm.spec import llm_help

#: every method option but the AEG context: what ``plan`` takes (an AEG is already made)
PLANNING = tuple(k for k in OPTIONS if k != "context")
#: every method option: what ``tidy`` takes
TIDYING = tuple(OPTIONS)

BaseUrlOpt = typer.Option(
    None, "--base-url", help="OpenAI-compatible server URL for openai: (else $OPENAI_BASE_URL)."
)
ConcurrencyOpt = typer.Option(4, "--concurrency", min=1, help="Model requests in flight (servers).")
TimeoutOpt = typer.Option(
    None, "--timeout", min=0.1, help="Seconds per model request (default $TIDYSCENE_TIMEOUT, 60)."
)
CacheOpt = typer.Option(True, "--cache/--no-cache", help="Reuse and keep model replies.")
PreferencesOpt = typer.Option(
    None,
    "--preferences",
    help="The household's own way (YAML or JSON): example placements {object, receptacle id} "
    "and rules, added to the scene's own preferences (see the README).",
)


def llm_option(default: str = DEFAULT_LLM, what: str = "Model profile") -> Any:
    """The ``--llm`` option with ``default``: the method's default profile, or a language
    model for a command that exists to have one write (``enhance``, the cost study)."""
    note = (" Default prior: the learned prior judges and decides, no language model (the "
            "measured best); --llm embedded adds SmolLM2 writing the AEG."
            if default == DEFAULT_LLM else "")
    return typer.Option(default, "--llm", help=llm_help(what) + note)


LlmOpt = llm_option()


@dataclass(frozen=True)
class ModelOptions:
    """What the model options say: which models, where, how many requests at once, and
    whether replies are cached."""

    llm: str
    base_url: str | None = None
    concurrency: int = 4
    cache: bool = True

    def profile(self, choice: JudgeChoice, usage: Any = None) -> Any:
        """The writer and judge these options name, as ``choice`` scores."""
        from tidyscene.aeg.profiles import resolve_profile

        return resolve_profile(self.llm, choice=choice, base_url=self.base_url,
                               concurrency=self.concurrency, cache=self.cache, usage=usage)


def grouped(name: str, params: list[inspect.Parameter],
             build: Callable[[dict[str, Any]], Any]) -> Callable:
    """A decorator: the command's keyword ``name`` is replaced, for the command line, by the
    options ``params``; their values reach the command as ``name=build(values)``."""

    def deco(fn: Callable) -> Callable:
        sig = inspect.signature(fn)
        if name not in sig.parameters:
            raise TypeError(f"{fn.__name__} takes no {name!r}")
        hints = typing.get_type_hints(fn)
        own = [p.replace(annotation=hints.get(p.name, p.annotation))
               for p in sig.parameters.values() if p.name != name]
        taken = {p.name for p in params}

        @functools.wraps(fn)
        def command(**values: Any) -> Any:
            group = {k: values.pop(k) for k in list(values) if k in taken}
            return fn(**values, **{name: build(group)})

        everything = [*own, *params]
        command.__signature__ = sig.replace(parameters=everything)  # type: ignore[attr-defined]
        command.__annotations__ = {p.name: p.annotation for p in everything}
        return command

    return deco


def _method_param(name: str) -> inspect.Parameter:
    o = OPTIONS[name]
    if o.switch:
        default, kind = typer.Option(False, o.flag, help=o.text), bool
    elif o.kind is bool:
        default, kind = typer.Option(None, f"{o.flag}/--no-{o.flag[2:]}", help=o.text), bool
    else:
        default, kind = typer.Option(None, o.flag, help=o.text), o.kind
    annotation = kind if o.switch else kind | None
    return inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=default,
                             annotation=annotation)


def method_options(*names: str) -> Callable:
    """The command takes the method options ``names`` (rows of ``OPTIONS``) as ``given``:
    option name -> value, None where not given (a switch not given, too)."""

    def given(values: dict[str, Any]) -> dict[str, Any]:
        return {k: (None if OPTIONS[k].switch and not v else v) for k, v in values.items()}

    return grouped("given", [_method_param(n) for n in names], given)


def model_options(llm: Any = LlmOpt) -> Callable:
    """The command takes ``--llm`` (the option ``llm``: :func:`llm_option`), ``--base-url``,
    ``--concurrency`` and ``--cache/--no-cache`` as ``models``, one :class:`ModelOptions`."""
    kw = inspect.Parameter.KEYWORD_ONLY
    params = [
        inspect.Parameter("llm", kw, default=llm, annotation=str),
        inspect.Parameter("base_url", kw, default=BaseUrlOpt, annotation=str | None),
        inspect.Parameter("concurrency", kw, default=ConcurrencyOpt, annotation=int),
        inspect.Parameter("cache", kw, default=CacheOpt, annotation=bool),
    ]
    return grouped("models", params, lambda v: ModelOptions(**v))


def with_preferences_file(g: Any, path: Path | None) -> Any:
    """``g`` with the preferences of the file ``--preferences`` names added (none: ``g``)."""
    if path is None:
        return g
    from tidyscene.prefs.store import add_preferences, load_preferences

    return add_preferences(g, load_preferences(path), str(path))
