"""The standard atmosphere against JSBSim's own."""

import jsbsim
import numpy as np
import pytest
from jsbchute import density_ratio
from jsbchute.physics.atmosphere import SEA_LEVEL_DENSITY

pytestmark = pytest.mark.jsbsim

#: Largest accepted difference in sigma from JSBSim, 0 to 100,000 ft.
SIGMA_TOLERANCE = 1e-4


@pytest.fixture(scope="module")
def jsbsim_sigma(tmp_path_factory):
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    # The ball model's output directive writes BallOut.csv: into a temporary folder, not
    # the working directory (JSBSim opens the file at run_ic even with output disabled).
    fdm.set_output_path(str(tmp_path_factory.mktemp("jsbsim-output")))
    fdm.load_model("ball")
    fdm.disable_output()
    altitudes = np.linspace(0.0, 100000.0, 201)
    sigma = []
    for altitude in altitudes:
        fdm["ic/h-sl-ft"] = altitude
        fdm.run_ic()
        sigma.append(fdm["atmosphere/rho-slugs_ft3"] / fdm["atmosphere/rho-sl-slugs_ft3"])
    return altitudes, np.array(sigma), fdm["atmosphere/rho-sl-slugs_ft3"]


def test_density_ratio_agrees_with_jsbsim(jsbsim_sigma):
    altitudes, sigma, _ = jsbsim_sigma
    difference = np.abs(density_ratio(altitudes) - sigma)
    assert difference.max() < SIGMA_TOLERANCE, f"worst at {altitudes[difference.argmax()]:.0f} ft"


def test_sea_level_density_agrees_with_jsbsim(jsbsim_sigma):
    assert SEA_LEVEL_DENSITY == pytest.approx(jsbsim_sigma[2], rel=1e-5)
