"""Missions as planners fly them: a sounding's wind and air, sticks of loads, the drop zone's release window,
and the ballistic data of the CARP form."""

import itertools
import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from jsbchute.cli import main
from jsbchute.mission.ballistics import ballistic_entry, form_forward_travel, form_time_of_fall
from jsbchute.mission.carp import find_carp, ground_velocity_fps, run_sample
from jsbchute.mission.dispersion import DropZone, impact_arrays, inside_intervals, mission_summary
from jsbchute.mission.geodesy import offset_position
from jsbchute.mission.montecarlo import run_montecarlo
from jsbchute.mission.results import BallisticEntry
from jsbchute.mission.runfolder import finished_samples
from jsbchute.mission.scenario import load_scenario, parse_scenario
from jsbchute.mission.spec import DropSpec
from jsbchute.physics.atmosphere import SEA_LEVEL_DENSITY

from tests.builders import SCENARIO, scenario_data

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
LINDENBERG = EXAMPLES / "lindenberg-sounding-stick.toml"
G12 = EXAMPLES / "g12-a22-carp.toml"
#: JSBSim's density against the sounding's at every history row: the issue asks for 1 %; measured
#: 4.4e-4 with the air written every 30 ft of descent at most (in the descent on its 1 s rows), JSBSim's own
#: lapse rates carrying it in between (1.7e-4 at writes every 0.5 s; 4e-5 of it the two gas constants,
#: JSBSim's 1716.56 and ours 1716.49 ft lbf / (slug R)).
DENSITY_REQUIRED = 0.01
DENSITY_MEASURED = 5e-4
#: A sounding of the standard atmosphere's temperature and pressure moves the CARP's drift by this
#: at most [ft] (measured 0.003 ft: the log-pressure interpolation between its 500 ft levels, carried
#: up to 30 ft between writes by JSBSim's lapse rates).
STANDARD_SOUNDING_DRIFT_FT = 0.01
#: Identical loads of a still-air stick land one ground speed x interval apart within this [ft]
#: (measured 0.003 ft: their snatch states are the same; what is left is the ellipsoid's curvature).
STICK_SPACING_FT = 0.05
#: The CARP form's time of fall against the CARP's drop (measured 0.53 %: the ballistic data are
#: still-air drops at 1,000 and 2,500 ft, interpolated to 1,500 ft, the CARP's drop flies the wind,
#: which changes its speed through the air at snatch and its opening), and its forward travel
#: against the CARP's still-air throw (measured 0.23 %: the load lands swinging under its canopies, its place
#: off the canopies' by up to L sin(swing), a foot or two, which does not grow with the height as the form takes).
FORM_TIME_OF_FALL = 0.01
FORM_FORWARD_TRAVEL = 0.005
#: The steady rate of fall in the sounding's air against the standard's, over sqrt(rho_standard / rho) at
#: the last row: that row is within 0.2 g of steady, not exactly steady (measured 9e-5).
STEADY_DESCENT = 1e-3
#: A release s seconds late lands s x the ground velocity further on within this [ft] (measured
#: 0.01 ft; turbulence is seeded, the wind the same at every point of the plane).
SHIFTED_IMPACT_FT = 0.5


def _scenario(tmp_path, wind, **sections):
    return parse_scenario(scenario_data(wind=wind, **sections), str(tmp_path / "scenario.toml"))


def _standard_sounding(path, altitudes_ft):
    """A CSV sounding of a constant wind and the 1976 standard atmosphere's temperature and pressure."""
    lines = ["altitude_ft,speed_kt,from_deg,temperature_R,pressure_psf"]
    for altitude in altitudes_ft:
        geopotential = altitude * 20855531.5 / (20855531.5 + altitude)
        temperature = 518.67 - 0.00356616 * geopotential
        lines.append(f"{altitude},12,250,{temperature!r},{2116.228 * (temperature / 518.67) ** 5.25588!r}")
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.jsbsim
def test_a_constant_wind_sounding_drifts_as_the_constant_wind(tmp_path):
    (tmp_path / "wind.csv").write_text("altitude_ft,speed_kt,from_deg\n0,12,250\n3000,12,250\n")
    _standard_sounding(tmp_path / "standard.csv", range(0, 3001, 500))
    constant = find_carp(_scenario(tmp_path, {"speed_kt": 12.0, "from_deg": 250.0}))
    wind_only = find_carp(_scenario(tmp_path, {"sounding": "wind.csv"}))
    standard = find_carp(_scenario(tmp_path, {"sounding": "standard.csv"}))
    # A sounding without temperature and pressure flies the standard atmosphere: the very same drops.
    assert wind_only.drift_ft == constant.drift_ft
    assert wind_only.time_of_fall_s == constant.time_of_fall_s
    assert standard.drift_ft == pytest.approx(constant.drift_ft, abs=STANDARD_SOUNDING_DRIFT_FT)


@pytest.mark.jsbsim
def test_the_soundings_density_reaches_jsbsim(tmp_path):
    scenario = load_scenario(LINDENBERG)
    sounded = DropSpec.from_scenario(scenario).fly(tmp_path / "a")
    history, summary = sounded.history, sounded.summary
    # sigma is over the standard sea-level density: rho = sigma rho_0 at every row, release to landing.
    wanted = np.array([scenario.air.density(h) for h in history["altitude_ft"]])
    error = np.abs(history["sigma"] * SEA_LEVEL_DENSITY / wanted - 1)
    # From the release down to the landing (the row of the load's centre of gravity, a few feet up).
    assert history["altitude_ft"].max() >= scenario.altitude_ft - 1 and history["altitude_ft"].min() <= \
        scenario.dz_elevation_ft + 5
    assert error.max() < DENSITY_REQUIRED and error.max() < DENSITY_MEASURED
    # The opening model's sigma at snatch is the sounding's.
    assert summary.snatch_sigma * SEA_LEVEL_DENSITY == pytest.approx(
        scenario.air.density(summary.snatch_altitude_ft), rel=DENSITY_MEASURED)
    # And the descent is the thinner air's: the steady rate of fall goes as 1 / sqrt(rho).
    standard = replace(DropSpec.from_scenario(scenario), air=None).fly(tmp_path / "b")

    def last_density(drop):
        return drop.history["sigma"][np.flatnonzero(drop.history["phase"] == "descending")[-1]]

    assert summary.descent_rate_fps / standard.summary.descent_rate_fps == pytest.approx(
        math.sqrt(last_density(standard) / last_density(sounded)), rel=STEADY_DESCENT)


@pytest.mark.jsbsim
def test_a_stick_lands_one_ground_speed_times_the_interval_apart_in_still_air(tmp_path):
    scenario = _scenario(tmp_path, {"speed_kt": 0.0}, stick={"loads": 3, "interval_s": 1.0})
    carp = find_carp(scenario)
    velocity = ground_velocity_fps(scenario)
    stick = carp.stick
    assert [load.exit_time_s for load in stick] == [0.0, 1.0, 2.0]
    for before, after in itertools.pairwise(stick):
        assert after.impact_north_ft - before.impact_north_ft == pytest.approx(velocity[0], abs=STICK_SPACING_FT)
        assert after.impact_east_ft - before.impact_east_ft == pytest.approx(velocity[1], abs=STICK_SPACING_FT)
    # The centre load lands on the drop zone; the CARP is the first load's release.
    assert math.hypot(stick[1].impact_north_ft, stick[1].impact_east_ft) <= 5.0
    assert (carp.release_latitude_deg, carp.release_longitude_deg) == (
        stick[0].release_latitude_deg, stick[0].release_longitude_deg)


@pytest.mark.jsbsim
def test_the_carp_forms_arithmetic_reproduces_the_simulated_carp(tmp_path):
    scenario = load_scenario(G12)
    carp = find_carp(scenario)
    low, high = (ballistic_entry(scenario, height, 130.0, tmp_path / "drop") for height in (1000.0, 2500.0))
    height = scenario.altitude_ft - scenario.dz_elevation_ft
    share = (height - low.height_ft) / (high.height_ft - low.height_ft)
    entry = BallisticEntry(**{key: value + share * (getattr(high, key) - value) for key, value in low.to_dict().items()
                              if key != "status"})
    assert form_time_of_fall(entry, height) == pytest.approx(carp.time_of_fall_s, rel=FORM_TIME_OF_FALL)
    # The forward throw is the still-air drop's: its ground speed is the true airspeed.
    assert form_forward_travel(entry, scenario.true_airspeed_fps) == pytest.approx(carp.forward_throw_ft,
                                                                                    rel=FORM_FORWARD_TRAVEL)
    # Where they come from: VD and TFC the fall to the steady descent, DQ the throw at the ground speed.
    assert 0 < low.vertical_distance_ft < 500 and 0 < low.time_of_fall_constant_s < 15
    assert low.deceleration_quotient_s * scenario.true_airspeed_fps == pytest.approx(low.forward_travel_ft)


@pytest.mark.jsbsim
def test_ballistics_cli_writes_the_table(tmp_path, capsys):
    assert main(["ballistics", str(G12), "--heights", "1000,1500", "--airspeeds", "130",
                 "--output", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "TFC" in out and "DQ" in out
    lines = (tmp_path / "ballistics.csv").read_text().splitlines()
    assert lines[0].startswith("height_ft,true_airspeed_kt,rate_of_fall_fps,vertical_distance_ft") and len(lines) == 3


@pytest.mark.parametrize("arguments, message", [
    (["--heights", "1000,,2000"], "--heights = '1000,,2000' has an empty item"),
    (["--airspeeds", "900"], "true airspeed = 900 kt is outside the accepted range"),
    (["--heights", "20"], "height above the drop zone = 20 ft is outside the accepted range"),
])
def test_ballistics_bounds_are_refused_before_anything_runs(arguments, message, tmp_path, capsys):
    assert main(["ballistics", str(G12), *arguments, "--output", str(tmp_path)]) == 2
    assert message in capsys.readouterr().err


def test_a_release_above_the_soundings_top_is_refused(tmp_path, capsys):
    text = LINDENBERG.read_text().replace("altitude_ft = 1867.5", "altitude_ft = 6000.0")
    path = tmp_path / "high.toml"
    path.write_text(text.replace('"soundings/', f'"{EXAMPLES}/soundings/'))
    assert main(["carp", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.endswith("line 19: its top level is at 4882 ft, below the release at aircraft.altitude_ft = 6000 ft; "
                        "give a sounding that reaches the release altitude")
    assert len(err.splitlines()) == 1 and "Traceback" not in err


def test_a_bad_sounding_is_one_line_and_exit_2(tmp_path, capsys):
    (tmp_path / "bad.csv").write_text("altitude_ft,speed_kt,from_deg\n300,10,270\n200,12,270\n")
    path = tmp_path / "scenario.toml"
    path.write_text(LINDENBERG.read_text().replace("soundings/lindenberg-10393-2018-07-28-12z.txt", "bad.csv"))
    assert main(["carp", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f"jsbchute carp: error: sounding {tmp_path / 'bad.csv'} line 3: the height 200 ft is not above "
                   "line 2's 300 ft; levels must be listed upwards with increasing heights (wind levels)")


@pytest.mark.parametrize("changes, message", [
    ({"stick": {"loads": 3}}, "stick: give interval_s"),
    ({"stick": {"loads": 2.5, "interval_s": 1.0}}, "stick.loads = 2.5 must be a whole number from 1 to 40"),
    ({"stick": {"loads": 100, "interval_s": 1.0}}, "stick.loads = 100 is outside the accepted range [1, 40]"),
    ({"drop_zone": {**SCENARIO["drop_zone"], "length_ft": 1000.0}}, "takes both length_ft and width_ft"),
    ({"drop_zone": {**SCENARIO["drop_zone"], "radius_ft": 500.0, "length_ft": 1000.0, "width_ft": 500.0}},
     "give either length_ft and width_ft (a rectangle) or radius_ft"),
    ({"drop_zone": {**SCENARIO["drop_zone"], "radius_ft": -5.0}}, "drop_zone.radius_ft = -5 ft is outside"),
    ({"wind": {"sounding": "x.txt", "speed_kt": 5.0}}, "wind: give either sounding or speed_kt, not both"),
    ({"wind": {"sounding": ""}}, "wind.sounding = '': give the path of a sounding file"),
    ({"stick": {"loads": 2, "interval_s": 0.2},
      "uncertainties": {"exit_interval_s": {"distribution": "uniform", "low": -0.5, "high": 0.5}}},
     "uncertainties.exit_interval_s reaches -0.5 s, more than stick.interval_s = 0.2 s"),
])
def test_bad_stick_drop_zone_and_sounding_keys(changes, message, tmp_path):
    from jsbchute import InputError

    data = scenario_data(**{"wind": {"speed_kt": 5.0, "from_deg": 270.0}, **changes})
    with pytest.raises(InputError) as error:
        parse_scenario(data, str(tmp_path / "s.toml"))
    assert message in str(error.value)


@pytest.mark.jsbsim
def test_impacts_shift_exactly_with_the_release_time(tmp_path):
    """The release window's premise: released s seconds late, a drop lands s x the ground velocity further on.

    In still air, as the issue puts it: in turbulence the load's attitude (a box
    free to tumble: nothing in the model damps it) makes the trajectory sensitive
    to the least change, such as the planet rotation's inertial force at a latitude
    500 ft away, and the impacts of one turbulence seed shift by some 5 ft more.
    """
    scenario = replace(load_scenario(LINDENBERG), turbulence="none")
    carp = find_carp(scenario)
    velocity = ground_velocity_fps(scenario)
    shift = 2.5
    late = replace(carp, **dict(zip(("release_latitude_deg", "release_longitude_deg"), _moved(carp, velocity, shift))))
    on_time, shifted = (run_sample(scenario, c, 7, 0, tmp_path / "drop") for c in (carp, late))
    for a, b in zip(on_time, shifted):
        assert b["impact_north_ft"] - a["impact_north_ft"] == pytest.approx(velocity[0] * shift, abs=SHIFTED_IMPACT_FT)
        assert b["impact_east_ft"] - a["impact_east_ft"] == pytest.approx(velocity[1] * shift, abs=SHIFTED_IMPACT_FT)


def _moved(carp, velocity, seconds):
    return offset_position(carp.release_latitude_deg, carp.release_longitude_deg, velocity[0] * seconds,
                           velocity[1] * seconds)


@pytest.mark.jsbsim
def test_a_sticks_monte_carlo_reports_each_load_and_the_window(tmp_path):
    scenario = load_scenario(LINDENBERG)
    _, carp, result = run_montecarlo(scenario, 8, 5, tmp_path, executor="loop", progress=False)
    table = finished_samples(tmp_path, 8)
    assert table.num_rows == 8 * 3 and sorted(set(table["load"].to_pylist())) == [1, 2, 3]
    assert len(carp.stick) == 3 and len(result.per_load) == 3
    assert set(result.to_dict()["inside_probability"]) == {"loads", "stick"} and len(result.inside_probability.loads) == 3
    window = result.release_window_s
    assert window.early < 0 < window.late
    # The window of smaller drop zones, from the same drops: it shrinks as the drop zone does.
    velocity = ground_velocity_fps(scenario)

    def sampled(speed_change_kt, direction_change_deg):
        # Each sample's aircraft flies in the sample's wind: a late green light moves its loads at that velocity.
        return ground_velocity_fps(scenario, speed_change_kt * scenario.knot_fps, direction_change_deg)

    windows = []
    for scale in (1.0, 0.85, 0.7):
        zone = DropZone(scenario.dz_length_ft * scale, scenario.dz_width_ft * scale, scenario.heading_deg)
        windows.append(mission_summary(table, zone, velocity, 3, sample_velocity=sampled).release_window_s)
    assert windows[0] == window
    for big, small in itertools.pairwise(windows):
        assert big.early < small.early < 0 < small.late < big.late
    # Each window's edge is where a drop leaves the drop zone.
    impacts = impact_arrays(table)
    own = [sampled(row["sampled_wind_speed_kt"], row["sampled_wind_direction_deg"])
           for row in table.to_pylist() if row["status"] == "ok"]
    low, high = inside_intervals(DropZone(scenario.dz_length_ft, scenario.dz_width_ft, scenario.heading_deg),
                                 impacts.north_ft, impacts.east_ft, tuple(np.array(v) for v in zip(*own)))
    assert window.late in high and window.early in low
    for key in ("impact_north_ft", "impact_east_ft"):
        assert np.isfinite(table[key].to_numpy()).all()


@pytest.mark.jsbsim
@pytest.mark.dask
@pytest.mark.slow
def test_a_sticks_monte_carlo_outputs(tmp_path, capsys):
    assert main(["montecarlo", str(LINDENBERG), "--samples", "4", "--seed", "2", "--workers", "2",
                 "--output", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "inside the drop zone" in out and "release window" in out and "load 2:" in out
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert {"inside_probability", "release_window_s", "release_window_ft", "per_load"} <= set(summary)
    assert {"release_latitude_deg", "release_longitude_deg", "impact_latitude_deg",
            "impact_longitude_deg"} <= set(summary["carp"]["stick"][0])
    kml = (tmp_path / "impacts.kml").read_text()
    for name in ("drop zone", "computed air release point", "release window start", "release window end",
                 "50% dispersion ellipse", "95% dispersion ellipse", "sample 3, load 3"):  # loads from 1 in the KML
        assert f"<name>{name}" in kml, name
    assert (tmp_path / "dispersion.png").stat().st_size > 20000


@pytest.mark.jsbsim
def test_a_drop_with_air_and_no_wind_flies_the_air_too(tmp_path):
    """Drop(air=...) without a wind: the air is still written as the load descends."""
    from jsbchute.coupling.drop import Drop

    scenario = load_scenario(LINDENBERG)
    result = Drop.from_options("g12-a22", scenario.altitude_ft, scenario.true_airspeed_fps, 300.0,
                               deploy_delay_s=0.0, static_line_ft=15.0, ground_elevation_ft=scenario.dz_elevation_ft,
                               directory=tmp_path, air=scenario.air.at).run()
    wanted = np.array([scenario.air.density(h) for h in result.history["altitude_ft"]])
    assert np.abs(result.history["sigma"] * SEA_LEVEL_DENSITY / wanted - 1).max() < DENSITY_MEASURED


def test_the_fingerprint_follows_the_soundings_values(tmp_path):
    from jsbchute.mission.scenario import fingerprint

    (tmp_path / "soundings").mkdir()
    text = (EXAMPLES / "soundings" / "lindenberg-10393-2018-07-28-12z.txt").read_text()
    (tmp_path / "soundings" / "lindenberg-10393-2018-07-28-12z.txt").write_text(text)
    (tmp_path / "s.toml").write_text(LINDENBERG.read_text())
    before = fingerprint(load_scenario(tmp_path / "s.toml"))
    assert before == fingerprint(load_scenario(LINDENBERG))
    # One temperature changed by a tenth of a degree.
    (tmp_path / "soundings" / "lindenberg-10393-2018-07-28-12z.txt").write_text(
        text.replace("  977.0    283   25.6", "  977.0    283   25.7"))
    assert fingerprint(load_scenario(tmp_path / "s.toml")) != before


@pytest.mark.jsbsim
def test_a_stick_run_cut_within_a_sample_resumes_only_its_missing_loads(tmp_path):
    scenario = load_scenario(LINDENBERG)
    reference, cut = tmp_path / "reference", tmp_path / "cut"
    run_montecarlo(scenario, 3, 9, reference, executor="loop", progress=False)
    run_montecarlo(scenario, 3, 9, cut, executor="loop", progress=False)
    samples = cut / "samples.csv"
    lines = samples.read_bytes().splitlines(keepends=True)
    # Sample 2's last load lost, and its load 1 torn half-way, as by a kill within a chunk.
    samples.write_bytes(b"".join(lines[:-2]) + lines[-2][: len(lines[-2]) // 2])
    run_montecarlo(scenario, 3, 9, cut, resume=True, executor="loop", progress=False)
    assert finished_samples(cut, 3).to_pylist() == finished_samples(reference, 3).to_pylist()
