"""What the commands print: text (and an opening's JSON record) from result values; no physics here.

The study summaries are the parts of their Markdown reports that the command
line prints, so :mod:`jsbchute.output.reports` builds its reports from them.
"""

import math

import numpy as np

from ..paper import SECTION_9_CLAIMS, TABLE_OF_WEIGHT, TEST_WEIGHTS_LB
from .tables import json_ready

#: The solvers of the paper's theory, and the paper, named in an opening's summary (another model by itself).
THEORY = ("closed", "numerical")
PAPER = "Heinrich 1972"
#: Output keys of one opening, in order, with their labels and units.
OPENING_FIELDS = (
    ("filling_time_s", "filling time t_f", "s", ".3f"),
    ("peak_force_lbs", "peak opening force", "lb", ".0f"),
    ("peak_time_s", "time of the peak after snatch", "s", ".3f"),
    ("opening_force_coefficient", "opening-force coefficient F/(q_s (C_D S)max)", "", ".3f"),
    ("filling_distance_ft", "filling distance v_s t_f (eqn 14)", "ft", ".1f"),
    ("A", "mass parameter A (eqn 11)", "", ".3f"),
    ("B", "drag parameter B (eqn 11)", "s/ft", ".4f"),
    ("sigma", "density ratio sigma", "", ".4f"),
)


def opening_record(solution, inputs):
    """One scalar opening as a JSON-ready dict (no NaN: missing values are None).

    Parameters
    ----------
    solution : jsbchute.opening.OpeningSolution
        A scalar opening.
    inputs : dict
        The inputs to repeat under ``"inputs"`` (weight [lb], velocity [ft/s], ...).

    Returns
    -------
    dict
        The keys of :data:`OPENING_FIELDS` (s, lb, ft, s/ft), ``fills``, ``status``,
        ``solver``, ``model`` (its description), the eqn 1 terms at the peak [lb] when it fills (None for a model that
        gives the peak only, such as ``pflanz``), and ``inputs``.
    """
    record = json_ready({key: float(getattr(solution, key)) for key, *_ in OPENING_FIELDS})
    record["fills"] = bool(solution.fills)
    record["status"] = "ok" if solution.fills else "does not fill"
    record["solver"] = solution.solver
    record["model"] = solution.model.description
    if solution.fills and not _has_history(solution):
        record["force_terms_at_peak_lbs"] = None
    elif solution.fills:
        at_peak = solution.history(np.array([float(solution.peak_time_s / solution.filling_time_s)]))
        record["force_terms_at_peak_lbs"] = {
            "drag": float(at_peak.drag_lbs.ravel()[0]),
            "mass_rate": float(at_peak.mass_rate_lbs.ravel()[0]),
            "inertia": float(at_peak.inertia_lbs.ravel()[0]),
        }
    record["inputs"] = inputs
    return record


def _has_history(solution):
    """Whether the solution's model gives a force history (a peak-load method or an instant opening does not)."""
    return bool(solution.model.flies_drops and float(solution.filling_time_s) > 0.0)


def opening_summary(record):
    """The printed summary of one opening.

    Parameters
    ----------
    record : dict
        From :func:`opening_record`.

    Returns
    -------
    str
        Several lines.
    """
    inputs = record["inputs"]
    lines = [
        f"Parachute opening, {record['solver']} solver ({PAPER if record['solver'] in THEORY else record['model']})",
        (f"  suspended weight {inputs['weight_lb']:.1f} lb, snatch velocity {inputs['velocity_fps']:.1f} ft/s, "
        f"sigma {record['sigma']:.4f}"),
        (f"  canopy D_o {inputs['diameter_ft']:.2f} ft, C_D {inputs['cd']:.3f}, D_pmax/D_o "
        f"{inputs['max_diameter_ratio']:.3f}, L_s {inputs['line_length_ft']:.2f} ft, porosity {inputs['porosity']:.4f}"),
    ]
    if not record["fills"]:
        lines.append(
            "  The canopy does not fill: eqn 12 has no root. The load slows down before the inflow,"
            " less the outflow through the cloth, reaches the canopy's volume."
        )
        return "\n".join(lines)
    if inputs.get("gravity_fps2") is not None:
        lines.append(f"  flight path {inputs['flight_path_angle_deg']:.1f} deg below the horizontal, gravity "
                     f"{inputs['gravity_fps2']:.3f} ft/s^2")
    for key, label, unit, fmt in OPENING_FIELDS[:-1]:
        if record[key] is not None:
            lines.append(f"  {label:<46} {format(record[key], fmt):>10} {unit}")
    terms = record["force_terms_at_peak_lbs"]
    if terms is not None:
        lines.append(
            f"  at the peak: drag {terms['drag']:.0f} lb + mass rate {terms['mass_rate']:.0f} lb"
            f" + inertia {terms['inertia']:.0f} lb (eqn 1)"
        )
    envelope = record.get("envelope")
    if envelope:
        lines.append(
            f"  field-drop envelope: R_m {envelope['mass_ratio']:.2f} (suspended mass), canopy loading "
            f"{envelope['canopy_loading_psf']:.2f} psf, snatch Mach {envelope['snatch_mach']:.3f}")
        if envelope["peak_force_p05_lbs"] is None:
            lines.append(f"  {envelope['interval_note']}")
        else:
            lines.append(
                f"  90 % interval ({envelope['interval_model']}): peak force {envelope['peak_force_p05_lbs']:.0f}-"
                f"{envelope['peak_force_p95_lbs']:.0f} lb, filling time {envelope['filling_time_p05_s']:.3f}-"
                f"{envelope['filling_time_p95_s']:.3f} s")
        if envelope["extrapolated"]:
            lines.append(f"  extrapolated: {envelope['extrapolation']}")
    return "\n".join(lines)


def tables_report(comparison):
    """The paper's calculated Tables I and II beside this project's values.

    Parameters
    ----------
    comparison : jsbchute.studies.validation.TableComparison
        The rows and this project's filling times [s] and forces [lb] for them.

    Returns
    -------
    str
        A title, a header, one line per row and the largest differences [%].
    """
    header = (f"{'table':<6}{'W lb':>6}{'h ft':>8}{'v fps':>8}{'t_f paper':>11}{'t_f here':>10}{'diff %':>8}"
              f"{'F paper':>10}{'F here':>10}{'diff %':>8}")
    lines = [("Tables I and II, calculated rows: paper vs this project "
             "(28 ft canopy, C_D 0.75, D_pmax 0.70 D_o, Table IV porosity)"), header]
    for row, tf, dtf, force, dforce in zip(comparison.rows, comparison.filling_time_s,
                                          comparison.filling_time_error_percent, comparison.force_lbs,
                                          comparison.force_error_percent):
        lines.append(
            f"{TABLE_OF_WEIGHT[int(row.weight_lb)]:<6}{row.weight_lb:>6.0f}{row.altitude_ft:>8.0f}"
            f"{row.velocity_fps:>8.1f}{row.filling_time_s:>11.3f}{tf:>10.3f}{dtf:>+8.1f}"
            f"{row.force_lbs:>10.0f}{force:>10.0f}{dforce:>+8.1f}"
        )
    lines.append(
        f"largest difference: filling time {np.max(np.abs(comparison.filling_time_error_percent)):.1f} %, "
        f"force {np.max(np.abs(comparison.force_error_percent)):.1f} %"
    )
    return "\n".join(lines)


def _value(value, fmt, unit=""):
    return "-" if value is None else f"{format(value, fmt)}{(' ' + unit) if unit else ''}"


def drop_summary(summary):
    """The printed summary of a drop.

    Parameters
    ----------
    summary : jsbchute.coupling.drop.DropSummary
        The drop's summary.

    Returns
    -------
    str
        Several lines; ``-`` for what did not happen.
    """
    s = summary
    canopy = s.canopy
    lines = [
        f"Drop: {s.script} ({s.solver} opening model) - status: {s.status}",
        (f"  payload {s.weight_lb:.0f} lb; canopy D_o {canopy['diameter_ft']:.1f} ft, C_D {canopy['cd']:.2f}, "
        f"D_pmax/D_o {canopy['max_diameter_ratio']:.2f}, L_s {canopy['line_length_ft']:.1f} ft, "
        f"porosity {canopy['porosity']:.4f}"),
        f"  release       t = {s.release_time_s:.2f} s at {s.release_altitude_ft:.0f} ft MSL",
        f"  deployment    t = {_value(s.deploy_time_s, '.2f', 's')}",
        (f"  snatch        t = {_value(s.snatch_time_s, '.2f', 's')}, altitude "
        f"{_value(s.snatch_altitude_ft, '.0f', 'ft MSL')}, velocity {_value(s.snatch_velocity_fps, '.1f', 'ft/s')}, "
        f"sigma {_value(s.snatch_sigma, '.4f')}"),
        f"  filling time  {_value(s.filling_time_s, '.3f', 's')}",
        (f"  peak force    {_value(s.peak_force_lbs, '.0f', 'lb')} = {_value(s.peak_load_factor_g, '.1f', 'g')} "
        f"at t = {_value(s.peak_time_s, '.3f', 's')}"),
        f"  descent rate  {_value(s.descent_rate_fps, '.1f', 'ft/s')} at ground contact",
        (f"  landing       t = {_value(s.landing_time_s, '.1f', 's')}, {_value(s.landing_north_ft, '.0f', 'ft')} "
        f"north and {_value(s.landing_east_ft, '.0f', 'ft')} east of release (drift {_value(s.drift_ft, '.0f', 'ft')})"),
        (f"  drift         forward throw {_value(s.forward_throw_ft, '.0f', 'ft')} through the air, wind drift "
         f"{_value(s.wind_drift_ft, '.0f', 'ft')}; impact {_value(s.impact_speed_fps, '.1f', 'ft/s')}"),
        (f"  90 % interval peak force {_value(s.peak_force_p05_lbs, '.0f', 'lb')} to "
         f"{_value(s.peak_force_p95_lbs, '.0f', 'lb')}, filling time {_value(s.filling_time_p05_s, '.2f', 's')} to "
         f"{_value(s.filling_time_p95_s, '.2f', 's')} (of the last opening, at the field tests' definition)"),
    ]
    if s.detail and s.status.is_result:
        lines.insert(1, f"  {s.detail}")
    extrapolated = [w.removeprefix("extrapolated: ") for w in s.warnings if w.startswith("extrapolated: ")]
    lines += [f"  warning: {w}" for w in s.warnings if not w.startswith("extrapolated: ")]
    if extrapolated:
        lines.append("  extrapolated: " + "; ".join(extrapolated))
    if len(s.stages) > 1 or any(stage["canopy_count"] > 1 for stage in s.stages):
        lines.append("  openings (force of all N canopies, and of one):")
        for stage in s.stages:
            count = stage["canopy_count"]
            lines.append(
                f"    {stage['name']:<10} {stage['stage'] + ' to ' + stage['opens_to']:<24} "
                f"t = {stage['snatch_time_s']:.2f} s at {stage['snatch_altitude_ft']:.0f} ft MSL, "
                f"{stage['snatch_velocity_fps']:.1f} ft/s; t_f {_value(stage['filling_time_s'], '.3f', 's')}; "
                f"peak {_value(stage['peak_force_lbs'], '.0f', 'lb')}"
                + (f" ({count} x {_value(stage['peak_force_per_canopy_lbs'], '.0f', 'lb')})" if count > 1 else "")
                + f" = {_value(stage['peak_load_factor_g'], '.1f', 'g')}")
    return "\n".join(lines)


def carp_summary(carp):
    """The printed summary of a computed air release point.

    Parameters
    ----------
    carp : jsbchute.mission.results.CarpResult
        From :func:`jsbchute.mission.carp.find_carp`.

    Returns
    -------
    str
        Five lines: the point [deg], its offsets [ft] and the search, the time of
        fall [s], throw and drift [ft], the snatch conditions and the opening, the
        opening model and the main opening's 90 % interval [lb, s] or that it is
        extrapolated; a line per warning; a line per load of a stick (its exit
        time [s] and impact [ft]).
    """
    stick = carp.stick
    loads = "" if len(stick) < 2 else (
        f"\n  stick of {len(stick)} loads, the first released at the point above, the centre landing on the "
        "drop zone:" + "".join(
            f"\n    load {load.load}: exits at +{load.exit_time_s:.2f} s, lands {load.impact_north_ft:+.0f} "
            f"ft north, {load.impact_east_ft:+.0f} ft east of the drop zone" for load in stick))
    return (f"computed air release point: {carp.release_latitude_deg:.6f}, {carp.release_longitude_deg:.6f}"
            " (WGS 84; track, north and wind directions true, not magnetic)"
            f"\n  {carp.release_offset_along_track_ft:+.0f} ft along and {carp.release_offset_cross_track_ft:+.0f}"
            f" ft across the track from the drop zone; miss {carp.miss_distance_ft:.1f} ft after "
            f"{carp.iterations} drops ({carp.status})"
            f"\n  time of fall {carp.time_of_fall_s:.1f} s, forward throw {carp.forward_throw_ft:.0f} ft, "
            f"drift {carp.drift_ft:.0f} ft"
            f"\n  snatch at {carp.snatch_altitude_ft:.0f} ft above sea level, {carp.snatch_velocity_fps:.0f} ft/s; "
            f"filling time {carp.filling_time_s:.2f} s; peak force {carp.peak_force_lbs:.0f} lb "
            f"({carp.peak_load_factor_g:.1f} g)\n  " + _carp_opening_line(carp)
            + "".join(f"\n  warning: {line}" for line in carp.warnings) + loads)


def _carp_opening_line(carp):
    """The CARP's line of its opening model, the main opening's 90 % interval and its envelope."""
    line = f"opening model {carp.solver or '-'}"
    if carp.peak_force_p05_lbs is not None:
        line += (f"; 90 % interval: peak force {carp.peak_force_p05_lbs:.0f} to {carp.peak_force_p95_lbs:.0f} lb, "
                 f"filling time {_value(carp.filling_time_p05_s, '.2f')} to {_value(carp.filling_time_p95_s, '.2f')} s "
                 "(as the field tests time it)")
    if carp.extrapolated:
        reason = (carp.envelope or {}).get("reason")
        line += "; extrapolated" + (f" ({reason})" if reason else ": outside the 76 field drops' envelope")
    elif carp.extrapolated is None:
        line += "; envelope not assessed"
    return line


def montecarlo_summary(carp, result):
    """The printed summary of a Monte Carlo run.

    Parameters
    ----------
    carp : jsbchute.mission.results.CarpResult
        The release point flown from (:func:`jsbchute.mission.carp.find_carp`).
    result : jsbchute.mission.results.MissionSummary
        The dispersion (:func:`jsbchute.mission.dispersion.mission_summary`).

    Returns
    -------
    str
        The release point and the sample counts; with enough samples the mean
        point of impact, the CEPs, the ellipses [ft, deg] and the peak-force
        percentiles [lb].
    """
    lines = [(f"computed air release point: {carp.release_latitude_deg:.6f}, {carp.release_longitude_deg:.6f} "
             f"({carp.release_offset_along_track_ft:+.0f} ft along, {carp.release_offset_cross_track_ft:+.0f} ft "
             "across the track from the drop zone)"),
             f"samples: {result.samples}, ok {result.ok}, failed {result.failed}"]
    if result.per_load is not None:
        loads = len(result.per_load)
        lines[-1] = (f"drops: {result.samples} ({result.samples // loads} samples x {loads} loads), "
                     f"ok {result.ok}, failed {result.failed}")
    lines += _outcome_lines(carp, result)
    if result.has_ellipses:
        lines += [
            (f"mean point of impact: {result.mean_point_of_impact_north_ft:+.0f} ft north, "
            f"{result.mean_point_of_impact_east_ft:+.0f} ft east of the target"),
            (f"CEP about the target {result.cep_about_target_ft:.0f} ft, about the mean point "
            f"{result.cep_about_mean_point_ft:.0f} ft"),
        ]
        # A stick's pooled ellipses hold the loads' deliberate spacing: each load's own are below.
        pooled = " of all the loads pooled (the stick's spacing in them)" if result.per_load is not None else ""
        for label, e in result.ellipses.items():
            lines.append(f"{label} ellipse{pooled}: {e.semi_major_ft:.0f} x {e.semi_minor_ft:.0f} ft (semi-axes), "
                         f"major axis toward {e.major_axis_bearing_deg:.0f} deg")
        p = result.peak_force_percentiles_lbs
        lines.append(f"peak force: median {p['p50']:.0f} lb, 95th percentile {p['p95']:.0f} lb, "
                     f"99th {p['p99']:.0f} lb" + (f", {result.peak_force_uncertainty}"
                                                  if result.peak_force_uncertainty else ""))
    lines += _per_load_lines(result.per_load or [])
    if result.inside_probability is not None:
        lines += _inside_lines(result)
    return "\n".join(lines)


def _outcome_lines(carp, result):
    """A run's lines of its opening model, the drops not ``ok`` by status, the extrapolated and warned ones."""
    lines = [f"opening model: {result.solver or carp.solver or '-'}"]
    if result.statuses:
        lines.append("not ok: " + ", ".join(f"{status} {count}" for status, count in result.statuses.items()))
    if result.extrapolated:
        lines.append(f"extrapolated: {result.extrapolated} of {result.samples} drops opened outside the 76 field "
                     "drops' envelope")
    if result.with_warnings:
        lines.append(f"warnings: {result.with_warnings} of {result.samples} drops carry one (see samples' warnings)")
    lines += [f"warning (the CARP's nominal drop): {line}" for line in carp.warnings]
    return lines


def _per_load_lines(per_load):
    """Each load's own dispersion (its mean point, CEP and ellipses, numbered from 1) and the stick's spread: how
    far apart the first and the last load's mean points land [ft]."""
    lines = []
    for load, part in enumerate(per_load, start=1):
        if part.has_ellipses:
            own = ", ".join(f"{label} {e.semi_major_ft:.0f} x {e.semi_minor_ft:.0f} ft toward "
                            f"{e.major_axis_bearing_deg:.0f} deg" for label, e in part.ellipses.items())
            lines.append(f"load {load}: mean point of impact {part.mean_point_of_impact_north_ft:+.0f} ft north, "
                         f"{part.mean_point_of_impact_east_ft:+.0f} ft east; CEP about it "
                         f"{part.cep_about_mean_point_ft:.0f} ft; its ellipses {own} ({part.ok} of {part.samples} "
                         "landed)")
    placed = [(load, part) for load, part in enumerate(per_load, start=1) if part.has_ellipses]
    if len(placed) > 1:
        (one, first), (other, last) = placed[0], placed[-1]
        spread = math.hypot(last.mean_point_of_impact_north_ft - first.mean_point_of_impact_north_ft,
                            last.mean_point_of_impact_east_ft - first.mean_point_of_impact_east_ft)
        lines.append(f"stick spread: load {one}'s and load {other}'s mean points of impact {spread:.0f} ft apart")
    return lines


def _inside_lines(result):
    """The lines of a run's share inside the drop zone and its release window."""
    inside = result.inside_probability
    per_load = ", ".join("-" if p is None else f"{p:.0%}" for p in inside.loads)
    stick = "-" if inside.stick is None else f"{inside.stick:.0%}"
    window, distance = result.release_window_s, result.release_window_ft
    return [f"inside the drop zone: {stick} of the drops" + (f" (per load {per_load})" if len(inside.loads) > 1
                                                               else ""),
            "release window: none (fewer than 90 % land inside when released at the CARP)" if window is None
            else f"release window (90 % inside): {window.early:+.1f} s to {window.late:+.1f} s about "
                 f"the CARP ({distance.early:+.0f} ft to {distance.late:+.0f} ft along the track)"]


def markdown_row(row, columns, formats=None):
    """One row of a Markdown table.

    Parameters
    ----------
    row : dict
        Values by column; None, NaN and inf are shown as ``-``.
    columns : sequence of str
        The columns shown, in order.
    formats : dict, optional
        Column -> format spec of its floats (e.g. ``"+.3f"``).

    Returns
    -------
    str
    """
    formats = formats or {}
    cells = []
    for column in columns:
        value = row.get(column)
        if value is None or (isinstance(value, float) and not np.isfinite(value)):
            cells.append("-")
        else:
            cells.append(format(value, formats.get(column, "")) if isinstance(value, float) else str(value))
    return "| " + " | ".join(cells) + " |"


def markdown_table(rows, columns, formats=None):
    """A Markdown table: header, separator and one line per row (see :func:`markdown_row`).

    Parameters
    ----------
    rows : iterable of dict
        Values by column.
    columns : sequence of str
        The columns shown, in order, also the header.
    formats : dict, optional
        Column -> format spec of its floats.

    Returns
    -------
    str
    """
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += [markdown_row(row, columns, formats) for row in rows]
    return "\n".join(lines)


def validation_summary(findings):
    """The top of the validation report, which ``jsbchute validate`` prints: where the theory fails.

    Parameters
    ----------
    findings : jsbchute.studies.validation.Findings
        The numbers it states (ratios, rms log ratios, median errors [%]).

    Returns
    -------
    str
        Markdown: the title, how the drops are scored, and three findings.
    """
    light, medium, heavy = (findings.filling_time_ratio[w] for w in TEST_WEIGHTS_LB)
    lines = [
        "# Validation against the 76 field drops (Heinrich 1972, Tables I-III)",
        "",
        "Predicted over measured, per drop: `mean_log_ratio` is the bias (e^mean is the typical ratio),",
        "`rms_log_ratio` the total scatter, `median_abs_error_percent` the median of |predicted/measured - 1|.",
        "The 28 ft canopy with C_D = 0.75 and D_pmax = 0.70 D_o, as the paper's tables were computed.",
        "",
        "## Where the theory fails",
        "",
        f"* **Filling time of the loaded canopies.** The theory's t_f is {100 * (1 - medium):.0f} % "
        f"shorter than measured for 440 lb and {100 * (1 - heavy):.0f} % for 820 lb (geometric mean), "
        f"against {100 * (1 - light):.0f} % for 200 lb. The paper (section 8) gives two reasons: the "
        "field tests define filling time as snatch to the steady projected area, not as the instant the "
        "inflow has filled the hemisphere, and short squidding of the heavily loaded canopy, which the "
        "theory has no provision for."
        + (" Its failure grows with the canopy loading, as the paper says." if light > medium > heavy else ""),
        (f"* **Scatter of the forces.** Even where the bias is small the field forces scatter by "
        f"{findings.force_rms_log_ratio:.2f} in log ratio "
        f"(median error {findings.force_median_error_percent:.0f} %), about what the paper's own calculated "
        f"values show against the same drops (median {findings.paper_force_median_error_percent:.0f} % over the "
        "200 and 440 lb drops that its curves cover). Part of it is the tests' irregularities (the paper "
        "circles extremely low forces of the heavier canopies)."),
        (f"* **820 lb forces** are under-predicted (typical ratio {findings.heavy_force_ratio:.2f}); Table V's "
        f"averaged porosity gives {findings.heavy_force_ratio_table_v:.2f}, "
        "better, as section 9 says, but not enough to remove the bias."),
    ]
    return "\n".join(lines)


def sensitivity_summary(changes):
    """Section 9's claims beside this project's changes, which ``jsbchute sensitivity`` prints.

    Parameters
    ----------
    changes : list of dict
        From :func:`jsbchute.studies.sweeps.sensitivity_changes` (changes [%]).

    Returns
    -------
    str
        One Markdown bullet per claim, with the range of this project's force changes [%]
        (over the openings that fill at the velocity compared).
    """
    lines = []
    for case, (words, _) in SECTION_9_CLAIMS.items():
        forces = [r["force_change_percent"] for r in changes if r["case"] == case
                  and np.isfinite(r["force_change_percent"])]
        ours = (f"{min(forces):+.1f} % to {max(forces):+.1f} % over the weights and altitudes" if forces
                else "none: at the velocity compared the canopy does not fill")
        lines.append(f"* **{case}**: the paper, {words}; this project, {ours}.")
    return "\n".join(lines)


#: The table of the opening methods' statistics: columns and float formats.
COMPARE_COLUMNS = ("group", "method", "n", "mean_log_ratio", "rms_log_ratio", "median_abs_error_percent")
COMPARE_FORMATS = {"mean_log_ratio": "+.3f", "rms_log_ratio": ".3f", "median_abs_error_percent": ".1f"}


def compare_summary(statistics):
    """The methods' scores over all drops, which ``jsbchute compare`` prints.

    Parameters
    ----------
    statistics : list of dict
        From :func:`jsbchute.studies.sweeps.method_statistics`.

    Returns
    -------
    str
        The ``all`` rows of the report's Markdown table.
    """
    return "\n".join(markdown_row(row, COMPARE_COLUMNS, COMPARE_FORMATS) for row in statistics
                     if row["group"] == "all")


def ballistics_summary(rows):
    """The printed table of a load's parachute ballistic data.

    Parameters
    ----------
    rows : list of jsbchute.mission.results.BallisticEntry
        From :func:`jsbchute.mission.ballistics.ballistic_table`: per height [ft] and
        true airspeed [kt], RF [ft/s], VD [ft], TFC [s], ET [s], DQ [s], time of fall [s].

    Returns
    -------
    str
        A header and a line per row: a drop that did not land open gives its status instead of its data.
    """
    lines = [f"{'height':>8} {'TAS':>6} {'RF':>7} {'VD':>6} {'TFC':>6} {'ET':>5} {'DQ':>5} {'fall':>6}",
             f"{'ft AGL':>8} {'kt':>6} {'ft/s':>7} {'ft':>6} {'s':>6} {'s':>5} {'s':>5} {'s':>6}"]
    for row in rows:
        if row.status != "ok":  # no ballistic data: the drop did not land under its canopy open
            lines.append(f"{row.height_ft:8.0f} {row.true_airspeed_kt:6.1f} {row.status}"
                         + ("" if row.time_of_fall_s is None else f" (fall {row.time_of_fall_s:.1f} s)"))
            continue
        lines.append(f"{row.height_ft:8.0f} {row.true_airspeed_kt:6.1f} {row.rate_of_fall_fps:7.2f} "
                     f"{row.vertical_distance_ft:6.0f} {row.time_of_fall_constant_s:6.2f} "
                     f"{row.exit_time_s:5.2f} {row.deceleration_quotient_s:5.2f} {row.time_of_fall_s:6.1f}")
    return "\n".join(lines)
