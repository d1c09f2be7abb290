"""Batch openings from a table of cases: each bad row gets its reason, the rest are solved.

The cases are the columns :data:`REQUIRED_COLUMNS` (``sigma`` may replace
``altitude_ft``) and optionally :data:`OPTIONAL_COLUMNS` of an Arrow table, a
pandas DataFrame or a mapping of column names to sequences, in the paper's
units (lb, ft, ft/s, deg, ft/s^2). The options of a model
(:data:`OPTION_COLUMNS`: the flight-path angle, gravity and canopy weight of
the ``numerical`` model) are refused with a solver that takes none; with
``flight_path_angle_deg`` or ``gravity_fps2`` the openings are solved with
gravity along the path. A blank optional cell takes its default
(:data:`OPTION_DEFAULTS`; the line length is D_o's, sigma the altitude's). Cells may be numbers or text (the cells of a CSV file);
a missing cell is one rule for every kind of input (a mapping, an Arrow table, a DataFrame, a CSV or
Parquet file): a null or None, a blank cell, a NaN (how pandas writes a missing value) or the text
``nan`` is missing; an infinity is a value that is not finite, refused with its row's reason. Other columns are passed through unchanged;
columns named like the results (:data:`RESULT_COLUMNS`) and duplicate names
are refused, so that no value of the user's is overwritten. The rows are
solved vectorised, :data:`CHUNK_ROWS` at a time.

Examples
--------
>>> import pyarrow as pa
>>> cases = pa.table({"drop": ["a", "b"], "weight_lb": [200, -1], "altitude_ft": [13000, 13000],
...                   "velocity_fps": [250, 250], "diameter_ft": [28, 28], "cd": [0.75, 0.75],
...                   "porosity": [0.05, 0.05], "max_diameter_ratio": [0.70, 0.70]})
>>> solved = solve_cases(cases)
>>> solved.column_names[:2], solved.column("status").to_pylist()
(['drop', 'weight_lb'], ['ok', 'weight_lb = -1 lb is outside the accepted range [1, 100000] lb'])
>>> round(solved.column("filling_time_s")[0].as_py(), 3), solved.column("filling_time_s")[1].as_py()
(0.732, None)
"""

import sys
from collections import Counter
from collections.abc import Mapping

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from ..errors import InputError
from ..physics.atmosphere import ALTITUDE_LIMIT, SIGMA_LIMIT, STANDARD_GRAVITY, density_ratio
from ..physics.canopy import CD_LIMIT, DIAMETER_LIMIT, DIAMETER_RATIO_LIMIT, LINE_LENGTH_LIMIT, Canopy
from ..physics.porosity import POROSITY_LIMIT
from . import MODELS, get_model, solve_opening
from .envelope import (
    ENVELOPE_COLUMNS,
    INTERVAL_COLUMNS,
    envelope_columns,
    has_interval,
    interval_columns,
    interval_note,
)
from .model import VELOCITY_LIMIT, WEIGHT_LIMIT
from .numerical import CANOPY_WEIGHT_LIMIT, FLIGHT_PATH_LIMIT, GRAVITY_LIMIT

REQUIRED_COLUMNS = ("weight_lb", "altitude_ft", "velocity_fps", "diameter_ft", "cd", "porosity", "max_diameter_ratio")
#: The columns that are options of a model, and the option each gives (see :func:`option_solvers`).
OPTION_COLUMNS = {"flight_path_angle_deg": "flight_path_angle_deg", "gravity_fps2": "gravity",
                  "canopy_weight_lb": "canopy_weight_lb"}
#: What a blank cell of an option column is: level flight [deg], standard gravity [ft/s^2], no canopy weight [lb].
OPTION_DEFAULTS = {"flight_path_angle_deg": 0.0, "gravity_fps2": STANDARD_GRAVITY, "canopy_weight_lb": 0.0}
#: The columns whose presence solves the batch with gravity along the flight path.
GRAVITY_COLUMNS = ("flight_path_angle_deg", "gravity_fps2")
OPTIONAL_COLUMNS = ("line_length_ft", "sigma", *OPTION_COLUMNS)
CASE_COLUMNS = REQUIRED_COLUMNS + OPTIONAL_COLUMNS
#: The solution's results: floats (null where not solved).
SOLUTION_COLUMNS = ("filling_time_s", "peak_force_lbs", "peak_time_s", "opening_force_coefficient",
                    "filling_distance_ft")
#: The results, after the cases' own columns: the solution's, the envelope and 90 % interval
#: (:mod:`jsbchute.opening.envelope`: R_m, canopy loading [psf], snatch Mach, ``extrapolated``, its reason,
#: the peak-force and filling-time p05/p95 [lb, s] from the batch's own solver and its field-drop
#: quantiles, and ``interval_note``; null where not solved, the interval null for a solver the
#: validation does not score), then the row's status.
RESULT_COLUMNS = SOLUTION_COLUMNS + ENVELOPE_COLUMNS + ("status",)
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
    "flight_path_angle_deg": FLIGHT_PATH_LIMIT,
    "gravity_fps2": GRAVITY_LIMIT,
    "canopy_weight_lb": CANOPY_WEIGHT_LIMIT,
}
#: Rows of an in-memory table handled at a time (the file reader's chunks are about as long).
CHUNK_ROWS = 65_536
#: Rows given to the solver at once: its arrays stay within about 100 MB with the numerical solver
#: (about 26 kB per case; the closed solver's are about 150 bytes), and the closed solver is as fast.
SOLVE_ROWS = 4096
OK = "ok"
NOT_FILLED = "does not fill: eqn 12 has no root (the load slows before the canopy fills)"


def option_solvers(column):
    """The models that take the option an option column gives (:data:`OPTION_COLUMNS`).

    Examples
    --------
    >>> option_solvers("flight_path_angle_deg")
    ('numerical',)
    """
    return tuple(name for name, model in MODELS.items() if OPTION_COLUMNS[column] in model.options)


def check_columns(names, subject="the cases table", solver=None):
    """Refuse a header the batch cannot solve without guessing.

    Parameters
    ----------
    names : sequence of str
        The column names, in order.
    subject : str
        What the columns belong to, for the message (such as ``"cases file cases.csv"``).
    solver : str, optional
        The batch's model: an option column it does not take is refused.

    Raises
    ------
    InputError
        If a name appears twice, a name is one of :data:`RESULT_COLUMNS`, or
        a required column is missing (with a hint when a name differs from it
        only by case or spaces, or when the header is one field with another
        separator than the comma), or an option column is given to a solver
        that takes no such option.

    Examples
    --------
    >>> check_columns(["weight_lb", "weight_lb"])
    Traceback (most recent call last):
    ...
    jsbchute.errors.InputError: the cases table: the header names 'weight_lb' 2 times; each column name must appear once
    """
    names = [str(name) for name in names]
    repeated = {name: count for name, count in Counter(names).items() if count > 1}
    if repeated:
        listed = ", ".join(f"{name!r} {count} times" for name, count in repeated.items())
        raise InputError(f"{subject}: the header names {listed}; each column name must appear once")
    reserved = [name for name in names if name in RESULT_COLUMNS]
    if reserved:
        raise InputError(f"{subject}: column(s) {', '.join(reserved)} are named like the results; rename them "
                         f"(the results are added as {', '.join(RESULT_COLUMNS)})")
    missing = [name for name in REQUIRED_COLUMNS if name not in names]
    if "sigma" in names and "altitude_ft" in missing:
        missing.remove("altitude_ft")
    if missing:
        raise InputError(f"{subject} lacks the column(s) {', '.join(missing)}; required: {', '.join(REQUIRED_COLUMNS)}"
                         f" (sigma may replace altitude_ft); optional: {', '.join(OPTIONAL_COLUMNS)}"
                         f"{_header_hint(names, missing)}")
    if solver is not None:
        for name in names:
            if name in OPTION_COLUMNS and solver not in option_solvers(name):
                raise InputError(f"{subject}: column {name} is an option of the {', '.join(option_solvers(name))} "
                                 f"solver only, not of {solver}; solve with that solver or drop the column")


def _header_hint(names, missing):
    """Why the columns may look missing: a name with other case or spaces, or a header of one field."""
    near = [name for name in names if name.strip().lower() in missing and name not in missing]
    if near:
        return f" (the header has {', '.join(repr(name) for name in near)}: names must match exactly)"
    if len(names) == 1 and any(separator in names[0] for separator in ";\t|"):
        return f" (the header is one field, {names[0][:60]!r}: the columns must be separated by commas)"
    return ""


def _floats(column, name):
    """The cells of one case column as floats, which are missing, and why a given cell is not a number.

    Parameters
    ----------
    column : pyarrow.Array or pyarrow.ChunkedArray
        Numbers, or text (surrounding spaces are ignored; a blank cell is missing).
    name : str
        The column's name, for the reasons.

    Returns
    -------
    values : numpy.ndarray of float
        NaN where missing or not a finite number.
    missing : numpy.ndarray of bool
        Null, blank, NaN (how pandas writes a missing value) or the text ``nan``.
    reasons : dict of int to str
        Per row whose cell is there but is not a finite number.
    """
    if isinstance(column, pa.ChunkedArray):
        column = column.combine_chunks()
    if pa.types.is_dictionary(column.type):
        column = column.dictionary_decode()
    kind = column.type
    reasons = {}
    if pa.types.is_null(kind):
        return np.full(len(column), np.nan), np.ones(len(column), bool), reasons
    if pa.types.is_string(kind) or pa.types.is_large_string(kind) or pa.types.is_string_view(kind):
        text = column
        try:
            values = pc.cast(text, pa.float64())  # the common case: numbers only, blank cells already null
        except pa.ArrowInvalid:  # spaces around numbers, blank text or a cell that is not a number
            text = pc.utf8_trim_whitespace(column)
            text = pc.if_else(pc.equal(pc.utf8_length(text), 0), pa.scalar(None, text.type), text)
            try:
                values = pc.cast(text, pa.float64())
            except pa.ArrowInvalid:  # a cell that is not a number: Python's reading of each cell
                values = np.full(len(text), np.nan)
                for row, cell in enumerate(text.to_pylist()):
                    if cell is not None:
                        try:
                            values[row] = float(cell)
                        except ValueError:
                            reasons[row] = f"{name} = {cell!r} is not a number"
        if isinstance(values, pa.Array):
            values = values.to_numpy(zero_copy_only=False)
        # The text "nan" is missing as a NaN is (a cell that is not a number has its reason already).
        not_a_number = np.isnan(values)
        not_a_number[list(reasons)] = False
        missing = text.is_null().to_numpy(zero_copy_only=False) | not_a_number
        odd = ~missing & ~np.isfinite(values)
        for row in np.flatnonzero(odd):
            reasons.setdefault(int(row), f"{name} = {text[row].as_py()!r} is not a finite number")
    elif pa.types.is_integer(kind) or pa.types.is_floating(kind) or pa.types.is_decimal(kind):
        values = pc.cast(column, pa.float64()).to_numpy(zero_copy_only=False)
        # A NaN is missing, as in a DataFrame (whose NaN Arrow takes for null).
        missing = column.is_null().to_numpy(zero_copy_only=False) | np.isnan(values)
        for row in np.flatnonzero(~missing & ~np.isfinite(values)):
            reasons[int(row)] = f"{name} = {values[row]} is not a finite number"
    else:
        raise InputError(f"column {name} holds {kind} values, not numbers")
    infinite = ~missing & ~np.isfinite(values)
    if infinite.any():
        values = np.where(infinite, np.nan, values)  # a copy: Arrow's are read-only
    return values, missing, reasons


def solve_table(table, solver="closed", row_reasons=None):
    """The results of each row of an Arrow table of cases (one chunk: the rows are solved at once).

    Parameters
    ----------
    table : pyarrow.Table
        The cases; the columns are not checked here (see :func:`check_columns`).
    solver : str
        The opening model (a key of :data:`jsbchute.opening.MODELS`).
    row_reasons : pyarrow.Array of str, optional
        Per row, a reason found before (a ragged row of a file) or null; such
        rows are not solved and get it as their status.

    Returns
    -------
    pyarrow.Table
        The :data:`RESULT_COLUMNS`, one row per case: the results (null where
        not solved, never NaN or inf), and the status, ``"ok"`` or why not.
    """
    n = table.num_rows
    columns, missing, reasons = {}, {}, {}
    if row_reasons is not None:
        reasons.update((int(row), reason) for row, reason in
                       zip(np.flatnonzero(row_reasons.is_valid().to_numpy(zero_copy_only=False)),
                           row_reasons.drop_null().to_pylist()))
    for name in CASE_COLUMNS:
        if name in table.column_names:
            columns[name], missing[name], cell_reasons = _floats(table.column(name), name)
            for row, reason in cell_reasons.items():
                reasons.setdefault(row, reason)
        else:
            columns[name], missing[name] = np.full(n, np.nan), np.ones(n, bool)
    sigma_given, line_given = ~missing["sigma"], ~missing["line_length_ft"]
    applies = {"sigma": sigma_given, "altitude_ft": ~sigma_given, "line_length_ft": line_given}
    applies.update((name, ~missing[name]) for name in OPTION_COLUMNS)  # a blank option cell takes its default
    options = _options(table.column_names)
    spoiled = np.zeros(n, bool)
    spoiled[list(reasons)] = True
    for name, limit in LIMITS.items():
        values = columns[name]
        bad = limit.violated(values) & ~spoiled
        if name in applies:
            bad &= applies[name]
        for row in np.flatnonzero(bad):
            reasons[int(row)] = f"{name} is missing" if missing[name][row] else limit.message(name, values[row])
        spoiled |= bad
    for name, default in OPTION_DEFAULTS.items():
        columns[name] = np.where(missing[name], default, columns[name])
    solved = ~spoiled
    results = {name: np.full(n, np.nan) for name in SOLUTION_COLUMNS + ENVELOPE_COLUMNS
               if name not in ("extrapolation", "interval_note")}
    # Every result must be finite for the row to be solved; the interval of a model without one is null, and
    # so is the peak time of a model that gives none.
    checked = [name for name in results if (has_interval(solver) or name not in INTERVAL_COLUMNS)
               and (name != "peak_time_s" or get_model(solver).gives_peak_time)]
    reason_text = np.full(n, "", dtype=object)
    filled = np.zeros(n, bool)
    rows = np.flatnonzero(solved)
    for start in range(0, len(rows), SOLVE_ROWS):
        piece = rows[start:start + SOLVE_ROWS]
        solution = _solve_rows(piece, columns, sigma_given, line_given, solver, options)
        extra = _envelope_rows(solution, solver)
        reason_text[piece] = extra.pop("extrapolation")
        finite = solution["fills"].copy()
        for name, values in results.items():
            values[piece] = extra[name] if name in extra else solution[name]
            if name in checked:
                finite &= np.isfinite(values[piece])
        filled[piece] = finite
        for row in piece[solution["fills"] & ~finite]:
            reasons[int(row)] = "not solved: a result is not finite at these inputs"
    messages = [OK, NOT_FILLED] + [reasons[row] for row in sorted(reasons)]
    codes = np.where(filled, 0, 1).astype(np.int32)
    codes[sorted(reasons)] = np.arange(2, len(messages), dtype=np.int32)
    arrays = []
    for name in RESULT_COLUMNS[:-1]:
        if name == "extrapolation":
            arrays.append(pa.array(list(reason_text), pa.string(), mask=~filled))
        elif name == "interval_note":
            extrapolated = results["extrapolated"] > 0.5
            notes = pa.array([interval_note(solver, False), interval_note(solver, True)], pa.string())
            arrays.append(notes.take(pa.array(extrapolated.astype(np.int8), mask=~filled)))
        elif name == "extrapolated":
            arrays.append(pa.array(results[name] > 0.5, pa.bool_(), mask=~filled))
        elif name in INTERVAL_COLUMNS or name == "peak_time_s":
            # A model without an interval, or without a peak time: null, not NaN.
            arrays.append(pa.array(results[name], mask=~filled | ~np.isfinite(results[name])))
        else:
            arrays.append(pa.array(results[name], mask=~filled))
    arrays.append(pa.array(messages, pa.string()).take(pa.array(codes)))
    return pa.table(arrays, names=list(RESULT_COLUMNS))


def _options(names):
    """The option columns of a table's header, by option, and whether gravity is on (:data:`GRAVITY_COLUMNS`)."""
    return {"columns": [name for name in OPTION_COLUMNS if name in names],
            "gravity": any(name in names for name in GRAVITY_COLUMNS)}


def _solve_rows(rows, columns, sigma_given, line_given, solver, options):
    """:func:`~jsbchute.opening.solve_opening` for the given rows of the case columns.

    Returns
    -------
    dict of str to numpy.ndarray
        ``fills``, the :data:`SOLUTION_COLUMNS`, ``weight_lb``, ``sigma``, ``velocity_fps``,
        ``porosity`` and ``drag_area_ft2`` of each row. Rows of different gravity are solved
        apart (the numerical model takes one gravity per call).
    """
    pick = {name: values[rows] for name, values in columns.items()}
    sigma_given, line_given = sigma_given[rows], line_given[rows]
    sigma = np.where(sigma_given, pick["sigma"], density_ratio(np.where(sigma_given, 0.0, pick["altitude_ft"])))
    canopy = Canopy(pick["diameter_ft"], pick["cd"], pick["max_diameter_ratio"],
                    np.where(line_given, pick["line_length_ft"], pick["diameter_ft"]))
    names = SOLUTION_COLUMNS + ("fills", "weight_lb", "sigma", "velocity_fps", "porosity")
    out = {name: np.full(rows.size, np.nan) for name in names}
    out["fills"] = np.zeros(rows.size, bool)
    out["drag_area_ft2"] = canopy.drag_area_ft2
    gravities = np.unique(pick["gravity_fps2"]) if options["gravity"] else [None]
    for gravity in gravities:
        part = slice(None) if gravity is None else np.flatnonzero(pick["gravity_fps2"] == gravity)
        kwargs = {OPTION_COLUMNS[name]: pick[name][part] for name in options["columns"] if name != "gravity_fps2"}
        if gravity is not None:
            kwargs["gravity"] = float(gravity)
        part_canopy = Canopy(*(np.asarray(x)[part] for x in (canopy.diameter_ft, canopy.cd,
                                                             canopy.max_diameter_ratio, canopy.line_length_ft)))
        with np.errstate(all="ignore"):  # a case that does not fill gives NaN here, and gets its status
            solution = solve_opening(pick["weight_lb"][part], pick["velocity_fps"][part], part_canopy,
                                     pick["porosity"][part], sigma=sigma[part], solver=solver, **kwargs)
        for name in names:
            out[name][part] = getattr(solution, name)
    return out


def _envelope_rows(solution, solver):
    """The envelope and the 90 % interval of a solution's rows (:mod:`jsbchute.opening.envelope`)."""
    with np.errstate(all="ignore"):
        out = envelope_columns(solution["weight_lb"], solution["drag_area_ft2"], solution["sigma"],
                               solution["velocity_fps"])
        out.update(interval_columns(solver, solution["peak_force_lbs"], solution["filling_time_s"]))
    out["extrapolated"] = out["extrapolated"].astype(float)
    return out


def _is_data_frame(cases):
    """Whether ``cases`` is a pandas DataFrame, without importing pandas (a DataFrame implies it is)."""
    pandas = sys.modules.get("pandas")
    return pandas is not None and isinstance(cases, pandas.DataFrame)


def _frame_column(series):
    """One column of a DataFrame as an Arrow array; a column of mixed cells (numbers and text) as text."""
    try:
        return pa.array(series, from_pandas=True)
    except (pa.ArrowInvalid, pa.ArrowTypeError):
        return pa.array(series.astype("string"), from_pandas=True)


#: What a mapping of cases takes, as its refusals say.
MAPPING_ACCEPTED = ("accepted: a mapping of column names to one-dimensional sequences (lists, NumPy arrays) of "
                    "equal length, of real numbers, text or None")


def _mapping_column(name, values):
    """One column of a mapping of cases as an Arrow array: numbers, or text where cells are mixed; None is null."""
    if isinstance(values, (pa.Array, pa.ChunkedArray)):
        return values
    array = values if isinstance(values, np.ndarray) else np.asarray(values, dtype=object)
    if isinstance(values, (str, bytes)) or array.ndim == 0:
        raise InputError(f"cases column {name} is a single value ({values!r}), not a sequence; give one value "
                         f"per case ([{values!r}] for one case); {MAPPING_ACCEPTED}")
    if array.ndim != 1:
        raise InputError(f"cases column {name} has shape {array.shape}, not one value per case; {MAPPING_ACCEPTED}")
    cells = array.tolist() if array.dtype == object else None
    if np.iscomplexobj(array) or (cells is not None and any(isinstance(cell, complex) for cell in cells)):
        raise InputError(f"cases column {name} holds complex numbers; {MAPPING_ACCEPTED}")
    try:
        return pa.array(array if cells is None else cells, from_pandas=True)
    except (pa.ArrowInvalid, pa.ArrowTypeError, pa.ArrowNotImplementedError) as error:
        if cells is None:
            raise InputError(f"cases column {name} holds {array.dtype} values ({error}); {MAPPING_ACCEPTED}") from None
    # Numbers and text mixed: text, as a CSV's cells are.
    return pa.array([None if cell is None else str(cell) for cell in cells], pa.string())


def _mapping_table(cases):
    """A mapping of cases as an Arrow table, or an :class:`InputError` naming the column refused."""
    columns = {str(name): _mapping_column(name, values) for name, values in cases.items()}
    lengths = {name: len(column) for name, column in columns.items()}
    if len(set(lengths.values())) > 1:
        given = ", ".join(f"{name} {length}" for name, length in lengths.items())
        raise InputError(f"cases columns have unequal lengths ({given}); {MAPPING_ACCEPTED}")
    return pa.table(columns)


def solve_cases(cases, solver="closed"):
    """Solve a table of cases; the same kind of table back, with the results after the cases' columns.

    Parameters
    ----------
    cases : pyarrow.Table, pandas.DataFrame or mapping of str to sequence
        The cases, one per row (see the module's description for the columns).
    solver : str
        The opening model (a key of :data:`jsbchute.opening.MODELS`).

    Returns
    -------
    pyarrow.Table or pandas.DataFrame
        A copy of ``cases`` with the :data:`RESULT_COLUMNS` added: an Arrow
        table for a table or a mapping (results null where not solved), a
        DataFrame with the same index for a DataFrame (NaN where not solved).
        The status is ``"ok"`` or the reason the row was not solved.

    Raises
    ------
    InputError
        If the columns are refused (see :func:`check_columns`), a case
        column holds values that are neither numbers nor text, or the solver
        is not known.
    """
    get_model(solver)
    if _is_data_frame(cases):
        check_columns(cases.columns, solver=solver)
        table = pa.table({name: _frame_column(cases[name]) for name in CASE_COLUMNS if name in cases.columns})
        results = _solve_in_chunks(table, solver)
        solved = cases.copy()
        for name in RESULT_COLUMNS:
            solved[name] = results.column(name).to_numpy(zero_copy_only=False)
        return solved
    if isinstance(cases, Mapping):
        cases = _mapping_table(cases)
    if not isinstance(cases, pa.Table):
        raise InputError(f"cases of type {type(cases).__name__} are not accepted; accepted: a pyarrow.Table, "
                         "a pandas.DataFrame or a mapping of column names to sequences")
    check_columns(cases.column_names, solver=solver)
    return append_results(cases, _solve_in_chunks(cases, solver))


def append_results(table, results):
    """``table`` with the columns of ``results`` added after its own.

    Parameters
    ----------
    table : pyarrow.Table
        The cases.
    results : pyarrow.Table
        Their results, as :func:`solve_table` gives them (as many rows).

    Returns
    -------
    pyarrow.Table
    """
    for name, column in zip(results.column_names, results.columns):
        table = table.append_column(name, column)
    return table


def solved_rows(results):
    """How many rows of ``results`` (from :func:`solve_table`) are solved.

    Parameters
    ----------
    results : pyarrow.Table
        Results with their ``status`` column.

    Returns
    -------
    int
    """
    return int(pc.sum(pc.equal(results.column("status"), OK)).as_py() or 0)


def _solve_in_chunks(table, solver):
    """:func:`solve_table` over the table :data:`CHUNK_ROWS` rows at a time."""
    parts = [solve_table(table.slice(start, CHUNK_ROWS), solver) for start in range(0, table.num_rows, CHUNK_ROWS)]
    return pa.concat_tables(parts) if parts else solve_table(table, solver)
