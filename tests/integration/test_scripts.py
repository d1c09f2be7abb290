"""The nine field-test run scripts against the paper's data in jsbchute.paper.

Each scripts/flat28-WEIGHTlb-ALTITUDEft.xml sets Table IV's porosity by an event, typed
by hand; these tests parse the scripts (no JSBSim run) so that they and
:data:`jsbchute.paper.TABLE_IV` cannot drift apart.
"""

import re
import xml.etree.ElementTree as ET

import pytest
from jsbchute.coupling.contract import CANOPY_PROPERTIES, DEPLOY_COMMAND
from jsbchute.coupling.scripts import jsbsim_root
from jsbchute.paper import TABLE_IV, TEST_ALTITUDES_FT, TEST_WEIGHTS_LB

POROSITY = CANOPY_PROPERTIES["porosity"]

CONDITIONS = [(weight, altitude) for weight in TEST_WEIGHTS_LB for altitude in TEST_ALTITUDES_FT]


def _script(weight, altitude):
    return jsbsim_root() / "scripts" / f"flat28-{weight}lb-{altitude:.0f}ft.xml"


def _sets(script, name):
    """(event condition, value) of every <set name=NAME> of the script's events."""
    return [(" ".join(event.findtext("condition", "").split()), float(s.get("value")))
            for event in ET.parse(script).getroot().iter("event")
            for s in event.iter("set") if s.get("name") == name]


def _time_threshold(condition):
    match = re.fullmatch(r"simulation/sim-time-sec ge ([0-9.eE+-]+)", condition)
    assert match, f"not a simulation time condition: {condition!r}"
    return float(match.group(1))


@pytest.fixture(params=CONDITIONS, ids=[f"{w}lb-{a:.0f}ft" for w, a in CONDITIONS])
def condition(request):
    weight, altitude = request.param
    script = _script(weight, altitude)
    assert script.is_file(), f"no run script for {weight} lb at {altitude:.0f} ft"
    return weight, altitude, script


def test_porosity_is_table_iv(condition):
    weight, altitude, script = condition
    porosities = _sets(script, POROSITY)
    assert len(porosities) == 1, f"{script.name} sets {POROSITY} {len(porosities)} times"
    (when, porosity), = porosities
    assert porosity == TABLE_IV[weight][TEST_ALTITUDES_FT.index(altitude)]
    # Set at release, before the deployment command, so that the canopy has it at snatch.
    (deploy_when, _), = _sets(script, DEPLOY_COMMAND)
    assert _time_threshold(when) == 0.0 < _time_threshold(deploy_when)


def test_model_and_release_altitude_match_the_name(condition):
    weight, altitude, script = condition
    use = ET.parse(script).getroot().find("use")
    model = f"flat28-{weight}lb"
    assert use.get("aircraft") == model
    folder = jsbsim_root() / "aircraft" / model
    emptywt = ET.parse(folder / f"{model}.xml").getroot().find("mass_balance/emptywt")
    assert (emptywt.get("unit"), float(emptywt.text)) == ("LBS", weight)
    initialization = folder / f"{use.get('initialize')}.xml"
    release = ET.parse(initialization).getroot().find("altitude")
    assert (release.get("unit"), float(release.text)) == ("FT", altitude)
