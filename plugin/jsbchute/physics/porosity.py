"""Effective porosity of the canopy cloth, c = u / v (eqn 4).

Anything callable as ``porosity(sigma, velocity_fps)`` and returning c can be
given to the opening model; a plain number or array is a constant porosity.
This module supplies the paper's two sets of values for the 28 ft test canopy:
Table IV (the porosity at the snatch velocity) and Table V (the average of the
porosities at the snatch and the equilibrium velocities, section 9).

References
----------
.. [1] H. G. Heinrich, "A linearised theory of parachute opening dynamics",
   The Aeronautical Journal, vol. 76, no. 744, December 1972, Tables IV and V.
"""

import math

import numpy as np

from ..errors import InputError, Limit
from ..paper import TABLE_IV, TABLE_V, TEST_ALTITUDES_FT
from .atmosphere import density_ratio

#: Largest accepted effective porosity: above 1/2.2 the inflow velocity of
#: eqn 5 at full inflation, 2.2 c v, would exceed the system velocity.
MAX_POROSITY = 1.0 / 2.2
POROSITY_LIMIT = Limit(0.0, MAX_POROSITY, high_inclusive=False)

_TEST_SIGMAS = density_ratio(TEST_ALTITUDES_FT)


def check_porosity(value):
    """Return ``value`` as an array, or raise if outside [0, 1/2.2)."""
    return POROSITY_LIMIT.check("porosity", value)


def _interpolate_in_sigma(sigma, values_at_test_altitudes):
    """Linear in sigma between the test altitudes, held constant beyond them."""
    order = np.argsort(_TEST_SIGMAS)
    return np.interp(sigma, _TEST_SIGMAS[order], np.asarray(values_at_test_altitudes)[order])


class TableIVPorosity:
    """Table IV porosity of the 28 ft canopy for one suspended weight.

    Parameters
    ----------
    weight_lb : {200, 440, 820}
        Suspended weight of the field tests [lb].

    Notes
    -----
    The table gives one value per weight and altitude. Between the test
    altitudes c is interpolated linearly in sigma; above 21,000 ft and below
    6,000 ft the nearest test altitude's value is used.

    Examples
    --------
    >>> TableIVPorosity(200)(density_ratio(13000), 250.0).round(4)
    np.float64(0.05)
    """

    def __init__(self, weight_lb):
        if weight_lb not in TABLE_IV:
            accepted = ", ".join(str(w) for w in TABLE_IV)
            raise InputError(f"Table IV porosity has no weight_lb = {weight_lb}; accepted: {accepted}")
        self.weight_lb = weight_lb

    def __call__(self, sigma, velocity_fps):
        sigma, _ = np.broadcast_arrays(np.asarray(sigma, float), np.asarray(velocity_fps, float))
        return _interpolate_in_sigma(sigma, TABLE_IV[self.weight_lb])

    def __repr__(self):
        return f"TableIVPorosity({self.weight_lb})"


class TableVPorosity:
    """Table V velocity-averaged porosity c-bar of the 28 ft canopy, 820 lb.

    Notes
    -----
    Section 9: c-bar = (c(v_s) + c(v_e)) / 2, the mean of the porosities at
    the snatch and the equilibrium velocities. At each test altitude the
    table's three values are fitted by a straight line in the snatch velocity
    (they are linear to the table's last digit); between altitudes c-bar is
    interpolated linearly in sigma.

    Examples
    --------
    >>> TableVPorosity()(density_ratio(13000), 325.0).round(4)
    np.float64(0.0404)
    """

    def __call__(self, sigma, velocity_fps):
        sigma, velocity = np.broadcast_arrays(np.asarray(sigma, float), np.asarray(velocity_fps, float))
        at_altitudes = [np.interp(velocity, *TABLE_V[altitude]) for altitude in TEST_ALTITUDES_FT]
        order = np.argsort(_TEST_SIGMAS)
        stacked = np.stack(at_altitudes, axis=-1)[..., order]
        sigmas = _TEST_SIGMAS[order]
        # np.interp takes 1-D abscissae only; weight the two bracketing altitudes.
        index = np.clip(np.searchsorted(sigmas, sigma) - 1, 0, len(sigmas) - 2)
        low, high = sigmas[index], sigmas[index + 1]
        weight = np.clip((sigma - low) / (high - low), 0.0, 1.0)
        lower = np.take_along_axis(stacked, index[..., None], -1)[..., 0]
        upper = np.take_along_axis(stacked, index[..., None] + 1, -1)[..., 0]
        return lower + weight * (upper - lower)

    def __repr__(self):
        return "TableVPorosity()"


#: The paper's porosity tables by name, with what each covers.
POROSITY_TABLES = {
    "table-iv": "Table IV (by weight: 200, 440, 820 lb)",
    "table-v": "Table V (820 lb, averaged)",
}


def porosity_table(name, weight_lb=None):
    """The paper's porosity table called ``name`` (see :data:`POROSITY_TABLES`).

    Parameters
    ----------
    name : {"table-iv", "table-v"}
        Case-insensitive.
    weight_lb : float, optional
        Suspended weight [lb]; Table IV needs one of 200, 440, 820.

    Returns
    -------
    TableIVPorosity or TableVPorosity

    Examples
    --------
    >>> porosity_table("Table-IV", 440)
    TableIVPorosity(440)
    """
    key = str(name).lower()
    if key == "table-iv":
        # The table has three weights; anything else (an absurd or infinite weight too) is refused by name.
        weight = None if weight_lb is None else float(weight_lb)
        known = weight is not None and math.isfinite(weight) and round(weight) in TABLE_IV
        return TableIVPorosity(round(weight) if known else weight_lb)
    if key == "table-v":
        return TableVPorosity()
    raise InputError(f"porosity table {name!r} is not known; accepted: {', '.join(POROSITY_TABLES)}")


def evaluate(porosity, sigma, velocity_fps):
    """Effective porosity at (sigma, v): a constant, or a callable's value, checked."""
    value = porosity(sigma, velocity_fps) if callable(porosity) else porosity
    return check_porosity(value)
