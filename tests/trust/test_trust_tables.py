"""The trust benchmark's fold judges are trained by the judge's own recipe, as its weights file
records it (``prior train --recipe``): a setting the file does not name is the value it had when
the file was written, never today's default."""

from __future__ import annotations

from dataclasses import asdict

import pytest

from tidyscene.errors import InputError
from tidyscene.prior.model import load_model
from tidyscene.prior.train import ARCH, UNNAMED, TrainConfig
from tidyscene.trust.tables import fold_recipe


class _Weights:
    def __init__(self, config: dict):
        self.config = config


def test_the_shipped_prior_is_retrained_by_its_own_recipe():
    config = load_model().config
    cfg = fold_recipe(load_model())
    assert asdict(cfg) == {k: config[k] for k in asdict(cfg)}


def test_a_setting_the_file_does_not_name_is_the_value_it_had_then():
    config = {k: v for k, v in load_model().config.items() if k not in UNNAMED}
    cfg = fold_recipe(_Weights(config))
    # today's defaults differ (the gate also opens on table matches, matcher 1 ...): the fold
    # priors of an older file must not be trained with them
    assert cfg.knowledge_exact is False and TrainConfig().knowledge_exact is True
    assert cfg.knowledge_open == UNNAMED["knowledge_open"] != TrainConfig().knowledge_open
    assert cfg.knowledge_other_room == UNNAMED["knowledge_other_room"]


def test_weights_of_another_architecture_are_refused():
    with pytest.raises(InputError, match="does not build"):
        fold_recipe(_Weights({**load_model().config, "arch": "not-" + ARCH}))
