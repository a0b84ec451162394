"""Shared fixtures of the Python tests."""

import pytest
import shipbs


@pytest.fixture(scope="session")
def short_run():
    """2 s of the paper scenario with the nonsingular controller (2001 rows)."""
    return shipbs.simulate(shipbs.paper_scenario(), duration=2.0)
