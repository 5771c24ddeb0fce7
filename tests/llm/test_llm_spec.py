import pytest

from tidyscene.errors import InputError, ModelUnavailable
from tidyscene.llm import Spec, parse_spec, resolve, split_combination


@pytest.mark.parametrize(
    ("text", "spec"),
    [
        ("embedded", Spec("embedded")),
        (" Embedded ", Spec("embedded")),
        ("openai:gpt-4o-mini", Spec("openai", "gpt-4o-mini")),
        ("openai:org/model:tag", Spec("openai", "org/model:tag")),
        ("llamacpp:/m/x.gguf", Spec("llamacpp", "/m/x.gguf")),
        ("embedding", Spec("embedding")),
        ("random", Spec("random")),
        ("random:7", Spec("random", "7")),
        ("prior", Spec("prior")),
    ],
)
def test_parse_spec_accepts_the_grammar(text, spec):
    assert parse_spec(text) == spec
    assert parse_spec(str(spec)) == spec


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("", "empty"),
        ("gpt4", "unknown --llm spec 'gpt4'"),
        ("openai", "needs an argument"),
        ("openai:", "needs an argument"),
        ("embedded:x", "takes no argument"),
        ("random:abc", "integer"),
        ("prior+embedded", "combines"),
    ],
)
def test_parse_spec_rejects_with_one_line(text, words):
    with pytest.raises(InputError) as e:
        parse_spec(text)
    assert words in str(e.value)
    assert "\n" not in str(e.value)


def test_split_combination_checks_each_part():
    assert split_combination("prior+embedded") == [Spec("prior"), Spec("embedded")]
    with pytest.raises(InputError):
        split_combination("prior+nonsense")


def test_resolve_missing_gguf_is_model_unavailable(tmp_path):
    with pytest.raises(ModelUnavailable, match="GGUF file not found"):
        resolve(f"llamacpp:{tmp_path / 'none.gguf'}", cache=False)
    with pytest.raises(InputError, match=r"\.gguf"):
        resolve(f"llamacpp:{tmp_path / 'model.bin'}", cache=False)


def test_resolve_openai_remote_without_key_says_so(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    with pytest.raises(ModelUnavailable, match="OPENAI_API_KEY"):
        resolve("openai:gpt-4o-mini", base_url="https://api.example.com/v1", cache=False)
    with pytest.raises(InputError, match="not an http"):
        resolve("openai:m", base_url="ftp://x", cache=False)


def test_resolve_prior_is_left_to_the_method_layer():
    with pytest.raises(InputError, match="method layer"):
        resolve("prior", cache=False)


def test_judge_only_kinds_are_judges_built_from_the_table():
    from tidyscene.aeg.profiles import make_judge
    from tidyscene.llm.spec import BACKENDS

    judges = {k for k, b in BACKENDS.items() if b.judge_only}
    assert judges == {"embedding", "random", "prior"}
    for kind in judges:
        with pytest.raises(InputError, match="judge, not a language model"):
            resolve(kind, cache=False)
    assert make_judge("random:7", None).name == "random:7"
    assert not any(b.cacheable for b in BACKENDS.values() if b.judge_only)


def test_llm_help_lists_every_kind_of_the_table():
    from tidyscene.llm.spec import BACKENDS, llm_help

    text = llm_help()
    assert all(k in text for k in BACKENDS) and "JUDGE+WRITER" in text
