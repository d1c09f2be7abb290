"""The study commands' outputs: CSV, plots and Markdown reports (no physics here)."""

import numpy as np

from ..opening import solve_opening
from ..paper import FIGURES, SECTION_9_CLAIMS, TEST_ALTITUDES_FT, TEST_CANOPY, TEST_WEIGHTS_LB, load_rows
from ..physics.canopy import Canopy
from ..physics.porosity import TableIVPorosity
from ..studies.sweeps import (
    ALTITUDE_COLUMNS,
    COMPARE_COLUMNS,
    SENSITIVITY_CASES,
    SENSITIVITY_COLUMNS,
    TRAJECTORY_COLUMNS,
    altitude_study,
    compare_methods,
    measured_force_curves,
    method_statistics,
    prepare_output,
    sensitivity_changes,
    sensitivity_study,
    trajectory_altitude_study,
)
from ..studies.validation import FIELD_FACTOR, PAPER, VARIANTS, validate
from .tables import RowWriter

STATISTICS_COLUMNS = ("group", "variant", "quantity", "n", "mean_log_ratio", "rms_log_ratio",
                      "median_abs_error_percent")


def _progress(total, description):
    from tqdm import tqdm

    return tqdm(total=total, desc=description, unit="case", leave=False)


def _save(figure, path):
    figure.savefig(path, dpi=100)
    import matplotlib.pyplot as plt

    plt.close(figure)
    return path


def _markdown_table(rows, columns, formats=None):
    formats = formats or {}
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for row in rows:
        cells = []
        for column in columns:
            value = row.get(column)
            cells.append("-" if value is None else format(value, formats.get(column, "")) if isinstance(
                value, float) else str(value))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _find(rows, **match):
    return next(r for r in rows if all(r[k] == v for k, v in match.items()))


def run_validate(output):
    """`jsbchute validate`: every drop scored, statistics, Figs 3-8 and a report. Returns the paths."""
    from .plots import plot_validation

    directory = prepare_output(output)
    result = validate()
    drops = result.drops
    paths = {}
    names = [name for name in result.predictions]
    columns = ["weight_lb", "altitude_ft", "velocity_fps", "measured_force_lbs", "measured_filling_time_s"]
    for name in names:
        columns += [f"{name}: peak_force_lbs", f"{name}: filling_time_s"]
    with RowWriter(directory / "validation-drops.csv", columns) as writer:
        for k in range(len(drops)):
            row = {"weight_lb": float(drops.weight_lb[k]), "altitude_ft": float(drops.altitude_ft[k]),
                   "velocity_fps": float(drops.velocity_fps[k]), "measured_force_lbs": float(drops.force_lbs[k]),
                   "measured_filling_time_s": float(drops.filling_time_s[k])}
            for name, (force, filling_time) in result.predictions.items():
                for key, values in (("peak_force_lbs", force), ("filling_time_s", filling_time)):
                    row[f"{name}: {key}"] = "" if values is None or np.isnan(values[k]) else float(values[k])
            writer.write(row)
        paths["drops"] = writer.path
    statistics = result.statistics()
    with RowWriter(directory / "validation-statistics.csv", STATISTICS_COLUMNS) as writer:
        for row in statistics:
            writer.write(row)
        paths["statistics"] = writer.path

    canopy = Canopy(**TEST_CANOPY)
    calculated = load_rows("calculated")
    figures = []
    for weight in TEST_WEIGHTS_LB:
        grid = np.linspace(150.0, 500.0, 71)
        solutions = {h: solve_opening(weight, grid, canopy, TableIVPorosity(weight), altitude_ft=h)
                     for h in TEST_ALTITUDES_FT}
        for quantity in ("force_lbs", "filling_time_s"):
            theory = {h: (grid, s.peak_force_lbs if quantity == "force_lbs" else s.filling_time_s)
                      for h, s in solutions.items()}
            paper = {}
            for h in TEST_ALTITUDES_FT:
                rows = [r for r in calculated if r.weight_lb == weight and r.altitude_ft == h]
                if rows:
                    paper[h] = ([r.velocity_fps for r in rows], [getattr(r, quantity) for r in rows])
            number = FIGURES[weight][0 if quantity == "force_lbs" else 1]
            name = f"fig{number}-{'force' if quantity == 'force_lbs' else 'filling-time'}-{weight}lb.png"
            figures.append(_save(plot_validation(drops, weight, quantity, theory, paper), directory / name))
    paths["figures"] = figures
    paths["report"] = directory / "validation-report.md"
    paths["report"].write_text(validation_report(statistics, figures))
    return paths


def validation_report(statistics, figures):
    """The validation report in Markdown."""
    def stat(group, variant, quantity, key="median_abs_error_percent"):
        return _find(statistics, group=group, variant=variant, quantity=quantity)[key]

    base = VARIANTS[0].name
    heavy_time_bias = np.exp(stat("820 lb, all", base, "filling time", "mean_log_ratio"))
    medium_time_bias = np.exp(stat("440 lb, all", base, "filling time", "mean_log_ratio"))
    light_time_bias = np.exp(stat("200 lb, all", base, "filling time", "mean_log_ratio"))
    overall = [r for r in statistics if r["group"] == "all" or r["group"].endswith(", all")]
    lines = [
        "# Validation against the 76 field drops (Heinrich 1972, Tables I-III)",
        "",
        "Predicted over measured, per drop: `mean_log_ratio` is the bias (e^mean is the typical ratio),",
        "`rms_log_ratio` the total scatter, `median_abs_error_percent` the median of |predicted/measured - 1|.",
        "The 28 ft canopy with C_D = 0.75 and D_pmax = 0.70 D_o, as the paper's tables were computed.",
        "",
        "## Where the theory fails",
        "",
        f"* **Filling time of the loaded canopies.** The theory's t_f is {100 * (1 - medium_time_bias):.0f} % "
        f"shorter than measured for 440 lb and {100 * (1 - heavy_time_bias):.0f} % for 820 lb (geometric mean), "
        f"against {100 * (1 - light_time_bias):.0f} % for 200 lb. The paper (section 8) gives two reasons: the "
        "field tests define filling time as snatch to the steady projected area, not as the instant the "
        "inflow has filled the hemisphere, and short squidding of the heavily loaded canopy, which the "
        "theory has no provision for."
        + (" Its failure grows with the canopy loading, as the paper says."
           if light_time_bias > medium_time_bias > heavy_time_bias else ""),
        (f"* **Scatter of the forces.** Even where the bias is small the field forces scatter by "
        f"{stat('all', base, 'peak force', 'rms_log_ratio'):.2f} in log ratio "
        f"(median error {stat('all', base, 'peak force'):.0f} %), about what the paper's own calculated "
        f"values show against the same drops (median {stat('all', PAPER, 'peak force'):.0f} % over the "
        "200 and 440 lb drops that its curves cover). Part of it is the tests' irregularities (the paper "
        "circles extremely low forces of the heavier canopies)."),
        (f"* **820 lb forces** are under-predicted (typical ratio "
        f"{np.exp(stat('820 lb, all', base, 'peak force', 'mean_log_ratio')):.2f}); Table V's averaged "
        f"porosity gives {np.exp(stat('820 lb, all', 'closed, Table V', 'peak force', 'mean_log_ratio')):.2f}, "
        "better, as section 9 says, but not enough to remove the bias."),
        "",
        "## Beyond the paper, judged out of sample",
        "",
        "* `numerical`: eqns 1 and 3 integrated without the curve fits (no fitting).",
        "* Table V porosity for 820 lb: section 9's velocity-averaged porosity (no fitting).",
        (f"* `{FIELD_FACTOR}`: t = k_W t_f with k_W, per weight, the geometric mean of measured over "
        "predicted filling time on the *other two* altitudes; each altitude's drops are scored with a factor "
        "they did not inform."),
        "",
        _markdown_table(
            [{"variant": r["variant"], "quantity": r["quantity"], "n": r["n"],
              "mean log ratio": r["mean_log_ratio"], "rms log ratio": r["rms_log_ratio"],
              "median error %": r["median_abs_error_percent"]}
             for r in statistics if r["group"] == "all"],
            ["variant", "quantity", "n", "mean log ratio", "rms log ratio", "median error %"],
            {"mean log ratio": "+.3f", "rms log ratio": ".3f", "median error %": ".1f"}),
        "",
        _refinement_verdicts(statistics),
        "",
        "## Per weight",
        "",
        _markdown_table(
            [{"group": r["group"], "variant": r["variant"], "quantity": r["quantity"], "n": r["n"],
              "mean log ratio": r["mean_log_ratio"], "rms log ratio": r["rms_log_ratio"],
              "median error %": r["median_abs_error_percent"]} for r in overall if r["group"] != "all"],
            ["group", "variant", "quantity", "n", "mean log ratio", "rms log ratio", "median error %"],
            {"mean log ratio": "+.3f", "rms log ratio": ".3f", "median error %": ".1f"}),
        "",
        ("Every weight and altitude group is in `validation-statistics.csv`; every drop with every "
        "prediction in `validation-drops.csv`."),
        "",
        "## Figures (as the paper's Figs 3-8)",
        "",
    ]
    lines += [f"![{path.stem}]({path.name})" for path in figures]
    return "\n".join(lines) + "\n"


def _refinement_verdicts(statistics):
    base = VARIANTS[0].name

    def rms(variant, quantity, group="all"):
        return _find(statistics, group=group, variant=variant, quantity=quantity)["rms_log_ratio"]

    verdicts = []
    for variant, quantity, group in (("numerical, Table IV", "peak force", "all"),
                                     ("numerical, Table IV", "filling time", "all"),
                                     ("closed, Table V", "peak force", "820 lb, all"),
                                     (FIELD_FACTOR, "filling time", "all")):
        new, old = rms(variant, quantity, group), rms(base, quantity, group)
        word = "beats" if new < old else "does not beat"
        verdicts.append(f"* {variant}, {quantity} ({group}): rms log ratio {new:.3f} against {old:.3f} for "
                        f"the paper's closed form: it {word} the paper.")
    return "\n".join(verdicts)


def run_altitude_study(output, weights, altitudes, velocities, trajectory=False):
    """`jsbchute altitude-study`: the sweep (CSV written as it goes), Figs 9-11. Returns the paths."""
    from .plots import plot_altitude_study

    directory = prepare_output(output)
    name = "altitude-study-trajectory" if trajectory else "altitude-study"
    columns = TRAJECTORY_COLUMNS if trajectory else ALTITUDE_COLUMNS
    total = len(weights) * len(altitudes) * len(velocities)
    study = trajectory_altitude_study if trajectory else altitude_study
    with RowWriter(directory / f"{name}.csv", columns) as writer, _progress(total, name) as progress:
        points = study(writer, weights, altitudes, velocities, progress)
    figure = plot_altitude_study(points, measured_force_curves(weights))
    return {"csv": writer.path, "plot": _save(figure, directory / f"{name}.png")}


def run_sensitivity(output, velocities):
    """`jsbchute sensitivity`: section 9's variations, the changes at 400 fps, plots and a report."""
    from .plots import plot_variations

    directory = prepare_output(output)
    total = sum((1 if table == "table-v" else len(TEST_WEIGHTS_LB)) * len(TEST_ALTITUDES_FT)
                for _, _, table in SENSITIVITY_CASES.values())
    with RowWriter(directory / "sensitivity.csv", SENSITIVITY_COLUMNS) as writer, \
            _progress(total, "sensitivity") as progress:
        results = sensitivity_study(writer, velocities, progress)
    changes = sensitivity_changes(results, velocities)
    with RowWriter(directory / "sensitivity-changes.csv", list(changes[0])) as writer:
        for row in changes:
            writer.write(row)
    figures = []
    for weight in TEST_WEIGHTS_LB:
        series = {case: values for (case, w, h), values in results.items() if w == weight and h == 13000.0}
        figures.append(_save(plot_variations(velocities, series, f"Section 9 variations, {weight} lb at 13,000 ft"),
                             directory / f"sensitivity-{weight}lb-13000ft.png"))
    report = directory / "sensitivity-report.md"
    report.write_text(sensitivity_report(changes, figures))
    return {"csv": directory / "sensitivity.csv", "changes": directory / "sensitivity-changes.csv",
            "figures": figures, "report": report}


def sensitivity_report(changes, figures):
    lines = ["# Sensitivity to the inputs (section 9)", "",
             ("Changes against the base case (D_pmax 0.70 D_o, C_D 0.75, Table IV porosity; C_D 0.80 against "
             "C_D 0.70) at the snatch velocity nearest 400 fps, closed solver."), ""]
    for case, (words, _) in SECTION_9_CLAIMS.items():
        rows = [r for r in changes if r["case"] == case]
        forces = [r["force_change_percent"] for r in rows]
        lines.append(f"* **{case}**: the paper, {words}; this project, {min(forces):+.1f} % to "
                     f"{max(forces):+.1f} % over the weights and altitudes.")
    lines += ["", _markdown_table(changes, ["case", "against", "weight_lb", "altitude_ft", "velocity_fps",
                                            "force_change_percent", "filling_time_change_percent"],
                                  {"force_change_percent": "+.1f", "filling_time_change_percent": "+.1f",
                                   "weight_lb": ".0f", "altitude_ft": ".0f", "velocity_fps": ".0f"}), ""]
    lines += [f"![{path.stem}]({path.name})" for path in figures]
    return "\n".join(lines) + "\n"


def run_compare(output, ramp_time_s):
    """`jsbchute compare`: the opening methods at every measured drop, statistics, plot and report."""
    from .plots import plot_method_comparison

    directory = prepare_output(output)
    with RowWriter(directory / "compare.csv", COMPARE_COLUMNS) as writer:
        drops, forces = compare_methods(writer, ramp_time_s)
    statistics = method_statistics(drops, forces)
    with RowWriter(directory / "compare-statistics.csv", list(statistics[0])) as writer:
        for row in statistics:
            writer.write(row)
    plot = _save(plot_method_comparison(drops.force_lbs, forces), directory / "compare.png")
    report = directory / "compare-report.md"
    report.write_text("\n".join([
        "# Opening methods against the 76 field drops", "",
        ("Peak force on the payload: the 1972 theory (closed form, Table IV porosity); full drag at snatch "
        "(RocketPy, OpenRocket); the drag area ramped linearly over a chosen time with no added mass "
        f"(JSBSim's ball_chute; here {ramp_time_s:g} s); the same ramp over the theory's own t_f, no added "
        "mass. The ramps are solved exactly (see jsbchute.methods)."), "",
        _markdown_table(statistics, ["group", "method", "n", "mean_log_ratio", "rms_log_ratio",
                                     "median_abs_error_percent"],
                        {"mean_log_ratio": "+.3f", "rms_log_ratio": ".3f", "median_abs_error_percent": ".1f"}),
        "", f"![compare]({plot.name})", ""]))
    return {"csv": directory / "compare.csv", "statistics": directory / "compare-statistics.csv",
            "plot": plot, "report": report}
