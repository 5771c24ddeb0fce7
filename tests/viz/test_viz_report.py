import json
import re
from pathlib import Path

import numpy as np
import pytest
import viz_fixtures as fx
from PIL import Image

from tidyscene.viz.report import render_report, write_report

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def plan():
    return fx.housekeep_plan()


@pytest.fixture(scope="module")
def report(plan, tmp_path_factory) -> Path:
    return write_report(plan, tmp_path_factory.mktemp("report") / "report.html")


def _embedded(text: str) -> dict:
    m = re.search(r'<script type="application/json" id="data">(.*?)</script>', text, re.S)
    assert m
    return json.loads(m.group(1))


def test_report_is_self_contained_and_small(report):
    text = report.read_text()
    assert len(text.encode()) < 1_000_000
    # Nothing to fetch: the only URL is the SVG namespace name.
    urls = set(re.findall(r"https?://[^\s\"'<>)]+", text))
    assert urls <= {"http://www.w3.org/2000/svg"}
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=", text)


def test_model_text_is_escaped_everywhere(report, plan):
    text = report.read_text()
    assert "<script>window.__pwned" not in text
    assert "&lt;script&gt;window.__pwned" in text  # the moves table shows it as text
    data = _embedded(text)
    cond = data["objects"]["condiment_1"]
    assert fx.NASTY in cond["aff"]["Geometry"]  # round-trips exactly through the JSON
    assert fx.NASTY in cond["move"]["analysis"]


def test_every_drawn_object_is_an_svg_element(report, plan):
    text = report.read_text()
    ids = set(re.findall(r'class="obj[^"]*" data-id="([^"]+)"', text))
    assert ids == {o.id for o in plan.aeg.objects if o.box is not None}


def test_report_escapes_ids_and_categories_too(plan, tmp_path):
    g = plan.aeg
    objs = [o.model_copy(update={"category": 'evil"><script>x=1</script>'})
            if o.id == "shelf_58_0" else o for o in g.objects]
    bad = plan.model_copy(update={"aeg": g.model_copy(update={"objects": objs})})
    html = render_report(bad)
    assert "<script>x=1" not in html and "evil&quot;&gt;&lt;script&gt;" in html


@pytest.mark.browser
def test_report_in_a_real_browser(report, plan, tmp_path):
    if not Path(CHROMIUM).exists():
        pytest.skip("Debian chromium is not installed")  # CI's set-up installs it
    from playwright.sync_api import sync_playwright

    first = plan.moves[0]
    mover = plan.aeg.obj(first.object)
    judged = next(j for j in plan.judgements if j.object == first.object)
    errors: list[str] = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        try:
            page = browser.new_page(viewport={"width": 1500, "height": 1000})
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            requests: list[str] = []
            page.on("request", lambda r: requests.append(r.url))
            page.goto(report.resolve().as_uri())

            # 1. click the misplaced object on the SVG plan
            page.locator(f'#plan .obj[data-id="{first.object}"]').click()
            panel = page.inner_text("#detail")
            assert mover.category.replace("_", " ") in panel
            assert mover.affordance.fine_category in panel
            assert "A small" in panel and "<script>window.__pwned = 1</script>" in panel
            assert f"{judged.score:g} / 100" in panel
            assert page.evaluate("window.__pwned") is None
            ranked = [plan.aeg.obj(r).category.replace("_", " ") for r in first.ranking]
            items = page.locator("#detail ol.ranking li").all_inner_texts()
            assert [i.split()[0] for i in items] == [r.split()[0] for r in ranked]
            assert page.locator("#badges .badge").count() == len(first.ranking)

            # 2. click the target receptacle: it shows the placement scores it received
            page.locator(f'#plan .obj[data-id="{first.to}"]').click(force=True)
            panel = page.inner_text("#detail")
            assert "PLACEMENT SCORES IT RECEIVED" in panel.upper() and "(chosen)" in panel
            assert page.locator("#detail").get_attribute("data-id") == first.to

            # 3. click the last row of the moves table: selects that object on the plan
            last = plan.moves[-1]
            page.locator(f'#moves tr[data-id="{last.object}"]').click()
            assert page.locator("#detail").get_attribute("data-id") == last.object
            shape = page.locator(f'#plan .obj[data-id="{last.object}"]')
            assert "sel" in shape.get_attribute("class")
            assert "Model's analysis".upper() in page.inner_text("#detail").upper()
            page.keyboard.press("Escape")
            assert page.locator("#plan .sel").count() == 0
            page.locator(f'#moves tr[data-id="{last.object}"]').click()

            shot = tmp_path / "report.png"
            page.evaluate("window.scrollTo(0, 0)")
            page.screenshot(path=str(shot))
        finally:
            browser.close()
    assert not errors, errors
    assert all(u.startswith(("file:", "data:", "about:")) for u in requests), requests
    img = np.asarray(Image.open(shot).convert("RGB"))
    assert img.shape[:2] == (1000, 1500)
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 200  # a picture, not a blank page
    red = (np.abs(img.astype(int) - np.array((0xD7, 0x26, 0x1E))).sum(-1) < 40).sum()
    assert red > 50  # the misplaced markers and arrows were rendered
