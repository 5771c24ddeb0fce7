"""The shipped preference-evidence design is what the even-scenario selection gives."""

import pytest

from tidyscene.bench.prefs_fit import choose
from tidyscene.bench.scenarios import load_scenarios
from tidyscene.prefs.similarity import load_params


@pytest.mark.slow
@pytest.mark.model
def test_shipped_weights_are_reproduced_from_the_even_scenarios():
    even = [s for s in load_scenarios() if s.index % 2 == 0]
    p, table = choose(even)
    shipped = load_params()
    assert p == shipped  # Params compares everything but the notes
    assert shipped.notes["cv_accuracy"] == table
    assert max(table, key=table.get) == shipped.notes["design"]
