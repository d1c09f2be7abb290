"""JSBSim's own evaluation of an inflation schedule (the reactions file's slot) is the package's.

A slot's constants are written as a drop writes them at an opening; JSBSim's
values of the area fraction, the drag area, the air mass and its rate after each
step are compared with :meth:`jsbchute.opening.schedule.InflationSchedule.evaluate`
at the same time and density. Open or released, a slot holds what the drop wrote.
"""

import shutil

import jsbsim
import pytest
from jsbchute.coupling.reactions import (
    AREA_FRACTION,
    SLOT,
    SLOT_CONSTANTS,
    SLOT_OUTPUTS,
    SLOTS,
    TOTAL_AIR_MASS,
    TOTAL_AIR_MASS_RATE,
    TOTAL_DRAG_AREA,
)
from jsbchute.coupling.scripts import jsbsim_root
from jsbchute.opening.schedule import InflationSchedule

pytestmark = pytest.mark.jsbsim

#: JSBSim's doubles against numpy's, the same formula in another order of operations [relative].
SAME_FORMULA_TOLERANCE = 1e-12

SCHEDULES = {
    "first opening": InflationSchedule(461.8, 28.0, 0.5),
    "a cluster's reefed stage, n = 2": InflationSchedule(590.0 * 2, 35.7, 0.4, area_exponent=2.0),
    "a disreef from 0.13 of the area": InflationSchedule(6283.2, 100.0, 7.0, start_area_fraction=0.1276,
                                                         start_drag_area_ft2=590.0),
}


@pytest.fixture(scope="module")
def whole_file_root(tmp_path_factory):
    """The project's root with flat28-200lb flying the whole reactions file (four slots, as a user model would)."""
    root = tmp_path_factory.mktemp("root")
    for folder in ("aircraft", "systems", "scripts"):
        shutil.copytree(jsbsim_root() / folder, root / folder)
    model = root / "aircraft" / "flat28-200lb" / "flat28-200lb.xml"
    model.write_text(model.read_text().replace("parachute-reactions-1.xml", "parachute-reactions.xml"))
    return root


def _model(root):
    fdm = jsbsim.FGFDMExec(str(root))
    fdm.set_debug_level(0)
    fdm.load_script(str(root / "scripts" / "flat28-200lb-6000ft.xml"))
    fdm.run_ic()
    return fdm


@pytest.mark.parametrize("name", SCHEDULES)
def test_jsbsim_evaluates_the_packages_schedule(name, whole_file_root):
    schedule = SCHEDULES[name]
    count = 2 if "cluster" in name else 1
    fdm = _model(whole_file_root)
    slot, start = SLOT.format(2), 0.05
    constants = {"start-time-sec": start, "filling-time-sec": schedule.filling_time_s,
                 "area-exponent": schedule.area_exponent, "start-area-fraction": schedule.start_area_fraction,
                 "end-area-fraction": schedule.end_area_fraction,
                 # Drag areas as the drop writes them, all canopies together (the schedules above are given so).
                 "start-drag-area-ft2": schedule.start_drag_area_ft2, "end-drag-area-ft2": schedule.drag_area_max_ft2,
                 "air-mass-scale-ft3": count * schedule.diameter_ft**3, "inflating": 1.0}
    for constant, value in constants.items():
        fdm[f"{slot}/{constant}"] = value
    compared = 0
    while fdm["simulation/sim-time-sec"] < start + 1.2 * schedule.filling_time_s:
        fdm.run()
        time, density = fdm["simulation/sim-time-sec"], fdm["atmosphere/rho-slugs_ft3"]
        T = (time - start) / schedule.filling_time_s
        area_fraction, drag_area, air_mass, rate = schedule.evaluate(T, density)
        assert fdm[f"{slot}/{AREA_FRACTION}"] == pytest.approx(float(area_fraction), rel=SAME_FORMULA_TOLERANCE)
        assert fdm[f"{slot}/drag-area-ft2"] == pytest.approx(float(drag_area), rel=SAME_FORMULA_TOLERANCE)
        assert fdm[f"{slot}/air-mass-slugs"] == pytest.approx(count * float(air_mass), rel=SAME_FORMULA_TOLERANCE)
        assert fdm[f"{slot}/air-mass-rate-slugs_sec"] == pytest.approx(count * float(rate), rel=SAME_FORMULA_TOLERANCE,
                                                                       abs=1e-15)
        compared += 0.0 < T < 1.0
    assert compared > 10
    # The sums the forces apply count the slot.
    assert fdm["parachutes/drag-area-ft2"] == pytest.approx(fdm[f"{slot}/drag-area-ft2"], rel=1e-15)


def test_an_open_or_released_slot_holds_what_the_drop_wrote(whole_file_root):
    """As :meth:`jsbchute.coupling.parachute.Parachute.hold` and ``release`` write them, in two slots at once."""
    fdm = _model(whole_file_root)
    held = {SLOT.format(1): (461.8, 12.5, 0.0), SLOT.format(3): (590.0, 3.25, 0.0)}
    for slot, outputs in held.items():
        fdm[f"{slot}/end-drag-area-ft2"] = 2 * outputs[0]
        fdm[f"{slot}/air-mass-scale-ft3"] = 28.0**3
        fdm[f"{slot}/inflating"] = 0.0
        for output, value in zip(SLOT_OUTPUTS, outputs):
            fdm[f"{slot}/{output}"] = value
    for _ in range(3):
        fdm.run()
        for slot, outputs in held.items():
            assert [fdm[f"{slot}/{output}"] for output in SLOT_OUTPUTS] == list(outputs)
        for total, k in ((TOTAL_DRAG_AREA, 0), (TOTAL_AIR_MASS, 1), (TOTAL_AIR_MASS_RATE, 2)):
            assert fdm[total] == sum(outputs[k] for outputs in held.values())
    released = SLOT.format(3)
    for constant, idle in SLOT_CONSTANTS.items():
        fdm[f"{released}/{constant}"] = idle
    for output in SLOT_OUTPUTS:
        fdm[f"{released}/{output}"] = 0.0
    fdm.run()
    assert [fdm[f"{released}/{output}"] for output in SLOT_OUTPUTS] == [0.0, 0.0, 0.0]
    assert fdm[TOTAL_DRAG_AREA] == 461.8 and fdm[TOTAL_AIR_MASS] == 12.5
    idle = [SLOT.format(k) for k in range(1, SLOTS + 1) if SLOT.format(k) not in held]
    assert all(fdm[f"{slot}/{output}"] == 0.0 for slot in idle for output in SLOT_OUTPUTS)
