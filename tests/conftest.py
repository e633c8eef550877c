"""Shared test options: ``--regen-goldens`` rewrites the golden files instead of comparing.

The property tests draw fresh random examples on every run (hypothesis' default), so that a
developer's runs keep exploring. ``.ci/run`` sets ``HYPOTHESIS_PROFILE=ci``: the same examples on
every CI run, so that a submission is judged on a reproducible suite (a failure found by chance
locally becomes an ``@example``).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

GOLDENS = Path(__file__).parent / "goldens"

settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("HYPOTHESIS_PROFILE"):
    settings.load_profile(os.environ["HYPOTHESIS_PROFILE"])


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--regen-goldens",
        action="store_true",
        default=False,
        help="rewrite the golden files in tests/goldens/ from the current output instead of comparing",
    )


@pytest.fixture
def regen_goldens(request: pytest.FixtureRequest) -> bool:
    return bool(request.config.getoption("--regen-goldens"))


@pytest.fixture
def goldens() -> Path:
    return GOLDENS
