"""Scoring against the field drops."""

import numpy as np
import pytest
from jsbchute import InputError
from jsbchute.studies.sweeps import measured_force_curves
from jsbchute.studies.validation import (
    Drops,
    error_statistics,
    field_definition_filling_time,
    figure_panels,
    measured_curve,
    paper_curve_at,
    power_law_fit,
    validate,
)


def test_there_are_76_measured_drops():
    drops = Drops.measured()
    assert len(drops) == 76
    assert {w: int((drops.weight_lb == w).sum()) for w in (200, 440, 820)} == {200: 32, 440: 24, 820: 20}


def test_error_statistics():
    stats = error_statistics(np.array([2.0, 0.5, 1.0, np.nan]), np.array([1.0, 1.0, 1.0, 1.0]))
    assert stats["n"] == 3
    assert stats["mean_log_ratio"] == pytest.approx(0.0, abs=1e-12)
    assert stats["rms_log_ratio"] == pytest.approx(np.log(2) * np.sqrt(2 / 3))
    assert stats["median_abs_error_percent"] == pytest.approx(50.0)


def test_paper_curve_passes_through_its_own_rows():
    # Table II at 13,000 ft: the least-squares cubic through the five calculated rows.
    drops = Drops(np.array([440.0]), np.array([13000.0]), np.array([300.0]), np.array([1.0]), np.array([1.0]))
    force, filling_time = paper_curve_at(drops)
    assert force[0] == pytest.approx(8563, rel=0.02) and filling_time[0] == pytest.approx(0.384, rel=0.03)


def test_paper_curve_not_read_far_outside_its_rows():
    drops = Drops(np.array([200.0]), np.array([21000.0]), np.array([200.0]), np.array([1.0]), np.array([1.0]))
    assert np.isnan(paper_curve_at(drops)[0][0])


def test_field_factor_never_uses_the_held_out_altitude():
    drops = Drops.measured(weight_lb=440)
    predicted = np.ones(len(drops))
    corrected = field_definition_filling_time(drops, predicted)
    for altitude in (6000, 13000, 21000):
        held_out = drops.altitude_ft == altitude
        others = ~held_out
        expected = np.exp(np.log(drops.filling_time_s[others]).mean())
        np.testing.assert_allclose(corrected[held_out], expected)


def test_unknown_groups_are_refused():
    with pytest.raises(InputError, match="weight group 300 lb does not exist; accepted: 200, 440, 820"):
        Drops.measured(weight_lb=300)
    with pytest.raises(InputError, match="altitude group 5000 ft does not exist"):
        Drops.measured(altitude_ft=5000)


#: The measured scores of the closed form with Table IV porosity over all 76
#: drops, as obtained when this test was written; the bounds leave 10 % room.
def test_closed_form_scores_on_the_field_drops():
    rows = validate().statistics()
    force = next(r for r in rows if r["group"] == "all" and r["variant"] == "closed, Table IV"
                 and r["quantity"] == "peak force")
    assert force["n"] == 76
    assert abs(force["mean_log_ratio"]) < 0.05, "the forces are nearly unbiased overall"
    assert force["median_abs_error_percent"] < 20.0
    heavy_time = next(r for r in rows if r["group"] == "820 lb, all" and r["variant"] == "closed, Table IV"
                      and r["quantity"] == "filling time")
    assert np.exp(heavy_time["mean_log_ratio"]) < 0.5, "the heavily loaded canopy's t_f is far too short"


def test_power_law_fit_recovers_k_and_n():
    v = np.array([200.0, 260.0, 330.0, 410.0])
    k, n = power_law_fit(v, 0.04 * v**2.3)
    assert k == pytest.approx(0.04) and n == pytest.approx(2.3)


def test_measured_curves_are_monotonic_where_a_cubic_swings():
    # 440 lb at 21,000 ft: seven scattered drops, through which the cubic turned twice.
    drops = Drops.measured(weight_lb=440, altitude_ft=21000)
    grid, force = measured_curve(drops.velocity_fps, drops.force_lbs, 60)
    assert grid[0] == drops.velocity_fps.min() and grid[-1] == drops.velocity_fps.max()
    assert np.all(np.diff(force) < 0) or np.all(np.diff(force) > 0)
    curves = measured_force_curves([440])
    assert set(curves) == {(440, 6000.0), (440, 13000.0), (440, 21000.0)}
    np.testing.assert_allclose(curves[(440, 21000.0)][1], force)


def test_figure_panels_draw_the_scored_paper_curve():
    panels = figure_panels(Drops.measured(), 440)
    panel = panels["force_lbs"][13000.0]
    assert len(panel.measured[0]) == 10 and panel.measured_curve is not None
    # The paper's curve drawn is the one scored: read at the drops it matches paper_curve_at.
    grid, curve = panel.paper_curve
    drops = Drops(np.full(3, 440.0), np.full(3, 13000.0), grid[[0, 50, 99]], np.ones(3), np.ones(3))
    np.testing.assert_allclose(paper_curve_at(drops)[0], curve[[0, 50, 99]])
    assert figure_panels(Drops.measured(), 820)["force_lbs"][6000.0].paper is None
