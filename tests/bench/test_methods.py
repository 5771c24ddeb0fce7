"""tidyscene.bench.methods: the model environment a benchmark's methods share."""

from __future__ import annotations

import pytest

from tidyscene.aeg.profiles import resolve_profile
from tidyscene.bench.methods import ModelEnv
from tidyscene.errors import InputError
from tidyscene.llm.spec import BACKENDS


@pytest.mark.parametrize("kind", sorted(k for k, b in BACKENDS.items() if b.judge_only))
def test_can_generate_of_a_judge_only_spec_is_told_without_building_it(kind):
    spec = "random:0" if kind == "random" else kind
    env = ModelEnv(spec, progress=False)
    assert env.can_generate is False
    assert env._profiles == {}  # nothing loaded to tell
    # what the built profile says
    assert resolve_profile(spec, progress=False).lm.can_generate is False
    assert env.profile().lm.can_generate is False and env.can_generate is False


def test_can_generate_of_a_combination_builds_the_writer():
    env = ModelEnv("prior+random", progress=False)
    with pytest.raises(InputError, match="must be a language model"):
        env.can_generate  # noqa: B018 - the property is the call under test
