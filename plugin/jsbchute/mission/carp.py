"""The drops of a mission: the scenario's drop, the computed air release point, sampled drops.

Every drop here is a JSBSim-coupled drop (:class:`jsbchute.coupling.drop.Drop`) of the
scenario's model, released level at the scenario's altitude, true airspeed and
heading over ground at the drop zone's elevation, in the scenario's wind.

A stick of N identical loads leaves one every ``stick.interval_s``: load k
(from 1) is released k - 1 intervals after the first, that much further on at the
aircraft's velocity over the ground (:func:`ground_velocity_fps`: its true
airspeed along its heading plus the wind at the release altitude; the load
leaves with it, moving through the air at the aircraft's true airspeed). In a
crosswind the aircraft's track is not its heading: "along the track" and
"across" below are along and across the heading.
The CARP is where the first load leaves (the green light), placed so that the
stick's centre, (N - 1) / 2 intervals after it, lands on the drop zone.

Each drop is a :class:`~jsbchute.mission.spec.DropSpec`: the scenario's nominal
one, released elsewhere, in still air, or changed by a sample's draws
(:class:`~jsbchute.mission.spec.SampledInputs`, reproducible whatever runs them).
"""

import math
import tempfile
from pathlib import Path

import numpy as np

from ..coupling.drop import Status
from ..coupling.pool import ModelPool
from ..errors import DropError, InputError
from ..opening.envelope import INTERVAL_LEVEL_PERCENT, INTERVAL_QUANTILES
from .geodesy import local_offset_ft, moved, offset_position, track_axes
from .results import CarpResult, StickLoad
from .spec import SAMPLE_INPUTS, DropSpec, SampledInputs

#: The CARP is found when the nominal drop lands this close to the target [ft], in at most this many drops.
CARP_TOLERANCE_FT = 5.0
CARP_MAX_ITERATIONS = 8

#: The columns of ``samples.csv`` (a row per load of a sample). ``load`` numbers the stick's loads from 1, as what is
#: printed, briefed and drawn does; the key of a load's draws (:class:`~jsbchute.mission.spec.SampledInputs`, the
#: model's error) counts from 0 (load 1's draws are key 0's), so a sample draws what it drew before the column
#: counted from 1. ``peak_force_lbs`` and ``filling_time_s`` are the drop's highest peak and its first opening's t_f;
#: ``peak_force_canopy_lbs`` and ``filling_time_canopy_s`` those of the canopy deployed first
#: (``[deployment] canopy``), ``..._main_...`` those of ``[deployment] main`` (empty without one, or when it did not
#: open): columns named by the deployment's two roles, so that every run's samples have the same columns.
SAMPLE_COLUMNS = (
    "sample", "load", "exit_time_s", "status", "impact_latitude_deg", "impact_longitude_deg", "impact_north_ft", "impact_east_ft",
    "miss_distance_ft", "peak_force_lbs", "peak_load_factor_g", "filling_time_s",
    "peak_force_canopy_lbs", "filling_time_canopy_s", "peak_force_main_lbs", "filling_time_main_s", "time_of_fall_s",
    "snatch_time_s", "snatch_altitude_ft", "snatch_velocity_fps", "snatch_sigma",
    *(f"sampled_{name}" for name in (*SAMPLE_INPUTS, "exit_interval_s")), "turbulence_seed",
    "peak_force_drawn_lbs", "extrapolated", "warnings",
)
#: The ends of a drop that reached the ground (a landing point, a time of fall), ``OK`` the only one opened.
LANDED = (Status.OK, Status.NOT_FULLY_OPEN, Status.CANOPY_DID_NOT_FILL)
#: The generator's last key word of a sample's draw of the model's error (apart from its inputs' draws).
MODEL_ERROR_STREAM = 18
#: The standard normal's 95th percentile: a log-normal's p05 and p95 are 2 x 1.645 sd apart.
Z95 = 1.6448536269514722


def ground_velocity_fps(scenario, speed_change_fps=0.0, direction_change_deg=0.0, calm_from_deg=0.0):
    """The aircraft's velocity over the ground [ft/s]: its true airspeed along its heading plus the wind.

    The wind is the scenario's at the release altitude (turned and lengthened
    as a sample's, :meth:`~jsbchute.mission.scenario.WindProfile.at`): the
    aircraft flies through the air at its true airspeed, and releases its loads
    so (the drops' release state, see the module's description). A release a
    second late is one second of this further on.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    speed_change_fps : float
        A sample's change of the wind speed [ft/s].
    direction_change_deg : float
        A sample's change of the wind direction [deg].
    calm_from_deg : float
        Where a sample's wind blows from if the nominal one is calm [deg].

    Returns
    -------
    tuple of float
        North and east [ft/s].
    """
    along, _ = track_axes(scenario.heading_deg)
    wind_north, wind_east = scenario.wind.at(scenario.altitude_ft, speed_change_fps, direction_change_deg,
                                             calm_from_deg)
    return (scenario.true_airspeed_fps * along[0] + wind_north, scenario.true_airspeed_fps * along[1] + wind_east)


def exit_times(scenario):
    """When each load of the stick leaves, after the first [s] (nominal intervals).

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.

    Returns
    -------
    list of float
        One per load, the first 0.
    """
    return [k * scenario.stick_interval_s for k in range(scenario.stick_loads)]


def why_not_landed(summary):
    """How a drop that is a result but not an opened landing ended, in words, and what to change.

    Parameters
    ----------
    summary : jsbchute.coupling.drop.DropSummary
        The drop's summary.

    Returns
    -------
    str
        Its status, the load and the conditions, and what to change.
    """
    if summary.status is Status.DOES_NOT_FILL:
        speed = "" if summary.snatch_velocity_fps is None else f" at {summary.snatch_velocity_fps:.0f} ft/s at snatch"
        return (f"does not fill: W {summary.weight_lb:g} lb{speed}, {summary.detail or 'its canopy'}: the load "
                "slows down before the canopy fills (eqn 12 has no root); give a heavier load, a faster release or "
                "a smaller canopy")
    impact = "" if summary.landing_time_s is None else f", at {summary.landing_time_s:.1f} s"
    if summary.status is Status.NOT_FULLY_OPEN:
        return (f"landed before its canopy fully inflated ({summary.detail or 'no canopy open'}{impact}): deploy "
                "higher or sooner (a higher aircraft.altitude_ft or deployment.main_height_ft, a shorter "
                "deployment.delay_s or static line)")
    if summary.status is Status.CANOPY_DID_NOT_FILL:
        return (f"landed under what was open, {summary.detail or 'a canopy'} did not fill{impact}: give a "
                "heavier load, a faster release or a smaller canopy, or another [opening] model")
    return f"ended with status {summary.status.value!r} before it landed"


def landed(result, what):
    """The summary of a drop that landed (status OK); an InputError naming ``what`` otherwise.

    A drop may end as a result that is not a landing (its canopy does not fill):
    then it has no landing point, time of fall or descent rate.

    Parameters
    ----------
    result : jsbchute.coupling.drop.DropResult
        The drop.
    what : str
        The drop's name in the message (``"the CARP's nominal drop"``).

    Returns
    -------
    jsbchute.coupling.drop.DropSummary
        Its summary, every landing field set.

    Raises
    ------
    InputError
        If the drop did not land.
    """
    if result.status is Status.OK:
        return result.summary
    raise InputError(f"{what} {why_not_landed(result.summary)}")


def _carp_drop(spec, release, directory, which, fixed_step=False, pool=None):
    """The summary of a drop of the CARP's search; a drop that fails or does not land says which it was."""
    try:
        result = spec.released_at(*release).fly(directory, fixed_step=fixed_step, pool=pool)
    except DropError as error:
        raise DropError(f"the CARP's {which} from {release[0]:.6f}, {release[1]:.6f} failed: {error}",
                        error.result, error.status) from None
    return landed(result, f"the CARP's {which}")


def _search(spec, dz, tolerance_ft, max_iterations, directory, fixed_step, pool):
    """The nominal drops from over the drop zone, each moved by the last one's miss: the last release point,
    its drop's summary, the misses [ft]."""
    release, misses = dz, []
    for iteration in range(1, max_iterations + 1):
        summary = _carp_drop(spec, release, directory, f"nominal drop {iteration}", fixed_step, pool)
        miss_north, miss_east = local_offset_ft(*dz, summary.landing_latitude_deg, summary.landing_longitude_deg)
        misses.append(math.hypot(miss_north, miss_east))
        if misses[-1] <= tolerance_ft:
            break
        release = offset_position(*release, -miss_north, -miss_east)
    return release, summary, misses


def _stick(spec, dz, first, velocity, times, centre, directory, fixed_step, pool):
    """Each load of the stick flown from its own release point; the centre's drop (``centre``: its release
    point and summary) is not flown again."""
    loads = []
    for load, exit_time in enumerate(times):
        if exit_time == times[-1] / 2:
            release, flown = centre
        else:
            release = moved(first, velocity, exit_time)
            flown = _carp_drop(spec, release, directory, f"drop of load {load + 1}", fixed_step, pool)
        impact_north, impact_east = local_offset_ft(*dz, flown.landing_latitude_deg, flown.landing_longitude_deg)
        loads.append(StickLoad(load + 1, exit_time, *release, flown.landing_latitude_deg, flown.landing_longitude_deg,
                               impact_north, impact_east))
    return loads


def find_carp(scenario, tolerance_ft=CARP_TOLERANCE_FT, max_iterations=CARP_MAX_ITERATIONS, fixed_step=False):
    """The computed air release point: where the nominal drop lands on the drop zone.

    Starting over the drop zone, each iteration moves the release point by the
    miss of the last drop, until the miss is within ``tolerance_ft``. For a
    stick, the drop searched is the stick's centre's (the loads are identical);
    then each load is flown from its own release point.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    tolerance_ft : float
        Miss accepted [ft].
    max_iterations : int
        Drops flown at most.
    fixed_step : bool
        Fly every drop at the script's step (the reference for accuracy).

    Returns
    -------
    jsbchute.mission.results.CarpResult
        The release point, its offsets, the search, the time of fall, throw
        and drift, the snatch conditions and the opening, each load of the stick.
    """
    spec = DropSpec.from_scenario(scenario)
    dz = (scenario.dz_latitude_deg, scenario.dz_longitude_deg)
    velocity = ground_velocity_fps(scenario)
    times = exit_times(scenario)
    # The search's, the still air's and the stick's drops differ only in their release: one model, loaded once.
    with tempfile.TemporaryDirectory(prefix="jsbchute-carp-") as scratch, ModelPool() as pool:
        release, s, misses = _search(spec, dz, tolerance_ft, max_iterations, Path(scratch) / "drop", fixed_step,
                                     pool)
        still = _carp_drop(spec.in_still_air(), release, Path(scratch) / "still", "still-air drop", fixed_step,
                           pool)
        first = moved(release, velocity, -times[-1] / 2)
        stick = _stick(spec, dz, first, velocity, times, (release, s), Path(scratch) / "load", fixed_step, pool)
    along, across = track_axes(scenario.heading_deg)
    offset_north, offset_east = local_offset_ft(*dz, *first)
    throw_north, throw_east = still.landing_north_ft, still.landing_east_ft
    miss = misses[-1]
    return CarpResult(
        status="ok" if miss <= tolerance_ft else f"did not converge within {tolerance_ft:g} ft "
                                                 f"in {max_iterations} drops (last miss {miss:.1f} ft)",
        release_latitude_deg=first[0], release_longitude_deg=first[1],
        release_offset_along_track_ft=offset_north * along[0] + offset_east * along[1],
        release_offset_cross_track_ft=offset_north * across[0] + offset_east * across[1],
        miss_distance_ft=miss, iterations=len(misses), miss_history_ft=misses, time_of_fall_s=s.landing_time_s,
        forward_throw_ft=throw_north * along[0] + throw_east * along[1],
        drift_ft=math.hypot(s.landing_north_ft - throw_north, s.landing_east_ft - throw_east),
        drop_zone_latitude_deg=dz[0], drop_zone_longitude_deg=dz[1], ground_speed_fps=math.hypot(*velocity),
        stick=stick, snatch_time_s=s.snatch_time_s, snatch_altitude_ft=s.snatch_altitude_ft,
        snatch_velocity_fps=s.snatch_velocity_fps, snatch_sigma=s.snatch_sigma, filling_time_s=s.filling_time_s,
        peak_force_lbs=s.peak_force_lbs, peak_load_factor_g=s.peak_load_factor_g,
        descent_rate_fps=s.descent_rate_fps, weight_lb=s.weight_lb,
        # The scenario's load.weight_lb, canopies included; weight_lb is the payload's under them, as in a drop's summary.
        rigged_weight_lb=scenario.weight_lb, **opening_assessment(s))


def opening_assessment(summary):
    """What a CARP says of its nominal drop's opening: the model, the main opening's envelope and interval,
    whether it is extrapolated, the warnings.

    Parameters
    ----------
    summary : jsbchute.coupling.drop.DropSummary
        The nominal drop's.

    Returns
    -------
    dict
        :class:`~jsbchute.mission.results.CarpResult`'s ``solver``, ``extrapolated``, ``envelope`` (the last
        opening's), the 90 % interval of the peak force [lb] and of the filling time [s], ``warnings``.
    """
    stages = summary.stages or []
    # A summary from before the envelope was on every drop has none of these: None, not a made-up value.
    return {"solver": summary.solver, "extrapolated": getattr(summary, "extrapolated", None),
            "envelope": stages[-1].get("envelope") if stages else None,
            **{name: getattr(summary, name, None) for name in INTERVAL_FIELDS},
            "warnings": list(getattr(summary, "warnings", None) or [])}


#: The main opening's 90 % interval, as the drop's summary and the CARP name it.
INTERVAL_FIELDS = ("peak_force_p05_lbs", "peak_force_p95_lbs", "filling_time_p05_s", "filling_time_p95_s")


def sampled_exit_times(scenario, load_inputs):
    """When each load of a sample leaves after the first [s]: the intervals plus their sampled changes.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    load_inputs : list of jsbchute.mission.spec.SampledInputs
        Each load's inputs, in the stick's order.

    Returns
    -------
    list of float
        One per load, the first 0; no load leaves before the one ahead of it.
    """
    times = [0.0]
    for inputs in load_inputs[1:]:
        times.append(times[-1] + max(scenario.stick_interval_s + (inputs.exit_interval_s or 0.0), 0.0))
    return times


def run_sample(scenario, carp, seed, index, directory, pool=None):
    """One Monte Carlo sample from the CARP with sampled inputs: a drop per load of the stick.

    A drop that fails (it never opens, JSBSim gives up) is a row with its
    reason in ``status``, not an exception.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    carp : jsbchute.mission.results.CarpResult
        From :func:`find_carp`.
    seed : int
        The run's seed.
    index : int
        The sample's number.
    directory : Path
        Where the drop's run script is written.
    pool : jsbchute.coupling.pool.ModelPool, optional
        The loaded models its drops take theirs from (a chunk of samples loads its model once).

    Returns
    -------
    list of dict
        A row of :data:`SAMPLE_COLUMNS` per load (impact [deg] and [ft] from the
        target, peak force [lb] and [g], times [s], snatch conditions, sampled
        inputs); None where a value does not exist (a failed drop's, an input not sampled).
    """
    drawn = [SampledInputs.draw(scenario, seed, index, load) for load in range(scenario.stick_loads)]
    times = sampled_exit_times(scenario, drawn)
    # The aircraft flies through the sample's air: its ground velocity is in the sample's wind.
    velocity = ground_velocity_fps(scenario, *drawn[0].wind_change(scenario.knot_fps))
    # The green light's error moves every load's release alike.
    green_light = drawn[0].release_time_s or 0.0
    nominal = DropSpec.from_scenario(scenario)
    rows = []
    for load, (inputs, exit_time) in enumerate(zip(drawn, times)):
        release = moved(carp.release_point, velocity, green_light + exit_time)
        spec = inputs.applied_to(nominal.released_at(*release), scenario.wind, scenario.knot_fps)
        rows.append(_run_load(scenario, spec, inputs, {"sample": index, "load": load + 1, "exit_time_s": exit_time},
                              directory, (seed, index, load), pool))
    return rows


def _run_load(scenario, spec, inputs, numbers, directory, seed_numbers, pool):
    """The row of one load of a sample (its ``numbers``: sample, load from 1, exit time), flown as ``spec``: a drop
    that landed has its landing and opening, whatever its status; ``seed_numbers`` (the run's seed, the sample,
    the load's key from 0) key the draw of the model's error."""
    row = dict.fromkeys(SAMPLE_COLUMNS)
    # No warning is an empty text, not a null: a CSV and a Parquet run read back the same.
    row.update(numbers, **inputs.columns, warnings="")
    try:
        # A sample is wanted for its summary: its peaks over every step, its rows every 0.5 s.
        result = spec.fly(directory, every_step=False, pool=pool)
    except DropError as error:
        row["status"] = error.status.value if error.status else str(error)
        return row
    except InputError as error:
        row["status"] = str(error)
        return row
    except Exception as error:  # noqa: BLE001 - a diverging JSBSim run is recorded, not fatal
        row["status"] = f"failed: {type(error).__name__}: {error}"
        return row
    s = result.summary
    # Every result is counted under its own status: only an opened landing is "ok".
    row["status"] = result.status.value
    if result.status not in LANDED:
        return row
    north, east = local_offset_ft(scenario.dz_latitude_deg, scenario.dz_longitude_deg,
                                  s.landing_latitude_deg, s.landing_longitude_deg)
    extrapolated = getattr(s, "extrapolated", None)
    row.update(impact_latitude_deg=s.landing_latitude_deg,
               impact_longitude_deg=s.landing_longitude_deg, impact_north_ft=north, impact_east_ft=east,
               miss_distance_ft=math.hypot(north, east), peak_force_lbs=s.peak_force_lbs,
               peak_load_factor_g=s.peak_load_factor_g, filling_time_s=s.filling_time_s,
               time_of_fall_s=s.landing_time_s, snatch_time_s=s.snatch_time_s,
               snatch_altitude_ft=s.snatch_altitude_ft, snatch_velocity_fps=s.snatch_velocity_fps,
               snatch_sigma=s.snatch_sigma, extrapolated=None if extrapolated is None else float(extrapolated),
               warnings="; ".join(getattr(s, "warnings", None) or []),
               peak_force_drawn_lbs=drawn_peak_force(s.peak_force_lbs, s.solver, *seed_numbers))
    for role, name in (("canopy", scenario.canopy), ("main", scenario.main)):
        row[f"peak_force_{role}_lbs"], row[f"filling_time_{role}_s"] = canopy_opening(s.stages, name)
    return row


def canopy_opening(stages, name):
    """One canopy's peak force and filling time in a drop.

    Parameters
    ----------
    stages : list of dict
        The drop summary's ``stages``.
    name : str or None
        The canopy.

    Returns
    -------
    tuple
        The highest peak force of its stages [lb] and its first opening's t_f [s] (of a reefed canopy, to its
        first stage); None for what it did not reach, both for a canopy that did not open or is None.
    """
    own = [stage for stage in stages if name is not None and stage["name"] == name]
    peaks = [stage["peak_force_lbs"] for stage in own if stage["peak_force_lbs"] is not None]
    return (max(peaks) if peaks else None), (own[0]["filling_time_s"] if own else None)


def model_error_factor(solver, seed, index, load):
    """One draw of the opening model's error on the peak force, measured / predicted, for one load of a sample.

    Drawn from a log-normal fitted to the model's out-of-sample quantiles on the 76 field drops
    (:data:`~jsbchute.opening.envelope.INTERVAL_QUANTILES`, leave one weight x altitude group out), from
    ``numpy.random.default_rng([seed, index, load, MODEL_ERROR_STREAM])``: the same draw however the sample
    is run or resumed, and apart from the draws of the sample's inputs.

    Parameters
    ----------
    solver : str
        The opening model the drop flew.
    seed, index, load : int
        The run's seed, the sample's number, the load's key in the stick (from 0: the ``load`` column - 1).

    Returns
    -------
    float or None
        The factor [-]; None for a model the validation does not score (no interval).

    Notes
    -----
    ln(measured / predicted) ~ N(mu, s) with mu = (ln q05 + ln q95) / 2 and s = (ln q95 - ln q05) / (2 z95),
    z95 = 1.645, q05 and q95 the 5th and 95th percentiles of measured / predicted (the log-normal through both).
    """
    quantiles = INTERVAL_QUANTILES.get(solver)
    if quantiles is None:
        return None
    low, high = np.log(quantiles.peak_force)
    normal = np.random.default_rng([seed, index, load, MODEL_ERROR_STREAM]).standard_normal()
    return float(np.exp(0.5 * (low + high) + (high - low) / (2.0 * Z95) * normal))


def drawn_peak_force(peak_force_lbs, solver, seed, index, load):
    """The peak force [lb] with one draw of the model's error (:func:`model_error_factor`); None without one."""
    factor = model_error_factor(solver, seed, index, load)
    return None if factor is None or peak_force_lbs is None else peak_force_lbs * factor


def model_uncertainty_note(solver):
    """How the Monte Carlo's peak-force percentiles hold the model's uncertainty, in one line.

    Parameters
    ----------
    solver : str
        The opening model of the run.

    Returns
    -------
    str
    """
    quantiles = INTERVAL_QUANTILES.get(solver)
    if quantiles is None:
        return f"without the {solver} model's uncertainty (the field-drop validation does not score it)"
    low, high = quantiles.peak_force
    return (f"with the {solver} model's uncertainty: each drop's peak times one draw of a log-normal through its "
            f"out-of-sample {INTERVAL_LEVEL_PERCENT} % interval on the 76 field drops ({low:.2f} to {high:.2f} x)")


def run_samples(scenario, carp, seed, indices):
    """Run a chunk of samples: the unit of work sent to a Dask worker.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    carp : jsbchute.mission.results.CarpResult
        From :func:`find_carp`.
    seed : int
        The run's seed.
    indices : sequence of int
        The samples' numbers.

    Returns
    -------
    list of dict
        The :func:`run_sample` rows of each index (one per load), in order.
    """
    # The samples' drops differ only in their release and deployment: a chunk loads the model once.
    with tempfile.TemporaryDirectory(prefix="jsbchute-mc-") as scratch, ModelPool() as pool:
        return [row for i in indices for row in run_sample(scenario, carp, seed, int(i), Path(scratch) / "drop",
                                                           pool)]
