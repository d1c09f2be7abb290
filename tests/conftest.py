"""Shared fixtures: the paper's test canopy and its calculated tables; the jsbsim
marker on the doctests that run JSBSim."""

import types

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


def _imports_jsbsim(namespace):
    return any(isinstance(value, types.ModuleType) and value.__name__ == "jsbsim" for value in namespace.values())


def pytest_collection_modifyitems(config, items):
    """Mark as ``jsbsim`` the doctests of the modules that import jsbsim (coupling/drop.py's
    Drop example runs a drop), so that ``-m "not jsbsim"`` leaves them out.

    A doctest item (from --doctest-modules) carries its module's namespace in
    ``item.dtest.globs``; a test function is marked in its own file. This hook sees every
    item of the session, those of plugin/jsbchute too, whenever tests/ is collected.
    """
    for item in items:
        dtest = getattr(item, "dtest", None)
        if dtest is not None and _imports_jsbsim(dtest.globs):
            item.add_marker(pytest.mark.jsbsim)
