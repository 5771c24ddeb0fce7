"""Reply parsers: property-based (hypothesis) over the wrappings models put around answers."""

from __future__ import annotations

import contextlib

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tidyscene.errors import ModelReplyError
from tidyscene.llm import Message, Reply
from tidyscene.prompts.parsing import (
    ParseError,
    ask_structured,
    parse_choice,
    parse_fields,
    parse_related,
    parse_score,
)

# ---------------------------------------------------------------------------- scores
WRAPS = [
    "Score: {n}",
    "score: {n}/100",
    "**Score:** {n}",
    "**{n}**",
    "score = {n}.",
    '"{n}"',
    "Score (0-100): {n}",
    "I would rate it {n} because it fits.",
    "The placement is reasonable.\n\nFinal score: {n}",
    "Suitability: **{n}/100**",
    "{n}%",
    "`{n}`",
    "SCORE:{n}",
    "Score: {n} out of 100",
]
filler = st.sampled_from(["", "Well, ", "Analysis: the mug belongs in a cabinet. ", "> "])


@settings(deadline=None)
@given(n=st.integers(0, 100), wrap=st.sampled_from(WRAPS), pre=filler)
def test_score_found_in_any_wrapping(n, wrap, pre):
    assert parse_score(pre + wrap.format(n=n)) == n


@settings(deadline=None)
@given(n=st.integers(0, 10))
def test_score_out_of_ten_is_rescaled(n):
    assert parse_score(f"Score: {n}/10") == n * 10


@settings(deadline=None)
@given(n=st.integers(0, 100), m=st.integers(0, 100))
def test_labelled_score_beats_other_numbers(n, m):
    assert parse_score(f"There are {m} items nearby, 2 shelves. Score: {n}") == n


@settings(deadline=None)
@given(n=st.integers(101, 10_000))
def test_score_out_of_range_is_an_error(n):
    with pytest.raises(ParseError, match="outside 0-100"):
        parse_score(f"Score: {n}")


@settings(deadline=None)
@given(text=st.text(alphabet=st.characters(blacklist_categories=("Nd",)), max_size=80))
def test_score_without_number_is_an_error(text):
    with pytest.raises(ParseError, match="no score"):
        parse_score(text)


def test_several_unmarked_numbers_are_ambiguous():
    with pytest.raises(ParseError, match="several numbers"):
        parse_score("between 30 and 60")


# ---------------------------------------------------------------------------- fields
FIELDS = ["Geometry & position", "Relationships", "Unique usage", "Fine-grained category"]
value = st.text(alphabet="abcdefghijklmnopqrstuvwxyz ,", min_size=1, max_size=30).filter(
    lambda s: s.strip(" ,")
)
header = st.sampled_from(
    [
        "{i}. {f}: ",
        "**{i}. {f}:** ",
        "{i}) {f} - ",
        "- **{f}**: ",
        "{F}: ",
        "{i}. {lf}: ",
        "### {f}\n",
    ]
)


@settings(deadline=None)
@given(values=st.lists(value, min_size=4, max_size=4), fmt=header)
def test_fields_read_in_any_header_style(values, fmt):
    text = "\n".join(
        fmt.format(i=i, f=f, F=f.upper(), lf=f.lower()) + v
        for i, (f, v) in enumerate(zip(FIELDS, values, strict=True), 1)
    )
    got = parse_fields(text, FIELDS)
    assert list(got) == FIELDS
    for f, v in zip(FIELDS, values, strict=True):
        assert " ".join(got[f].split()) == " ".join(v.split()).strip()


@settings(deadline=None)
@given(values=st.lists(value, min_size=4, max_size=4))
def test_fields_by_number_alone(values):
    text = "\n".join(f"{i}. {v}" for i, v in enumerate(values, 1))
    got = parse_fields(text, FIELDS)
    assert [" ".join(got[f].split()) for f in FIELDS] == [" ".join(v.split()) for v in values]


def test_a_numbered_value_like_a_filled_fields_label_is_a_value():
    """Found by the property test above in a CI run: the fourth value "rela" reads as a
    misspelled "Relationships" heading, which is already filled."""
    got = parse_fields("1. a\n2. a\n3. a\n4. rela", FIELDS)
    assert got["Fine-grained category"] == "rela" and got["Relationships"] == "a"


def test_field_values_continue_over_lines_and_allow_hyphens():
    text = (
        "Geometry & position: a tall box\nin the corner\nRelationships: near the sofa\n"
        "Unique usage: holds books\nFine-grained category: wall-mounted bookshelf"
    )
    got = parse_fields(text, FIELDS)
    assert got["Geometry & position"] == "a tall box in the corner"
    assert got["Fine-grained category"] == "wall-mounted bookshelf"


@settings(deadline=None)
@given(drop=st.integers(0, 3))
def test_missing_field_is_named(drop):
    text = "\n".join(f"{f}: something" for i, f in enumerate(FIELDS) if i != drop)
    with pytest.raises(ParseError, match="missing field") as e:
        parse_fields(text, FIELDS)
    assert FIELDS[drop] in e.value.problem


# ---------------------------------------------------------------------------- choices
CANDS = ["kitchen counter", "coffee table", "table", "bookshelf_2", "dish rack"]
choice_wrap = st.sampled_from(
    [
        "Best receptacle: {c}",
        "**{C}**",
        "The best place is the {c}.",
        'Answer: "{c}"',
        "I choose {n}. {c}",
        "Best receptacle: {n}",
        "{n}",
        "Final answer: {c}\nAnalysis: ok",
    ]
)


@settings(deadline=None)
@given(i=st.integers(0, len(CANDS) - 1), wrap=choice_wrap)
def test_choice_by_name_or_number(i, wrap):
    c = CANDS[i].replace("_", " ")
    assert parse_choice(wrap.format(c=c, C=c.title(), n=i + 1), CANDS) == i


def test_longer_name_wins_over_its_part():
    assert parse_choice("Put it on the coffee table.", CANDS) == 1
    assert parse_choice("Put it on the table.", CANDS) == 2


def test_choice_fuzzy_typo():
    assert parse_choice("Best receptacle: kitchen countr", CANDS) == 0


def test_choice_ambiguous_or_absent_is_an_error():
    with pytest.raises(ParseError, match="several candidates"):
        parse_choice("either the dish rack or the kitchen counter", CANDS)
    with pytest.raises(ParseError, match="none of the candidates"):
        parse_choice("the garage", CANDS)
    with pytest.raises(ParseError, match="none of the candidates"):
        parse_choice("Best receptacle: 9", CANDS)


# ---------------------------------------------------------------------------- related objects
ROOM = ["kettle", "toaster", "coffee maker", "sink", "fridge_1"]


@settings(deadline=None)
@given(
    picks=st.lists(st.integers(0, len(ROOM) - 1), min_size=1, max_size=5, unique=True),
    bullet=st.sampled_from(["- ", "* ", "1. ", "• "]),
    sep=st.sampled_from([": ", " - ", " — ", " ("]),
)
def test_related_objects_with_relations(picks, bullet, sep):
    lines = [f"{bullet}{ROOM[i].replace('_', ' ')}{sep}used with item {i}" for i in picks]
    lines.insert(1, f"{bullet}unicorn{sep}not in the room")
    got = parse_related("\n".join(lines), ROOM)
    assert [r.index for r in got] == picks
    assert all(r.relation.startswith("used with item") for r in got)


def test_related_none_and_nothing_known():
    assert parse_related("None.", ROOM) == []
    with pytest.raises(ParseError, match="none of the room's objects"):
        parse_related("- dragon: guards gold", ROOM)


# ---------------------------------------------------------------------------- re-asking
class Scripted:
    backend, model = "scripted", "s1"
    can_generate, supports_images, supports_scoring = True, False, False

    def __init__(self, *texts):
        self.texts, self.seen = list(texts), []

    def generate(self, messages, **kw):
        self.seen.append(messages)
        return Reply(self.texts.pop(0), self.backend, self.model)


def test_ask_structured_reasks_once_quoting_the_problem():
    lm = Scripted("I think it is fine.", "Score: 70")
    got = ask_structured(lm, [Message("user", "rate")], parse_score, "detect/score")
    assert got.value == 70 and len(got.attempts) == 2 and got.reply.text == "Score: 70"
    retry = lm.seen[1]
    assert retry[-2] == Message("assistant", "I think it is fine.")
    assert "no score" in retry[-1].content


def test_ask_structured_first_answer_needs_no_reask():
    lm = Scripted("**40**")
    assert ask_structured(lm, [Message("user", "rate")], parse_score, "p").value == 40
    assert len(lm.seen) == 1


def test_ask_structured_gives_up_naming_the_prompt():
    lm = Scripted("no idea", "still no idea")
    with pytest.raises(ModelReplyError, match="prompt 'plan/choose'") as e:
        ask_structured(
            lm, [Message("user", "pick")], lambda t: parse_choice(t, CANDS), "plan/choose"
        )
    assert "still no idea" in str(e.value)
    assert ModelReplyError.exit_code == 4


@settings(max_examples=200, deadline=None)
@given(text=st.text(max_size=200))
def test_parsers_never_crash_on_arbitrary_text(text):
    for fn in (
        parse_score,
        lambda t: parse_fields(t, FIELDS),
        lambda t: parse_choice(t, CANDS),
        lambda t: parse_related(t, ROOM),
    ):
        with contextlib.suppress(ParseError):
            fn(text)
