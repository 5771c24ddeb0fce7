import pytest

from tidyscene.prompts import templates


def test_every_template_loads_with_a_user_message_and_a_versioned_id():
    names = templates.names()
    assert {
        "local_receptacle",
        "local_carriable",
        "area",
        "semantic_edges",
        "affordance_update",
        "judge",
        "decide",
    } <= set(names)
    for n in names:
        t = templates.load(n)
        assert t.sections["user"]
        assert t.id.startswith(n + "@") and len(t.digest) == 8


def test_render_fills_fields_and_refuses_a_missing_one():
    pid, msgs = templates.render(
        "local_carriable", sentence="A cup on a shelf.", name="cup", image_note=""
    )
    assert pid == templates.load("local_carriable").id
    assert [m.role for m in msgs] == ["system", "user"]
    assert "A cup on a shelf." in msgs[1].content and "{" not in msgs[1].content
    with pytest.raises(KeyError, match="sentence"):
        templates.render("local_carriable", name="cup", image_note="")


def test_judge_parts_carry_the_methods_calibration_points():
    p = templates.parts()
    detect, place = p["calibration"]["detect"], p["calibration"]["place"]
    assert "100" in detect and "must move" in detect
    assert "50" in detect and "hard to judge" in detect
    assert "best place" in place and "unsuitable" in place and "special conditions" in place
    assert "100" not in p["uncalibrated"]["detect"].split("0 to 100")[1]
