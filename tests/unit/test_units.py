"""Unit conversion of command-line values: every kind takes its own dimension only."""

import math
import time

import pytest
from jsbchute import InputError
from jsbchute.units import KINDS, to_default_unit


@pytest.mark.parametrize("text, kind, expected", [
    ("200", "weight", 200.0),
    ("90 kg", "weight", 90 / 0.45359237),
    ("1000 N", "weight", 1000 / 4.4482216152605),
    ("200 lbf", "weight", 200.0),
    ("1000 kg*m/s**2", "weight", 1000 / 4.4482216152605),
    ("1800 m", "length", 1800 / 0.3048),
    ("1.8km", "length", 1800 / 0.3048),
    ("75 m/s", "velocity", 75 / 0.3048),
    ("75 m s^-1", "velocity", 75 / 0.3048),
    ("150 knot", "velocity", 150 * 1852 / 3600 / 0.3048),
    ("270 km/h", "velocity", 75 / 0.3048),
])
def test_conversions(text, kind, expected):
    assert to_default_unit(text, kind, "x") == pytest.approx(expected, rel=1e-9)


#: One quantity of each dimension a user might type by mistake, by dimension.
SAMPLES = {
    "[mass]": "250 kg",
    "[force]": "250 N",
    "[length]": "250 m",
    "[length] / [time]": "250 m/s",
    "[time]": "250 s",
    "[length] ** 2": "250 m**2",
    "[length] ** 3": "250 m**3",
    "[mass] / [length] ** 3": "1.2 kg/m**3",
    "[mass] / [length] / [time] ** 2": "250 Pa",
    "[length] / [time] ** 2": "9.8 m/s**2",
    "[temperature]": "250 K",
    "dimensionless": "250 percent",
}


@pytest.mark.parametrize("kind", sorted(KINDS))
@pytest.mark.parametrize("dimension", sorted(SAMPLES))
def test_every_kind_refuses_every_other_dimension(kind, dimension):
    accepted = KINDS[kind][1]
    if dimension in accepted:
        assert math.isfinite(to_default_unit(SAMPLES[dimension], kind, kind))
        return
    with pytest.raises(InputError, match=rf"^{kind} = '.*' has dimension .*; accepted: a plain number in "):
        to_default_unit(SAMPLES[dimension], kind, kind)


def test_the_reported_cases_are_refused():
    """A velocity, an altitude and a diameter given in kg (once converted as weights)."""
    for text, kind, name in (("250 kg", "velocity", "velocity"), ("13000 kg", "length", "altitude"),
                             ("28 kg", "length", "diameter")):
        with pytest.raises(InputError, match=r"has dimension \[mass\]"):
            to_default_unit(text, kind, name)


@pytest.mark.parametrize("text, message", [
    ("90 furlongs_per_fortnight", "unknown unit"),
    ("90 flurbs", "unknown unit"),
    ("5 s", "has dimension [time]"),
    ("fast", "is not a number nor a number with a unit"),
    ("", "is not a number nor a number with a unit"),
    ("(3 m", "is not a number nor a number with a unit"),
    ("2 m / 0", "is not a number nor a number with a unit"),
    ("100 degC", "has dimension [temperature]"),
])
def test_bad_units(text, message):
    with pytest.raises(InputError, match=message.replace("[", r"\[").replace("]", r"\]")):
        to_default_unit(text, "velocity", "velocity")


#: Longest a refused expression may take [s]: Pint would evaluate 10**10**10 for ever.
REFUSAL_TIME_S = 1.0


@pytest.mark.parametrize("text", ["10**10**10 m", "9**9**9 m", "1 m**999999999", "2**2**2**2**2 m"])
def test_arithmetic_that_would_not_finish_is_refused_at_once(text):
    start = time.perf_counter()
    with pytest.raises(InputError, match="is not a number nor a number with a unit"):
        to_default_unit(text, "length", "altitude")
    assert time.perf_counter() - start < REFUSAL_TIME_S


@pytest.mark.parametrize("text", ["inf", "nan", "1e400 m", "-inf ft/s"])
def test_non_finite_numbers_pass_to_the_range_checks(text):
    """Units convert; the Limit of the input refuses (jsbchute.errors.Limit never accepts NaN)."""
    kind = "velocity" if "/" in text else "length"
    assert not math.isfinite(to_default_unit(text, kind, "x"))
