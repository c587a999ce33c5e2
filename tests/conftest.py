"""Shared pytest fixtures."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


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
