"""The studies' Markdown reports, rendered from their results (no physics, no files but the text)."""

from .text import (
    COMPARE_COLUMNS,
    COMPARE_FORMATS,
    markdown_table,
    sensitivity_summary,
    validation_summary,
)

#: Columns and float formats of the validation report's tables.
_SCORE_COLUMNS = ["variant", "quantity", "n", "mean log ratio", "rms log ratio", "median error %"]
_SCORE_FORMATS = {"mean log ratio": "+.3f", "rms log ratio": ".3f", "median error %": ".1f"}


def _score_row(row, *keys):
    """A statistics row with the report's column names (and ``keys`` kept as they are)."""
    return {**{key: row[key] for key in keys}, "variant": row["variant"], "quantity": row["quantity"], "n": row["n"],
            "mean log ratio": row["mean_log_ratio"], "rms log ratio": row["rms_log_ratio"],
            "median error %": row["median_abs_error_percent"]}


def _images(figures):
    return [f"![{path.stem}]({path.name})" for path in figures]


def validation_report(findings, statistics, figures):
    """The validation report.

    Parameters
    ----------
    findings : jsbchute.studies.validation.Findings
        What it states (see :func:`~jsbchute.output.text.validation_summary`).
    statistics : list of dict
        :meth:`jsbchute.studies.validation.Validation.statistics` (rms and mean log
        ratios, median errors [%]).
    figures : list of Path
        The figures, shown by file name (the report sits beside them).

    Returns
    -------
    str
        Markdown.
    """
    verdicts = [f"* {variant}, {quantity} ({group}): rms log ratio {new:.3f} against {old:.3f} for the paper's "
                f"closed form: it {'beats' if new < old else 'does not beat'} the paper."
                for variant, quantity, group, new, old in findings.refinements]
    lines = [
        validation_summary(findings),
        "",
        "## Beyond the paper, judged out of sample",
        "",
        "* `numerical`: eqns 1 and 3 integrated without the curve fits (no fitting).",
        "* Table V porosity for 820 lb: section 9's velocity-averaged porosity (no fitting).",
        (f"* `{findings.field_factor}`: t = k_W t_f with k_W, per weight, the geometric mean of measured over "
        "predicted filling time on the *other two* altitudes; each altitude's drops are scored with a factor "
        "they did not inform."),
        "",
        markdown_table([_score_row(r) for r in statistics if r["group"] == "all"], _SCORE_COLUMNS, _SCORE_FORMATS),
        "",
        "\n".join(verdicts),
        "",
        "## Per weight",
        "",
        markdown_table([_score_row(r, "group") for r in statistics if r["group"].endswith(", all")],
                       ["group", *_SCORE_COLUMNS], _SCORE_FORMATS),
        "",
        ("Every weight and altitude group is in `validation-statistics.csv`; every drop with every "
        "prediction in `validation-drops.csv`."),
        "",
        "## Figures (as the paper's Figs 3-8)",
        "",
        *_images(figures),
    ]
    return "\n".join(lines) + "\n"


def sensitivity_report(changes, figures):
    """The sensitivity report (section 9).

    Parameters
    ----------
    changes : list of dict
        From :func:`jsbchute.studies.sweeps.sensitivity_changes` (changes [%]).
    figures : list of Path
        The figures, shown by file name.

    Returns
    -------
    str
        Markdown.
    """
    lines = ["# Sensitivity to the inputs (section 9)", "",
             ("Changes against the base case (D_pmax 0.70 D_o, C_D 0.75, Table IV porosity; C_D 0.80 against "
             "C_D 0.70) at the snatch velocity nearest 400 fps, closed solver."), "",
             sensitivity_summary(changes),
             "", markdown_table(changes, ["case", "against", "weight_lb", "altitude_ft", "velocity_fps",
                                          "force_change_percent", "filling_time_change_percent"],
                                {"force_change_percent": "+.1f", "filling_time_change_percent": "+.1f",
                                 "weight_lb": ".0f", "altitude_ft": ".0f", "velocity_fps": ".0f"}), "",
             *_images(figures)]
    return "\n".join(lines) + "\n"


def compare_report(statistics, ramp_time_s, plot):
    """The report of the opening methods against the field drops.

    Parameters
    ----------
    statistics : list of dict
        From :func:`jsbchute.studies.sweeps.method_statistics`.
    ramp_time_s : float
        The ramp time of the ramped drag area [s].
    plot : Path
        The figure, shown by file name.

    Returns
    -------
    str
        Markdown.
    """
    return "\n".join([
        "# Opening methods against the 76 field drops", "",
        ("Peak force on the payload: the 1972 theory (closed form, Table IV porosity); full drag at snatch "
        "(RocketPy, OpenRocket); the drag area ramped linearly over a chosen time with no added mass "
        f"(JSBSim's ball_chute; here {ramp_time_s:g} s); the same ramp over the theory's own t_f, no added "
        "mass. The ramps are solved exactly (see jsbchute.methods)."), "",
        markdown_table(statistics, COMPARE_COLUMNS, COMPARE_FORMATS),
        "", *_images([plot]), ""])
