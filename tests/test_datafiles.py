"""The data files' JSON copies in the cache folder give exactly what their YAML gives."""

import datetime
import math
from pathlib import Path

import pytest
import yaml

from tidyscene import datafiles
from tidyscene.prior import knowledge
from tidyscene.prior.texts import PHRASINGS_FILE
from tidyscene.prompts.templates import TEMPLATE_DIR

#: every package file read through datafiles.load_yaml
PACKAGE_FILES = [knowledge.KNOWLEDGE_FILE, knowledge.ADDITIONS_FILE, knowledge.NAMES_FILE,
                 *sorted(knowledge.VOCABULARY_DIR.glob("*.yaml")), PHRASINGS_FILE,
                 *sorted(TEMPLATE_DIR.glob("*.yaml"))]


@pytest.fixture
def cache(tmp_path, monkeypatch) -> Path:
    monkeypatch.setenv("TIDYSCENE_CACHE_DIR", str(tmp_path))
    return tmp_path / datafiles.FOLDER


@pytest.mark.parametrize("path", PACKAGE_FILES, ids=lambda p: p.name)
def test_the_copy_of_every_package_file_is_its_yaml(cache, path):
    want = yaml.safe_load(path.read_text(encoding="utf-8"))  # the pure-Python loader
    first = datafiles.load_yaml_file(path)
    assert len(list(cache.glob("*.json"))) == 1  # written by the first read
    second = datafiles.load_yaml_file(path)
    assert first == want and second == want
    assert list(first) == list(want) and list(second) == list(want)  # key order too


def test_an_edited_file_is_parsed_again(cache, tmp_path):
    f = tmp_path / "t.yaml"
    f.write_text("a: 1\n")
    assert datafiles.load_yaml_file(f) == {"a": 1}
    f.write_text("a: 2\n")
    assert datafiles.load_yaml_file(f) == {"a": 2}
    assert len(list(cache.glob("*.json"))) == 2


def test_data_json_cannot_hold_is_not_copied(cache):
    assert datafiles.load_yaml(b"1: one\n") == {1: "one"}  # JSON keys are strings
    assert datafiles.load_yaml(b"when: 2024-01-02\n") == {"when": datetime.date(2024, 1, 2)}
    assert math.isnan(datafiles.load_yaml(b"x: .nan\n")["x"])
    assert not cache.exists() or not list(cache.glob("*.json"))


def test_a_broken_copy_is_parsed_again_and_rewritten(cache):
    raw = b"a: [1, 2]\n"
    datafiles.load_yaml(raw)
    [copy] = cache.glob("*.json")
    copy.write_text("{not json")
    assert datafiles.load_yaml(raw) == {"a": [1, 2]}
    assert datafiles.load_yaml(raw) == {"a": [1, 2]}
    assert copy.read_text().startswith("{\"a\"")
