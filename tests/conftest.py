"""Shared pytest fixtures."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import settings

ROOT = Path(__file__).resolve().parent.parent

# The property tests draw the same examples on every run of `make test` (a red CI is a
# change of the code, not of the draw, as the Rust fuzz targets' fixed seed);
# HYPOTHESIS_PROFILE=explore draws new ones.
settings.register_profile("gate", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "gate"))


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


def run_cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Run the robocell command in a subprocess (as a user would)."""
    env = {**os.environ, "MPLBACKEND": "Agg"}
    env.pop("ROBOCELL_DEBUG", None)
    return subprocess.run(
        [sys.executable, "-m", "robocell.cli", *args], capture_output=True, text=True, cwd=cwd, env=env
    )


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture(scope="session")
def browser():
    """One headless Chromium per pytest worker process, driven by Playwright
    (tests/browser.py); the tests open a fresh page of it each. Skips, saying what to
    install, without Playwright or Chromium."""
    from browser import Browser, unavailable

    why = unavailable()
    if why is not None:
        pytest.skip(why)
    b = Browser()
    yield b
    b.close()
