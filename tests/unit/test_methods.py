"""The other opening methods, solved exactly."""

import numpy as np
import pytest
from jsbchute.opening.baselines import instant_opening, ramped_opening
from jsbchute.physics.atmosphere import SEA_LEVEL_DENSITY, STANDARD_GRAVITY
from scipy.integrate import solve_ivp


@pytest.mark.parametrize("ramp_time", [0.2, 0.5, 3.0])
def test_ramp_against_direct_integration(ramp_time):
    weight, v0, sigma, drag_area = 200.0, 250.0, 0.6715, 461.8
    mass, rho = weight / STANDARD_GRAVITY, SEA_LEVEL_DENSITY * sigma
    t = np.linspace(0.0, 4.0, 200001)

    def deceleration(time, v):
        return [-0.5 * rho * drag_area * min(time / ramp_time, 1.0) * v[0] ** 2 / mass]

    v = solve_ivp(deceleration, (0, 4.0), [v0], t_eval=t, rtol=1e-11, atol=1e-9).y[0]
    force = 0.5 * rho * drag_area * np.minimum(t / ramp_time, 1.0) * v**2
    peak, when = ramped_opening(weight, v0, sigma, drag_area, ramp_time)
    assert peak == pytest.approx(force.max(), rel=1e-6)
    assert when == pytest.approx(t[force.argmax()], abs=1e-4)


def test_instant_opening_is_the_drag_at_snatch():
    force, when = instant_opening([200.0, 440.0], 300.0, 0.8, 461.8)
    np.testing.assert_allclose(force, 0.5 * SEA_LEVEL_DENSITY * 0.8 * 300.0**2 * 461.8)
    np.testing.assert_array_equal(when, 0.0)


def test_a_slow_ramp_peaks_at_its_end():
    _, when = ramped_opening(5000.0, 250.0, 0.8, 461.8, 0.3)
    assert when == pytest.approx(0.3)
