"""Writing a drop's outputs: time-history CSV, summary JSON and the plot."""

import csv
import json
from pathlib import Path

from .csvout import json_ready
from .errors import InputError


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
        paths["summary"].write_text(json.dumps(json_ready(result.summary), indent=2) + "\n")
        if plot and len(result.history["time_s"]):
            from .plots import plot_drop

            paths["plot"] = directory / "drop.png"
            plot_drop(result).savefig(paths["plot"], dpi=110)
    except OSError as error:
        raise InputError(f"cannot write the outputs to {directory}: {error.strerror}") from None
    return paths


def summary_json(result):
    """The summary as one JSON object (no NaN)."""
    return json.dumps(json_ready(result.summary), indent=2)
