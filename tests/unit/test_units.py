"""Unit conversion of command-line values."""

import pytest
from jsbchute import InputError
from jsbchute.units import to_default_unit


@pytest.mark.parametrize("text, kind, expected", [
    ("200", "weight", 200.0),
    ("90 kg", "weight", 90 / 0.45359237),
    ("1000 N", "weight", 1000 / 4.4482216152605),
    ("200 lbf", "weight", 200.0),
    ("1800 m", "length", 1800 / 0.3048),
    ("75 m/s", "velocity", 75 / 0.3048),
    ("150 knot", "velocity", 150 * 1852 / 3600 / 0.3048),
])
def test_conversions(text, kind, expected):
    assert to_default_unit(text, kind, "x") == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("text, message", [
    ("90 furlongs_per_fortnight", "unknown unit"),
    ("90 flurbs", "unknown unit"),
    ("5 s", "has dimension [time]"),
    ("fast", "is not a number nor a number with a unit"),
])
def test_bad_units(text, message):
    with pytest.raises(InputError, match=message.replace("[", r"\[").replace("]", r"\]")):
        to_default_unit(text, "velocity", "velocity")
