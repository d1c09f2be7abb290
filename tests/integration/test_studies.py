"""The study commands: their outputs, their figures, and bad input."""

import csv

import pytest
from jsbchute.cli import main


def _rows(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


@pytest.mark.slow
def test_validate_writes_report_figures_and_csv(tmp_path, capsys):
    assert main(["validate", "--output", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "Where the theory fails" in out
    assert len(_rows(tmp_path / "validation-drops.csv")) == 76
    assert sorted(p.name for p in tmp_path.glob("fig*.png")) == [
        "fig3-force-200lb.png", "fig4-force-440lb.png", "fig5-force-820lb.png",
        "fig6-filling-time-200lb.png", "fig7-filling-time-440lb.png", "fig8-filling-time-820lb.png"]
    report = (tmp_path / "validation-report.md").read_text()
    assert "leave one altitude out" in report and "beat" in report
    groups = {r["group"] for r in _rows(tmp_path / "validation-statistics.csv")}
    assert "820 lb, 21000 ft" in groups and "all" in groups


@pytest.mark.slow
def test_altitude_study_closed(tmp_path):
    assert main(["altitude-study", "--output", str(tmp_path), "--velocities", "200:400:50"]) == 0
    rows = _rows(tmp_path / "altitude-study.csv")
    assert len(rows) == 3 * 5 * 5
    force = {(r["weight_lb"], r["altitude_ft"]): float(r["peak_force_lbs"]) for r in rows
             if r["velocity_fps"] == "400"}
    # The theory: force falls with altitude, more for the heavily loaded canopy (section 8).
    drop_200 = 1 - force[("200", "30000")] / force[("200", "0")]
    drop_820 = 1 - force[("820", "30000")] / force[("820", "0")]
    assert 0 < drop_200 < drop_820
    assert (tmp_path / "altitude-study.png").stat().st_size > 20000


@pytest.mark.jsbsim
def test_altitude_study_trajectory(tmp_path):
    assert main(["altitude-study", "--trajectory", "--output", str(tmp_path), "--weights", "440",
                 "--altitudes", "13000", "--velocities", "250:300:50"]) == 0
    rows = _rows(tmp_path / "altitude-study-trajectory.csv")
    assert [r["status"] for r in rows] == ["ok", "ok"]
    # Released level at 250 ft/s and deployed at once, the load snatches at about that speed.
    assert float(rows[0]["velocity_fps"]) == pytest.approx(250, rel=0.05)


@pytest.mark.slow
def test_sensitivity_against_section_9(tmp_path, capsys):
    assert main(["sensitivity", "--output", str(tmp_path)]) == 0
    changes = _rows(tmp_path / "sensitivity-changes.csv")
    smaller = [float(r["force_change_percent"]) for r in changes if r["case"] == "D_pmax 0.68 D_o"]
    higher_cd = [float(r["force_change_percent"]) for r in changes if r["case"] == "C_D 0.80"]
    table_v = [float(r["force_change_percent"]) for r in changes if r["case"] == "Table V porosity (820 lb)"]
    # Section 9's directions hold; its sizes: ~10 %, ~3 %, <= 5 % (this project: 5-9 %, 0-6 %, 2-3 %).
    assert all(0 < c < 12 for c in smaller)
    assert all(0 < c < 7 for c in higher_cd)
    assert all(0 < c <= 5 for c in table_v)
    assert "this project" in capsys.readouterr().out


def test_compare_methods(tmp_path):
    assert main(["compare", "--output", str(tmp_path), "--ramp-time", "0.5"]) == 0
    statistics = {r["method"]: r for r in _rows(tmp_path / "compare-statistics.csv") if r["group"] == "all"}
    theory = float(statistics["theory (closed, Table IV)"]["rms_log_ratio"])
    instant = float(statistics["full drag at snatch"]["rms_log_ratio"])
    assert instant > 3 * theory, "full drag at snatch overstates the force several times"
    assert len(_rows(tmp_path / "compare.csv")) == 4 * 76


@pytest.mark.parametrize("args, message", [
    (["altitude-study", "--weights", "300"], "weight group(s) 300 unknown; accepted: 200, 440, 820 lb"),
    (["altitude-study", "--velocities", "400:300:10"], "velocity range 400:300:10 is empty"),
    (["altitude-study", "--altitudes", "150000"], "altitude_ft = 150000 ft is outside"),
    (["sensitivity", "--velocities", "200:450"], "give START:STOP:STEP"),
    (["compare", "--ramp-time", "0"], "ramp_time_s = 0 s is outside"),
])
def test_bad_input_exit_2(args, message, capsys, tmp_path):
    assert main([*args, "--output", str(tmp_path)]) == 2
    assert message in capsys.readouterr().err


def test_unwritable_output_exit_2(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert main(["validate", "--output", str(blocker / "sub")]) == 2
    assert "cannot be written" in capsys.readouterr().err


def test_interrupted_sweep_keeps_finished_rows(tmp_path, monkeypatch, capsys):
    from jsbchute.studies import sweeps as studies

    calls = {"n": 0}
    original = studies.solve_opening

    def interrupt_after_two(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] > 2:
            raise KeyboardInterrupt
        return original(*args, **kwargs)

    monkeypatch.setattr(studies, "solve_opening", interrupt_after_two)
    assert main(["altitude-study", "--output", str(tmp_path), "--velocities", "200:300:50"]) == 130
    assert len(_rows(tmp_path / "altitude-study.csv")) == 2 * 3
    assert capsys.readouterr().err.endswith(f"interrupted; what was finished is in {tmp_path}\n")
