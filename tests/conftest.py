"""Shared fixtures: the paper's test canopy and its calculated tables."""

import pytest
from jsbchute import Canopy
from jsbchute.paper import TEST_CANOPY, load_rows


@pytest.fixture
def test_canopy():
    """The 28 ft canopy as the paper's Tables I and II were computed."""
    return Canopy(**TEST_CANOPY)


@pytest.fixture
def table_i_calculated():
    """Calculated rows of Table I (200 lb)."""
    return [row for row in load_rows("calculated") if row.weight_lb == 200]


@pytest.fixture
def table_ii_calculated():
    """Calculated rows of Table II (440 lb)."""
    return [row for row in load_rows("calculated") if row.weight_lb == 440]
