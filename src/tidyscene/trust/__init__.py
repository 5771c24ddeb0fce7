"""Can a person trust the default ``tidy``? The cross-validation that chooses the safe-move
rules (:mod:`tidyscene.aeg.safety`) on the Housekeep train houses, and the checks of the
default ``tidy`` on the held-out val houses. ``benchmarks/bench_trust.py`` runs them.

It sits above :mod:`tidyscene.bench` and :mod:`tidyscene.prior` (it trains priors without
some objects and scores plans with the benchmarks' metrics; the prior reads the benchmarks'
annotations), so neither imports it.

* :mod:`.tables`: the train-house tables -- every carriable's scores on its current place and
  on every receptacle, by a judge that never saw it (:func:`.tables.fold_judges`);
* :mod:`.select`: the safe-move rules replayed over a grid on those tables and the setting
  chosen by the declared rule, leave-one-house-out (:func:`.select.cv`);
* :mod:`.heldout`: the default ``tidy`` on val episodes scored against their truth
  (:func:`.heldout.val`), its wall time as a person runs it (:func:`.heldout.wall`), and
  whether a language model deciding among the safe candidates beats the judge's best
  (:func:`.heldout.writer`).

Every plan here is made by :func:`tidyscene.aeg.pipeline.tidy`, the composition the CLI runs;
the tables score with the judge ``tidy`` would use and replay the rules through the planner's
own :func:`~tidyscene.aeg.safety.eligible_places`. How the shipped defaults were chosen with
these functions is in ``docs/history.md``.
"""
