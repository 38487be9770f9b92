"""Shared fixtures: the default config and its design, built once per test session."""

from __future__ import annotations

import threading

import pytest

from hilbench.config import BenchConfig, load_config
from hilbench.design import Design, design_from_config


@pytest.fixture(scope="session")
def config() -> BenchConfig:
    return load_config()


@pytest.fixture(scope="session")
def design(config: BenchConfig) -> Design:
    return design_from_config(config)


@pytest.fixture(autouse=True)
def no_leaked_threads():
    """A test must not leave threads running behind it."""
    before = set(threading.enumerate())
    yield
    leaked = [t for t in threading.enumerate() if t not in before and t.is_alive() and not t.daemon]
    assert not leaked, f"test leaked threads: {leaked}"
