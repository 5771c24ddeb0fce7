"""Ask when unsure: a tidy-up that learns the household by asking, and remembers.

* :mod:`~tidyscene.ask.questions` -- the open objects of a plan and the value of asking;
* :mod:`~tidyscene.ask.loop` -- the stage: ask, learn, plan again; ``answer(question)``;
* :mod:`~tidyscene.ask.household` -- the household memory file;
* :mod:`~tidyscene.ask.answers` -- answers from a file or a truth file;
* :mod:`~tidyscene.ask.terminal` -- the questions at a terminal.
"""
