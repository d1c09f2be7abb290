"""Quantities given with units ("90 kg", "1800 m", "75 m/s"), converted by Pint.

A plain number is taken in the paper's and JSBSim's units (lb, ft, ft/s).
A weight may be given as a mass (kg, lb) or as a force (N, lbf); a mass is
taken at standard gravity, so that 1 lb of mass weighs 1 lbf.
"""

from functools import lru_cache

from .errors import InputError

#: Default unit and the Pint dimensionalities accepted, by kind of quantity.
KINDS = {
    "weight": ("lbf", ("[mass]", "[force]")),
    "length": ("ft", ("[length]",)),
    "velocity": ("ft/s", ("[length] / [time]",)),
}


@lru_cache(maxsize=1)
def registry():
    """The shared Pint unit registry (built once: it takes a moment).

    Returns
    -------
    pint.UnitRegistry
    """
    import pint

    return pint.UnitRegistry()


def to_default_unit(text, kind, name):
    """Value of ``text`` in the default unit of ``kind``.

    Parameters
    ----------
    text : str or float
        A plain number (already in the default unit) or a number with a unit.
    kind : {"weight", "length", "velocity"}
        What the quantity is.
    name : str
        Parameter name for error messages.

    Returns
    -------
    float
        The value in lbf, ft or ft/s.

    Examples
    --------
    >>> round(to_default_unit("90 kg", "weight", "weight"), 2)
    198.42
    >>> round(to_default_unit("1800 m", "length", "altitude"), 1)
    5905.5
    >>> to_default_unit("250", "velocity", "velocity")
    250.0
    """
    unit, dimensions = KINDS[kind]
    try:
        return float(text)
    except ValueError:
        pass
    import pint

    ureg = registry()
    try:
        quantity = ureg.Quantity(str(text))
    except (pint.errors.UndefinedUnitError, pint.errors.DefinitionSyntaxError, AttributeError, ValueError,
            TypeError) as error:
        raise InputError(f"{name} = {text!r}: unknown unit or not a number ({error})") from None
    accepted = f"a plain number in {unit}, or a {' or '.join(d.strip('[]') for d in dimensions)} with its unit"
    if not isinstance(quantity, ureg.Quantity):
        raise InputError(f"{name} = {text!r} is not a quantity; accepted: {accepted}")
    dimensionality = str(quantity.dimensionality)
    if dimensionality == "[mass]":
        return float((quantity * ureg.standard_gravity).to("lbf").magnitude)
    if not any(quantity.check(dimension) for dimension in dimensions):
        raise InputError(f"{name} = {text!r} has dimension {dimensionality}; accepted: {accepted}")
    return float(quantity.to(unit).magnitude)
