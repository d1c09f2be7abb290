"""Text and JSON renderings of results; no physics here."""

import numpy as np

from ..paper import TABLE_OF_WEIGHT
from .tables import json_ready

#: Output keys of one opening, in order, with their labels and units.
OPENING_FIELDS = (
    ("filling_time_s", "filling time t_f (eqn 12)", "s", ".3f"),
    ("peak_force_lbs", "peak opening force", "lb", ".0f"),
    ("peak_time_s", "time of the peak after snatch", "s", ".3f"),
    ("opening_force_coefficient", "opening-force coefficient F/(q_s (C_D S)max)", "", ".3f"),
    ("filling_distance_ft", "filling distance v_s t_f (eqn 14)", "ft", ".1f"),
    ("A", "mass parameter A (eqn 11)", "", ".3f"),
    ("B", "drag parameter B (eqn 11)", "s/ft", ".4f"),
    ("sigma", "density ratio sigma", "", ".4f"),
)


def opening_record(solution, inputs):
    """One scalar opening as a JSON-ready dict (no NaN: missing values are None)."""
    record = json_ready({key: float(getattr(solution, key)) for key, *_ in OPENING_FIELDS})
    record["fills"] = bool(solution.fills)
    record["status"] = "ok" if solution.fills else "does not fill"
    record["solver"] = solution.solver
    if solution.fills:
        at_peak = solution.history(np.array([float(solution.peak_time_s / solution.filling_time_s)]))
        record["force_terms_at_peak_lbs"] = {
            "drag": float(at_peak.drag_lbs.ravel()[0]),
            "mass_rate": float(at_peak.mass_rate_lbs.ravel()[0]),
            "inertia": float(at_peak.inertia_lbs.ravel()[0]),
        }
    record["inputs"] = inputs
    return record


def opening_summary(record):
    """Readable multi-line summary of :func:`opening_record`'s dict."""
    inputs = record["inputs"]
    lines = [
        f"Parachute opening, {record['solver']} solver (Heinrich 1972)",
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
    for key, label, unit, fmt in OPENING_FIELDS[:-1]:
        lines.append(f"  {label:<46} {format(record[key], fmt):>10} {unit}")
    terms = record["force_terms_at_peak_lbs"]
    lines.append(
        f"  at the peak: drag {terms['drag']:.0f} lb + mass rate {terms['mass_rate']:.0f} lb"
        f" + inertia {terms['inertia']:.0f} lb (eqn 1)"
    )
    return "\n".join(lines)


def tables_report(comparison):
    """The paper's calculated Tables I and II beside this project's values."""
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
    """Readable multi-line summary of a drop."""
    s = summary
    canopy = s.canopy
    lines = [
        f"Drop: {s.script} ({s.solver} opening model) - status: {s.status}",
        (f"  payload {s.weight_lb:.0f} lb; canopy D_o {canopy['diameter_ft']:.1f} ft, C_D {canopy['cd']:.2f}, "
        f"D_pmax/D_o {canopy['max_diameter_ratio']:.2f}, L_s {canopy['line_length_ft']:.1f} ft, "
        f"porosity {canopy['porosity']:.4f}"),
        f"  release       t = {s.release_time_s:.2f} s at {s.release_altitude_ft:.0f} ft",
        f"  deployment    t = {_value(s.deploy_time_s, '.2f', 's')}",
        (f"  snatch        t = {_value(s.snatch_time_s, '.2f', 's')}, altitude "
        f"{_value(s.snatch_altitude_ft, '.0f', 'ft')}, velocity {_value(s.snatch_velocity_fps, '.1f', 'ft/s')}, "
        f"sigma {_value(s.snatch_sigma, '.4f')}"),
        f"  filling time  {_value(s.filling_time_s, '.3f', 's')}",
        (f"  peak force    {_value(s.peak_force_lbs, '.0f', 'lb')} = {_value(s.peak_load_factor_g, '.1f', 'g')} "
        f"at t = {_value(s.peak_time_s, '.3f', 's')}"),
        f"  descent rate  {_value(s.descent_rate_fps, '.1f', 'ft/s')} at ground contact",
        (f"  landing       t = {_value(s.landing_time_s, '.1f', 's')}, {_value(s.landing_north_ft, '.0f', 'ft')} "
        f"north and {_value(s.landing_east_ft, '.0f', 'ft')} east of release (drift {_value(s.drift_ft, '.0f', 'ft')})"),
    ]
    return "\n".join(lines)
