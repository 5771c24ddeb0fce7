"""The method: affordance-enhanced graph, misplacement detection, rearrangement planning.

``enhance`` (the AEG) -> ``detect`` -> ``plan`` -> ``apply``; ``pipeline.tidy`` is the one
function that chains the stages, for every mode: the presets (``full``, ``fast``) and the
ablations are data in ``settings``. ``heatmap`` and ``rank`` ask the same judges about an
activity or every place. Judges live in ``scoring`` (and the packages ``prior`` and ``prefs``,
all implementing :mod:`tidyscene.judging`), ``--llm`` profiles in ``profiles``, and everything
the model is told comes from ``tidyscene.prompts.templates``.
"""
