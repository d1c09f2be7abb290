"""The drops of a mission: the scenario's drop, the computed air release point, sampled drops.

Every drop here is a JSBSim-coupled drop (:class:`jsbchute.coupling.drop.Drop`) of the
scenario's model, released level at the scenario's altitude, airspeed and
heading over ground at the drop zone's elevation, in the scenario's wind.

Samples are reproducible whatever runs them: sample i draws its inputs from
``numpy.random.default_rng([seed, i])`` and sets JSBSim's turbulence seed from
the same generator.
"""

import math
import tempfile
from pathlib import Path

import numpy as np

from ..coupling.drop import Drop, Status
from ..errors import DropError, InputError
from .scenario import TURBULENCE

#: WGS84 semi-major axis [ft] and first eccentricity squared.
_WGS84_A_FT = 6378137.0 / 0.3048
_WGS84_E2 = 6.69437999014e-3
#: The CARP is found when the nominal drop lands this close to the target [ft], in at most this many drops.
CARP_TOLERANCE_FT = 5.0
CARP_MAX_ITERATIONS = 8

#: The uncertain inputs a sample draws, and the columns of ``samples.csv``.
SAMPLE_INPUTS = ("wind_speed_kt", "wind_direction_deg", "release_time_s", "deploy_delay_s", "cd", "porosity")
SAMPLE_COLUMNS = (
    "sample", "status", "impact_latitude_deg", "impact_longitude_deg", "impact_north_ft", "impact_east_ft",
    "miss_distance_ft", "peak_force_lbs", "peak_load_factor_g", "filling_time_s", "time_of_fall_s",
    "snatch_time_s", "snatch_altitude_ft", "snatch_velocity_fps", "snatch_sigma",
    *(f"sampled_{name}" for name in SAMPLE_INPUTS), "turbulence_seed",
)


def _radii_ft(latitude_deg):
    """Meridian and prime-vertical radii of curvature of WGS84 at a latitude [ft]."""
    s2 = math.sin(math.radians(latitude_deg)) ** 2
    meridian = _WGS84_A_FT * (1 - _WGS84_E2) / (1 - _WGS84_E2 * s2) ** 1.5
    prime_vertical = _WGS84_A_FT / math.sqrt(1 - _WGS84_E2 * s2)
    return meridian, prime_vertical


def local_offset_ft(lat0, lon0, lat1, lon1):
    """Where point 1 is from point 0, on the local tangent plane at point 0 (WGS84).

    Parameters
    ----------
    lat0, lon0 : float
        Point 0 [deg].
    lat1, lon1 : float
        Point 1 [deg].

    Returns
    -------
    tuple of float
        North and east [ft] of point 1 from point 0.
    """
    meridian, prime_vertical = _radii_ft(lat0)
    return (math.radians(lat1 - lat0) * meridian,
            math.radians(lon1 - lon0) * prime_vertical * math.cos(math.radians(lat0)))


def offset_position(lat, lon, north_ft, east_ft):
    """The point at an offset from (lat, lon), on the local tangent plane there (WGS84).

    Parameters
    ----------
    lat, lon : float
        The origin [deg].
    north_ft, east_ft : float
        The offset [ft].

    Returns
    -------
    tuple of float
        Latitude and longitude [deg] of the point.
    """
    meridian, prime_vertical = _radii_ft(lat)
    return (lat + math.degrees(north_ft / meridian),
            lon + math.degrees(east_ft / (prime_vertical * math.cos(math.radians(lat)))))


def _track_axes(heading_deg):
    """Unit vectors (north, east) along and across (to the right of) the track."""
    h = math.radians(heading_deg)
    return (math.cos(h), math.sin(h)), (-math.sin(h), math.cos(h))


def _drop(scenario, latitude, longitude, directory, inputs=None, still_air=False, seed=None):
    """One JSBSim drop of the scenario released at (latitude, longitude) [deg]; a DropResult.

    ``inputs`` are a sample's (:func:`sample_inputs`); its run script is
    written to ``directory``. Turbulence is on when a ``seed`` is given (a
    sample); the nominal drops of the CARP fly the mean wind, or none with
    ``still_air``.
    """
    inputs = inputs or {}
    properties = {}
    if "cd" in inputs:
        properties["parachute/cd"] = inputs["cd"]
    if "porosity" in inputs:
        properties["parachute/porosity"] = inputs["porosity"]
    severity, wind_at_20ft_kt = TURBULENCE[scenario.turbulence]
    if severity and seed is not None and not still_air:
        properties.update({"atmosphere/randomseed": seed, "atmosphere/turb-type": 3,
                           "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps": wind_at_20ft_kt * scenario.knot_fps,
                           "atmosphere/turbulence/milspec/severity": severity})
    speed_change = inputs.get("wind_speed_kt", 0.0)
    direction_change = inputs.get("wind_direction_deg", 0.0)
    if still_air:
        def wind(_):
            return 0.0, 0.0
    else:
        speed_change_fps = speed_change * scenario.knot_fps

        def wind(altitude_ft):
            return scenario.wind.at(altitude_ft, speed_change_fps, direction_change)
    delay = (scenario.deploy_delay_s or 0.0) + inputs.get("deploy_delay_s", 0.0)
    drop = Drop.from_options(
        scenario.model, scenario.altitude_ft, scenario.true_airspeed_fps, scenario.heading_deg,
        deploy_delay_s=max(delay, 0.0), directory=directory, properties=properties,
        static_line_ft=scenario.static_line_ft, latitude_deg=latitude, longitude_deg=longitude,
        ground_elevation_ft=scenario.dz_elevation_ft, wind=wind)
    return drop.run()


def find_carp(scenario, tolerance_ft=CARP_TOLERANCE_FT, max_iterations=CARP_MAX_ITERATIONS):
    """The computed air release point: where the nominal drop lands on the drop zone.

    Starting over the drop zone, each iteration moves the release point by the
    miss of the last drop, until the miss is within ``tolerance_ft``.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    tolerance_ft : float
        Miss accepted [ft].
    max_iterations : int
        Drops flown at most.

    Returns
    -------
    dict
        ``status`` (``"ok"``, or why not), the release point [deg], its offsets
        from the drop zone along and across the track [ft], the miss [ft] and its
        history, the drops flown, the time of fall [s], the forward throw (the
        still-air travel along the track) and the drift (what the wind adds) [ft],
        the drop zone [deg], the snatch conditions and the opening (the drop
        summary's keys and units).
    """
    dz = (scenario.dz_latitude_deg, scenario.dz_longitude_deg)
    release = dz
    with tempfile.TemporaryDirectory(prefix="jsbchute-carp-") as scratch:
        history = []
        for iteration in range(1, max_iterations + 1):
            result = _drop(scenario, *release, Path(scratch) / "drop")
            s = result.summary
            miss_north, miss_east = local_offset_ft(*dz, s.landing_latitude_deg, s.landing_longitude_deg)
            miss = math.hypot(miss_north, miss_east)
            history.append(miss)
            if miss <= tolerance_ft:
                break
            release = offset_position(*release, -miss_north, -miss_east)
        still = _drop(scenario, *release, Path(scratch) / "still", still_air=True).summary
    along, across = _track_axes(scenario.heading_deg)
    offset_north, offset_east = local_offset_ft(*dz, *release)
    throw_north, throw_east = still.landing_north_ft, still.landing_east_ft
    carp = {
        "status": "ok" if miss <= tolerance_ft else f"did not converge within {tolerance_ft:g} ft "
                                                     f"in {max_iterations} drops (last miss {miss:.1f} ft)",
        "release_latitude_deg": release[0],
        "release_longitude_deg": release[1],
        "release_offset_along_track_ft": offset_north * along[0] + offset_east * along[1],
        "release_offset_cross_track_ft": offset_north * across[0] + offset_east * across[1],
        "miss_distance_ft": miss,
        "iterations": iteration,
        "miss_history_ft": history,
        "time_of_fall_s": s.landing_time_s,
        "forward_throw_ft": throw_north * along[0] + throw_east * along[1],
        "drift_ft": math.hypot(s.landing_north_ft - throw_north, s.landing_east_ft - throw_east),
        "drop_zone_latitude_deg": dz[0],
        "drop_zone_longitude_deg": dz[1],
    }
    for key in ("snatch_time_s", "snatch_altitude_ft", "snatch_velocity_fps", "snatch_sigma", "filling_time_s",
                "peak_force_lbs", "peak_load_factor_g", "descent_rate_fps"):
        carp[key] = getattr(s, key)
    return carp


def sample_inputs(scenario, seed, index):
    """The sampled inputs of one Monte Carlo sample, drawn from the seed and its index alone.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission and its uncertainties.
    seed : int
        The run's seed.
    index : int
        The sample's number.

    Returns
    -------
    tuple
        The inputs (name in :data:`SAMPLE_INPUTS` -> value, in the scenario's
        units: kt, deg, s, C_D, porosity) and the JSBSim turbulence seed (int).
    """
    rng = np.random.default_rng([seed, index])
    inputs = {name: scenario.uncertainties[name].sample(rng) for name in SAMPLE_INPUTS
              if name in scenario.uncertainties}
    return inputs, int(rng.integers(1, 2**31 - 1))


def run_sample(scenario, carp, seed, index, directory):
    """One Monte Carlo drop from the CARP with sampled inputs.

    A drop that fails (it never opens, JSBSim gives up) is a row with its
    reason in ``status``, not an exception.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    carp : dict
        From :func:`find_carp`.
    seed : int
        The run's seed.
    index : int
        The sample's number.
    directory : Path
        Where the drop's run script is written.

    Returns
    -------
    dict
        A row of :data:`SAMPLE_COLUMNS` (impact [deg] and [ft] from the target,
        peak force [lb] and [g], times [s], snatch conditions, sampled inputs).
    """
    inputs, turbulence_seed = sample_inputs(scenario, seed, index)
    along, _ = _track_axes(scenario.heading_deg)
    shift = scenario.true_airspeed_fps * inputs.get("release_time_s", 0.0)
    release = offset_position(carp["release_latitude_deg"], carp["release_longitude_deg"],
                              shift * along[0], shift * along[1])
    row = dict.fromkeys(SAMPLE_COLUMNS, "")
    row.update(sample=index, turbulence_seed=turbulence_seed,
               **{f"sampled_{name}": value for name, value in inputs.items()})
    try:
        result = _drop(scenario, *release, directory, inputs, seed=turbulence_seed)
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
    if result.status is not Status.OK:
        row["status"] = result.status.value
        return row
    north, east = local_offset_ft(scenario.dz_latitude_deg, scenario.dz_longitude_deg,
                                  s.landing_latitude_deg, s.landing_longitude_deg)
    row.update(status="ok", impact_latitude_deg=s.landing_latitude_deg,
               impact_longitude_deg=s.landing_longitude_deg, impact_north_ft=north, impact_east_ft=east,
               miss_distance_ft=math.hypot(north, east), peak_force_lbs=s.peak_force_lbs,
               peak_load_factor_g=s.peak_load_factor_g, filling_time_s=s.filling_time_s,
               time_of_fall_s=s.landing_time_s, snatch_time_s=s.snatch_time_s,
               snatch_altitude_ft=s.snatch_altitude_ft, snatch_velocity_fps=s.snatch_velocity_fps,
               snatch_sigma=s.snatch_sigma)
    return row


def run_samples(scenario, carp, seed, indices):
    """Run a chunk of samples: the unit of work sent to a Dask worker.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    carp : dict
        From :func:`find_carp`.
    seed : int
        The run's seed.
    indices : sequence of int
        The samples' numbers.

    Returns
    -------
    list of dict
        One :func:`run_sample` row per index, in order.
    """
    with tempfile.TemporaryDirectory(prefix="jsbchute-mc-") as scratch:
        return [run_sample(scenario, carp, seed, int(i), Path(scratch) / "drop") for i in indices]
