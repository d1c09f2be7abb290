"""Batch openings from the records of a cases file: each bad row gets its reason, the rest are solved."""

import numpy as np

from ..errors import InputError
from ..physics.atmosphere import ALTITUDE_LIMIT, SIGMA_LIMIT, density_ratio
from ..physics.canopy import CD_LIMIT, DIAMETER_LIMIT, DIAMETER_RATIO_LIMIT, LINE_LENGTH_LIMIT, Canopy
from ..physics.porosity import POROSITY_LIMIT
from . import solve_opening
from .model import VELOCITY_LIMIT, WEIGHT_LIMIT

REQUIRED_COLUMNS = ("weight_lb", "altitude_ft", "velocity_fps", "diameter_ft", "cd", "porosity", "max_diameter_ratio")
OPTIONAL_COLUMNS = ("line_length_ft", "sigma")
RESULT_COLUMNS = ("filling_time_s", "peak_force_lbs", "peak_time_s", "opening_force_coefficient",
                  "filling_distance_ft", "status")
LIMITS = {
    "weight_lb": WEIGHT_LIMIT,
    "altitude_ft": ALTITUDE_LIMIT,
    "velocity_fps": VELOCITY_LIMIT,
    "diameter_ft": DIAMETER_LIMIT,
    "cd": CD_LIMIT,
    "porosity": POROSITY_LIMIT,
    "max_diameter_ratio": DIAMETER_RATIO_LIMIT,
    "line_length_ft": LINE_LENGTH_LIMIT,
    "sigma": SIGMA_LIMIT,
}


def _numbers(records, column):
    """The column as floats (NaN where empty), and the reason per unparsable cell."""
    values = np.full(len(records), np.nan)
    reasons = [""] * len(records)
    for i, record in enumerate(records):
        text = (record.get(column) or "").strip()
        if not text:
            continue
        try:
            values[i] = float(text)
        except ValueError:
            reasons[i] = f"{column} = {text!r} is not a number"
    return values, reasons


def check_columns(fieldnames):
    """Raise :class:`InputError` if a required column is missing."""
    missing = [c for c in REQUIRED_COLUMNS if c not in fieldnames]
    if "sigma" in fieldnames and "altitude_ft" in missing:
        missing.remove("altitude_ft")
    if missing:
        raise InputError(
            f"cases file lacks the column(s) {', '.join(missing)}; required: {', '.join(REQUIRED_COLUMNS)}"
            f" (sigma may replace altitude_ft); optional: {', '.join(OPTIONAL_COLUMNS)}"
        )


def solve_cases(records, solver="closed"):
    """Solve the cases in ``records`` (dicts of CSV cells); one result dict per record."""
    if not records:
        return []
    check_columns(records[0].keys())
    n = len(records)
    status = [""] * n
    columns = {}
    for column in REQUIRED_COLUMNS + OPTIONAL_COLUMNS:
        values, reasons = _numbers(records, column)
        columns[column] = values
        status = [s or r for s, r in zip(status, reasons)]
    sigma_given = ~np.isnan(columns["sigma"])
    line_given = ~np.isnan(columns["line_length_ft"])
    for column, limit in LIMITS.items():
        values = columns[column]
        if column == "sigma":
            applies = sigma_given
        elif column == "altitude_ft":
            applies = ~sigma_given
        elif column == "line_length_ft":
            applies = line_given
        else:
            applies = np.ones(n, bool)
        bad = applies & limit.violated(values)
        for i in np.flatnonzero(bad):
            if not status[i]:
                status[i] = (f"{column} is missing" if np.isnan(values[i]) else limit.message(column, values[i]))
    valid = np.array([not s for s in status])
    results = [dict(zip(RESULT_COLUMNS[:-1], [None] * 5), status=s) for s in status]
    if valid.any():
        pick = {column: values[valid] for column, values in columns.items()}
        sigma = np.where(sigma_given[valid], pick["sigma"],
                         density_ratio(np.where(sigma_given[valid], 0.0, pick["altitude_ft"])))
        canopy = Canopy(pick["diameter_ft"], pick["cd"], pick["max_diameter_ratio"],
                        np.where(line_given[valid], pick["line_length_ft"], pick["diameter_ft"]))
        solution = solve_opening(pick["weight_lb"], pick["velocity_fps"], canopy, pick["porosity"],
                                 sigma=sigma, solver=solver)
        for k, i in enumerate(np.flatnonzero(valid)):
            if solution.fills[k]:
                results[i] = {name: float(getattr(solution, name)[k]) for name in RESULT_COLUMNS[:-1]}
                results[i]["status"] = "ok"
            else:
                results[i]["status"] = "does not fill: eqn 12 has no root (the load slows before the canopy fills)"
    return results
