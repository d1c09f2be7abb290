"""Issue 18, the mission's side: the opening model a mission flies, unopened drops counted as such, the
ballistic data under the last canopy fully open, the envelope, interval and model uncertainty in CARP and
Monte Carlo summaries."""

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
from jsbchute.cli import main
from jsbchute.coupling.drop import DROP_SOLVERS, DropResult, DropSummary, Status
from jsbchute.errors import InputError
from jsbchute.mission import carp as carp_module
from jsbchute.mission.ballistics import ballistic_entry, form_time_of_fall, full_inflation_time_s
from jsbchute.mission.carp import (
    SAMPLE_COLUMNS,
    landed,
    model_error_factor,
    model_uncertainty_note,
    run_sample,
)
from jsbchute.mission.dispersion import dispersion, mission_summary
from jsbchute.mission.results import CarpResult
from jsbchute.mission.runfolder import SAMPLE_SCHEMA
from jsbchute.mission.scenario import DEFAULT_DROP_SOLVER, fingerprint, load_scenario, parse_scenario, with_solver
from jsbchute.mission.spec import DropSpec
from jsbchute.opening.envelope import INTERVAL_QUANTILES

from tests.builders import scenario_data

ROOT = Path(__file__).resolve().parents[2]
G12 = ROOT / "examples" / "g12-a22-carp.toml"
#: Draws of the model's error whose 5th and 95th percentiles must give back the interval's within this
#: (relative; the sampling error of a 5 % quantile of 20,000 draws of this spread is about 1 %).
DRAWN_QUANTILE_TOLERANCE = 0.03
DRAWS = 20_000
#: The reefed load's RF against its descent rate at the ground (mean over the steady fall against the
#: last row: the density changes by 10 % over the 1,700 ft fallen; measured 2.4 %).
REEFED_RATE_OF_FALL = 0.04
#: The CARP form's time of fall from a 5,000 ft entry of the 20 s reefed load applied at 2,500 ft, against
#: the drop flown there (measured 4.3 %, the RF taken higher up; measured 25 % with the reefed canopy's
#: VD and TFC, the steady descent under the reefed stage taken as the stabilisation).
REEFED_FORM_TIME_OF_FALL = 0.06
#: The long reefing delay [s] and the height of the ballistic entry [ft].
REEF_DELAY_S = 20.0


def _other_solver(name):
    return next(solver for solver in DROP_SOLVERS if solver != name)


# -- 1. the opening model a mission flies ----------------------------------------------------------------------


def test_the_scenario_names_the_opening_model_and_the_fingerprint_holds_it():
    plain = parse_scenario(scenario_data())
    assert plain.solver == DEFAULT_DROP_SOLVER
    other = _other_solver(DEFAULT_DROP_SOLVER)
    chosen = parse_scenario(scenario_data(opening={"model": other}))
    assert chosen.solver == other and DropSpec.from_scenario(chosen).solver == other
    assert fingerprint(chosen) != fingerprint(plain), "another opening model is another run"
    assert with_solver(plain, other) == chosen and with_solver(plain, None) is plain


@pytest.mark.parametrize("where, make", [
    ("opening.model", lambda: parse_scenario(scenario_data(opening={"model": "pflanz"}))),
    ("--solver", lambda: with_solver(parse_scenario(scenario_data()), "ramp-ish")),
])
def test_a_model_that_flies_no_drop_is_refused_in_one_line_listing_those_that_do(where, make):
    with pytest.raises(InputError) as error:
        make()
    message = str(error.value)
    assert message.startswith(where) and "\n" not in message
    assert all(name in message for name in DROP_SOLVERS)


def test_the_cli_refuses_an_unknown_solver_with_exit_2(capsys):
    assert main(["carp", str(G12), "--solver", "nope"]) == 2
    err = capsys.readouterr().err
    assert "--solver = 'nope'" in err and len(err.strip().splitlines()) == 1


def test_the_spec_flies_its_model(tmp_path):
    spec = DropSpec.from_scenario(parse_scenario(scenario_data()))
    other = _other_solver(spec.solver)
    assert replace(spec, solver=other).drop(tmp_path).solver == other


# -- 2. unopened drops counted as such ------------------------------------------------------------------------


def _summary(status, **values):
    """A drop's summary that landed (or not) with ``status``: the mission reads only these fields."""
    fields = dict.fromkeys(DropSummary.__dataclass_fields__)
    fields.update(status=status, script="drop.xml", solver="closed", release_time_s=0.0, weight_lb=2000.0,
                  canopy={}, stages=[], landing_time_s=15.0, landing_latitude_deg=35.1, landing_longitude_deg=-79.19,
                  landing_north_ft=0.0, landing_east_ft=900.0, peak_force_lbs=3000.0, release_latitude_deg=35.1,
                  release_longitude_deg=-79.2, release_altitude_ft=1800.0,
                  detail="main at 31 % of its drag area, impact 112 ft/s")
    return DropSummary(**{**fields, **values})


def _fake_fly(statuses):
    """A DropSpec.fly giving the drops' summaries with ``statuses`` in turn."""
    turns = iter(statuses)

    def fly(spec, directory, fixed_step=False, every_step=True, pool=None):
        return DropResult(_summary(next(turns)), history={})
    return fly


@pytest.mark.parametrize("status, advice", [(Status.NOT_FULLY_OPEN, "deploy higher or sooner"),
                                            (Status.CANOPY_DID_NOT_FILL, "heavier load")])
def test_a_carp_whose_nominal_drop_does_not_open_is_refused_with_what_to_change(status, advice):
    with pytest.raises(InputError) as error:
        landed(DropResult(_summary(status), history={}), "the CARP's nominal drop 1")
    message = str(error.value)
    assert "\n" not in message and advice in message and "31 % of its drag area" in message


def test_the_carp_cli_exits_2_for_an_unopened_nominal_drop(monkeypatch, capsys):
    monkeypatch.setattr(DropSpec, "fly", _fake_fly([Status.NOT_FULLY_OPEN] * 3))
    assert main(["carp", str(G12)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "landed before its canopy fully inflated" in err


def _carp():
    return CarpResult(status="ok", release_latitude_deg=35.1, release_longitude_deg=-79.21, release_offset_along_track_ft=-1000.0,
                      release_offset_cross_track_ft=0.0, miss_distance_ft=1.0, iterations=2, miss_history_ft=[1.0],
                      time_of_fall_s=50.0, forward_throw_ft=500.0, drift_ft=800.0, drop_zone_latitude_deg=35.1,
                      drop_zone_longitude_deg=-79.2, ground_speed_fps=230.0, stick=[], snatch_time_s=1.0,
                      snatch_altitude_ft=1790.0, snatch_velocity_fps=200.0, snatch_sigma=0.95, filling_time_s=3.0,
                      peak_force_lbs=8000.0, peak_load_factor_g=4.0, descent_rate_fps=22.0, weight_lb=2000.0)


def test_unopened_samples_are_counted_under_their_status_never_ok(monkeypatch):
    scenario = load_scenario(G12)
    statuses = [Status.OK] * 4 + [Status.NOT_FULLY_OPEN] * 2 + [Status.CANOPY_DID_NOT_FILL]
    monkeypatch.setattr(DropSpec, "fly", _fake_fly(statuses))
    rows = [row for i in range(len(statuses)) for row in run_sample(scenario, _carp(), 7, i, Path("unused"))]
    assert [row["status"] for row in rows] == [s.value for s in statuses]
    unopened = rows[4]
    assert unopened["impact_east_ft"] is not None, "an unopened load still lands somewhere: its impact is kept"
    summary = dispersion(rows)
    assert summary.ok == 4 and summary.failed == 3
    assert summary.statuses == {"landed before full inflation": 2, "a canopy did not fill": 1}
    # The same counts from the run's table (as a resumed run reads them).
    table = pa.Table.from_pylist(rows, schema=SAMPLE_SCHEMA)
    assert dispersion(table).statuses == summary.statuses and dispersion(table).ok == 4


# -- 4. envelope, interval and the model's uncertainty ---------------------------------------------------------


@pytest.mark.parametrize("solver", DROP_SOLVERS)
def test_each_samples_model_error_is_drawn_once_from_the_models_interval(solver):
    first = model_error_factor(solver, 3, 11, 0)
    assert first == model_error_factor(solver, 3, 11, 0), "a resumed sample draws the same"
    assert first != model_error_factor(solver, 3, 11, 1) != model_error_factor(solver, 3, 12, 0)
    draws = np.array([model_error_factor(solver, 3, i, 0) for i in range(DRAWS)])
    expected = INTERVAL_QUANTILES[solver].peak_force
    assert np.percentile(draws, [5, 95]) == pytest.approx(expected, rel=DRAWN_QUANTILE_TOLERANCE)
    assert solver in model_uncertainty_note(solver) and "76 field drops" in model_uncertainty_note(solver)


def test_a_model_without_an_interval_draws_nothing_and_says_so():
    assert model_error_factor("instant", 0, 0, 0) is None
    assert "without the instant model's uncertainty" in model_uncertainty_note("instant")


def test_the_summarys_peak_force_percentiles_are_of_the_drawn_peaks(monkeypatch):
    scenario = load_scenario(G12)
    monkeypatch.setattr(DropSpec, "fly", _fake_fly([Status.OK] * 50))
    rows = [row for i in range(50) for row in run_sample(scenario, _carp(), 5, i, Path("unused"))]
    drawn = np.array([row["peak_force_drawn_lbs"] for row in rows])
    assert drawn == pytest.approx([3000.0 * model_error_factor("closed", 5, i, 0) for i in range(50)])
    summary = mission_summary(rows, None, (230.0, 0.0), solver="closed", uncertainty=model_uncertainty_note("closed"))
    assert summary.peak_force_percentiles_lbs["p95"] == pytest.approx(np.percentile(drawn, 95))
    assert summary.to_dict()["solver"] == "closed" and "uncertainty" in summary.to_dict()["peak_force_uncertainty"]


def test_the_carp_carries_the_nominal_drops_envelope_interval_and_warnings():
    envelope = {"mass_ratio": 8.9, "extrapolated": True, "reason": "R_m 8.9 above 3.17"}
    summary = _summary(Status.OK, stages=[{"envelope": None}, {"envelope": envelope}])
    # The fields the drop's side adds (BRIEF2): set here as it will, read by the CARP.
    for name, value in (("extrapolated", True), ("peak_force_p05_lbs", 4000.0), ("peak_force_p95_lbs", 9000.0),
                        ("filling_time_p05_s", 2.0), ("filling_time_p95_s", 6.0), ("warnings", ["extrapolated"])):
        setattr(summary, name, value)
    assessed = carp_module.opening_assessment(summary)
    assert assessed == {"solver": "closed", "extrapolated": True, "envelope": envelope, "peak_force_p05_lbs": 4000.0,
                        "peak_force_p95_lbs": 9000.0, "filling_time_p05_s": 2.0, "filling_time_p95_s": 6.0,
                        "warnings": ["extrapolated"]}
    bare = carp_module.opening_assessment(_summary(Status.OK))
    assert bare["extrapolated"] is None and bare["peak_force_p05_lbs"] is None, "not assessed is None, never False"


def test_the_sample_columns_hold_the_drawn_peak_the_flag_and_the_warnings():
    assert SAMPLE_COLUMNS[-3:] == ("peak_force_drawn_lbs", "extrapolated", "warnings")


@pytest.mark.jsbsim
def test_the_carp_and_its_json_name_the_model_flown(capsys):
    other = _other_solver(DEFAULT_DROP_SOLVER)
    assert main(["carp", str(G12), "--json", "--solver", other]) == 0
    carp = json.loads(capsys.readouterr().out)
    assert carp["solver"] == other and set(carp) >= {"extrapolated", "envelope", "peak_force_p05_lbs", "warnings"}
    assert main(["carp", str(G12)]) == 0
    assert f"opening model {DEFAULT_DROP_SOLVER}" in capsys.readouterr().out


# -- 3. ballistic data under the last canopy, after its last disreef -----------------------------------------


@pytest.fixture(scope="module")
def reefed():
    """The g11-reefed load over a drop zone at 300 ft in still air, its reef1 stage held 20 s."""
    scenario = parse_scenario(scenario_data("g11-reefed", **{"deployment.canopy": "main", "aircraft.altitude_ft": 5300.0,
                                                             "wind": {"speed_kt": 0.0, "from_deg": 0.0}}))
    spec = replace(DropSpec.from_scenario(scenario),
                   extra_properties={"parachutes/main/reef1/disreef-delay-sec": REEF_DELAY_S})
    return scenario, spec


@pytest.mark.jsbsim
def test_ballistic_data_are_taken_after_the_last_disreef(reefed, tmp_path):
    scenario, spec = reefed
    entry = ballistic_entry(scenario, 5000.0, 130.0, tmp_path / "high", spec)
    flown = replace(spec.in_still_air(), altitude_ft=5300.0).fly(tmp_path / "flown")
    disreef = flown.summary.stages[-1]
    assert disreef["stage"] == "disreefed" and disreef["snatch_time_s"] > REEF_DELAY_S, "the delay reached JSBSim"
    assert entry.time_of_fall_constant_s >= full_inflation_time_s(flown.summary) - flown.summary.release_time_s
    assert entry.rate_of_fall_fps == pytest.approx(flown.summary.descent_rate_fps, rel=REEFED_RATE_OF_FALL)
    lower = ballistic_entry(scenario, 2500.0, 130.0, tmp_path / "low", spec)
    assert form_time_of_fall(entry, 2500.0) == pytest.approx(lower.time_of_fall_s, rel=REEFED_FORM_TIME_OF_FALL)


def test_a_ballistic_row_of_an_unopened_drop_has_its_status_and_no_data(monkeypatch, tmp_path):
    scenario = load_scenario(G12)
    monkeypatch.setattr(DropSpec, "fly", _fake_fly([Status.NOT_FULLY_OPEN]))
    entry = ballistic_entry(scenario, 1500.0, 130.0, tmp_path)
    assert entry.status == "landed before full inflation" and entry.rate_of_fall_fps is None
    assert entry.time_of_fall_s == 15.0 and not math.isnan(entry.exit_time_s)
