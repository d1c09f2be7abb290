"""The ``jsbchute`` command line.

Bad input is reported on one line of stderr with exit status 2.
"""

import argparse
import json
import sys
from pathlib import Path

from .errors import InputError
from .opening import THEORIES, solve_opening
from .physics.canopy import HEMISPHERE_DIAMETER_RATIO, Canopy
from .physics.porosity import POROSITY_TABLES, porosity_table
from .units import to_default_unit


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def _opening_parser(subparsers):
    parser = subparsers.add_parser(
        "opening",
        help="filling time and opening force of one parachute opening, or a batch from CSV",
        description="Filling time and opening force from the 1972 linearised theory. Plain numbers are in lb, "
        "ft and ft/s; a value with a unit ('90 kg', '1800 m', '75 m/s') is converted.",
    )
    parser.add_argument("--weight", help="suspended weight W (lb, or with a unit)")
    altitude = parser.add_mutually_exclusive_group()
    altitude.add_argument("--altitude", help="snatch altitude (ft, or with a unit), -5,000 to 100,000 ft")
    altitude.add_argument("--sigma", type=float, help="density ratio rho/rho_0 instead of the altitude")
    parser.add_argument("--velocity", help="snatch velocity v_s (ft/s, or with a unit)")
    parser.add_argument("--diameter", help="nominal canopy diameter D_o (ft, or with a unit)")
    parser.add_argument("--cd", type=float, default=0.75, help="drag coefficient on S_o = pi D_o^2/4 (default 0.75)")
    parser.add_argument(
        "--porosity",
        help="effective porosity c (0 to 1/2.2), or table-iv / table-v for the paper's values",
    )
    parser.add_argument("--max-diameter-ratio", type=float, default=HEMISPHERE_DIAMETER_RATIO,
                        help="D_pmax/D_o (default 2/pi = 0.637, the theory's hemisphere)")
    parser.add_argument("--line-length", help="suspension-line length L_s (ft, or with a unit; default D_o)")
    parser.add_argument("--solver", choices=THEORIES, default="closed",
                        help="closed: the paper's eqns 10-13 (default); numerical: eqns 1 and 3 integrated")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of the summary")
    parser.add_argument("--cases", help="CSV of cases to solve as a batch (see the README for its columns)")
    parser.add_argument("--output", help="with --cases: the CSV to write")
    parser.set_defaults(run=_run_opening)


def _porosity(text, weight_lb):
    if text is None:
        raise InputError(f"--porosity is required: a number from 0 to 1/2.2, or one of {', '.join(POROSITY_TABLES)}")
    if text.lower() in POROSITY_TABLES:
        return porosity_table(text, weight_lb)
    try:
        return float(text)
    except ValueError:
        accepted = ", ".join(POROSITY_TABLES)
        raise InputError(f"porosity = {text!r} is not a number nor one of {accepted}") from None


def _run_opening(args):
    if args.cases:
        from .opening.batch import run_batch

        if not args.output:
            raise InputError("--cases needs --output, the CSV file to write")
        total, ok = run_batch(args.cases, args.output, args.solver)
        print(f"solved {ok} of {total} cases; wrote {args.output}", file=sys.stderr)
        return 0
    required = {"--weight": args.weight, "--velocity": args.velocity, "--diameter": args.diameter}
    missing = [flag for flag, value in required.items() if value is None]
    if args.altitude is None and args.sigma is None:
        missing.append("--altitude (or --sigma)")
    if missing:
        raise InputError(f"missing {', '.join(missing)} (or give --cases FILE --output FILE)")
    weight = to_default_unit(args.weight, "weight", "weight")
    velocity = to_default_unit(args.velocity, "velocity", "velocity")
    diameter = to_default_unit(args.diameter, "length", "diameter")
    line_length = None if args.line_length is None else to_default_unit(args.line_length, "length", "line_length")
    altitude = None if args.altitude is None else to_default_unit(args.altitude, "length", "altitude")
    canopy = Canopy(diameter, args.cd, args.max_diameter_ratio, line_length)
    porosity = _porosity(args.porosity, weight)
    solution = solve_opening(weight, velocity, canopy, porosity, sigma=args.sigma, altitude_ft=altitude,
                             solver=args.solver)
    from .output.text import opening_record, opening_summary

    inputs = {
        "weight_lb": weight, "velocity_fps": velocity, "altitude_ft": altitude, "diameter_ft": diameter,
        "cd": args.cd, "max_diameter_ratio": args.max_diameter_ratio,
        "line_length_ft": float(canopy.line_length_ft), "porosity": float(solution.porosity),
    }
    record = opening_record(solution, inputs)
    print(json.dumps(record, indent=2) if args.json else opening_summary(record))
    return 0


def _tables_parser(subparsers):
    parser = subparsers.add_parser(
        "tables", help="the paper's Tables I and II beside this project's values",
        description="The calculated rows of Tables I (200 lb) and II (440 lb) of the paper beside this "
        "project's values for the same inputs, with the differences in percent.",
    )
    parser.add_argument("--solver", choices=THEORIES, default="closed", help="solver to compare (default closed)")
    parser.set_defaults(run=_run_tables)


def _run_tables(args):
    from .output.text import tables_report
    from .studies.validation import compare_calculated_tables

    print(tables_report(compare_calculated_tables(args.solver)))
    return 0


def _drop_parser(subparsers):
    parser = subparsers.add_parser(
        "drop", help="a JSBSim drop trajectory with the parachute opening modelled",
        description="Run a drop: a JSBSim run script (default: the demo), or a level release built from "
        "--model, --altitude and --velocity. Writes history.csv, summary.json and drop.png.",
    )
    parser.add_argument("script", nargs="?", help="JSBSim run script (default: scripts/demo.xml)")
    parser.add_argument("--model", help="model under aircraft/, e.g. flat28-200lb (instead of a script)")
    parser.add_argument("--altitude", help="release altitude (ft, or with a unit)")
    parser.add_argument("--velocity", help="release airspeed (ft/s, or with a unit)")
    parser.add_argument("--heading", type=float, default=0.0, help="release heading [deg] (default 0, north)")
    parser.add_argument("--deploy-delay", type=float, default=1.0, help="deployment after release [s] (default 1)")
    parser.add_argument("--solver", choices=THEORIES, default="closed",
                        help="opening model for the filling time at snatch (default closed)")
    parser.add_argument("--output", help="folder for the outputs (default ./jsbchute-output/NAME)")
    parser.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    parser.add_argument("--no-plot", action="store_true", help="do not write drop.png")
    parser.set_defaults(run=_run_drop)


def _run_drop(args):
    from .coupling.drop import Drop
    from .coupling.scripts import jsbsim_root, list_models
    from .errors import DropError
    from .output.tables import summary_json, write_outputs
    from .output.text import drop_summary

    if args.model and args.script:
        raise InputError("give either a run script or --model, not both")
    if args.model:
        missing = [flag for flag, value in (("--altitude", args.altitude), ("--velocity", args.velocity))
                   if value is None]
        if missing:
            raise InputError(f"--model needs {' and '.join(missing)}")
        name = f"{args.model}-{args.altitude}-{args.velocity}".replace(" ", "")
        output = Path(args.output or Path("jsbchute-output") / name)
        known = list_models()
        if args.model not in known:
            raise InputError(f"model {args.model!r} does not exist under {jsbsim_root() / 'aircraft'}; "
                             f"models: {', '.join(known)}")
        drop = Drop.from_options(
            args.model, to_default_unit(args.altitude, "length", "altitude"),
            to_default_unit(args.velocity, "velocity", "velocity"), args.heading, args.deploy_delay,
            directory=output / "jsbsim", solver=args.solver,
        )
    else:
        script = args.script or "scripts/demo.xml"
        output = Path(args.output or Path("jsbchute-output") / Path(script).stem)
        drop = Drop(script, solver=args.solver)
    try:
        result = drop.run()
    except DropError as error:
        if error.result is not None:
            paths = write_outputs(error.result, output, plot=not args.no_plot)
            print(f"what was simulated is in {paths['history']}", file=sys.stderr)
        raise
    paths = write_outputs(result, output, plot=not args.no_plot)
    print(summary_json(result) if args.json else drop_summary(result.summary))
    print(f"wrote {', '.join(str(p) for p in paths.values())}", file=sys.stderr)
    return 0


def _numbers(text, name):
    try:
        return [float(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise InputError(f"--{name} = {text!r}: give numbers separated by commas") from None


def _velocities(text):
    parts = text.split(":")
    if len(parts) != 3:
        raise InputError(f"--velocities = {text!r}: give START:STOP:STEP in ft/s, e.g. 150:500:10")
    from .studies.sweeps import velocity_range

    return velocity_range(*_numbers(",".join(parts), "velocities"))


def _study_parsers(subparsers):
    validate = subparsers.add_parser(
        "validate", help="the model at every one of the 76 field drops: errors, Figs 3-8, report",
        description="Score the paper's calculated values and this project's solvers and porosity choices "
        "against every measured drop of Tables I-III; write CSV, plots in the manner of Figs 3-8 and a report.")
    validate.add_argument("--output", default="jsbchute-output/validate", help="output folder")
    validate.set_defaults(run=_run_validate)

    altitude = subparsers.add_parser(
        "altitude-study", help="peak force and filling time against snatch velocity by altitude (Figs 9-11)",
        description="Peak force and filling time against snatch velocity for each weight at several altitudes, "
        "closed form (default) or through JSBSim drops (--trajectory).")
    altitude.add_argument("--output", default="jsbchute-output/altitude-study", help="output folder")
    altitude.add_argument("--weights", default="200,440,820", help="suspended weights [lb]: 200, 440, 820")
    altitude.add_argument("--altitudes", default="0,6000,13000,21000,30000", help="altitudes [ft]")
    altitude.add_argument("--velocities", help="START:STOP:STEP [ft/s] (default 150:500:10; 150:500:25 "
                                               "with --trajectory)")
    altitude.add_argument("--trajectory", action="store_true", help="run JSBSim drops instead of the closed form")
    altitude.set_defaults(run=_run_altitude_study)

    sensitivity = subparsers.add_parser(
        "sensitivity", help="section 9: D_pmax, C_D and porosity variations",
        description="Section 9 reproduced: D_pmax 0.70 to 0.68 D_o, C_D 0.7 to 0.8, Table IV against "
        "Table V porosity, on the force and the filling time across snatch velocity.")
    sensitivity.add_argument("--output", default="jsbchute-output/sensitivity", help="output folder")
    sensitivity.add_argument("--velocities", default="200:450:10", help="START:STOP:STEP [ft/s]")
    sensitivity.set_defaults(run=_run_sensitivity)

    compare = subparsers.add_parser(
        "compare", help="this theory against instant full drag and drag-area ramps, at the 76 drops",
        description="Peak force and its time from this theory, full drag at snatch, a drag area ramped over "
        "--ramp-time, and a ramp over the theory's t_f, against the measured drops.")
    compare.add_argument("--output", default="jsbchute-output/compare", help="output folder")
    compare.add_argument("--ramp-time", type=float, default=1.0, help="ramp time of method (c) [s] (default 1)")
    compare.set_defaults(run=_run_compare)


def _mission_parsers(subparsers):
    carp = subparsers.add_parser(
        "carp", help="computed air release point of a mission scenario",
        description="Find where to release so that the nominal drop lands on the drop zone, by iterating "
        "JSBSim-coupled drops.")
    carp.add_argument("scenario", help="mission scenario (TOML)")
    carp.add_argument("--json", action="store_true", help="print one JSON object")
    carp.set_defaults(run=_run_carp)
    montecarlo = subparsers.add_parser(
        "montecarlo", help="Monte Carlo dispersion of a mission scenario on Dask",
        description="Sampled JSBSim-coupled drops from the computed air release point: impact points, CEP, "
        "dispersion ellipses, peak-force percentiles; on an embedded Dask cluster or --scheduler.")
    montecarlo.add_argument("scenario", help="mission scenario (TOML)")
    montecarlo.add_argument("--samples", type=int, required=True, help="number of drops")
    montecarlo.add_argument("--seed", type=int, default=0, help="seed of the sampled inputs (default 0)")
    montecarlo.add_argument("--scheduler", help="address of a Dask scheduler, e.g. tcp://host:8786")
    montecarlo.add_argument("--workers", type=int, help="workers of the embedded cluster (default: every core)")
    montecarlo.add_argument("--output", default="jsbchute-output/montecarlo", help="output folder")
    montecarlo.add_argument("--resume", action="store_true", help="run only the samples missing from --output")
    montecarlo.set_defaults(run=_run_montecarlo)


def _run_carp(args):
    from .mission.carp import find_carp
    from .mission.scenario import load_scenario

    carp = find_carp(load_scenario(args.scenario))
    if args.json:
        print(json.dumps(carp, indent=2))
    else:
        print(f"computed air release point: {carp['release_latitude_deg']:.6f}, {carp['release_longitude_deg']:.6f}"
              f"\n  {carp['release_offset_along_track_ft']:+.0f} ft along and {carp['release_offset_cross_track_ft']:+.0f}"
              f" ft across the track from the drop zone; miss {carp['miss_distance_ft']:.1f} ft after "
              f"{carp['iterations']} drops ({carp['status']})"
              f"\n  time of fall {carp['time_of_fall_s']:.1f} s, forward throw {carp['forward_throw_ft']:.0f} ft, "
              f"drift {carp['drift_ft']:.0f} ft"
              f"\n  snatch at {carp['snatch_altitude_ft']:.0f} ft, {carp['snatch_velocity_fps']:.0f} ft/s; "
              f"filling time {carp['filling_time_s']:.2f} s; peak force {carp['peak_force_lbs']:.0f} lb "
              f"({carp['peak_load_factor_g']:.1f} g)")
    return 0 if carp["status"] == "ok" else 1


def _run_montecarlo(args):
    from .mission.montecarlo import read_samples, run_montecarlo, summary_text, write_kml
    from .mission.scenario import load_scenario
    from .output.plots import plot_dispersion

    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers = {args.workers}: give at least 1")
    scenario = load_scenario(args.scenario)
    paths, carp, result = run_montecarlo(scenario, args.samples, args.seed, args.output, args.scheduler,
                                         args.resume, args.workers)
    rows = [r for r in read_samples(paths["samples"]) if int(r["sample"]) < args.samples]
    directory = paths["samples"].parent
    paths["summary"] = directory / "summary.json"
    paths["summary"].write_text(json.dumps({"carp": carp, **result}, indent=2) + "\n")
    if result["ok"] >= 3:
        figure = plot_dispersion(rows, result, f"{Path(scenario.path).name}: {result['ok']} drops")
        paths["plot"] = directory / "dispersion.png"
        figure.savefig(paths["plot"], dpi=100)
    paths["kml"] = write_kml(directory / "impacts.kml", scenario, carp, rows, result)
    print(summary_text(carp, result))
    _report_paths(paths)
    return 0


def _report_paths(paths):
    flat = []
    for value in paths.values():
        flat += value if isinstance(value, list) else [value]
    print("wrote " + ", ".join(str(p) for p in flat))


def _run_validate(args):
    from .output.reports import run_validate

    paths = run_validate(args.output)
    print(paths["report"].read_text().split("## Beyond the paper")[0].strip())
    _report_paths(paths)
    return 0


def _run_altitude_study(args):
    from .output.reports import run_altitude_study
    from .studies.sweeps import check_weights

    weights = check_weights([int(w) if float(w).is_integer() else w for w in _numbers(args.weights, "weights")])
    altitudes = _numbers(args.altitudes, "altitudes")
    if not altitudes:
        raise InputError("--altitudes is empty; give altitudes in ft separated by commas")
    from .physics.atmosphere import ALTITUDE_LIMIT

    for altitude in altitudes:
        ALTITUDE_LIMIT.check("altitude_ft", altitude)
    velocities = _velocities(args.velocities or ("150:500:25" if args.trajectory else "150:500:10"))
    paths = run_altitude_study(args.output, weights, altitudes, velocities, args.trajectory)
    _report_paths(paths)
    return 0


def _run_sensitivity(args):
    from .output.reports import run_sensitivity

    paths = run_sensitivity(args.output, _velocities(args.velocities))
    print("\n".join(line for line in paths["report"].read_text().splitlines() if line.startswith("* ")))
    _report_paths(paths)
    return 0


def _run_compare(args):
    from .output.reports import run_compare

    paths = run_compare(args.output, args.ramp_time)
    print("\n".join(line for line in paths["report"].read_text().splitlines() if line.startswith("| all")))
    _report_paths(paths)
    return 0


def build_parser():
    """The ``jsbchute`` argument parser with all subcommands."""
    parser = _Parser(prog="jsbchute", description="Parachute opening dynamics for JSBSim trajectories.")
    subparsers = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _opening_parser(subparsers)
    _tables_parser(subparsers)
    _drop_parser(subparsers)
    _study_parsers(subparsers)
    _mission_parsers(subparsers)
    return parser


def main(argv=None):
    """Run the command line; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except InputError as error:
        print(f"jsbchute {args.command}: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"jsbchute {args.command}: interrupted; the rows finished so far are in the output CSV",
              file=sys.stderr)
        return 130
