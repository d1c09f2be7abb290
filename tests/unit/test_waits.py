"""The run-script events a stowed canopy waits for (coupling/waits.py): which scripts' events can be seen
coming, and how long a step may be before one could fire."""

import math
from pathlib import Path
from types import SimpleNamespace

import pytest
from jsbchute.coupling.parachute import RELEASED, STOWED
from jsbchute.coupling.scripts import DEPLOY_DELAY, DEPLOY_TIME, STATIC_LINE_STRETCHED, drop_script
from jsbchute.coupling.waits import MAX_STOWED_STEP_S, Threshold, Waits, approach_time, script_waits
from jsbchute.physics.atmosphere import STANDARD_GRAVITY

from tests.builders import write_run_script

SCRIPT_DT_S = 1.0 / 120.0


def test_a_threshold_from_rest_is_reached_no_sooner_than_twice_the_worst_progress_allows():
    # 2 (a tau^2 / 2) = gap: tau = sqrt(gap / a), a static line of 15 ft at 1 g.
    assert approach_time(15.0, 0.0, STANDARD_GRAVITY) == pytest.approx(math.sqrt(15.0 / STANDARD_GRAVITY), rel=1e-12)
    # 2 |rate| tau = gap without acceleration; a closed gap now; a rate's sign is ignored.
    assert approach_time(100.0, -25.0, 0.0) == pytest.approx(2.0)
    assert approach_time(0.0, 25.0, STANDARD_GRAVITY) == approach_time(-3.0, 25.0, STANDARD_GRAVITY) == 0.0
    assert approach_time(10.0, 0.0, 0.0) == math.inf


def test_the_drop_scripts_jsbchute_writes_are_seen_coming(tmp_path):
    """A static line's distance with its delay, a deployment on time, an automatic activation device and the
    drogue's cut-away: every event of them is a threshold."""
    (tmp_path / "static.xml").write_text(drop_script("g12-a22", "release.xml", 0.2, static_line_ft=15.0,
                                                     canopy="main"))
    stretched, deploy = script_waits(tmp_path / "static.xml")
    # The static line stretched gives a command of no canopy, and sets the deployment's time.
    assert stretched.commands == {STATIC_LINE_STRETCHED} and stretched.sets == {STATIC_LINE_STRETCHED, DEPLOY_TIME}
    assert stretched.thresholds == (Threshold("distance", "parachutes/aircraft-distance-ft", 15.0, True, False),)
    assert deploy.commands == {"parachutes/main/deploy-cmd"} and deploy.delay_s == 0.0 and deploy.bounded
    (line,) = deploy.thresholds
    assert (line.kind, line.against, math.isnan(line.value)) == ("time", DEPLOY_TIME, True)
    (tmp_path / "halo.xml").write_text(drop_script("a22-halo", "release.xml", 1.0, canopy="drogue", main="main",
                                                   main_height_agl_ft=1200.0))
    deploy, aad, cut_away = script_waits(tmp_path / "halo.xml")
    assert deploy.thresholds[0].against == DEPLOY_DELAY
    assert aad.thresholds == (Threshold("height", "position/h-agl-ft", 1200.0, False),) and aad.bounded
    # The cut-away also waits for the drogue's deployment, a line no state bounds: its height is seen coming.
    assert cut_away.commands == {"parachutes/drogue/release-cmd"} and not cut_away.bounded
    assert cut_away.thresholds == (Threshold("height", "position/h-agl-ft", 1200.0, False),)


def test_an_operator_in_capitals_is_read_as_jsbsim_reads_it(tmp_path):
    script = write_run_script(tmp_path / "upper.xml", "a22-halo", [
        ("main", "position/h-agl-ft LE 1200", {"parachutes/main/deploy-cmd": 1})])
    (wait,) = script_waits(script)
    assert wait.thresholds == (Threshold("height", "position/h-agl-ft", 1200.0, False, False),)


@pytest.mark.parametrize("condition", [
    '<condition logic="OR">simulation/sim-time-sec ge 2.0\n velocities/vt-fps le 50</condition>',
    "<condition>simulation/sim-time-sec ge 2.0<condition>position/h-agl-ft le 900</condition></condition>",
    "<condition>velocities/vt-fps le 50</condition>",
    "<condition>position/h-agl-ft le fcs/deploy-height</condition>",
])
def test_an_event_that_cannot_be_seen_coming_leaves_the_scripts_step(tmp_path, condition):
    """Combined otherwise than by AND, nested, or on properties a state does not bound: None, and the drop flies
    the script's step while a canopy is stowed, as before."""
    script = tmp_path / "user.xml"
    script.write_text(f"""<runscript><use aircraft="flat28-200lb" initialize="release"/><run start="0" end="60"
      dt="0.00833333"><event name="deploy">{condition}<set name="parachute/deploy-cmd" value="1"/></event>
      </run></runscript>""")
    assert script_waits(script) is None


def test_a_continuous_event_and_a_script_that_cannot_be_read_leave_the_scripts_step(tmp_path):
    script = write_run_script(tmp_path / "ramp.xml", "flat28-200lb", [
        ("deploy", "simulation/sim-time-sec ge 1.0", {"parachute/deploy-cmd": 1})])
    script.write_text(script.read_text().replace('<event name="deploy"', '<event name="deploy" continuous="true"'))
    assert script_waits(script) is None
    assert script_waits(tmp_path / "missing.xml") is None


def _flight(tmp_path, events, height_ft=3000.0, v_down_fps=100.0, states=None, values=None):
    """A drop of two canopies, drogue and main, at ``height_ft`` descending at ``v_down_fps``, with ``events`` (or
    the run script they are) and the properties ``values`` (name -> a list holding the value, to change later)."""
    script = events if isinstance(events, Path) else write_run_script(tmp_path / "drop.xml", "a22-halo", events)
    nodes = {name: SimpleNamespace(get_double_value=lambda held=held: held[0]) for name, held in (values or {}).items()}
    fdm = SimpleNamespace(get_property_manager=lambda: SimpleNamespace(get_node=nodes.get))
    states = states or {"drogue": STOWED, "main": STOWED}
    parachutes = [SimpleNamespace(state=states[name], system=SimpleNamespace(
        property=lambda leaf, name=name: f"parachutes/{name}/{leaf}")) for name in ("drogue", "main")]
    zero = lambda: 0.0
    read = SimpleNamespace(height=lambda: height_ft, altitude=lambda: height_ft, v_down=lambda: v_down_fps,
                           **{f"{kind}_{axis}": zero for kind in ("aero", "external") for axis in "xyz"})
    flight = SimpleNamespace(parachutes=parachutes, probe=SimpleNamespace(read=read), script_dt=SCRIPT_DT_S, fdm=fdm,
                             body_mass=30.0, release=(0.0, 0.0, height_ft, 0.0), release_velocity=(0.0, 0.0))
    return Waits(flight, script_waits(script))


DROGUE_AT_2S = ("drogue", "simulation/sim-time-sec ge 2.0", {"parachutes/drogue/deploy-cmd": 1})
MAIN_AT_1200FT = ("main", "position/h-agl-ft le 1200", {"parachutes/main/deploy-cmd": 1})


def test_the_step_is_half_the_time_before_a_height_could_be_reached(tmp_path):
    """A drogue due at 2 s: the script's step while it waits (0); a main due at 1,200 ft, 10 ft above it at
    100 ft/s: half the time in which twice its fall at 2 g could cover the gap; far above, the cap."""
    assert _flight(tmp_path, [DROGUE_AT_2S, MAIN_AT_1200FT]).step_bound_s(1.0) == 0.0
    near = _flight(tmp_path, [DROGUE_AT_2S, MAIN_AT_1200FT], height_ft=1210.0,
                   states={"drogue": RELEASED, "main": STOWED})
    assert near.step_bound_s(1.0) == pytest.approx(0.5 * approach_time(10.0, 100.0, 2.0 * STANDARD_GRAVITY))
    assert 0.02 < near.step_bound_s(1.0) < 0.03
    far = _flight(tmp_path, [DROGUE_AT_2S, MAIN_AT_1200FT], states={"drogue": RELEASED, "main": STOWED})
    assert far.step_bound_s(1.0) == MAX_STOWED_STEP_S
    # Past the main's height the script's step (0: no step of the fitted policy's), whatever the time.
    low = _flight(tmp_path, [DROGUE_AT_2S, MAIN_AT_1200FT], height_ft=1100.0,
                  states={"drogue": RELEASED, "main": STOWED})
    assert low.step_bound_s(30.0) == 0.0


def test_events_done_bound_no_step(tmp_path):
    """Every canopy deployed: no pending event (the cap alone); a timed event of anything else is done once its
    time has come."""
    porosity = ("porosity", "simulation/sim-time-sec ge 0.0", {"parachutes/main/porosity": 0.05})
    done = _flight(tmp_path, [DROGUE_AT_2S, MAIN_AT_1200FT, porosity], states={"drogue": RELEASED, "main": RELEASED})
    assert done.step_bound_s(5.0) == MAX_STOWED_STEP_S
    # Its time come, it fires at the start of the coming step, whatever that step's length.
    assert done.step_bound_s(0.0) == MAX_STOWED_STEP_S
    later = ("porosity", "simulation/sim-time-sec ge 3.0", {"parachutes/main/porosity": 0.05})
    waiting = _flight(tmp_path, [DROGUE_AT_2S, MAIN_AT_1200FT, later], states={"drogue": RELEASED, "main": RELEASED})
    # Before its time, the script's step (a time waited for is not approached at fitted steps).
    assert waiting.step_bound_s(2.96) == 0.0
    # A strict time (gt) does not hold at a step that starts on it: the script's step there, done after.
    strict = ("porosity", "simulation/sim-time-sec gt 3.0", {"parachutes/main/porosity": 0.05})
    waiting = _flight(tmp_path, [DROGUE_AT_2S, MAIN_AT_1200FT, strict], states={"drogue": RELEASED, "main": RELEASED})
    assert waiting.step_bound_s(3.0) == 0.0 and waiting.step_bound_s(3.0 + SCRIPT_DT_S) == MAX_STOWED_STEP_S


def test_a_canopy_no_event_deploys_leaves_the_scripts_step(tmp_path):
    """Its model's own systems may deploy it, which the script does not show: step bound 0 throughout."""
    assert _flight(tmp_path, [DROGUE_AT_2S]).step_bound_s(0.0) == 0.0


def _static_line_halo(tmp_path, persistent=False):
    """A drogue deployed 0.2 s after a 15 ft static line is stretched, the main at 1,200 ft, the drogue cut away."""
    script = tmp_path / "static.xml"
    text = drop_script("a22-halo", "release.xml", 0.2, static_line_ft=15.0, canopy="drogue", main="main",
                       main_height_agl_ft=1200.0)
    script.write_text(text.replace('<event name="static line stretched"',
                                   '<event name="static line stretched" persistent="true"') if persistent else text)
    return script


def test_a_static_line_once_seen_stretched_no_longer_holds_the_step(tmp_path):
    """The static line's event gives a command of no canopy: waited for at the script's step until the command is
    seen given; then, the drogue deployed, the main's height alone bounds the step (the cap, far above it)."""
    stretched = [0.0]
    waits = _flight(tmp_path, _static_line_halo(tmp_path), states={"drogue": RELEASED, "main": STOWED},
                    values={STATIC_LINE_STRETCHED: stretched})
    assert waits.step_bound_s(0.5) == 0.0
    stretched[0] = 1.0
    assert waits.step_bound_s(0.5) == MAX_STOWED_STEP_S


def test_a_persistent_event_may_fire_again_and_holds_the_step(tmp_path):
    stretched = [0.0]
    waits = _flight(tmp_path, _static_line_halo(tmp_path, persistent=True),
                    states={"drogue": RELEASED, "main": STOWED}, values={STATIC_LINE_STRETCHED: stretched})
    stretched[0] = 1.0
    assert waits.step_bound_s(0.5) == 0.0


def test_a_command_given_before_the_drop_is_no_sign_its_event_fired(tmp_path):
    """A command of no canopy already at 1 as the drop starts: its event is waited for as any other."""
    waits = _flight(tmp_path, _static_line_halo(tmp_path), states={"drogue": RELEASED, "main": STOWED},
                    values={STATIC_LINE_STRETCHED: [1.0]})
    assert waits.step_bound_s(0.5) == 0.0


def test_a_command_two_events_give_does_not_tell_the_second_has_fired(tmp_path):
    """An "arm" at 2 s and a "ballast" at 20 s set one flag: the flag given at 2 s is no sign of the ballast's
    event, which is still waited for at the script's step."""
    flag = [0.0]
    events = [("arm", "simulation/sim-time-sec ge 2.0", {"fcs/flag": 1}),
              ("ballast", "simulation/sim-time-sec ge 20.0", {"fcs/flag": 1, "inertia/pointmass-weight-lbs": 50}),
              DROGUE_AT_2S, MAIN_AT_1200FT]
    waits = _flight(tmp_path, events, states={"drogue": RELEASED, "main": STOWED}, values={"fcs/flag": flag})
    flag[0] = 1.0
    assert waits.step_bound_s(5.0) == 0.0
