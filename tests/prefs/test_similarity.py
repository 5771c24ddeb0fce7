"""The examples' evidence, on given similarities (no model): how much each receptacle's own
examples speak for an object."""

import numpy as np

from tidyscene.prefs.similarity import Evidence, Params, _max_per_receptacle

P = Params(tau=10.0, speaks_at=0.2, speaks_width=0.02)


def _evidence(likeness_at, reference=0.3):
    likeness_at = np.array([likeness_at], dtype=float)
    return Evidence(("fridge", "bathtub", "sofa"), np.array([[0.5, 0.4, np.nan]]), [],
                    np.nanmax(likeness_at, axis=1), np.array([reference]), likeness_at)


def test_each_receptacles_examples_speak_by_the_same_bar():
    # like the fridge's examples (0.6 against the bar 0.3), unlike the bathtub's (0.1)
    ev = _evidence([0.6, 0.1, np.nan])
    fridge, bathtub, sofa = ev.speaks_at_each(P)[0]
    assert fridge > 0.99 and bathtub < 1e-4 and sofa == 0  # no example on the sofa
    assert np.isclose(ev.speaks(P)[0], fridge)  # the object's g: its most alike example
    # the bar is the absolute one where the objects in play are less alike than it
    assert _evidence([0.25, 0.15, np.nan], reference=0.1).speaks_at_each(P)[0][0] > 0.9


def test_the_most_alike_example_on_each_receptacle():
    to_ex = np.array([[0.1, 0.7, 0.3, 0.9], [0.5, 0.2, 0.6, 0.0]])
    got = _max_per_receptacle(to_ex, np.array([2, 0, 2, -1]), 3)
    assert np.allclose(got[:, [0, 2]], [[0.7, 0.3], [0.2, 0.6]]) and np.isnan(got[:, 1]).all()
