"""Studies over many openings: the altitude effect, sensitivity to the inputs, and
the opening methods side by side. Rows are handed to a writer as they are
finished, so that an interrupted sweep keeps them.
"""

import tempfile
from pathlib import Path

import numpy as np

from ..errors import DropError, InputError, Limit
from ..opening import solve_opening
from ..opening.baselines import RAMP_TIME_LIMIT, instant_opening, ramped_opening
from ..opening.model import VELOCITY_LIMIT
from ..paper import TEST_ALTITUDES_FT, TEST_CANOPY, TEST_WEIGHTS_LB
from ..physics.atmosphere import ALTITUDE_LIMIT, density_ratio
from ..physics.canopy import Canopy
from ..physics.porosity import TableIVPorosity, porosity_table
from .validation import VARIANTS, WEIGHT_GROUPS, Drops, error_statistics, measured_curve, solve_at_drops

DEFAULT_ALTITUDES_FT = (0.0, 6000.0, 13000.0, 21000.0, 30000.0)
#: Lowest release of a trajectory study: the load must open before the ground (sea level).
MIN_TRAJECTORY_RELEASE_FT = 300.0
#: The step of a velocity sweep [ft/s] (the points it makes are bounded by MAX_SWEEP_POINTS).
SWEEP_STEP_LIMIT = Limit(0.0, np.inf, "ft/s", low_inclusive=False, high_inclusive=False)
#: Most points of a velocity sweep: more than a plot can show, and the whole accepted
#: velocity range at 0.5 ft/s.
MAX_SWEEP_POINTS = 2000
#: Points of the measured curves of the altitude-study plot.
MEASURED_CURVE_POINTS = 60


def velocity_range(start, stop, step):
    """The snatch velocities of a sweep, from ``start`` to ``stop`` inclusive.

    Parameters
    ----------
    start, stop, step : float
        First and last velocity and the step [ft/s]: start <= stop, both
        snatch velocities the model accepts (10 to 800 ft/s), step > 0, and at
        most :data:`MAX_SWEEP_POINTS` points.

    Returns
    -------
    numpy.ndarray
        The velocities [ft/s], none beyond ``stop``.

    Raises
    ------
    InputError
        If the range is empty or too long, or a velocity is not accepted,
        naming the part at fault.

    Examples
    --------
    >>> velocity_range(150, 200, 20)
    array([150., 170., 190.])
    """
    sweep = f"velocity range {start:g}:{stop:g}:{step:g}"
    try:
        VELOCITY_LIMIT.check("START", start)
        VELOCITY_LIMIT.check("STOP", stop)
        SWEEP_STEP_LIMIT.check("STEP", step)
    except InputError as error:
        raise InputError(f"{sweep}: {error}") from None
    if stop < start:
        raise InputError(f"{sweep} is empty: STOP is below START")
    # The relative slack keeps a STOP reached by the steps (150:500:10 ends at 500).
    points = np.floor((stop - start) / step * (1.0 + 1e-12)) + 1
    if points > MAX_SWEEP_POINTS:
        raise InputError(f"{sweep} has {points:.3g} points; at most {MAX_SWEEP_POINTS} (take a larger STEP)")
    return np.minimum(start + step * np.arange(int(points), dtype=float), float(stop))


def check_velocities(velocities):
    """Check the velocities of a sweep given as values: at least one, at most
    :data:`MAX_SWEEP_POINTS`, each a snatch velocity the model accepts.

    Parameters
    ----------
    velocities : array_like of float
        Velocities [ft/s].

    Returns
    -------
    numpy.ndarray
        The velocities [ft/s], 1-D.

    Raises
    ------
    InputError
        Naming what is wrong.
    """
    velocities = np.ravel(np.asarray(velocities, dtype=float))
    if not 1 <= velocities.size <= MAX_SWEEP_POINTS:
        raise InputError(f"a sweep of {velocities.size} velocities; give 1 to {MAX_SWEEP_POINTS}")
    return VELOCITY_LIMIT.check("velocity_fps", velocities)


def check_weights(weights):
    """Check the weights of a study: each one of the test vehicles', once.

    Parameters
    ----------
    weights : sequence of float
        Suspended weights [lb], at least one.

    Returns
    -------
    list of int
        The weights [lb].

    Raises
    ------
    InputError
        If there is none, naming every weight that is not a test weight, or
        naming a repeated one.
    """
    if len(weights) == 0:
        raise InputError(f"no weight given; accepted: {WEIGHT_GROUPS.describe()}")
    unknown = [w for w in weights if WEIGHT_GROUPS.violated(w)]
    if unknown:
        raise InputError(f"weight group(s) {', '.join(f'{w:g}' for w in unknown)} unknown; "
                         f"accepted: {WEIGHT_GROUPS.describe()}")
    _refuse_repeats("weights", weights, "lb")
    return [int(w) for w in weights]


def check_altitudes(altitudes):
    """Check the altitudes of a study: at least one, each accepted once.

    Parameters
    ----------
    altitudes : sequence of float
        Altitudes [ft].

    Returns
    -------
    list of float
        The altitudes [ft].

    Raises
    ------
    InputError
        If there is none, one is outside :data:`~jsbchute.physics.atmosphere.ALTITUDE_LIMIT`
        or one is repeated.
    """
    if len(altitudes) == 0:
        raise InputError(f"no altitude given; give altitudes in ft within {ALTITUDE_LIMIT.describe()}")
    ALTITUDE_LIMIT.check("altitude_ft", altitudes)
    _refuse_repeats("altitudes", altitudes, "ft")
    return [float(h) for h in altitudes]


def _refuse_repeats(name, values, unit):
    """Raise :class:`InputError` if a value of ``values`` comes twice (its curve would be drawn twice)."""
    repeated = sorted({v for v in values if list(values).count(v) > 1})
    if repeated:
        raise InputError(f"{name} repeat {', '.join(f'{v:g}' for v in repeated)} {unit}; give each once")


def measured_force_curves(weights):
    """The power laws through the measured forces of each weight at each test altitude.

    Parameters
    ----------
    weights : sequence of int
        Test weights [lb].

    Returns
    -------
    dict
        (weight [lb], altitude [ft]) -> (velocities [ft/s], forces [lb]) of the
        power law (:func:`~jsbchute.studies.validation.measured_curve`), where
        there are two drops or more.
    """
    return {group: measured_curve(velocity, force, MEASURED_CURVE_POINTS)
            for group, (velocity, force, _) in measured_force_points(weights).items() if velocity.size > 1}


def measured_force_points(weights):
    """The measured drops of each weight at each test altitude, as the power laws of
    :func:`measured_force_curves` are fitted to them.

    Parameters
    ----------
    weights : sequence of int
        Test weights [lb].

    Returns
    -------
    dict
        (weight [lb], altitude [ft]) -> (snatch velocities [ft/s], peak forces [lb], filling times [s]), where
        there is a drop.
    """
    drops = Drops.measured()
    points = {}
    for weight in weights:
        for altitude in TEST_ALTITUDES_FT:
            mask = (drops.weight_lb == weight) & (drops.altitude_ft == altitude)
            if mask.any():
                points[(weight, altitude)] = (drops.velocity_fps[mask], drops.force_lbs[mask],
                                              drops.filling_time_s[mask])
    return points


ALTITUDE_COLUMNS = ("weight_lb", "altitude_ft", "sigma", "velocity_fps", "porosity", "peak_force_lbs",
                    "filling_time_s", "peak_time_s", "status")


def altitude_study(writer, weights, altitudes, velocities, progress=None):
    """Closed-form peak force and filling time over velocity, per weight and altitude.

    Parameters
    ----------
    writer : jsbchute.output.tables.RowWriter
        Takes each row of :data:`ALTITUDE_COLUMNS` as it is solved.
    weights : sequence of int
        Test weights [lb] (Table IV porosity).
    altitudes : sequence of float
        Snatch altitudes [ft].
    velocities : numpy.ndarray
        Snatch velocities [ft/s].
    progress : tqdm.tqdm, optional
        Advanced by the openings solved.

    Returns
    -------
    dict
        (weight [lb], altitude [ft]) -> (velocities [ft/s], peak forces [lb],
        filling times [s]; NaN where the canopy does not fill).
    """
    canopy = Canopy(**TEST_CANOPY)
    points = {}
    for weight in weights:
        for altitude in altitudes:
            s = solve_opening(weight, velocities, canopy, TableIVPorosity(weight), altitude_ft=altitude)
            for k, v in enumerate(velocities):
                writer.write({"weight_lb": weight, "altitude_ft": altitude, "sigma": float(s.sigma[k]),
                              "velocity_fps": float(v), "porosity": float(s.porosity[k]),
                              "peak_force_lbs": float(s.peak_force_lbs[k]) if s.fills[k] else "",
                              "filling_time_s": float(s.filling_time_s[k]) if s.fills[k] else "",
                              "peak_time_s": float(s.peak_time_s[k]) if s.fills[k] else "",
                              "status": "ok" if s.fills[k] else "does not fill"})
            points[(weight, altitude)] = (np.asarray(velocities, float), s.peak_force_lbs, s.filling_time_s)
            if progress:
                progress.update(len(velocities))
    return points


TRAJECTORY_COLUMNS = ALTITUDE_COLUMNS + ("release_altitude_ft", "snatch_altitude_ft")


def trajectory_altitude_study(writer, weights, altitudes, velocities, progress=None):
    """The altitude study through JSBSim drops of the flat28 models, stopped at full inflation.

    Each drop is released level at the altitude (at least 300 ft above the sea-level
    ground) and the velocity, deploys at release and opens with the closed form's
    t_f and Table IV porosity; the points are plotted at the drop's own snatch velocity.

    Parameters
    ----------
    writer : jsbchute.output.tables.RowWriter
        Takes each row of :data:`TRAJECTORY_COLUMNS` as its drop ends.
    weights : sequence of int
        Test weights [lb].
    altitudes : sequence of float
        Altitudes [ft].
    velocities : numpy.ndarray
        Release airspeeds [ft/s].
    progress : tqdm.tqdm, optional
        Advanced by the drops flown.

    Returns
    -------
    dict
        (weight [lb], altitude [ft]) -> (snatch velocities [ft/s], peak forces
        [lb], filling times [s]) of the drops that filled.
    """
    from ..coupling.drop import Drop, Status  # JSBSim loads for the drops only
    from ..coupling.pool import ModelPool

    points = {}
    porosity_at = {w: TableIVPorosity(w) for w in weights}
    # A weight's drops differ only in their release: its model loaded once.
    with tempfile.TemporaryDirectory(prefix="jsbchute-study-") as scratch, ModelPool() as pool:
        for weight in weights:
            for altitude in altitudes:
                release = max(altitude, MIN_TRAJECTORY_RELEASE_FT)
                sigma = float(density_ratio(release))
                porosity = float(porosity_at[weight](sigma, 0.0))
                speeds, forces, times = [], [], []
                for v in velocities:
                    row = {"weight_lb": weight, "altitude_ft": altitude, "release_altitude_ft": release,
                           "porosity": porosity}
                    try:
                        result = Drop.from_options(f"flat28-{weight}lb", release, float(v), deploy_delay_s=0.0,
                                                   directory=Path(scratch) / "drop",
                                                   properties={"parachute/porosity": porosity}, pool=pool
                                                   ).run(stop_after_inflation=True)
                        s = result.summary
                        row.update(sigma=s.snatch_sigma, velocity_fps=s.snatch_velocity_fps,
                                   snatch_altitude_ft=s.snatch_altitude_ft,
                                   peak_force_lbs=s.peak_force_lbs if s.filling_time_s else "",
                                   filling_time_s=s.filling_time_s or "",
                                   peak_time_s=s.peak_time_s - s.snatch_time_s if s.filling_time_s else "",
                                   status="ok" if result.status is Status.INFLATED else result.status.value)
                        if s.filling_time_s:
                            speeds.append(s.snatch_velocity_fps)
                            forces.append(s.peak_force_lbs)
                            times.append(s.filling_time_s)
                    except DropError as error:
                        row.update(velocity_fps=float(v), status=error.status.value if error.status else str(error))
                    writer.write(row)
                    if progress:
                        progress.update(1)
                points[(weight, altitude)] = (np.array(speeds), np.array(forces), np.array(times))
    return points


SENSITIVITY_COLUMNS = ("case", "weight_lb", "altitude_ft", "velocity_fps", "max_diameter_ratio", "cd", "porosity",
                       "peak_force_lbs", "filling_time_s")

#: Section 9's variations: label -> (D_pmax / D_o, C_D, porosity table).
SENSITIVITY_CASES = {
    "base: D_pmax 0.70 D_o, C_D 0.75, Table IV": (0.70, 0.75, "table-iv"),
    "D_pmax 0.68 D_o": (0.68, 0.75, "table-iv"),
    "C_D 0.70": (0.70, 0.70, "table-iv"),
    "C_D 0.80": (0.70, 0.80, "table-iv"),
    "Table V porosity (820 lb)": (0.70, 0.75, "table-v"),
}


def _case_weights(table):
    """The weights a porosity table is studied at: Table V is the 820 lb canopy's."""
    return (820,) if table == "table-v" else TEST_WEIGHTS_LB


def sensitivity_sweeps():
    """How many velocity sweeps :func:`sensitivity_study` solves (for a progress bar).

    Returns
    -------
    int
    """
    return sum(len(_case_weights(table)) * len(TEST_ALTITUDES_FT) for _, _, table in SENSITIVITY_CASES.values())


def sensitivity_study(writer, velocities, progress=None):
    """Section 9 reproduced for each weight at each test altitude.

    Parameters
    ----------
    writer : jsbchute.output.tables.RowWriter
        Takes each row of :data:`SENSITIVITY_COLUMNS` as it is solved.
    velocities : numpy.ndarray
        Snatch velocities [ft/s].
    progress : tqdm.tqdm, optional
        Advanced by the sweeps solved.

    Returns
    -------
    dict
        (case, weight [lb], altitude [ft]) -> (peak forces [lb], filling times [s]) on ``velocities``.
    """
    results = {}
    for case, (ratio, cd, table) in SENSITIVITY_CASES.items():
        canopy = Canopy(TEST_CANOPY["diameter_ft"], cd, ratio)
        for weight in _case_weights(table):
            porosity = porosity_table(table, weight)
            for altitude in TEST_ALTITUDES_FT:
                s = solve_opening(weight, velocities, canopy, porosity, altitude_ft=altitude)
                for k, v in enumerate(velocities):
                    writer.write({"case": case, "weight_lb": weight, "altitude_ft": altitude,
                                  "velocity_fps": float(v), "max_diameter_ratio": ratio, "cd": cd,
                                  "porosity": float(s.porosity[k]), "peak_force_lbs": float(s.peak_force_lbs[k]),
                                  "filling_time_s": float(s.filling_time_s[k])})
                results[(case, weight, altitude)] = (s.peak_force_lbs, s.filling_time_s)
                if progress:
                    progress.update(1)
    return results


def sensitivity_changes(results, velocities, at_velocity_fps=400.0):
    """The change of force and filling time of each variation against its reference, at one velocity.

    C_D 0.80 is set against C_D 0.70 (section 9's comparison), every other case
    against the base case.

    Parameters
    ----------
    results : dict
        From :func:`sensitivity_study`.
    velocities : numpy.ndarray
        Its snatch velocities [ft/s].
    at_velocity_fps : float
        The velocity compared, or the nearest swept [ft/s].

    Returns
    -------
    list of dict
        Rows: case, against, weight [lb], altitude [ft], velocity [ft/s] and the
        force and filling-time changes [%].
    """
    index = int(np.argmin(np.abs(np.asarray(velocities) - at_velocity_fps)))
    base = next(iter(SENSITIVITY_CASES))
    reference = "C_D 0.70"
    rows = []
    for (case, weight, altitude), (force, filling_time) in results.items():
        against = reference if case == "C_D 0.80" else base
        if case in (base, reference):
            continue
        base_force, base_time = results[(against, weight, altitude)]
        rows.append({"case": case, "against": against, "weight_lb": weight, "altitude_ft": altitude,
                     "velocity_fps": float(velocities[index]),
                     "force_change_percent": float(100 * (force[index] / base_force[index] - 1)),
                     "filling_time_change_percent": float(100 * (filling_time[index] / base_time[index] - 1))})
    return rows


COMPARE_COLUMNS = ("weight_lb", "altitude_ft", "velocity_fps", "measured_force_lbs", "method", "peak_force_lbs",
                   "peak_time_s", "ramp_time_s")


def compare_methods(writer, ramp_time_s):
    """Peak force and its time from each opening method at every measured drop.

    Parameters
    ----------
    writer : jsbchute.output.tables.RowWriter
        Takes each row of :data:`COMPARE_COLUMNS`.
    ramp_time_s : float
        Ramp time of the ramped drag area [s], within the ramp model's
        :data:`~jsbchute.opening.baselines.RAMP_TIME_LIMIT` (0.001 to 600 s).

    Returns
    -------
    tuple
        The drops (:class:`~jsbchute.studies.validation.Drops`) and method ->
        peak force at each drop [lb].
    """
    RAMP_TIME_LIMIT.check_number("ramp_time_s", ramp_time_s)
    drops = Drops.measured()
    drag_area = float(Canopy(**TEST_CANOPY).drag_area_ft2)
    theory = solve_at_drops(VARIANTS[0], drops)
    theory_force, theory_time, filling_time = (theory[key] for key in
                                               ("peak_force_lbs", "peak_time_s", "filling_time_s"))
    sigma = density_ratio(drops.altitude_ft)
    no_ramp = np.full(len(drops), np.nan)
    # method -> (peak force, its time, ramp time)
    methods = {
        "theory (closed, Table IV)": (theory_force, theory_time, no_ramp),
        "full drag at snatch": (*instant_opening(drops.weight_lb, drops.velocity_fps, sigma, drag_area), no_ramp),
        f"drag area ramped over {ramp_time_s:g} s": (
            *ramped_opening(drops.weight_lb, drops.velocity_fps, sigma, drag_area, ramp_time_s),
            np.full(len(drops), ramp_time_s)),
        "drag area ramped over the theory's t_f": (
            *ramped_opening(drops.weight_lb, drops.velocity_fps, sigma, drag_area, filling_time), filling_time),
    }
    for method, (force, time, ramp) in methods.items():
        for k in range(len(drops)):
            writer.write({"weight_lb": float(drops.weight_lb[k]), "altitude_ft": float(drops.altitude_ft[k]),
                          "velocity_fps": float(drops.velocity_fps[k]),
                          "measured_force_lbs": float(drops.force_lbs[k]), "method": method,
                          "peak_force_lbs": float(force[k]), "peak_time_s": float(time[k]),
                          "ramp_time_s": "" if np.isnan(ramp[k]) else float(ramp[k])})
    return drops, {method: values[0] for method, values in methods.items()}


def method_statistics(drops, forces):
    """Error statistics of each method's peak force, per weight and overall.

    Parameters
    ----------
    drops : jsbchute.studies.validation.Drops
        The measured drops.
    forces : dict
        Method -> peak force at each drop [lb].

    Returns
    -------
    list of dict
        Rows: group ("W lb" or "all"), method and
        :func:`~jsbchute.studies.validation.error_statistics`.
    """
    rows = []
    for label, mask in [(f"{w} lb", drops.weight_lb == w) for w in TEST_WEIGHTS_LB] + [("all", slice(None))]:
        for method, force in forces.items():
            rows.append({"group": label, "method": method,
                         **error_statistics(np.asarray(force)[mask], drops.force_lbs[mask])})
    return rows
