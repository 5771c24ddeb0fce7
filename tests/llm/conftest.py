"""A real OpenAI-compatible server (llama-cpp-python's, with the embedded GGUF) on loopback."""

from __future__ import annotations

import pytest

from tidyscene.llm.testing import local_server


@pytest.fixture(scope="session")
def llama_server():
    """One server for the whole session; tests that kill a server start their own."""
    with local_server() as server:
        yield server


@pytest.fixture()
def cache_file(tmp_path):
    return tmp_path / "replies.sqlite"
