"""The calibrated opening models, the envelope and the interval: their equations and constants."""

import numpy as np
import pytest
from jsbchute import Canopy, InputError, get_model, solve_opening
from jsbchute.opening import MODELS, PREDICTORS, THEORIES
from jsbchute.opening.envelope import FIELD_ENVELOPE, assess_opening, envelope_columns
from jsbchute.opening.pflanz import force_reduction_factor
from jsbchute.physics.atmosphere import SEA_LEVEL_DENSITY, STANDARD_GRAVITY, density_ratio
from jsbchute.studies.validation import Drops

#: A grid of 200,001 points in T finds Pflanz's closed-form peak to this (relative).
GRID_PEAK_TOLERANCE = 1e-6
#: The envelope's stated ranges are the data's rounded outwards to 3 figures (at most 1e-3 off).
ROUNDING = 1e-3

CANOPY = Canopy(28.0, cd=0.75, max_diameter_ratio=0.70)


def test_the_new_models_are_registered_and_the_peak_load_method_flies_no_drop():
    assert list(MODELS)[4:] == ["distance", "berndt-deweese", "pressure-porosity", "pflanz", "porous-distance",
                                "momentum"]
    for peak_load_method in ("pflanz", "momentum"):
        assert peak_load_method in PREDICTORS and peak_load_method not in THEORIES
    for peak_load_method in ("pflanz", "momentum"):
        with pytest.raises(InputError, match=f"the {peak_load_method} model gives the peak force only and cannot "
                                             "fly a drop; use a model that flies drops"):
            get_model(peak_load_method).schedule(CANOPY, 1.0)
        with pytest.raises(InputError, match="gives the peak force only, no history"):
            get_model(peak_load_method).history(None, 0.5)
    for name in ("distance", "berndt-deweese", "pressure-porosity", "porous-distance"):
        assert get_model(name).schedule(CANOPY, 0.8).drag_area_ft2(0.5) == pytest.approx(0.5 * CANOPY.drag_area_ft2)


def test_the_distance_law_fills_in_n_diameters():
    s = solve_opening(200.0, [200.0, 400.0], CANOPY, 0.05, altitude_ft=13000, solver="distance")
    np.testing.assert_allclose(s.filling_distance_ft, 8.0 * 28.0, rtol=1e-12)
    s = solve_opening(200.0, 250.0, CANOPY, 0.05, altitude_ft=13000, solver="distance", fill_constant=7.0)
    assert float(s.filling_time_s) == pytest.approx(7.0 * 28.0 / 250.0, rel=1e-12)
    with pytest.raises(InputError, match=r"fill_constant = 0.5 is outside the accepted range \[1, 40\]"):
        solve_opening(200.0, 250.0, CANOPY, 0.05, altitude_ft=13000, solver="distance", fill_constant=0.5)


def test_berndt_deweese_scales_as_v_to_the_minus_0_85():
    s = solve_opening(440.0, [200.0, 400.0], CANOPY, 0.05, altitude_ft=6000, solver="berndt-deweese")
    assert s.filling_time_s[0] / s.filling_time_s[1] == pytest.approx(2.0**0.85, rel=1e-12)


def test_the_porous_fill_distance_grows_as_sigma_v_to_the_p():
    s = solve_opening(200.0, [150.0, 300.0], CANOPY, 0.05, sigma=[1.0, 0.5], solver="porous-distance")
    # sigma v_s is 150 ft/s in both: the same fill distance, n D_o (300 / 150)^-p.
    np.testing.assert_allclose(s.filling_distance_ft, 9.5 * 28.0 * 0.5**0.48, rtol=1e-12)
    s = solve_opening(200.0, 300.0, CANOPY, 0.05, sigma=1.0, solver="porous-distance", fill_constant=8.0,
                      flow_exponent=0.0)
    assert float(s.filling_time_s) == pytest.approx(8.0 * 28.0 / 300.0, rel=1e-12)  # Knacke's law at p = 0
    with pytest.raises(InputError, match=r"flow_exponent = 1.5 is outside the accepted range \[0, 1\]"):
        solve_opening(200.0, 250.0, CANOPY, 0.05, sigma=1.0, solver="porous-distance", flow_exponent=1.5)


def test_pflanz_factor_is_the_peak_of_its_own_equation_of_motion():
    T = np.linspace(0.0, 1.0, 200001)
    for A in (0.05, 0.3, 3.0, 100.0):
        for j in (1.0, 2.0, 6.0):
            grid = np.max(T**j / (1.0 + T ** (j + 1) / ((j + 1) * A)) ** 2)
            assert float(force_reduction_factor(A, j)[0]) == pytest.approx(grid, rel=GRID_PEAK_TOLERANCE)


def test_pflanz_peak_is_c_x_x1_q_drag_area():
    s = solve_opening(820.0, 300.0, CANOPY, 0.05, sigma=0.8359, solver="pflanz", force_coefficient=1.5)
    q = 0.5 * SEA_LEVEL_DENSITY * 0.8359 * 300.0**2
    A = 2 * 820.0 / STANDARD_GRAVITY / (SEA_LEVEL_DENSITY * 0.8359 * CANOPY.drag_area_ft2 * 300.0 * 8 * 28 / 300.0)
    assert float(s.peak_force_lbs) == pytest.approx(1.5 * float(force_reduction_factor(A)[0]) * q
                                                    * float(CANOPY.drag_area_ft2), rel=1e-12)


def test_a_porosity_rising_with_pressure_lengthens_the_fast_fills_only():
    closed = solve_opening(200.0, [150.0, 400.0], CANOPY, 0.05, altitude_ft=13000)
    corrected = solve_opening(200.0, [150.0, 400.0], CANOPY, 0.05, altitude_ft=13000, solver="pressure-porosity")
    # q_s is 18 psf at 150 ft/s (below q_ref, less porous) and 128 psf at 400 ft/s (more porous).
    assert corrected.filling_time_s[0] < closed.filling_time_s[0]
    assert corrected.filling_time_s[1] > closed.filling_time_s[1]
    assert corrected.peak_force_lbs[1] < closed.peak_force_lbs[1]


def test_the_envelope_ranges_are_those_of_the_76_drops():
    d = Drops.measured()
    drag_area = float(CANOPY.drag_area_ft2)
    columns = envelope_columns(d.weight_lb, drag_area, density_ratio(d.altitude_ft), d.velocity_fps)
    for key, (low, high, _) in FIELD_ENVELOPE.items():
        assert 0 <= columns[key].min() - low <= ROUNDING
        assert 0 <= high - columns[key].max() <= ROUNDING
    assert not columns["extrapolated"].any()


def test_a_g12_partial_load_is_extrapolated_and_the_interval_says_so():
    g12 = Canopy(64.0, cd=0.75, max_diameter_ratio=0.70)
    e = assess_opening(1000.0, g12, 0.9567, 220.0)
    assert e.extrapolated and e.mass_ratio > FIELD_ENVELOPE["mass_ratio"][1]
    assert e.interval_note.startswith("extrapolated: mass ratio R_m")
    record = e.to_dict()
    assert all(np.isfinite(record[key]) for key in ("peak_force_p05_lbs", "peak_force_p95_lbs",
                                                     "filling_time_p05_s", "filling_time_p95_s"))


def test_bad_envelope_input_names_the_input_and_range():
    with pytest.raises(InputError, match=r"velocity_fps = 900 ft/s is outside the accepted range \[10, 800\] ft/s"):
        assess_opening(200.0, CANOPY, 0.6715, 900.0)


def test_the_momentum_peak_is_k_m_v_over_t_f_at_the_porous_fill():
    s = solve_opening(200.0, [150.0, 300.0], CANOPY, 0.05, sigma=[1.0, 0.5], solver="momentum")
    porous = solve_opening(200.0, [150.0, 300.0], CANOPY, 0.05, sigma=[1.0, 0.5], solver="porous-distance")
    np.testing.assert_array_equal(s.filling_time_s, porous.filling_time_s)  # the porous law's t_f
    # The law gives no peak time (eqn 13's would be another model's): none, not a number to print.
    assert np.isnan(s.peak_time_s).all()
    # The law's own constant; to rounding only.
    np.testing.assert_allclose(s.peak_force_lbs, 1.51 * 200.0 / STANDARD_GRAVITY * np.array([150.0, 300.0])
                               / s.filling_time_s, rtol=1e-12)
    s = solve_opening(200.0, 300.0, CANOPY, 0.05, sigma=1.0, solver="momentum", force_constant=2.0)
    assert float(s.peak_force_lbs) == pytest.approx(2.0 * 200.0 / STANDARD_GRAVITY * 300.0 / float(s.filling_time_s),
                                                    rel=1e-12)
    with pytest.raises(InputError, match=r"force_constant = 6 is outside the accepted range \[0.1, 5\]"):
        solve_opening(200.0, 250.0, CANOPY, 0.05, sigma=1.0, solver="momentum", force_constant=6.0)


def test_a_heavy_load_s_momentum_peak_is_capped_at_the_infinite_mass_opening_force():
    s = solve_opening(100000.0, 300.0, CANOPY, 0.05, sigma=1.0, solver="momentum")
    # C_x = 1.7 (pflanz's) times q_s (C_D S)_o, to rounding.
    assert float(s.opening_force_coefficient) == pytest.approx(1.7, rel=1e-12)


def test_the_momentum_law_fills_a_g12_in_seconds_with_peaks_growing_with_the_load():
    # A 64 ft G-12 at 700-2,200 lb, 130 kt, 1,500 ft (sigma 0.9567): the porous fill, about 2.3 s for every load
    # (its t_f knows no weight), and peaks of 3,090-9,700 lb, in proportion to the load (K m v_s / t_f, uncapped).
    g12 = Canopy(64.0, cd=0.75, max_diameter_ratio=0.70)
    weights = np.array([700.0, 1000.0, 1500.0, 2200.0])
    s = solve_opening(weights, 130 * 1.68781, g12, 0.05, sigma=density_ratio(1500.0), solver="momentum")
    np.testing.assert_allclose(s.filling_time_s, 2.33, atol=0.005)
    np.testing.assert_allclose(s.peak_force_lbs, [3087.0, 4411.0, 6616.0, 9704.0], rtol=1e-3)
    assert np.all(s.opening_force_coefficient < 0.1)  # far below the cap of 1.7


def test_a_batch_of_momentum_openings_is_solved_with_no_peak_time_and_its_summary_names_the_law():
    from jsbchute.opening.batch import solve_cases
    from jsbchute.output.text import opening_record, opening_summary

    cases = {"weight_lb": [1000.0, 200.0], "velocity_fps": [200.0, 150.0], "diameter_ft": [28.0, 28.0],
             "altitude_ft": [5000.0, 1000.0], "porosity": [0.05, 0.05], "cd": [0.75, 0.75],
             "max_diameter_ratio": [0.637, 0.637]}
    table = solve_cases(cases, solver="momentum").to_pydict()
    assert table["status"] == ["ok", "ok"] and table["peak_time_s"] == [None, None]
    single = solve_opening(1000.0, 200.0, Canopy(28.0, cd=0.75, max_diameter_ratio=0.637), 0.05,
                           altitude_ft=5000.0, solver="momentum")
    assert table["peak_force_lbs"][0] == pytest.approx(float(single.peak_force_lbs), rel=1e-12)
    record = opening_record(single, {"weight_lb": 1000.0, "velocity_fps": 200.0, "diameter_ft": 28.0, "cd": 0.75,
                                     "max_diameter_ratio": 0.637, "line_length_ft": 28.0, "porosity": 0.05})
    text = opening_summary(record)
    assert record["peak_time_s"] is None and "time of the peak" not in text
    assert "Heinrich" not in text.splitlines()[0] and "K m v_s/t_f" in text.splitlines()[0]
