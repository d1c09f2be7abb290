"""Validation against the 76 field drops of Tables I-III.

The theory is evaluated at every measured drop (weight, altitude, snatch
velocity) and scored by the log ratio of predicted to measured values: its mean
is the bias, its root mean square the total scatter; the median absolute error
is given in percent.

Variants scored
---------------
* the paper's own calculated values (Tables I and II; Table III's are not in the
  copy), read at the measured velocities from the least-squares curve through
  them, as the paper draws it (polynomial in v_s up to the cubic), and only within
  25 ft/s of the calculated range;
* this project's ``closed`` and ``numerical`` solvers with Table IV porosity, and
  for 820 lb with Table V's averaged porosity (section 9);
* out of sample, a filling time read at the field tests' definition (snatch to
  steady projected area, which the paper expects to be longer than t_f, the more
  so the heavier the canopy loading): t = k_W t_f, with the factor k_W for each
  weight fitted on the other two altitudes' drops and scored on the third.
"""

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..opening import solve_opening
from ..paper import TEST_ALTITUDES_FT, TEST_CANOPY, TEST_WEIGHTS_LB, load_rows
from ..physics.canopy import Canopy
from ..physics.porosity import porosity_table

#: How far outside the paper's calculated velocities its curve is still read [ft/s].
PAPER_CURVE_MARGIN_FPS = 25.0


@dataclass(frozen=True)
class Variant:
    """A way of predicting the drops: a solver and a porosity table."""

    name: str
    solver: str
    porosity: str
    weights: tuple = TEST_WEIGHTS_LB


VARIANTS = (
    Variant("closed, Table IV", "closed", "table-iv"),
    Variant("numerical, Table IV", "numerical", "table-iv"),
    Variant("closed, Table V", "closed", "table-v", (820,)),
    Variant("numerical, Table V", "numerical", "table-v", (820,)),
)
PAPER = "paper's calculated curve"
FIELD_FACTOR = "closed, Table IV, field-definition t_f (leave one altitude out)"


@dataclass
class Drops:
    """The measured drops as arrays."""

    weight_lb: np.ndarray
    altitude_ft: np.ndarray
    velocity_fps: np.ndarray
    force_lbs: np.ndarray
    filling_time_s: np.ndarray

    @classmethod
    def measured(cls, weight_lb=None, altitude_ft=None):
        """The measured rows, optionally of one weight and/or altitude group."""
        if weight_lb is not None and weight_lb not in TEST_WEIGHTS_LB:
            raise InputError(f"weight group {weight_lb:g} lb does not exist; accepted: "
                             f"{', '.join(str(w) for w in TEST_WEIGHTS_LB)}")
        if altitude_ft is not None and altitude_ft not in TEST_ALTITUDES_FT:
            raise InputError(f"altitude group {altitude_ft:g} ft does not exist; accepted: "
                             f"{', '.join(f'{h:.0f}' for h in TEST_ALTITUDES_FT)}")
        rows = [r for r in load_rows("measured")
                if (weight_lb is None or r.weight_lb == weight_lb)
                and (altitude_ft is None or r.altitude_ft == altitude_ft)]
        return cls(*(np.array([getattr(r, name) for r in rows]) for name in
                     ("weight_lb", "altitude_ft", "velocity_fps", "force_lbs", "filling_time_s")))

    def __len__(self):
        return self.weight_lb.size

    def groups(self):
        """(weight, altitude) pairs present, in order."""
        return sorted({(float(w), float(h)) for w, h in zip(self.weight_lb, self.altitude_ft)})


def solve_at_drops(variant, drops):
    """Peak force [lb], filling time [s] and time of the peak [s] of ``variant`` at each drop.

    NaN where the variant does not apply (a weight it has no porosity for).
    """
    out = {key: np.full(len(drops), np.nan) for key in ("peak_force_lbs", "filling_time_s", "peak_time_s")}
    canopy = Canopy(**TEST_CANOPY)
    for weight in variant.weights:
        index = np.flatnonzero(drops.weight_lb == weight)
        if index.size == 0:
            continue
        solution = solve_opening(weight, drops.velocity_fps[index], canopy, porosity_table(variant.porosity, weight),
                                 altitude_ft=drops.altitude_ft[index], solver=variant.solver)
        for key, values in out.items():
            values[index] = getattr(solution, key)
    return out


def predict(variant, drops):
    """Peak force [lb] and filling time [s] of ``variant`` at each drop (NaN where it does not apply)."""
    out = solve_at_drops(variant, drops)
    return out["peak_force_lbs"], out["filling_time_s"]


def least_squares_curve(velocity, values, degree=3):
    """Coefficients of the least-squares polynomial in v_s, up to the cubic (as Figs 3-8)."""
    return np.polyfit(velocity, values, min(degree, len(velocity) - 1))


def paper_curve_at(drops):
    """The paper's calculated values read at the drops' velocities (NaN where it gives none)."""
    calculated = load_rows("calculated")
    force = np.full(len(drops), np.nan)
    filling_time = np.full(len(drops), np.nan)
    for weight, altitude in drops.groups():
        rows = [r for r in calculated if r.weight_lb == weight and r.altitude_ft == altitude]
        if len(rows) < 2:
            continue
        v = np.array([r.velocity_fps for r in rows])
        index = np.flatnonzero((drops.weight_lb == weight) & (drops.altitude_ft == altitude))
        inside = index[(drops.velocity_fps[index] >= v.min() - PAPER_CURVE_MARGIN_FPS)
                       & (drops.velocity_fps[index] <= v.max() + PAPER_CURVE_MARGIN_FPS)]
        force[inside] = np.polyval(least_squares_curve(v, [r.force_lbs for r in rows]), drops.velocity_fps[inside])
        filling_time[inside] = np.polyval(least_squares_curve(v, [r.filling_time_s for r in rows]),
                                          drops.velocity_fps[inside])
    return force, filling_time


def field_definition_filling_time(drops, filling_time):
    """t = k_W t_f with k_W fitted on the other altitudes of the same weight (leave one altitude out).

    k_W is the geometric mean of measured / predicted filling time over the
    training drops, so the held-out altitude's drops never inform their own factor.
    """
    corrected = np.full(len(drops), np.nan)
    log_ratio = np.log(drops.filling_time_s / filling_time)
    for weight, altitude in drops.groups():
        held_out = (drops.weight_lb == weight) & (drops.altitude_ft == altitude)
        training = (drops.weight_lb == weight) & (drops.altitude_ft != altitude) & np.isfinite(log_ratio)
        if training.any():
            corrected[held_out] = filling_time[held_out] * np.exp(log_ratio[training].mean())
    return corrected


def error_statistics(predicted, measured):
    """n, mean and rms of ln(predicted/measured), and the median absolute error in percent."""
    valid = np.isfinite(predicted) & np.isfinite(measured)
    if not valid.any():
        return {"n": 0, "mean_log_ratio": None, "rms_log_ratio": None, "median_abs_error_percent": None}
    ratio = predicted[valid] / measured[valid]
    log_ratio = np.log(ratio)
    return {
        "n": int(valid.sum()),
        "mean_log_ratio": float(log_ratio.mean()),
        "rms_log_ratio": float(np.sqrt(np.mean(log_ratio**2))),
        "median_abs_error_percent": float(100 * np.median(np.abs(ratio - 1))),
    }


@dataclass
class Validation:
    """Predictions of every variant at every drop, and their error statistics."""

    drops: Drops
    predictions: dict  # name -> (force, filling time)

    def statistics(self):
        """Rows: group ("W lb, h ft" or "all"), variant, quantity and the error statistics."""
        rows = []
        groups = [(f"{w:.0f} lb, {h:.0f} ft", (self.drops.weight_lb == w) & (self.drops.altitude_ft == h))
                  for w, h in self.drops.groups()]
        groups += [(f"{w:.0f} lb, all", self.drops.weight_lb == w) for w in sorted(set(self.drops.weight_lb))]
        groups.append(("all", np.ones(len(self.drops), bool)))
        for label, mask in groups:
            for name, (force, filling_time) in self.predictions.items():
                for quantity, predicted, measured in (("peak force", force, self.drops.force_lbs),
                                                      ("filling time", filling_time, self.drops.filling_time_s)):
                    if predicted is None:
                        continue
                    stats = error_statistics(predicted[mask], measured[mask])
                    if stats["n"]:
                        rows.append({"group": label, "variant": name, "quantity": quantity, **stats})
        return rows


def validate(weight_lb=None, altitude_ft=None):
    """Score the paper's values and this project's variants against the measured drops."""
    drops = Drops.measured(weight_lb, altitude_ft)
    predictions = {PAPER: paper_curve_at(drops)}
    for variant in VARIANTS:
        predictions[variant.name] = predict(variant, drops)
    _, closed_time = predictions["closed, Table IV"]
    predictions[FIELD_FACTOR] = (None, field_definition_filling_time(drops, closed_time))
    return Validation(drops, predictions)


@dataclass
class TableComparison:
    """The paper's calculated rows beside this project's values for them."""

    rows: list
    filling_time_s: np.ndarray
    force_lbs: np.ndarray

    @property
    def filling_time_error_percent(self):
        """This project's filling time against the paper's, in percent."""
        return 100.0 * (self.filling_time_s / np.array([r.filling_time_s for r in self.rows]) - 1.0)

    @property
    def force_error_percent(self):
        """This project's peak force against the paper's, in percent."""
        return 100.0 * (self.force_lbs / np.array([r.force_lbs for r in self.rows]) - 1.0)


def compare_calculated_tables(solver="closed"):
    """Solve every calculated row of Tables I and II as the paper did.

    The canopy is :data:`~jsbchute.paper.TEST_CANOPY` and the porosity Table IV's
    for the row's weight and altitude.
    """
    rows = load_rows("calculated")
    drops = Drops(*(np.array([getattr(r, name) for r in rows]) for name in
                    ("weight_lb", "altitude_ft", "velocity_fps", "force_lbs", "filling_time_s")))
    force, filling_time = predict(Variant("paper's inputs", solver, "table-iv"), drops)
    return TableComparison(rows, filling_time, force)
