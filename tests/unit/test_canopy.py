"""Canopy geometry and air masses (sections 3 and 5)."""

import numpy as np
import pytest
from jsbchute.physics.canopy import (
    Canopy,
    apparent_mass,
    apparent_mass_slope,
    included_mass,
    included_mass_slope,
    inlet_diameter,
    inlet_diameter_fit,
    max_volume,
    projected_diameter,
)


def test_hemisphere_volume_of_the_paper_canopy():
    # V_max = pi D_pmax^3 / 12 with D_pmax = 0.70 x 28 ft.
    assert float(max_volume(28.0, 0.70)) == pytest.approx(np.pi * 19.6**3 / 12)
    assert float(Canopy(28.0, max_diameter_ratio=0.70).max_volume_ft3) == pytest.approx(1971.2, abs=0.1)


def test_inlet_diameter_and_its_fit():
    T = np.linspace(0.0, 1.0, 101)
    exact = inlet_diameter(28.0, 28.0, T)
    fit = inlet_diameter_fit(28.0, T)
    # At full inflation both are the projected diameter 2 D_o / pi (section 4).
    assert exact[-1] == pytest.approx(float(projected_diameter(28.0, 1.0)))
    assert fit[-1] == pytest.approx(exact[-1])
    # From T = 0.2 on the fit T^(2/3) lies within 2.4 % of eqn 2's d at L_s = D_o (measured);
    # toward T = 0 it falls away (9 % low at T = 0.1, 33 % at 0.01), since eqn 2 goes as T^(1/2).
    late = T >= 0.2
    assert np.max(np.abs(fit[late] / exact[late] - 1)) < 0.025
    assert fit[10] / exact[10] - 1 == pytest.approx(-0.086, abs=0.002)


def test_air_masses_at_full_inflation():
    # Eqns 8 + 9 at T = 1: 0.0928 rho D_o^3 (the reading notes).
    total = included_mass(1.0, 1.0, 1.0) + apparent_mass(1.0, 1.0, 1.0)
    assert float(total) == pytest.approx(0.0928, abs=5e-5)


@pytest.mark.parametrize("mass, slope", [(included_mass, included_mass_slope), (apparent_mass, apparent_mass_slope)])
def test_mass_slopes_are_derivatives(mass, slope):
    s = np.linspace(0.05, 0.95, 19)
    h = 1e-6
    numeric = (mass(0.002, 28.0, s + h) - mass(0.002, 28.0, s - h)) / (2 * h)
    np.testing.assert_allclose(slope(0.002, 28.0, s), numeric, rtol=1e-6)
