import pytest

from tidyscene.aeg.profiles import NoTextModel, resolve_profile
from tidyscene.aeg.scoring import EmbeddingJudge, LMJudge, RandomJudge
from tidyscene.errors import InputError, ModelUnavailable


def test_judge_only_specs_have_no_writer(tmp_path):
    p = resolve_profile("embedding", cache=False)
    assert isinstance(p.judge, EmbeddingJudge) and not p.lm.can_generate
    p = resolve_profile("random:5", cache=False)
    assert isinstance(p.judge, RandomJudge) and p.judge.seed == 5


def test_prior_profile_uses_the_learned_prior_and_no_text_model():
    pytest.importorskip("tidyscene.prior.judge")
    p = resolve_profile("prior", cache=False)
    assert p.judge.name == "prior" and isinstance(p.lm, NoTextModel)
    with pytest.raises(ModelUnavailable, match="prior\\+embedded"):
        p.lm.generate([])


@pytest.mark.model
def test_combination_splits_judge_and_writer(tmp_path):
    pytest.importorskip("tidyscene.prior.judge")
    p = resolve_profile("prior+embedded", cache=tmp_path / "c.sqlite")
    assert p.judge.name == "prior" and p.lm.can_generate and p.lm.backend == "embedded"
    p = resolve_profile("embedded", mode="likelihood", cache=tmp_path / "c.sqlite")
    assert isinstance(p.judge, LMJudge) and p.judge.name == "embedded/likelihood"


@pytest.mark.parametrize("spec", ["random+embedding", "embedded+prior", "a+b+c", "nonsense"])
def test_bad_combinations_are_input_errors(spec):
    with pytest.raises(InputError):
        resolve_profile(spec, cache=False)
