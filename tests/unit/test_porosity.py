"""Unit tests of the porosity tables and interface."""

import numpy as np
import pytest
from jsbchute import Canopy, InputError, TableIVPorosity, TableVPorosity, density_ratio, solve_opening
from jsbchute.paper import TABLE_V


@pytest.mark.parametrize("weight, expected", [(200, [0.0505, 0.050, 0.046]), (440, [0.054, 0.051, 0.048]),
                                              (820, [0.054, 0.051, 0.048])])
def test_table_iv_at_the_test_altitudes(weight, expected):
    sigma = density_ratio([6000, 13000, 21000])
    np.testing.assert_allclose(TableIVPorosity(weight)(sigma, 300.0), expected, rtol=1e-12)


def test_table_iv_between_and_beyond_the_test_altitudes():
    porosity = TableIVPorosity(200)
    between = porosity(density_ratio(17000), 300.0)
    assert 0.046 < between < 0.050
    assert porosity(density_ratio(30000), 300.0) == pytest.approx(0.046)
    assert porosity(density_ratio(0), 300.0) == pytest.approx(0.0505)


def test_table_iv_refuses_other_weights():
    with pytest.raises(InputError, match="Table IV porosity has no weight_lb = 300; accepted: 200, 440, 820"):
        TableIVPorosity(300)


def test_table_v_reproduces_every_entry():
    porosity = TableVPorosity()
    for altitude, (velocities, values) in TABLE_V.items():
        np.testing.assert_allclose(porosity(density_ratio(altitude), np.array(velocities)), values, rtol=1e-12)


def test_table_v_averages_are_17_to_25_percent_below_table_iv():
    # Section 9: "the effective porosity was reduced by 17% to 25%".
    reduction = [1 - values[i] / cvs for (_, values), cvs in zip(TABLE_V.values(), (0.054, 0.051, 0.048))
                 for i in range(3)]
    assert 0.16 < min(reduction) and max(reduction) < 0.28


def test_user_porosity_function_sees_sigma_and_velocity():
    seen = {}

    def porosity(sigma, velocity_fps):
        seen["sigma"], seen["velocity"] = sigma, velocity_fps
        return 0.03 + 1e-5 * velocity_fps

    s = solve_opening(200, [250.0, 350.0], Canopy(28.0, 0.75, 0.70), porosity, altitude_ft=13000)
    np.testing.assert_allclose(s.porosity, [0.0325, 0.0335])
    np.testing.assert_allclose(seen["sigma"], density_ratio(13000))


def test_user_porosity_out_of_range_is_refused():
    with pytest.raises(InputError, match="porosity = 0.6"):
        solve_opening(200, 300, Canopy(28.0), lambda sigma, v: 0.6, altitude_ft=13000)
