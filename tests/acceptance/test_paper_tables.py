"""Acceptance: the calculated columns of the paper's Tables I and II.

The reading notes say what is reachable: about 1 % in filling time and force at
13,000 and 21,000 ft for both weights; 440 lb at 6,000 ft to 0.1 % with Table
IV's c = 0.054; 200 lb at 6,000 ft not within 2 % with any single c: with
c = 0.0505 the filling time is about 6.7 % low and the forces 1-4 % off.
"""

import numpy as np
import pytest
from jsbchute import TableIVPorosity, solve_opening

#: 13,000 and 21,000 ft rows: largest accepted difference, percent. The
#: largest measured is 1.4 % (filling time, 440 lb, 21,000 ft, 350 fps).
HIGH_ALTITUDE_TOLERANCE_PERCENT = 1.5
#: 440 lb at 6,000 ft with c = 0.054.
TABLE_II_6000FT_TOLERANCE_PERCENT = 0.2
#: 200 lb at 6,000 ft: the filling time comes out low by this band, as measured.
TABLE_I_6000FT_FILLING_TIME_BAND_PERCENT = (-7.0, -6.3)
TABLE_I_6000FT_FORCE_TOLERANCE_PERCENT = 4.0


def _solve(rows, weight, canopy):
    return solve_opening(
        weight,
        np.array([r.velocity_fps for r in rows]),
        canopy=canopy,
        porosity=TableIVPorosity(weight),
        altitude_ft=np.array([r.altitude_ft for r in rows]),
    )


def _errors(rows, solution):
    tf_paper = np.array([r.filling_time_s for r in rows])
    force_paper = np.array([r.force_lbs for r in rows])
    return (100 * (solution.filling_time_s / tf_paper - 1), 100 * (solution.peak_force_lbs / force_paper - 1))


def _report(rows, errors):
    return "; ".join(f"{r.altitude_ft:.0f} ft {r.velocity_fps:.0f} fps: {e:+.2f} %" for r, e in zip(rows, errors))


@pytest.mark.parametrize("weight", [200, 440])
def test_high_altitude_rows_within_about_one_percent(weight, table_i_calculated, table_ii_calculated, test_canopy):
    table = table_i_calculated if weight == 200 else table_ii_calculated
    rows = [r for r in table if r.altitude_ft in (13000, 21000)]
    tf_error, force_error = _errors(rows, _solve(rows, weight, test_canopy))
    assert np.all(np.abs(tf_error) < HIGH_ALTITUDE_TOLERANCE_PERCENT), "filling time: " + _report(rows, tf_error)
    assert np.all(np.abs(force_error) < HIGH_ALTITUDE_TOLERANCE_PERCENT), "peak force: " + _report(rows, force_error)


def test_table_ii_at_6000_ft_with_second_column_porosity(table_ii_calculated, test_canopy):
    rows = [r for r in table_ii_calculated if r.altitude_ft == 6000]
    tf_error, force_error = _errors(rows, _solve(rows, 440, test_canopy))
    assert np.all(np.abs(tf_error) < TABLE_II_6000FT_TOLERANCE_PERCENT), _report(rows, tf_error)
    assert np.all(np.abs(force_error) < TABLE_II_6000FT_TOLERANCE_PERCENT), _report(rows, force_error)


def test_table_i_at_6000_ft_discrepancy_as_measured(table_i_calculated, test_canopy):
    """The known discrepancy: the paper's 200 lb, 6,000 ft filling times are not reproduced."""
    rows = [r for r in table_i_calculated if r.altitude_ft == 6000]
    tf_error, force_error = _errors(rows, _solve(rows, 200, test_canopy))
    low, high = TABLE_I_6000FT_FILLING_TIME_BAND_PERCENT
    assert np.all((tf_error > low) & (tf_error < high)), "filling time: " + _report(rows, tf_error)
    assert np.all(np.abs(force_error) < TABLE_I_6000FT_FORCE_TOLERANCE_PERCENT), "force: " + _report(rows, force_error)


def test_no_single_porosity_reproduces_table_i_at_6000_ft_within_two_percent(table_i_calculated, test_canopy):
    rows = [r for r in table_i_calculated if r.altitude_ft == 6000]
    velocities = np.array([r.velocity_fps for r in rows])
    paper = np.array([[r.filling_time_s, r.force_lbs] for r in rows])
    porosities = np.linspace(0.0, 0.12, 241)[:, None]
    s = solve_opening(200, velocities[None, :], test_canopy, porosities, altitude_ft=6000)
    worst = np.maximum(np.abs(s.filling_time_s / paper[:, 0] - 1), np.abs(s.peak_force_lbs / paper[:, 1] - 1))
    assert np.nanmin(np.nanmax(worst, axis=1)) > 0.02
