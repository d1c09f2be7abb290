"""Drops through JSBSim: every run script, the outputs, and what goes wrong."""

import json
import re
import shutil
from pathlib import Path

import pytest
from jsbchute import Drop, DropError, InputError, write_outputs
from jsbchute.cli import main
from jsbchute.coupling.drop import HISTORY_COLUMNS
from jsbchute.coupling.scripts import drop_script, jsbsim_root, release_initialization

from tests.builders import write_run_script

SCRIPTS = sorted((jsbsim_root() / "scripts").glob("*.xml"))


def test_there_are_scripts_for_the_nine_test_conditions():
    names = {p.stem for p in SCRIPTS}
    for weight in (200, 440, 820):
        for altitude in (6000, 13000, 21000):
            assert f"flat28-{weight}lb-{altitude}ft" in names


@pytest.mark.jsbsim
@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_every_script_runs_to_ground_contact(script):
    result = Drop(script).run()
    s = result.summary
    assert s.status == "ok"
    assert s.landing_time_s > s.snatch_time_s + s.filling_time_s > s.deploy_time_s
    assert result.history["altitude_ft"][-1] < s.snatch_altitude_ft
    assert 0 < s.peak_force_lbs and 0 < s.descent_rate_fps < 60


@pytest.mark.jsbsim
def test_static_line_deploys_at_its_length():
    result = Drop("scripts/g12-a22-static-line.xml").run()
    history = result.history
    at_deploy = history["time_s"] >= result.summary.deploy_time_s
    # Free fall lasts until the load is 15 ft from the aircraft: a fraction of a second.
    assert 0.2 < result.summary.deploy_time_s < 1.5
    assert history["phase"][at_deploy][0] == "deploying"


@pytest.mark.jsbsim
def test_altitude_deployment():
    result = Drop("scripts/flat28-200lb-altitude-deploy.xml").run()
    deploy = result.history["time_s"] >= result.summary.deploy_time_s
    assert result.history["altitude_ft"][deploy][0] == pytest.approx(1200, abs=5)


@pytest.mark.jsbsim
def test_phases_follow_in_order():
    phases = Drop("scripts/demo.xml").run().history["phase"]
    order = [phase for i, phase in enumerate(phases) if i == 0 or phase != phases[i - 1]]
    assert order == ["freefall", "deploying", "inflating", "settling", "descending", "landed"]


@pytest.mark.jsbsim
def test_from_options_removes_its_temporary_folder():
    drop = Drop.from_options("flat28-200lb", 3000.0, 200.0)
    folder = drop.script.parent
    assert (folder / "release.xml").is_file()
    assert drop.run().status == "ok"
    assert not folder.exists()
    with pytest.raises(InputError, match="no longer exists"):
        drop.run()


@pytest.mark.jsbsim
def test_from_options_removes_its_temporary_folder_when_the_drop_fails():
    drop = Drop.from_options("flat28-200lb", 3000.0, 200.0)
    with pytest.raises(DropError, match="time limit reached"):
        drop.run(max_time_s=1.0)
    assert not drop.script.parent.exists()


@pytest.mark.jsbsim
def test_from_options_keeps_a_given_directory(tmp_path):
    Drop.from_options("flat28-200lb", 3000.0, 200.0, directory=tmp_path / "drop").run()
    assert (tmp_path / "drop" / "drop.xml").is_file()


@pytest.mark.parametrize("option, value, message", [
    ("altitude_ft", 540.0, "altitude_ft = 540 ft is outside the accepted range [550, 100000] ft"),
    ("velocity_fps", 0.0, "velocity_fps = 0 ft/s is outside the accepted range [10, 800] ft/s"),
    ("deploy_delay_s", -1.0, "deploy_delay_s = -1 s is outside the accepted range [0, 600] s"),
    ("velocity_fps", float("nan"), "velocity_fps = nan ft/s is outside"),
])
def test_from_options_range_checks(option, value, message):
    options = {"altitude_ft": 3000.0, "velocity_fps": 200.0, "deploy_delay_s": 1.0, option: value}
    with pytest.raises(InputError, match=re.escape(message)):
        Drop.from_options("flat28-200lb", ground_elevation_ft=500.0, **options)


@pytest.mark.jsbsim
def test_outputs_written(tmp_path):
    result = Drop("scripts/flat28-440lb-6000ft.xml").run()
    paths = write_outputs(result, tmp_path / "out")
    header = paths["history"].read_text().splitlines()[0].split(",")
    assert header == list(HISTORY_COLUMNS)
    summary = json.loads(paths["summary"].read_text())
    assert summary["peak_force_lbs"] == pytest.approx(result.summary.peak_force_lbs)
    assert paths["plot"].stat().st_size > 20000


def test_missing_script():
    with pytest.raises(InputError, match="run script nowhere.xml does not exist"):
        Drop("nowhere.xml")


@pytest.mark.jsbsim
def test_script_that_does_not_parse(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<runscript><use aircraft=")
    with pytest.raises(InputError, match="could not be loaded"):
        Drop(bad).run()


@pytest.mark.jsbsim
def test_model_without_parachute(tmp_path):
    root = tmp_path / "root"
    (root / "aircraft" / "bare").mkdir(parents=True)
    shutil.copytree(jsbsim_root() / "aircraft" / "flat28-common", root / "aircraft" / "flat28-common")
    shutil.copytree(jsbsim_root() / "aircraft" / "load-common", root / "aircraft" / "load-common")
    model = (jsbsim_root() / "aircraft" / "flat28-200lb" / "flat28-200lb.xml").read_text()
    model = model.replace('<system file="parachute-flat28"/>', "")
    model = model.replace('<external_reactions file="../../systems/parachute-reactions-1.xml"/>', "")
    (root / "aircraft" / "bare" / "bare.xml").write_text(model)
    (root / "scripts").mkdir()
    script = root / "scripts" / "drop.xml"
    init = root / "aircraft" / "bare" / "release.xml"
    init.write_text(release_initialization(3000, 200))
    script.write_text(drop_script("bare", init, 1.0))
    with pytest.raises(InputError, match="the model has no parachute; include a canopy system"):
        Drop(script, root=root).run()


@pytest.mark.jsbsim
def test_deployment_never_commanded_keeps_the_history(tmp_path):
    script = write_run_script(tmp_path / "drop.xml", "flat28-200lb", release=(3000.0, 250.0), end_s=5)
    with pytest.raises(DropError, match="deployment never commanded") as error:
        Drop(script).run()
    assert error.value.result.history["time_s"][-1] == pytest.approx(5.0, abs=0.1)


@pytest.mark.jsbsim
def test_landed_before_snatch(tmp_path):
    script = write_run_script(tmp_path / "drop.xml", "flat28-200lb",
                              [("late", "simulation/sim-time-sec ge 100", {"parachute/deploy-cmd": 1})],
                              release=(300.0, 250.0))
    with pytest.raises(DropError, match=r"landed before snatch \(the load landed at .* s before event 'late' when "
                                        r"simulation/sim-time-sec ge 100 .*\); deploy earlier or release higher") as error:
        Drop(script).run()
    assert error.value.result.summary.status == "landed before snatch"


@pytest.mark.jsbsim
def test_canopy_that_cannot_fill_is_a_result(tmp_path):
    script = write_run_script(tmp_path / "drop.xml", "flat28-200lb", [
        ("porous", "simulation/sim-time-sec ge 0", {"parachute/porosity": 0.4}),
        ("deploy", "simulation/sim-time-sec ge 0.5", {"parachute/deploy-cmd": 1}),
    ], release=(6000.0, 250.0))
    result = Drop(script).run()
    assert result.status == "does not fill"
    assert result.summary.snatch_velocity_fps > 200 and result.summary.filling_time_s is None
    assert result.history["phase"][-1] == "deploying"


@pytest.mark.jsbsim
def test_cli_default_demo(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["drop", "--no-plot"]) == 0
    out, err = capsys.readouterr()
    assert "peak force" in out and "jsbchute-output/demo/history.csv" in err
    assert (tmp_path / "jsbchute-output" / "demo" / "summary.json").is_file()


@pytest.mark.jsbsim
def test_cli_model_options_json(tmp_path, capsys):
    status = main(["drop", "--model", "flat28-820lb", "--altitude", "13000", "--velocity", "320",
                   "--heading", "90", "--deploy-delay", "0.5", "--output", str(tmp_path), "--json"])
    summary = json.loads(capsys.readouterr().out)
    assert status == 0
    for key in ("snatch_time_s", "snatch_altitude_ft", "snatch_velocity_fps", "snatch_sigma", "filling_time_s",
                "peak_force_lbs", "peak_load_factor_g", "peak_time_s", "descent_rate_fps", "landing_time_s",
                "drift_ft", "weight_lb"):
        assert isinstance(summary[key], float), key
    assert set(summary["canopy"]) >= {"diameter_ft", "cd", "max_diameter_ratio", "porosity", "line_length_ft"}
    assert summary["weight_lb"] == pytest.approx(820.0)
    assert summary["landing_east_ft"] > 100, "released eastbound, the load is thrown east"
    assert (Path(tmp_path) / "drop.png").is_file()


@pytest.mark.parametrize("args, message", [
    (["drop", "scripts/none.xml"], "run script scripts/none.xml does not exist"),
    (["drop", "--model", "nosuch", "--altitude", "1000", "--velocity", "200"], "model 'nosuch' does not exist"),
    (["drop", "--model", "flat28-200lb", "--altitude", "1000"], "--model needs --velocity"),
    (["drop", "--model", "flat28-200lb", "--altitude", "-10", "--velocity", "200"], "altitude_ft = -10"),
])
def test_cli_bad_input_exit_2(args, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(args) == 2
    assert message in capsys.readouterr().err


@pytest.mark.jsbsim
def test_cli_failed_drop_writes_what_was_simulated(tmp_path, capsys):
    script = write_run_script(tmp_path / "drop.xml", "flat28-200lb", release=(3000.0, 250.0), end_s=3)
    assert main(["drop", str(script), "--output", str(tmp_path / "out"), "--no-plot"]) == 1
    err = capsys.readouterr().err
    assert "deployment never commanded" in err and "what was simulated is in" in err
    assert (tmp_path / "out" / "history.csv").is_file()


@pytest.mark.jsbsim
def test_invalid_canopy_property_at_snatch(tmp_path):
    script = write_run_script(tmp_path / "drop.xml", "flat28-200lb", [
        ("bad", "simulation/sim-time-sec ge 0", {"parachute/porosity": 0.6}),
        ("deploy", "simulation/sim-time-sec ge 0.5", {"parachute/deploy-cmd": 1}),
    ], release=(6000.0, 250.0))
    with pytest.raises(DropError, match=r"invalid canopy at snatch \(canopy parachute: parachute/porosity = 0.6 is outside"):
        Drop(script).run()


@pytest.mark.jsbsim
def test_wind_from_jsbsim_atmosphere_drifts_the_load(tmp_path):
    """A 20 ft/s wind toward the east carries the canopy with it for the whole descent."""
    calm = Drop(write_run_script(tmp_path / "drop.xml", "flat28-440lb", [
        ("deploy", "simulation/sim-time-sec ge 0.5", {"parachute/deploy-cmd": 1}),
    ], release=(3000.0, 250.0))).run()
    (tmp_path / "wind").mkdir()
    windy = Drop(write_run_script(tmp_path / "wind" / "drop.xml", "flat28-440lb", [
        ("wind", "simulation/sim-time-sec ge 0", {"atmosphere/wind-east-fps": 20}),
        ("deploy", "simulation/sim-time-sec ge 0.5", {"parachute/deploy-cmd": 1}),
    ], release=(3000.0, 250.0))).run()
    drift = windy.summary.landing_east_ft - calm.summary.landing_east_ft
    # Under the canopy the load moves with the air: the drift is about wind x time aloft.
    assert drift == pytest.approx(20.0 * windy.summary.landing_time_s, rel=0.05)


@pytest.mark.jsbsim
@pytest.mark.parametrize("dt", ["0", "-0.01", "1.0"])
def test_a_run_step_that_cannot_fly_is_refused(tmp_path, dt):
    script = write_run_script(tmp_path / "drop.xml", "flat28-200lb", [("deploy", "simulation/sim-time-sec ge 1", {})],
                              release=(6000.0, 250.0))
    script.write_text(script.read_text().replace('dt="0.00833333"', f'dt="{dt}"'))
    with pytest.raises(InputError, match=r"its run step dt = .* s is outside the accepted range \[0.0001, 0.05\] s"):
        Drop(script).run()


def test_a_release_heading_must_be_an_angle():
    with pytest.raises(InputError, match="heading_deg = nan deg is outside the accepted range"):
        Drop.from_options("flat28-200lb", 6000.0, 250.0, heading_deg=float("nan"))


@pytest.mark.jsbsim
def test_a_pass_that_neither_fires_nor_steps_is_a_fault_found_at_once(monkeypatch):
    """The loop's guarantee: every pass fires an event or steps JSBSim (or hands back for an event that is then
    due). A policy that breaks it - hands back without a step, the class of the disreef fault - is reported at
    the second such pass, not after a hundred, and never hangs."""
    from jsbchute.coupling import policies

    monkeypatch.setattr(policies.Fitted, "fly", lambda self, flight: None)
    with pytest.raises(DropError, match=r"the drop stopped advancing at t = 0\.000000 s \(the canopies parachute "
                                        r"stowed\): a jsbchute fault"):
        Drop("scripts/demo.xml").run()


@pytest.mark.jsbsim
def test_an_event_still_due_after_it_fired_is_a_fault_found_at_once(monkeypatch):
    """The other half of the guarantee: a fired event is no longer due, so the loop cannot fire it forever."""
    from jsbchute.coupling import events

    monkeypatch.setattr(events.FullInflation, "fire", lambda self, now: None)
    with pytest.raises(DropError, match=r"the event FullInflation is still due at t = [\d.]+ s after it fired: a "
                                        r"jsbchute fault"):
        Drop("scripts/demo.xml").run()


@pytest.mark.jsbsim
@pytest.mark.parametrize("script", ["scripts/demo.xml", "scripts/g11-reefed-static-line.xml",
                                    "scripts/a22-halo-18000ft.xml"])
def test_the_events_come_in_time_order_and_each_once(script):
    """Seen by an observer: the rows' times never go back, every event fires at a row's time or before it, and
    each canopy deploys and snatches once; a reefed canopy disreefs once per stage."""
    times, events = [], []

    def watch(step):
        assert not times or step.time_s >= times[-1]
        assert all(time <= step.time_s for _, _, time in step.events)
        times.append(step.time_s)
        events.extend(step.events)

    result = Drop(script).run(observer=watch)
    assert len(times) == len(result.history["time_s"])
    kinds = [(kind, canopy) for kind, canopy, _ in events]
    for stage in result.summary.stages:
        assert kinds.count(("Deployment", stage["name"])) == 1
        assert kinds.count(("Snatch", stage["name"])) == 1
    disreefs = sum(stage["stage"] == "disreefed" for stage in result.summary.stages)
    assert sum(kind == "Disreef" for kind, _ in kinds) == disreefs


@pytest.mark.parametrize("max_time_s", [float("nan"), float("inf"), 0.0, -1.0, "60"])
def test_a_time_limit_that_is_not_a_positive_number_is_refused_before_flying(max_time_s):
    with pytest.raises(InputError, match="max_time_s = .*: give a positive number of seconds"):
        Drop("scripts/demo.xml").run(max_time_s=max_time_s)


@pytest.mark.parametrize("solver", ["instant", "ramp", "pflanz", "momentum", "nope"])
def test_a_solver_that_cannot_fly_a_drop_is_refused_before_flying(solver):
    with pytest.raises(InputError, match=f"solver = '{solver}' cannot fly a drop"):
        Drop("scripts/demo.xml", solver=solver)


@pytest.mark.parametrize("name", ['parachute/cd"', "parachute/<cd>", "parachute/c d", "", "a//b"])
def test_a_property_name_jsbsim_cannot_take_is_refused_naming_it(name, tmp_path):
    with pytest.raises(InputError, match=re.escape(repr(name)) + " is not a JSBSim property name"):
        Drop.from_options("flat28-200lb", 6000.0, 250.0, directory=tmp_path, properties={name: 0.054})
    with pytest.raises(InputError, match="loaded_properties: " + re.escape(repr(name))):
        Drop.from_options("flat28-200lb", 6000.0, 250.0, directory=tmp_path, loaded_properties={name: 1.0})
    with pytest.raises(InputError, match=re.escape(repr(name))):
        Drop("scripts/demo.xml", properties={name: 1.0})


@pytest.mark.jsbsim
def test_properties_are_set_before_the_initial_conditions_not_written_into_the_script(tmp_path):
    drop = Drop.from_options("flat28-200lb", 3000.0, 200.0, directory=tmp_path,
                             properties={"parachute/porosity": 0.054321987654321})
    assert "<set" not in drop.script.read_text().split('name="deploy"')[0]
    assert "porosity" not in drop.script.read_text()
    result = drop.run(stop_after_inflation=True)
    assert result.summary.stages[0]["canopy"]["porosity"] == 0.054321987654321


@pytest.mark.jsbsim
def test_a_seed_given_as_a_property_flies_the_turbulence_a_release_event_set_it_for(tmp_path):
    """A random seed is set once the initial conditions are final, as a run script's event at release set it."""
    turbulence = {"atmosphere/turb-type": 3, "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps": 25.0,
                  "atmosphere/turbulence/milspec/severity": 3}

    def drop(name, seed):
        return Drop.from_options("flat28-440lb", 3000.0, 200.0, directory=tmp_path / name,
                                 properties={**turbulence, **({"atmosphere/randomseed": seed} if seed else {})})

    scripted = drop("event", None)
    event = ('\n    <event name="seed">\n      <condition>simulation/sim-time-sec ge 0</condition>\n'
             '      <set name="atmosphere/randomseed" value="7"/>\n    </event>')
    text = scripted.script.read_text()
    scripted.script.write_text(text.replace("\n    <event", event + "\n    <event", 1))
    assert text.count("<event") + 1 == scripted.script.read_text().count("<event")
    landings = [result.summary.landing_north_ft for result in (
        drop("property", 7).run(every_step=False), scripted.run(every_step=False),
        drop("another", 8).run(every_step=False))]
    assert landings[0] == landings[1] != landings[2]


@pytest.mark.jsbsim
@pytest.mark.parametrize("folder", ['a&b', 'a<b', 'a"b', "a'b&<\"c"])
def test_a_carp_like_drop_flies_from_a_folder_whose_name_xml_would_take_for_markup(folder, tmp_path, monkeypatch):
    """The run script, the initialization and the properties of a CARP's drop, in a folder given and in a
    temporary folder (TMPDIR) named with &, < and quotes."""
    import tempfile

    weird = tmp_path / folder
    weird.mkdir()
    options = {"static_line_ft": 15.0, "properties": {"parachute/porosity": 0.05},
               "loaded_properties": {"inertia/pointmass-weight-lbs[0]": 200.0}}
    given = Drop.from_options("flat28-200lb", 1500.0, 200.0, directory=weird / "drop", **options).run()
    monkeypatch.setattr(tempfile, "tempdir", str(weird))
    scratch = Drop.from_options("flat28-200lb", 1500.0, 200.0, **options)
    assert str(weird) in str(scratch.script)
    assert scratch.run().summary.to_dict() | {"script": None} == given.summary.to_dict() | {"script": None}
    assert given.status.value == "ok"


@pytest.mark.jsbsim
def test_a_models_checks_run_once_for_its_property_catalog(monkeypatch):
    """A Monte Carlo's drops load one model: its contract is checked at the first, and again for another model."""
    from jsbchute.coupling import contract

    checked = []
    original = contract._checked_canopies

    def counted(fdm, source, said):
        checked.append(Path(source).name)
        return original(fdm, source, said)

    monkeypatch.setattr(contract, "_checked_canopies", counted)
    monkeypatch.setattr(contract, "_CHECKED", {})
    canopies = [[stage["name"] for stage in Drop(script).run(stop_after_inflation=True).summary.stages]
                for script in ("scripts/g12-a22-static-line.xml", "scripts/g12-a22-static-line.xml",
                               "scripts/demo.xml")]
    assert checked == ["g12-a22-static-line.xml", "demo.xml"]
    assert canopies[0] == canopies[1] == canopies[2] == ["parachute"]
