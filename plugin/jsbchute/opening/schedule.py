"""The inflation schedule: how the drag area and the air masses grow with T = t / t_f.

An opening model's schedule is what a trajectory needs from it after snatch:
the drag area (C_D S)(T), the included plus apparent air mass m_i + m_a
(eqns 8 and 9) and its rate. The numerical solver integrates with the same
schedule that the JSBSim drop writes, so the two cannot drift apart.

References
----------
.. [1] H. G. Heinrich, "A linearised theory of parachute opening dynamics",
   The Aeronautical Journal, vol. 76, no. 744, pp. 723-731, December 1972.
"""

from dataclasses import dataclass

import numpy as np

from ..physics.canopy import apparent_mass, apparent_mass_slope, included_mass, included_mass_slope


@dataclass(frozen=True)
class InflationSchedule:
    """Drag area and air mass of an opening canopy as functions of T = t / t_f.

    Parameters
    ----------
    drag_area_max_ft2 : float or numpy.ndarray
        Drag area of the inflated canopy (C_D S)_max [ft^2].
    diameter_ft : float or numpy.ndarray
        Nominal diameter D_o [ft], which scales the air masses of eqns 8 and 9.
    filling_time_s : float or numpy.ndarray
        t_f [s]; 0 for a canopy that is open at snatch.
    area_exponent : float or numpy.ndarray
        n in S_p / S_p,max = T^n; 1 is the paper's linear growth.
    air_masses : bool
        Whether the included and apparent air masses act (False for the
        baselines that other trajectory tools use, which have none).
    start_area_fraction, end_area_fraction : float or numpy.ndarray
        Projected-area fraction s of the full canopy at T = 0 and at T = 1 [-]:
        0 and 1 for an opening from the closed canopy to the full one; a
        reefed stage ends at its reefed fraction, and a disreef starts there.
    start_drag_area_ft2 : float or numpy.ndarray
        Drag area at T = 0 [ft^2]: 0 from the closed canopy, the reefed drag
        area for a disreef.

    Notes
    -----
    With x = T^n, the projected-area fraction is s = s_0 + (s_1 - s_0) x and
    the drag area D_0 + ((C_D S)_max - D_0) x; the air mass is m_i(s) + m_a(s)
    of eqns 8 and 9 and its rate (dm_i/ds + dm_a/ds) (ds/dT) / t_f. Beyond
    T = 1 the canopy stays as it is at T = 1 and the rate is zero (at T = 1
    itself the rate is the one it fills with).
    """

    drag_area_max_ft2: object
    diameter_ft: object
    filling_time_s: object
    area_exponent: object = 1.0
    air_masses: bool = True
    start_area_fraction: object = 0.0
    end_area_fraction: object = 1.0
    start_drag_area_ft2: object = 0.0

    def evaluate(self, T, density):
        """Area fraction s [-], drag area [ft^2], air mass [slug] and its rate [slug/s] at T, in one pass.

        The same values as :meth:`area_fraction`, :meth:`drag_area_ft2`,
        :meth:`air_mass_slugs` and :meth:`air_mass_rate_slugs_per_s`, with the
        growth T^n computed once (the numerical solver calls this in its
        innermost loop).

        Parameters
        ----------
        T : array_like
            Dimensionless time t / t_f [-].
        density : array_like
            Air density rho [slug/ft^3].

        Returns
        -------
        tuple of numpy.ndarray
        """
        T = np.asarray(T, dtype=float)
        clipped = np.clip(T, 0.0, 1.0)
        growth = clipped**self.area_exponent
        s0, s1, d0 = self.start_area_fraction, self.end_area_fraction, self.start_drag_area_ft2
        s = s0 + (s1 - s0) * growth
        drag_area = d0 + (self.drag_area_max_ft2 - d0) * growth
        if not self.air_masses:
            zero = np.zeros(np.broadcast_shapes(s.shape, np.shape(density)))
            return s, drag_area, zero, zero
        D_o = self.diameter_ft
        mass = included_mass(density, D_o, s) + apparent_mass(density, D_o, s)
        growth_rate = np.where(T <= 1.0, self.area_exponent * clipped ** (self.area_exponent - 1.0), 0.0)
        slope = included_mass_slope(density, D_o, s) + apparent_mass_slope(density, D_o, s)
        return s, drag_area, mass, slope * (s1 - s0) * growth_rate / self.filling_time_s

    def _growth(self, T):
        """x = T^n, held at 1 from T = 1 on [-]."""
        return np.clip(T, 0.0, 1.0) ** self.area_exponent

    def area_fraction(self, T):
        """Projected-area fraction s of the full canopy [-]."""
        s0 = self.start_area_fraction
        return s0 + (self.end_area_fraction - s0) * self._growth(T)

    def area_fraction_rate(self, T):
        """ds/dT [-], up to T = 1 (the rate with which the canopy reaches full inflation); zero after."""
        T = np.asarray(T, dtype=float)
        growth_rate = self.area_exponent * np.clip(T, 0.0, 1.0) ** (self.area_exponent - 1.0)
        return np.where(T <= 1.0, (self.end_area_fraction - self.start_area_fraction) * growth_rate, 0.0)

    def drag_area_ft2(self, T):
        """Drag area (C_D S)(T) [ft^2]."""
        d0 = self.start_drag_area_ft2
        return d0 + (self.drag_area_max_ft2 - d0) * self._growth(T)

    def air_mass_slugs(self, T, density):
        """Included plus apparent air mass m_i + m_a, eqns 8 and 9 [slug].

        Parameters
        ----------
        T : array_like
            Dimensionless time t / t_f [-].
        density : array_like
            Air density rho [slug/ft^3].
        """
        if not self.air_masses:
            return np.zeros(np.broadcast_shapes(np.shape(T), np.shape(density)))
        s = self.area_fraction(T)
        return included_mass(density, self.diameter_ft, s) + apparent_mass(density, self.diameter_ft, s)

    def air_mass_rate_slugs_per_s(self, T, density):
        """Rate of the air mass d(m_i + m_a)/dt [slug/s] (zero without air masses or after T = 1)."""
        if not self.air_masses:
            return np.zeros(np.broadcast_shapes(np.shape(T), np.shape(density)))
        s = self.area_fraction(T)
        slope = included_mass_slope(density, self.diameter_ft, s) + apparent_mass_slope(density, self.diameter_ft, s)
        return slope * self.area_fraction_rate(T) / self.filling_time_s
