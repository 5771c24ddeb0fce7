"""The method: affordance-enhanced graph, misplacement detection, rearrangement planning.

``enhance`` (the AEG) -> ``detect`` -> ``plan`` -> ``apply``, run together by
``pipeline.tidy``; ``heatmap`` asks the same judges about an activity. Judges live in
``scoring`` (and ``tidyscene.prior``), ``--llm`` profiles in ``profiles``, and everything the
model is told comes from ``tidyscene.prompts.templates``.
"""
