"""Unit tests of the closed solution, eqns 10-14."""

import numpy as np
import pytest
from jsbchute import (
    Canopy,
    InputError,
    drag_parameter,
    filling_time,
    filling_time_from_distance,
    mass_parameter,
    opening_force,
    solve_opening,
    velocity_ratio,
)
from jsbchute.opening.closed import ADDED_MASS_CONSTANT, DRAG_CONSTANT, MASS_CONSTANT
from jsbchute.opening.model import WEIGHT_LIMIT
from jsbchute.physics.atmosphere import SEA_LEVEL_DENSITY, STANDARD_GRAVITY
from jsbchute.physics.canopy import apparent_mass, included_mass
from scipy.integrate import solve_ivp


def test_mass_constant_is_the_scale_over_sea_level_density():
    # 5e4 = 118.9 / rho_0: the paper's scale rho D_o^3 / 118.9 (to the 4 digits it prints).
    assert MASS_CONSTANT * SEA_LEVEL_DENSITY == pytest.approx(118.9, rel=1e-3)


def test_drag_constant_is_the_same_scale():
    # 2 * (rho (C_D S) / 2) / (rho D_o^3 / 118.85) = 118.85 per unit (C_D S)/D_o^3; the paper rounds to 120.
    assert DRAG_CONSTANT == pytest.approx(MASS_CONSTANT * SEA_LEVEL_DENSITY, rel=0.01)


def test_added_mass_constant_from_eqns_8_and_9():
    # m_i + m_a of eqns 8 and 9 over rho D_o^3 on the 118.85 scale: 11.03 at T = 1 and a
    # least-squares line of slope 11.12 over 0 <= T <= 1; the paper's linear fit is 11.25.
    scale = MASS_CONSTANT * SEA_LEVEL_DENSITY
    T = np.linspace(0.0, 1.0, 10001)
    masses = included_mass(1.0, 1.0, T) + apparent_mass(1.0, 1.0, T)
    slope = np.polyfit(T, masses, 1)[0]
    assert scale * masses[-1] == pytest.approx(ADDED_MASS_CONSTANT, rel=0.02)
    assert scale * slope == pytest.approx(ADDED_MASS_CONSTANT, rel=0.015)


def test_eqn_11_is_the_integral_of_eqn_10():
    A, B, v0 = 21.0, 1.8, 250.0
    a = ADDED_MASS_CONSTANT

    def eqn_10(T, v):
        return (-2 * a * v - B * T * v**2) / (2 * (A + a * T))

    T = np.linspace(0.0, 1.0, 11)
    reference = solve_ivp(eqn_10, (0, 1), [v0], t_eval=T, rtol=1e-12, atol=1e-12).y[0]
    np.testing.assert_allclose(v0 * velocity_ratio(T, A, B, v0), reference, rtol=1e-9)


def test_eqn_13_is_payload_mass_times_deceleration():
    A, B, v0, W, t_f = 21.0, 1.8, 250.0, 200.0, 0.7
    T = np.linspace(0.05, 0.95, 19)
    h = 1e-6
    dv_dt = v0 * (velocity_ratio(T + h, A, B, v0) - velocity_ratio(T - h, A, B, v0)) / (2 * h * t_f)
    np.testing.assert_allclose(opening_force(T, A, B, v0, W, t_f), -W / STANDARD_GRAVITY * dv_dt, rtol=1e-6)


def test_infinite_mass_limit(test_canopy):
    """A -> infinity: v stays v_o; the force is the drag plus the mass-rate term.

    The reading notes give the limit as the drag rho (C_D S)_max T v_o^2 / 2 alone; eqn 13
    keeps its 22.5 term, the rate of the fitted air mass 11.25 T times v_o, which stays finite.
    Approached at the heaviest accepted weight: to first order in 1/A, eqn 11 gives
    1 - v/v_o <= (11.25 + B v_o / 4) / A, and the inertia of the added mass is at most
    (11.25 + B v_o / 2) / A of the mass-rate term.
    """
    sigma, v0 = 0.8, 300.0
    s = solve_opening(WEIGHT_LIMIT.high, v0, test_canopy, 0.05, sigma=sigma)
    first_order = (ADDED_MASS_CONSTANT + float(s.B) * v0 / 2) / float(s.A)
    assert first_order < 0.02, "the heaviest accepted load is close to the limit"
    T = np.linspace(0.0, 1.0, 11)
    history = s.history(T)
    np.testing.assert_allclose(history.velocity_fps, v0, rtol=first_order)
    # On the paper's scale 120 stands for 118.85, so its drag is 120/118.85 of rho/2 (C_D S) T v^2.
    scale = MASS_CONSTANT * SEA_LEVEL_DENSITY
    drag = 0.5 * SEA_LEVEL_DENSITY * sigma * test_canopy.drag_area_ft2 * T * v0**2 * DRAG_CONSTANT / scale
    np.testing.assert_allclose(history.drag_lbs, drag, rtol=2 * first_order)  # drag goes with v^2
    # The fitted added mass is rho D_o^3 11.25 T / 118.85; its rate times v_o:
    mass_rate = SEA_LEVEL_DENSITY * sigma * 28.0**3 * ADDED_MASS_CONSTANT / scale / float(s.filling_time_s) * v0
    np.testing.assert_allclose(history.mass_rate_lbs, mass_rate, rtol=first_order)
    # The drag's v^2 deficit plus the added mass's inertia.
    np.testing.assert_allclose(history.force_lbs, drag + mass_rate, rtol=2 * first_order)


def test_filling_time_satisfies_eqn_12(test_canopy):
    W, v0, sigma, c = 440.0, 300.0, 0.6715, 0.051
    t_f = float(filling_time(W, v0, sigma, c, test_canopy))
    A = mass_parameter(W, sigma, 28.0)
    B = drag_parameter(t_f, test_canopy.drag_area_ft2, 28.0)
    T = np.linspace(0.0, 1.0, 200001)
    integrand = ((1 + 2.2 * c * T - T) * np.cbrt(T) - 2.2 * c) * T * velocity_ratio(T, A, B, v0)
    volume = t_f * v0 * 28.0**2 / np.pi * np.trapezoid(integrand, T)
    assert volume == pytest.approx(float(test_canopy.max_volume_ft3), rel=1e-6)


def test_force_terms_of_eqn_1_add_up(test_canopy):
    s = solve_opening(200.0, 250.0, test_canopy, 0.05, altitude_ft=13000)
    h = s.history()
    np.testing.assert_allclose(h.drag_lbs + h.mass_rate_lbs + h.inertia_lbs, h.force_lbs, rtol=1e-12)
    assert np.all(h.inertia_lbs <= 0.0), "the system decelerates, so the inertia term reduces the force"
    assert h.force_lbs.max() == pytest.approx(float(s.peak_force_lbs), rel=1e-4)


def test_scalar_list_and_array_inputs_agree(test_canopy):
    velocities = [200.0, 300.0, 400.0]
    as_list = solve_opening(440, velocities, test_canopy, 0.051, altitude_ft=13000)
    as_array = solve_opening(np.float64(440), np.array(velocities), test_canopy, np.array(0.051), altitude_ft=13000)
    scalars = [solve_opening(440, v, test_canopy, 0.051, altitude_ft=13000) for v in velocities]
    for name in ("filling_time_s", "peak_force_lbs", "peak_time_s", "opening_force_coefficient"):
        np.testing.assert_array_equal(getattr(as_list, name), getattr(as_array, name))
        np.testing.assert_allclose(getattr(as_list, name), [float(getattr(s, name)) for s in scalars], rtol=1e-12)
    assert scalars[0].filling_time_s.shape == ()


def test_inputs_broadcast(test_canopy):
    weights = np.array([200.0, 440.0, 820.0])[:, None]
    velocities = np.array([250.0, 300.0, 350.0, 400.0])[None, :]
    s = solve_opening(weights, velocities, test_canopy, 0.05, altitude_ft=13000)
    assert s.peak_force_lbs.shape == (3, 4)
    assert s.history(np.linspace(0, 1, 5)).force_lbs.shape == (3, 4, 5)
    one = solve_opening(820.0, 350.0, test_canopy, 0.05, altitude_ft=13000)
    assert s.peak_force_lbs[2, 2] == pytest.approx(float(one.peak_force_lbs), rel=1e-12)


def test_canopy_arrays_broadcast():
    canopy = Canopy(np.array([24.0, 28.0, 35.0]), cd=0.75, max_diameter_ratio=0.70)
    s = solve_opening(200.0, 300.0, canopy, 0.05, altitude_ft=6000)
    single = solve_opening(200.0, 300.0, Canopy(35.0, 0.75, 0.70), 0.05, altitude_ft=6000)
    assert s.filling_time_s[2] == pytest.approx(float(single.filling_time_s), rel=1e-12)
    assert np.all(np.diff(s.filling_time_s) > 0), "a larger canopy takes longer to fill"


def test_large_batch_in_one_call(test_canopy):
    rng = np.random.default_rng(0)
    n = 100_000
    s = solve_opening(rng.uniform(100, 1000, n), rng.uniform(150, 500, n), test_canopy, 0.05,
                      altitude_ft=rng.uniform(0, 30000, n))
    assert s.fills.all()
    assert np.isfinite(s.peak_force_lbs).all() and (s.peak_force_lbs > 0).all()


@pytest.mark.parametrize("weight, altitude, velocity, threshold", [
    (200, 6000, 175, 0.17),
    (200, 13000, 250, 0.18),
    (820, 6000, 300, 0.22),
])
def test_canopy_that_cannot_fill(weight, altitude, velocity, threshold, test_canopy):
    # The notes: no root above c of about 0.17, 0.18 and 0.22 for these cases.
    c = np.array([threshold - 0.01, threshold + 0.01])
    s = solve_opening(weight, velocity, test_canopy, c, altitude_ft=altitude)
    assert s.fills.tolist() == [True, False]
    assert np.isnan(s.filling_time_s[1]) and np.isnan(s.peak_force_lbs[1])


def test_filling_distance_and_section_7(test_canopy):
    s = solve_opening(440, [250.0, 350.0], test_canopy, 0.051, altitude_ft=13000)
    distance = s.filling_distance_ft
    np.testing.assert_allclose(distance, s.velocity_fps * s.filling_time_s)
    # Without gravity v/v_o is a function of T alone, so the filling distance is constant (eqn 14).
    assert distance[0] == pytest.approx(distance[1], rel=1e-9)
    predicted = filling_time_from_distance(distance[0], 350.0)
    assert predicted == pytest.approx(s.filling_time_s[1], rel=1e-9)


def test_filling_time_rises_with_drag_coefficient_and_volume():
    # Section 9: the filling time decreases with the canopy volume... as written it
    # "decreases with the canopy volume" when the volume decreases; and increases with C_D.
    small = solve_opening(200, 400, Canopy(28.0, 0.75, 0.68), 0.05, altitude_ft=13000)
    large = solve_opening(200, 400, Canopy(28.0, 0.75, 0.70), 0.05, altitude_ft=13000)
    high_cd = solve_opening(200, 400, Canopy(28.0, 0.80, 0.70), 0.05, altitude_ft=13000)
    assert small.filling_time_s < large.filling_time_s < high_cd.filling_time_s
    assert small.peak_force_lbs > large.peak_force_lbs, "the theory predicts more force for a smaller diameter"
    assert high_cd.peak_force_lbs > large.peak_force_lbs, "and more force for a higher drag coefficient"


@pytest.mark.parametrize("kwargs, message", [
    ({"weight_lb": -5}, "weight_lb = -5 lb is outside the accepted range [1, 100000] lb"),
    ({"velocity_fps": 0}, "velocity_fps = 0 ft/s is outside the accepted range [10, 800] ft/s"),
    ({"porosity": 0.5}, "porosity = 0.5 is outside the accepted range [0, 0.454545)"),
    ({"altitude_ft": 150000}, "altitude_ft = 150000 ft is outside the accepted range [-5000, 100000] ft"),
    ({"altitude_ft": None, "sigma": 2.0}, "sigma = 2 is outside the accepted range [0.0139, 1.1548]"),
    ({"weight_lb": [200, np.nan]}, "weight_lb = nan lb is outside"),
    ({"solver": "euler"}, "solver = 'euler' is not known; accepted: closed, numerical, instant, ramp"),
])
def test_bad_input_names_parameter_value_and_range(kwargs, message, test_canopy):
    arguments = {"weight_lb": 200, "velocity_fps": 250, "canopy": test_canopy, "porosity": 0.05, "altitude_ft": 13000}
    arguments.update(kwargs)
    with pytest.raises(InputError) as error:
        solve_opening(**arguments)
    assert message in str(error.value)


def test_bad_canopy():
    with pytest.raises(InputError, match=r"diameter_ft = 0 ft is outside the accepted range \[1, 200\] ft"):
        Canopy(0.0)
    with pytest.raises(InputError, match="max_diameter_ratio = 1.2"):
        Canopy(28.0, max_diameter_ratio=1.2)
