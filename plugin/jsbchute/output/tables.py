"""CSV and JSON files: the writers the commands share, and a drop's output files."""

import csv
import json
import math
from pathlib import Path

from ..errors import InputError
from .plots import plot_drop, save_figure


class RowWriter:
    """A CSV file written row by row and flushed, so that finished rows survive an interruption.

    Parameters
    ----------
    path : str or Path
        The CSV file.
    columns : sequence of str
        Its columns, in order.
    digits : int
        Significant digits of the floats written; None is written as an empty cell.
    append : bool
        Write after the rows already in the file (no header).
    """

    def __init__(self, path, columns, digits=6, append=False):
        self.path = Path(path)
        self.digits = digits
        try:
            self.handle = open(self.path, "a" if append else "w", newline="")  # noqa: SIM115 - closed by close()
        except OSError as error:
            raise InputError(f"cannot write {self.path}: {error.strerror}") from None
        self.writer = csv.DictWriter(self.handle, fieldnames=list(columns))
        if not append:
            self.writer.writeheader()

    def write(self, row):
        """Write one row and flush it to the file.

        Parameters
        ----------
        row : dict
            Values by column (floats in the units of the column's name).
        """
        self.writer.writerow({key: "" if value is None else f"{value:.{self.digits}g}" if isinstance(value, float)
                              else value for key, value in row.items()})
        self.handle.flush()

    def close(self):
        """Close the file."""
        self.handle.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def write_rows(path, columns, rows, digits=6):
    """Write a whole table as CSV.

    Parameters
    ----------
    path : str or Path
        The CSV file.
    columns : sequence of str
        Its columns, in order.
    rows : iterable of dict
        One dict per row, by column.
    digits : int
        Significant digits of the floats.

    Returns
    -------
    Path
        ``path``.
    """
    with RowWriter(path, columns, digits) as writer:
        for row in rows:
            writer.write(row)
    return writer.path


def prepare_output(directory):
    """Create an output folder if needed and check that it can be written.

    Parameters
    ----------
    directory : str or Path
        The folder.

    Returns
    -------
    Path
        ``directory``.

    Raises
    ------
    InputError
        If the folder cannot be created or written.
    """
    directory = Path(directory)
    try:
        directory.mkdir(parents=True, exist_ok=True)
        probe = directory / ".jsbchute-write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as error:
        raise InputError(f"output folder {directory} cannot be written: {error.strerror}") from None
    return directory


def json_ready(value):
    """``value`` with every float that is not finite (NaN, inf) replaced by None, recursively.

    Parameters
    ----------
    value : object
        Dicts, lists, tuples and scalars.

    Returns
    -------
    object
        The same structure (tuples become lists).
    """
    if isinstance(value, dict):
        return {key: json_ready(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(item) for item in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_json(path, value):
    """Write ``value`` as an indented JSON file.

    Parameters
    ----------
    path : str or Path
        The file.
    value : object
        Anything :func:`json.dumps` takes.

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    path.write_text(json.dumps(value, indent=2) + "\n")
    return path


def write_outputs(result, directory, plot=True):
    """Write a drop's ``history.csv``, ``summary.json`` and (unless ``plot`` is False) ``drop.png``.

    Parameters
    ----------
    result : jsbchute.coupling.drop.DropResult
        The drop (or what was simulated of it).
    directory : str or Path
        The folder, created if needed.
    plot : bool
        Whether to draw ``drop.png`` (when the history has rows).

    Returns
    -------
    dict of str to Path
        ``history``, ``summary`` and ``plot`` (if drawn), in that order.

    Raises
    ------
    InputError
        If ``directory`` cannot be written.
    """
    directory = Path(directory)
    try:
        directory.mkdir(parents=True, exist_ok=True)
        paths = {"history": directory / "history.csv", "summary": directory / "summary.json"}
        with open(paths["history"], "w", newline="") as handle:
            writer = csv.writer(handle)
            columns = list(result.history)
            writer.writerow(columns)
            for row in zip(*(result.history[c] for c in columns)):
                writer.writerow([f"{v:.9g}" if isinstance(v, float) else v for v in row])
        write_json(paths["summary"], json_ready(result.summary.to_dict()))
        if plot and len(result.history["time_s"]):
            paths["plot"] = save_figure(plot_drop(result), directory / "drop.png", dpi=110)
    except OSError as error:
        raise InputError(f"cannot write the outputs to {directory}: {error.strerror}") from None
    return paths


def summary_json(result):
    """A drop's summary as one JSON object (no NaN).

    Parameters
    ----------
    result : jsbchute.coupling.drop.DropResult
        The drop.

    Returns
    -------
    str
        Indented JSON.
    """
    return json.dumps(json_ready(result.summary.to_dict()), indent=2)
