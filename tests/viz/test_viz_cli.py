import json

import pytest
import viz_fixtures as fx
from PIL import Image

from tidyscene.cli import main


def run(capsys, *argv):
    with pytest.raises(SystemExit) as e:
        main(list(argv))
    out, err = capsys.readouterr()
    return e.value.code, out, err


@pytest.fixture(scope="module")
def plan_file(tmp_path_factory):
    return fx.write_plan(fx.housekeep_plan(), tmp_path_factory.mktemp("p") / "plan.json")


def test_plot_detects_plans_and_scenes(capsys, plan_file, tmp_path):
    code, out, _ = run(capsys, "plot", str(plan_file), "-o", str(tmp_path / "p.png"), "--json")
    assert code == 0
    res = json.loads(out)
    assert res["input"] == "plan" and res["moves"] == 4 and res["objects"] == 87
    assert Image.open(tmp_path / "p.png").size[0] > 1000
    code, out, _ = run(capsys, "plot", str(fx.EXAMPLE), "-o", str(tmp_path / "s.png"), "--json")
    assert code == 0 and json.loads(out)["input"] == "scene"


def test_report_writes_html(capsys, plan_file, tmp_path):
    code, _, err = run(capsys, "report", str(plan_file), "-o", str(tmp_path / "r.html"))
    assert code == 0 and "wrote" in err
    assert (tmp_path / "r.html").read_text().startswith("<!DOCTYPE html>")


def _one_line_error(code, out, err, *needles):
    assert code == 2, err
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("tidyscene: error: ")
    assert "Traceback" not in err
    for n in needles:
        assert n in lines[0]


def test_report_refuses_a_scene_file(capsys, tmp_path):
    r = run(capsys, "report", str(fx.EXAMPLE), "-o", str(tmp_path / "r.html"))
    _one_line_error(*r, "merom_1_ep0.json", "$.format", "tidyscene.plan")
    assert not (tmp_path / "r.html").exists()


def test_truncated_plan(capsys, plan_file, tmp_path):
    bad = tmp_path / "cut.json"
    bad.write_text(plan_file.read_text()[:5000])
    for cmd, out in (("report", "r.html"), ("plot", "p.png")):
        r = run(capsys, cmd, str(bad), "-o", str(tmp_path / out))
        _one_line_error(*r, "cut.json", "JSON")


def test_unknown_format_and_dangling_move(capsys, plan_file, tmp_path):
    other = tmp_path / "other.json"
    other.write_text('{"format": "something.else", "items": []}')
    _one_line_error(*run(capsys, "plot", str(other), "-o", str(tmp_path / "x.png")),
                    "$.format", "something.else")
    data = json.loads(plan_file.read_text())
    data["moves"][0]["to"] = "no_such_receptacle"
    dang = tmp_path / "dangling.json"
    dang.write_text(json.dumps(data))
    _one_line_error(*run(capsys, "report", str(dang), "-o", str(tmp_path / "x.html")),
                    "$.moves[0].to", "no_such_receptacle")
    data = json.loads(plan_file.read_text())
    data["judgements"][0]["score"] = "high"
    wrong = tmp_path / "wrong.json"
    wrong.write_text(json.dumps(data))
    _one_line_error(*run(capsys, "plot", str(wrong), "-o", str(tmp_path / "x.png")),
                    "$.judgements[0].score")
