"""CSV and JSON output shared by the commands, and a drop's output files."""

import csv
import json
import math
from pathlib import Path

from ..errors import InputError


class RowWriter:
    """A CSV file written row by row and flushed, so that finished rows survive an interruption.

    Floats are written with ``digits`` significant digits, None as an empty cell.
    With ``append`` the rows go after those already in the file (no header).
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
        self.writer.writerow({key: "" if value is None else f"{value:.{self.digits}g}" if isinstance(value, float)
                              else value for key, value in row.items()})
        self.handle.flush()

    def close(self):
        self.handle.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def json_ready(value):
    """``value`` with every float that is not finite (NaN, inf) replaced by None, recursively."""
    if isinstance(value, dict):
        return {key: json_ready(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(item) for item in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_outputs(result, directory, plot=True):
    """Write ``history.csv``, ``summary.json`` and (unless ``plot`` is False) ``drop.png``.

    Returns the paths written. Raises :class:`InputError` if ``directory``
    cannot be written.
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
        paths["summary"].write_text(json.dumps(json_ready(result.summary.to_dict()), indent=2) + "\n")
        if plot and len(result.history["time_s"]):
            from .plots import plot_drop

            paths["plot"] = directory / "drop.png"
            plot_drop(result).savefig(paths["plot"], dpi=110)
    except OSError as error:
        raise InputError(f"cannot write the outputs to {directory}: {error.strerror}") from None
    return paths


def summary_json(result):
    """The summary as one JSON object (no NaN)."""
    return json.dumps(json_ready(result.summary.to_dict()), indent=2)
