"""Mission analysis: scenarios, the CARP, and Monte Carlo on Dask."""

import csv
import json
import math
from pathlib import Path

import pytest
from jsbchute import InputError
from jsbchute.cli import main
from jsbchute.mission.carp import find_carp, local_offset_ft, offset_position
from jsbchute.mission.montecarlo import run_montecarlo
from jsbchute.mission.scenario import load_scenario, parse_scenario

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples").glob("*.toml"))
G12 = next(p for p in EXAMPLES if p.name == "g12-a22-carp.toml")

#: The CARP must put the nominal drop within this distance of the target (the issue's figure).
CARP_TOLERANCE_FT = 5.0


def _rows(path):
    with open(path, newline="") as handle:
        return sorted(csv.DictReader(handle), key=lambda r: int(r["sample"]))


def _scenario(**changes):
    data = {
        "drop_zone": {"latitude_deg": 35.0, "longitude_deg": -79.0, "elevation_ft": 300.0},
        "aircraft": {"altitude_ft": 1800.0, "true_airspeed_kt": 130.0, "heading_deg": 90.0},
        "load": {"model": "g12-a22"},
        "deployment": {"static_line_ft": 15.0},
        "wind": {"speed_kt": 10.0, "from_deg": 270.0},
    }
    for dotted, value in changes.items():
        section, _, key = dotted.partition(".")
        if value is None:
            data[section].pop(key, None)
        else:
            data.setdefault(section, {})[key] = value
    return data


def test_there_are_two_complete_example_scenarios():
    assert len(EXAMPLES) >= 2
    for path in EXAMPLES:
        assert load_scenario(path).uncertainties


def test_local_offsets_round_trip():
    lat, lon = offset_position(35.0, -79.0, 1500.0, -2500.0)
    north, east = local_offset_ft(35.0, -79.0, lat, lon)
    assert north == pytest.approx(1500.0, abs=1e-3) and east == pytest.approx(-2500.0, abs=1e-3)


@pytest.mark.jsbsim
@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_carp_lands_the_nominal_drop_on_the_target(path):
    carp = find_carp(load_scenario(path))
    assert carp["status"] == "ok"
    assert carp["miss_distance_ft"] < CARP_TOLERANCE_FT
    # Released upwind and short of the target: the throw and the drift come back to it.
    assert carp["release_offset_along_track_ft"] < 0
    assert carp["forward_throw_ft"] > 0 and carp["drift_ft"] > 0


@pytest.mark.jsbsim
def test_carp_in_still_air_is_the_forward_throw_behind_the_target():
    scenario = parse_scenario(_scenario(**{"wind.speed_kt": 0.0}))
    carp = find_carp(scenario)
    assert carp["release_offset_along_track_ft"] == pytest.approx(-carp["forward_throw_ft"], abs=CARP_TOLERANCE_FT)
    assert abs(carp["release_offset_cross_track_ft"]) < CARP_TOLERANCE_FT


@pytest.mark.jsbsim
def test_carp_cli_json(capsys):
    assert main(["carp", str(G12), "--json"]) == 0
    carp = json.loads(capsys.readouterr().out)
    for key in ("release_latitude_deg", "release_longitude_deg", "release_offset_along_track_ft",
                "release_offset_cross_track_ft", "miss_distance_ft", "time_of_fall_s", "peak_force_lbs"):
        assert isinstance(carp[key], float), key


@pytest.mark.jsbsim
@pytest.mark.dask
@pytest.mark.slow
def test_montecarlo_same_seed_same_results_whatever_the_workers(tmp_path):
    scenario = load_scenario(G12)
    one = run_montecarlo(scenario, 12, 7, tmp_path / "one", workers=1, progress=False)
    two = run_montecarlo(scenario, 12, 7, tmp_path / "two", workers=2, progress=False)
    assert _rows(one[0]["samples"]) == _rows(two[0]["samples"])
    assert one[2]["cep_about_target_ft"] == two[2]["cep_about_target_ft"]


@pytest.mark.jsbsim
@pytest.mark.slow
def test_montecarlo_resume_runs_only_the_missing_samples(tmp_path):
    scenario = load_scenario(G12)
    full = run_montecarlo(scenario, 10, 1, tmp_path / "full", executor="loop", progress=False)[0]["samples"]
    part = tmp_path / "part"
    paths = run_montecarlo(scenario, 10, 1, part, executor="loop", progress=False)[0]
    lines = paths["samples"].read_text().splitlines()
    paths["samples"].write_text("\n".join(lines[:5]) + "\n")  # as if interrupted after 4 samples
    run_montecarlo(scenario, 10, 1, part, resume=True, executor="loop", progress=False)
    assert _rows(paths["samples"]) == _rows(full)
    with pytest.raises(InputError, match="already holds 10 samples; give --resume"):
        run_montecarlo(scenario, 10, 1, part, executor="loop", progress=False)
    with pytest.raises(InputError, match="--resume with --seed 2, but .* was run with seed 1"):
        run_montecarlo(scenario, 10, 2, part, resume=True, executor="loop", progress=False)


@pytest.mark.jsbsim
def test_failed_samples_are_recorded_and_the_run_goes_on(tmp_path):
    data = _scenario(**{"uncertainties.deploy_delay_s": {"distribution": "uniform", "low": 0.0, "high": 30.0}})
    scenario = parse_scenario(data, "late-deployments")
    _, _, result = run_montecarlo(scenario, 8, 0, tmp_path, executor="loop", progress=False)
    rows = _rows(tmp_path / "samples.csv")
    statuses = {r["status"] for r in rows}
    assert len(rows) == 8 and "landed before snatch" in statuses and "ok" in statuses
    assert result["failed"] == sum(r["status"] != "ok" for r in rows)


@pytest.mark.jsbsim
@pytest.mark.dask
@pytest.mark.slow
def test_montecarlo_cli_outputs(tmp_path, capsys):
    assert main(["montecarlo", str(G12), "--samples", "12", "--seed", "3", "--workers", "2",
                 "--output", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "CEP about the target" in out and "95% ellipse" in out
    rows = _rows(tmp_path / "samples.csv")
    for key in ("sample", "status", "impact_latitude_deg", "impact_longitude_deg", "peak_force_lbs",
                "filling_time_s", "sampled_wind_speed_kt", "sampled_cd", "snatch_velocity_fps"):
        assert rows[0][key] != "", key
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert set(summary["ellipses"]) == {"50%", "95%"}
    a50, a95 = summary["ellipses"]["50%"], summary["ellipses"]["95%"]
    # Gaussian ellipses: the 95 % one is sqrt(ln 20 / ln 2) = 2.08 times the 50 % one.
    assert a95["semi_major_ft"] / a50["semi_major_ft"] == pytest.approx(math.sqrt(math.log(20) / math.log(2)))
    kml = (tmp_path / "impacts.kml").read_text()
    assert kml.count("<Placemark>") == 2 + 12 + 2
    assert (tmp_path / "dispersion.png").stat().st_size > 20000


@pytest.mark.parametrize("changes, message", [
    ({"aircraft.heading_deg": None}, "missing key aircraft.heading_deg"),
    ({"aircraft.colour": "grey"}, "unknown key(s) aircraft.colour"),
    ({"wind.speed_kt": None, "wind.from_deg": None,
      "wind.profile": [{"altitude_ft": 1000.0, "speed_kt": 5.0, "from_deg": 0.0},
                       {"altitude_ft": 500.0, "speed_kt": 8.0, "from_deg": 0.0}]},
     "wind.profile: altitude_ft must increase strictly"),
    ({"uncertainties.cd": {"distribution": "normal", "mean": 0.75, "sd": -0.1}},
     "uncertainties.cd.sd = -0.1 is impossible"),
    ({"uncertainties.porosity": {"distribution": "uniform", "low": 0.06, "high": 0.04}},
     "uncertainties.porosity: low = 0.06 must be below high = 0.04"),
    ({"uncertainties.cd": {"distribution": "cauchy", "x": 1}}, "distribution = 'cauchy' is unknown"),
    ({"drop_zone.elevation_ft": 2000.0}, "aircraft.altitude_ft = 1800 ft is not above the drop zone"),
    ({"load.model": "nosuch"}, "load.model = 'nosuch' is not a model under aircraft/"),
    ({"deployment.delay_s": 1.0}, "deployment: give exactly one of static_line_ft and delay_s"),
    ({"aircraft.altitude_ft": 70000.0}, "aircraft.altitude_ft = 70000 ft is outside the accepted range [-1000, 60000] ft"),
    ({"aircraft.heading_deg": "east"}, "aircraft.heading_deg = 'east' must be a number"),
    ({"wind.speed_kt": None, "wind.from_deg": None,
      "wind.profile": [{"altitude_ft": 300.0, "speed_kt": 5.0, "from_deg": 0.0},
                       {"altitude_ft": 1800.0, "speed_kt": 300.0, "from_deg": 0.0}]},
     "wind.profile[1].speed_kt = 300 kt is outside the accepted range [0, 200] kt"),
])
def test_bad_scenarios(changes, message, tmp_path, capsys):
    with pytest.raises(InputError) as error:
        parse_scenario(_scenario(**changes))
    assert message in str(error.value)
    # The command line says it in one line, exit 2, before any sample runs.
    path = tmp_path / "bad.toml"
    path.write_text(_toml(_scenario(**changes)))
    assert main(["montecarlo", str(path), "--samples", "5", "--output", str(tmp_path / "out")]) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "out" / "samples.csv").exists()


def _toml(data):
    def value(v):
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, dict):
            return "{ " + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + " }"
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return repr(v)

    return "\n".join(f"[{section}]\n" + "\n".join(f"{k} = {value(v)}" for k, v in table.items())
                     for section, table in data.items()) + "\n"


def test_unreadable_scenario(capsys, tmp_path):
    assert main(["carp", str(tmp_path / "none.toml")]) == 2
    assert "cannot read scenario" in capsys.readouterr().err
    broken = tmp_path / "broken.toml"
    broken.write_text("[drop_zone\n")
    assert main(["carp", str(broken)]) == 2
    assert "is not valid TOML" in capsys.readouterr().err


@pytest.mark.dask
@pytest.mark.slow
def test_unreachable_scheduler(capsys, tmp_path):
    status = main(["montecarlo", str(G12), "--samples", "2", "--scheduler", "tcp://127.0.0.1:9",
                   "--output", str(tmp_path)])
    assert status == 2 and "cannot reach the Dask scheduler tcp://127.0.0.1:9" in capsys.readouterr().err
