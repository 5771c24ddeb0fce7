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


def test_random_backend_is_seeded_and_order_independent():
    from tidyscene.llm import Message

    m = [Message("user", "where does the mug go?")]
    a = resolve("random:1", cache=False)
    b = resolve("random:1", cache=False)
    c = resolve("random:2", cache=False)
    assert a.score(m, ["x", "y", "z"]) == b.score(m, ["x", "y", "z"])
    assert a.score(m, ["z", "x"]) == [a.score(m, ["z"])[0], a.score(m, ["x"])[0]]
    assert a.score(m, ["x", "y"]) != c.score(m, ["x", "y"])
    probs = a.next_token_logprobs(m, ["1", "2", "3"])
    assert sum(2.718281828459045**v for v in probs.values()) == pytest.approx(1.0)
    assert not a.can_generate
    with pytest.raises(ModelUnavailable, match="cannot write text"):
        a.generate(m)
