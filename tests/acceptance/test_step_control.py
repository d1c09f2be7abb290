"""The default step control against the fixed step, the reference (issue 11's accuracy targets).

Every run script in scripts/ is flown both ways; the settled descent's longer step
must change the landing point by at most 2 ft, the landing time by at most 0.1 s,
and every opening's peak force by at most 0.5 %.
"""

import itertools
import math

import pytest
from jsbchute import Drop
from jsbchute.coupling.scripts import jsbsim_root

from tests.builders import write_run_script

pytestmark = pytest.mark.jsbsim

#: The issue's targets, default step control against --fixed-step.
LANDING_POINT_FT = 2.0
LANDING_TIME_S = 0.1
PEAK_FORCE = 0.005

SCRIPTS = sorted((jsbsim_root() / "scripts").glob("*.xml"))


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda path: path.stem)
def test_the_default_step_lands_where_the_fixed_step_does(script):
    _lands_as_the_fixed_step(lambda fixed_step: Drop(script, fixed_step=fixed_step))


#: A G-11 under a light load (the model's 3,200 lb less this ballast [lb]), released level with its main
#: deployed half a second later (Drop.from_options' arguments): openings the scripts do not fly.
LIGHT_G11 = {"model": "g11-reefed", "deploy_delay_s": 0.5, "canopy": "main"}
BALLAST = "inertia/pointmass-weight-lbs[1]"


def _light_g11(ballast_lb, altitude_ft, velocity_fps):
    return lambda fixed_step: Drop.from_options(altitude_ft=altitude_ft, velocity_fps=velocity_fps,
                                                properties={BALLAST: ballast_lb}, fixed_step=fixed_step, **LIGHT_G11)


def _main_then_drogue(tmp_path):
    """The a22-halo main deployed at 1 s, its drogue at 2.3 s: the drogue's lines pay out during the main's fill."""
    script = write_run_script(tmp_path / "main-then-drogue.xml", "a22-halo", [
        ("main", "simulation/sim-time-sec ge 1.0", {"parachutes/main/deploy-cmd": 1}),
        ("drogue", "simulation/sim-time-sec ge 2.3", {"parachutes/drogue/deploy-cmd": 1})],
        initialize="release-18000ft-250fps", end_s=900)
    return lambda fixed_step: Drop(script, root=jsbsim_root(), fixed_step=fixed_step)


@pytest.mark.parametrize("case", ["lands while its main disreefs", "a 21 s disreefed fill", "a drogue deploying"])
def test_openings_the_scripts_do_not_fly_land_where_the_fixed_step_does(case, tmp_path):
    """An inflation's t_f / 100 steps, longer than the script's, near the ground, over a slow fill, beside lines
    paying out (measured: 0.009 s, 0.02 s and 0.026 s; peaks within 0.24 % and 0.22 %)."""
    drop = {"lands while its main disreefs": _light_g11(-2800.0, 290.0, 150.0),
            "a 21 s disreefed fill": _light_g11(-3100.0, 3000.0, 250.0),
            "a drogue deploying": _main_then_drogue(tmp_path)}[case]
    _lands_as_the_fixed_step(drop)


def _lands_as_the_fixed_step(drop):
    """``drop(fixed_step)``'s default step against its fixed step: the landing, the stages and their peaks."""
    fixed, default = (drop(fixed_step).run().summary for fixed_step in (True, False))
    assert default.status == fixed.status
    miss = math.hypot(default.landing_north_ft - fixed.landing_north_ft, default.landing_east_ft - fixed.landing_east_ft)
    assert miss < LANDING_POINT_FT, f"lands {miss:.2f} ft from the fixed step's landing point"
    assert abs(default.landing_time_s - fixed.landing_time_s) < LANDING_TIME_S
    assert [(s["name"], s["stage"]) for s in default.stages] == [(s["name"], s["stage"]) for s in fixed.stages]
    for ours, reference in zip(default.stages, fixed.stages):
        change = ours["peak_force_lbs"] / reference["peak_force_lbs"] - 1
        assert abs(change) < PEAK_FORCE, f"{ours['name']} {ours['stage']}: peak {100 * change:+.3f} %"


EXAMPLES = sorted((jsbsim_root() / "examples").glob("*.toml"))


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda path: path.stem)
def test_the_default_step_finds_the_fixed_steps_carp(example):
    """Every example scenario's CARP: the release point, the time of fall and the peak, both ways."""
    from jsbchute.mission.carp import find_carp
    from jsbchute.mission.geodesy import local_offset_ft
    from jsbchute.mission.scenario import load_scenario

    scenario = load_scenario(example)
    fixed, default = (find_carp(scenario, fixed_step=fixed_step) for fixed_step in (True, False))
    assert fixed.status == default.status == "ok"
    north, east = local_offset_ft(fixed.release_latitude_deg, fixed.release_longitude_deg,
                                  default.release_latitude_deg, default.release_longitude_deg)
    assert math.hypot(north, east) < LANDING_POINT_FT, f"the release points are {math.hypot(north, east):.2f} ft apart"
    assert abs(default.time_of_fall_s - fixed.time_of_fall_s) < LANDING_TIME_S
    assert abs(default.peak_force_lbs / fixed.peak_force_lbs - 1) < PEAK_FORCE


#: A drop kept for its summary (every_step=False: the opening flown in chunks, JSBSim tracking the riser
#: force's peak) against every step recorded in Python: the same peaks to rounding (measured: identical, but
#: for 1e-11 on a22-halo's main, whose drogue settles a few steps apart) and the same landing within this [s]
#: (measured: 0.0081 s at most, on g12-a22: coasting, the settling is checked every 0.05 s at the script's
#: step and every 5 steps at a fitted one, instead of every step, and the descent's steps start from there).
SUMMARY_PEAK = 1e-9
SUMMARY_LANDING_TIME_S = 0.02
#: a22-halo's main is deployed by its script's height after the drogue's descent, flown at fitted steps with the
#: main stowed (coupling/waits.py) from where each drop's drogue settled, a few steps apart: the two reach the
#: main's height at states a little apart, and its peak and its time differ by this (measured 4.0e-9 and 3.9e-9 s).
SUMMARY_PEAK_AFTER_A_STOWED_DESCENT = 1e-8


@pytest.mark.parametrize("script", ["scripts/g12-a22-static-line.xml", "scripts/g11-reefed-static-line.xml",
                                    "scripts/a22-halo-18000ft.xml", "scripts/demo.xml"])
def test_a_drop_kept_for_its_summary_has_every_steps_peaks(script):
    recorded, summary = (Drop(script).run(every_step=every_step).summary for every_step in (True, False))
    for ours, reference in zip(summary.stages, recorded.stages):
        after_stowed_descent = "a22-halo" in script and ours["name"] == "main"
        assert ours["peak_force_lbs"] == pytest.approx(reference["peak_force_lbs"], rel=(
            SUMMARY_PEAK_AFTER_A_STOWED_DESCENT if after_stowed_descent else SUMMARY_PEAK))
        assert ours["peak_time_s"] == pytest.approx(reference["peak_time_s"], abs=(
            SUMMARY_PEAK_AFTER_A_STOWED_DESCENT if after_stowed_descent else 1e-9))
    # The drop's peak is its largest stage's (a22-halo's main's).
    assert summary.peak_force_lbs == max(stage["peak_force_lbs"] for stage in summary.stages)
    assert abs(summary.landing_time_s - recorded.landing_time_s) < SUMMARY_LANDING_TIME_S


#: In turbulence the default step flies another realisation of JSBSim's Dryden turbulence than the fixed
#: step does (its filters are stepped at the longer step in the descent), so single drops differ; their
#: dispersion must not. Over this many samples of the G-12/A-22 example's Monte Carlo inputs, the means of
#: the time of fall and of the impact point agree within this many standard errors of their difference,
#: and the standard deviations within this ratio (measured on 150 samples of another seed's run: means within 0.6 standard
#: errors, standard deviations within 3 %).
TURBULENT_SAMPLES = 100
MEANS_WITHIN_STANDARD_ERRORS = 3.0
SPREAD_RATIO = 1.25


def test_in_turbulence_the_default_step_disperses_as_the_fixed_step_does(tmp_path):
    import numpy as np
    from jsbchute.mission.carp import find_carp
    from jsbchute.mission.scenario import load_scenario
    from jsbchute.mission.spec import DropSpec, SampledInputs

    scenario = load_scenario(jsbsim_root() / "examples" / "g12-a22-carp.toml")
    carp = find_carp(scenario)
    flown = {True: [], False: []}
    at_the_carp = DropSpec.from_scenario(scenario).released_at(*carp.release_point)
    for index in range(TURBULENT_SAMPLES):
        sample = SampledInputs.draw(scenario, 7, index).applied_to(at_the_carp, scenario.wind, scenario.knot_fps)
        for fixed_step, drops in flown.items():
            summary = sample.fly(tmp_path / "drop", fixed_step=fixed_step, every_step=False).summary
            drops.append((summary.landing_time_s, summary.landing_north_ft, summary.landing_east_ft))
    fixed, default = np.array(flown[True]), np.array(flown[False])
    standard_error = np.sqrt((fixed.var(0, ddof=1) + default.var(0, ddof=1)) / TURBULENT_SAMPLES)
    for k, name in enumerate(("time of fall [s]", "impact north [ft]", "impact east [ft]")):
        difference = default[:, k].mean() - fixed[:, k].mean()
        assert abs(difference) < MEANS_WITHIN_STANDARD_ERRORS * standard_error[k], (
            f"{name}: the means differ by {difference:.2f}, {abs(difference) / standard_error[k]:.1f} standard errors")
        ratio = default[:, k].std(ddof=1) / fixed[:, k].std(ddof=1)
        assert 1 / SPREAD_RATIO < ratio < SPREAD_RATIO, f"{name}: the standard deviations differ by a ratio {ratio:.2f}"


#: A stage's cutters fire at the snatch plus their delay, to rounding [s], whatever the step and the
#: wind updates around them (some delays once hung the fixed step's loop, others came a step late).
DISREEF_TIME_S = 1e-9
KNOT_FPS = 1.68781


@pytest.mark.parametrize("fixed_step", [True, False], ids=["fixed", "default"])
@pytest.mark.parametrize("delay_s", [10.0, 10.37, 12.123])
def test_a_disreef_comes_at_its_time(fixed_step, delay_s):
    import signal

    def hung(*_):
        raise TimeoutError("the drop did not end within 60 s")

    def wind(altitude_ft):
        return -(8 + 27 * min(max(altitude_ft, 0.0), 3000.0) / 3000.0) * KNOT_FPS, 0.0

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(60)
    try:
        result = Drop.from_options("g11-reefed", 3000.0, 200.0, canopy="main", fixed_step=fixed_step, wind=wind,
                                   properties={"parachutes/main/reef1/disreef-delay-sec": delay_s}).run()
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    reefed, disreefed = result.summary.stages
    assert result.status.value == "ok" and disreefed["stage"] == "disreefed"
    assert disreefed["snatch_time_s"] == pytest.approx(reefed["snatch_time_s"] + delay_s, abs=DISREEF_TIME_S)


#: The settling after g12-a22's fill, at the descent's fitted step: in at most this share of the script's steps
#: (measured: 53 rows over 1.76 s, against 219 at the script's step), its steps up to the pendulum's bound
#: (measured 0.093 s; the script's is 1/120 s).
SETTLING_STEP_SHARE = 0.35
SETTLING_LONGEST_STEP_S = 0.05


def _settling_steps(result):
    """The steps [s] of each stretch of a drop's history (every step recorded) labelled settling."""
    import numpy as np

    time, settling = result.history["time_s"], np.flatnonzero(result.history["phase"] == "settling")
    return [np.diff(time[stretch]) for stretch in np.split(settling, np.flatnonzero(np.diff(settling) > 1) + 1)]


def test_the_settling_after_a_fill_is_flown_at_the_fitted_step_the_fixed_step_at_the_scripts():
    script = "scripts/g12-a22-static-line.xml"
    (fitted,), (fixed,) = (_settling_steps(Drop(script, fixed_step=fixed_step).run()) for fixed_step in (False, True))
    assert len(fitted) < SETTLING_STEP_SHARE * len(fixed)
    assert fitted.max() > SETTLING_LONGEST_STEP_S
    assert fixed.max() == pytest.approx(1 / 120, rel=1e-4)


def test_a_reefed_stage_settles_at_the_scripts_step_until_its_cutters_fire():
    """Its state at the cutters sets the disreefed opening: flown as the fixed step flies it."""
    reefed, *_ = _settling_steps(Drop("scripts/g11-reefed-static-line.xml").run())
    assert len(reefed) > 100 and reefed.max() == pytest.approx(1 / 120, rel=1e-4)


def test_a_drogue_cut_away_over_a_stowed_main_leaves_its_height_deployment_at_the_fixed_steps_step(tmp_path):
    """The drogue released at 3,000 ft, the main deployed at 2,500 ft: the free fall between flown at fitted
    steps after the release's few script steps (stepped at once at 0.05 s, the main came a script step late and
    its peak 0.22 % low; measured now: the same step, the peak 0.03 % low)."""
    script = write_run_script(tmp_path / "cut-then-main.xml", "a22-halo", [
        ("static line", "parachutes/aircraft-distance-ft ge 15.0", {"parachutes/drogue/deploy-cmd": 1}),
        ("cut away", "position/h-agl-ft le 3000", {"parachutes/drogue/release-cmd": 1}),
        ("main", "position/h-agl-ft le 2500", {"parachutes/main/deploy-cmd": 1})],
        initialize="release-18000ft-250fps", end_s=900)
    fixed, default = (Drop(script, root=jsbsim_root(), fixed_step=fixed_step).run(every_step=False).summary
                      for fixed_step in (True, False))
    snatch = [{stage["name"]: stage["snatch_time_s"] for stage in s.stages}["main"] for s in (fixed, default)]
    assert snatch[1] == pytest.approx(snatch[0], abs=1e-9), f"the main snatched {snatch[1] - snatch[0]:+.4f} s late"
    _lands_as_the_fixed_step(lambda fixed_step: Drop(script, root=jsbsim_root(), fixed_step=fixed_step))


#: The ground approach of g12-a22 (the last 0.6 s before the lowest contact reaches the ground): at most this
#: many steps (measured 12: 0.2, 0.13, 0.089, 0.059, 0.040, 0.026, 0.018 s, then the script's; the script's step
#: over the last 0.5 s took some 60), the last ones the script's, and no step of a few microseconds in the
#: descent (two stops of a stretch a hair apart once made one, 4e-5 s, before a step of 0.2 s).
APPROACH_STEPS = 16
SHORTEST_DESCENT_STEP_S = 1e-3


def test_the_ground_approach_shrinks_the_step_to_the_scripts(monkeypatch):
    import jsbsim

    steps = []

    class Traced(jsbsim.FGFDMExec):
        def run(self):
            steps.append((self.get_sim_time(), self.get_delta_t()))
            return super().run()

    monkeypatch.setattr(jsbsim, "FGFDMExec", Traced)
    summary = Drop("scripts/g12-a22-static-line.xml").run(every_step=False).summary
    script_dt = steps[0][1]
    approach = [dt for time, dt in steps if time > summary.landing_time_s - 0.6]
    assert len(approach) <= APPROACH_STEPS, f"{len(approach)} steps in the ground approach"
    assert approach[-2:] == [script_dt, script_dt]
    assert all(later <= earlier + 1e-12 for earlier, later in itertools.pairwise(approach))
    descent = [dt for time, dt in steps if summary.snatch_time_s + summary.filling_time_s + 2.0 < time]
    assert min(descent) > SHORTEST_DESCENT_STEP_S
