"""Shared pytest configuration: the ``--runslow`` switch for tests marked ``slow``."""

import pytest


def pytest_addoption(parser):
    parser.addoption("--runslow", action="store_true", default=False, help="also run tests marked slow")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--runslow"):
        return
    skip_slow = pytest.mark.skip(reason="slow: run with --runslow (see README, 'Tests')")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip_slow)


# --- hypothesis (tests/property): a few hundred examples per property by default, many thousands under
# --runslow; the failing examples hypothesis finds are kept in the repository (committed), so every run
# replays them first.
from pathlib import Path  # noqa: E402

from hypothesis import HealthCheck, settings  # noqa: E402
from hypothesis.database import DirectoryBasedExampleDatabase  # noqa: E402

EXAMPLES = DirectoryBasedExampleDatabase(str(Path(__file__).parent / ".hypothesis-examples"))
_COMMON = {"database": EXAMPLES, "deadline": None, "suppress_health_check": [HealthCheck.too_slow]}
settings.register_profile("symnum", max_examples=200, **_COMMON)
settings.register_profile("symnum-slow", max_examples=5000, **_COMMON)
settings.load_profile("symnum")


def pytest_configure(config):
    if config.getoption("--runslow") and not config.getoption("--hypothesis-profile", None):
        settings.load_profile("symnum-slow")
