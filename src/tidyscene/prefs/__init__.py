"""The household's own way: preferences from examples and corrections.

* :mod:`~tidyscene.prefs.store` -- preferences files, adding them to a scene, ``prefer``;
* :mod:`~tidyscene.prefs.similarity` -- what the examples say about an object;
* :mod:`~tidyscene.prefs.judge` -- the judge that follows them, commonsense where they are
  silent;
* :mod:`~tidyscene.bench.prefs_fit` -- how the design was chosen (even TidyBot scenarios).
"""
