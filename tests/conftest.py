"""Fixtures every test package shares."""

from __future__ import annotations

import signal

import pytest


@pytest.fixture(scope="module")
def sigint_default():
    """Children started meanwhile get Ctrl-C at its default, as a terminal user's command does.

    A shell without job control starts background commands (``make test &``, nohup) with SIGINT
    ignored, and an ignored signal stays ignored in every child: a command under test would then
    rightly ignore the Ctrl-C a test sends it. A Python handler in the test process is reset to the
    default at exec, so installing one here gives the children the default disposition.
    """
    ignored = signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    if ignored:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        if ignored:
            signal.signal(signal.SIGINT, signal.SIG_IGN)
