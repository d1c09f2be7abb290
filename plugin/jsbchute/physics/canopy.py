"""Canopy geometry and the air masses of an inflating flat circular canopy.

Sections 3 and 5 of Heinrich (1972). ``s`` below is the projected-area fraction
``S_p / S_p,max``; in the paper the projected area grows linearly with time, so
``s`` equals the dimensionless time ``T = t / t_f``.

References
----------
.. [1] H. G. Heinrich, "A linearised theory of parachute opening dynamics",
   The Aeronautical Journal, vol. 76, no. 744, pp. 723-731, December 1972.
"""

from dataclasses import dataclass

import numpy as np

from ..errors import Limit

#: The theory's maximum projected diameter ratio D_pmax / D_o: a flat circular
#: canopy inflated to a hemisphere, D_max = 2 D_o / pi (section 3).
HEMISPHERE_DIAMETER_RATIO = 2.0 / np.pi

#: Nominal diameter D_o [ft]: from a 1 ft pilot canopy or store retarder to past the
#: largest canopies flown (the Shuttle boosters' 136 ft mains, Ares I's 150 ft).
DIAMETER_LIMIT = Limit(1.0, 200.0, "ft")
#: Drag coefficient on S_o [-]: real canopies span 0.28-0.42 (guide surface), 0.3-0.5
#: (ribbon), 0.75-0.9 (solid flat, conical, ringsail) to 1.5-1.8 (vortex ring).
CD_LIMIT = Limit(0.2, 2.0)
#: D_pmax / D_o [-]: inflated canopies reach 0.6-0.95 (0.67-0.70 for the solid flat);
#: a reefed stage far less; 1 is a canopy spread to its flat diameter.
DIAMETER_RATIO_LIMIT = Limit(0.1, 1.0)
#: Suspension-line length L_s [ft]: real lines are 0.6-2 D_o, of the diameters above.
LINE_LENGTH_LIMIT = Limit(0.5, 500.0, "ft")


@dataclass(frozen=True)
class Canopy:
    """A solid flat circular canopy.

    Parameters
    ----------
    diameter_ft : float or array_like
        Nominal diameter D_o [ft], 1 to 200.
    cd : float or array_like
        Drag coefficient C_D on the nominal area S_o = pi D_o^2 / 4 [-], 0.2 to 2.
    max_diameter_ratio : float or array_like
        Maximum projected diameter over nominal diameter, D_pmax / D_o [-], 0.1 to 1.
        It sets the maximum volume of the continuity equation; the paper's
        Tables I and II were computed with 0.70.
    line_length_ft : float or array_like, optional
        Suspension-line length L_s [ft], 0.5 to 500; defaults to ``diameter_ft``,
        the paper's simplification for eqn 7.

    Raises
    ------
    InputError
        If a value is outside its range (the ``*_LIMIT`` of this module, which
        say why).
    """

    diameter_ft: object
    cd: object = 0.75
    max_diameter_ratio: object = HEMISPHERE_DIAMETER_RATIO
    line_length_ft: object = None

    def __post_init__(self):
        diameter = DIAMETER_LIMIT.check("diameter_ft", self.diameter_ft)
        line_length = diameter if self.line_length_ft is None else self.line_length_ft
        checked = {
            "diameter_ft": diameter,
            "cd": CD_LIMIT.check("cd", self.cd),
            "max_diameter_ratio": DIAMETER_RATIO_LIMIT.check("max_diameter_ratio", self.max_diameter_ratio),
            "line_length_ft": LINE_LENGTH_LIMIT.check("line_length_ft", line_length),
        }
        for name, value in checked.items():
            object.__setattr__(self, name, value)

    @property
    def nominal_area_ft2(self):
        """Nominal area S_o = pi D_o^2 / 4 [ft^2]."""
        return nominal_area(self.diameter_ft)

    @property
    def drag_area_ft2(self):
        """Drag area of the inflated canopy (C_D S)_max [ft^2]."""
        return self.cd * self.nominal_area_ft2

    @property
    def max_volume_ft3(self):
        """Volume of the inflated canopy V_max [ft^3] (hemisphere of D_pmax)."""
        return max_volume(self.diameter_ft, self.max_diameter_ratio)


def nominal_area(diameter_ft):
    """Nominal canopy area S_o = pi D_o^2 / 4 [ft^2] of diameter D_o [ft]."""
    return np.pi * np.asarray(diameter_ft, dtype=float) ** 2 / 4.0


def max_volume(diameter_ft, max_diameter_ratio=HEMISPHERE_DIAMETER_RATIO):
    """Volume of the fully inflated canopy, a hemisphere of diameter D_pmax.

    Parameters
    ----------
    diameter_ft : array_like
        Nominal diameter D_o [ft].
    max_diameter_ratio : array_like
        D_pmax / D_o [-].

    Returns
    -------
    numpy.ndarray
        V_max = pi D_pmax^3 / 12 [ft^3], the left side of eqn 12.
    """
    projected = np.asarray(max_diameter_ratio, dtype=float) * np.asarray(diameter_ft, dtype=float)
    return np.pi * projected**3 / 12.0


def projected_diameter(diameter_ft, area_fraction):
    """Projected diameter D_p = (2 D_o / pi) s^(1/2) [ft] (section 3)."""
    return HEMISPHERE_DIAMETER_RATIO * np.asarray(diameter_ft) * np.sqrt(area_fraction)


def inlet_diameter(diameter_ft, line_length_ft, area_fraction):
    """Inlet diameter d of the developing canopy, eqn 2.

    Parameters
    ----------
    diameter_ft : array_like
        Nominal diameter D_o [ft].
    line_length_ft : array_like
        Suspension-line length L_s [ft].
    area_fraction : array_like
        Projected-area fraction s [-] (the paper's T).

    Returns
    -------
    numpy.ndarray
        d [ft].

    Notes
    -----
    Eqn 2: d = (4/pi) L_s D_o s^(1/2) / (2 L_s + D_o - D_o s^(1/2)), from the
    O'Hara-type frustum of Fig. 2 with D_p = (2 D_o/pi) s^(1/2).
    """
    root = np.sqrt(area_fraction)
    return (4.0 / np.pi) * line_length_ft * diameter_ft * root / (
        2.0 * line_length_ft + diameter_ft - diameter_ft * root
    )


def inlet_diameter_fit(diameter_ft, area_fraction):
    """The paper's curve fit of eqn 2 for L_s = D_o: d = (2 D_o / pi) s^(2/3) [ft].

    Used in eqn 7. At s = 1 it equals eqn 2 with L_s = D_o exactly.
    """
    return HEMISPHERE_DIAMETER_RATIO * np.asarray(diameter_ft) * np.asarray(area_fraction) ** (2.0 / 3.0)


def included_mass(density, diameter_ft, area_fraction):
    """Air mass included by the canopy, eqn 8.

    Parameters
    ----------
    density : array_like
        Air density rho [slug/ft^3].
    diameter_ft : array_like
        Nominal diameter D_o [ft].
    area_fraction : array_like
        Projected-area fraction s [-] (the paper's T).

    Returns
    -------
    numpy.ndarray
        m_i [slug].

    Notes
    -----
    Eqn 8: m_i = (2 rho D_o^3 / (3 pi^2)) [1.058 - (s - 1.31)^2 / 1.62].
    The fit is slightly negative for s < 0.0008; it is clipped at zero there.
    """
    scale = 2.0 * density * np.asarray(diameter_ft) ** 3 / (3.0 * np.pi**2)
    return scale * np.maximum(1.058 - (area_fraction - 1.31) ** 2 / 1.62, 0.0)


def included_mass_slope(density, diameter_ft, area_fraction):
    """Derivative of eqn 8 with respect to the area fraction, dm_i/ds [slug]."""
    scale = 2.0 * density * np.asarray(diameter_ft) ** 3 / (3.0 * np.pi**2)
    positive = 1.058 - (area_fraction - 1.31) ** 2 / 1.62 > 0.0
    return np.where(positive, scale * -2.0 * (area_fraction - 1.31) / 1.62, 0.0)


def apparent_mass(density, diameter_ft, area_fraction):
    """Apparent mass of the inflating canopy, eqn 9.

    Notes
    -----
    m_a = 0.25 s pi R^3 rho with R = D_p / 2 = (D_o / pi) s^(1/2), so that
    eqn 9: m_a = rho D_o^3 s^(3/2) / (4 pi^2) [slug].
    """
    return density * np.asarray(diameter_ft) ** 3 * np.asarray(area_fraction) ** 1.5 / (4.0 * np.pi**2)


def apparent_mass_slope(density, diameter_ft, area_fraction):
    """Derivative of eqn 9 with respect to the area fraction, dm_a/ds [slug]."""
    return 1.5 * density * np.asarray(diameter_ft) ** 3 * np.sqrt(area_fraction) / (4.0 * np.pi**2)
