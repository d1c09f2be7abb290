"""Parachute ballistic data for the planners' CARP form, derived from simulated drops.

The US Air Force's Computed Air Release Point procedure (AFI 11-231, *Computed
Air Release Point Procedures*, 31 August 2005) computes a release point by hand
from a load's ballistic data:

* rate of fall (RF): the steady descent rate under the open canopy [ft/s];
* vertical distance (VD): the height the load falls from exit until it is
  stabilised under the canopy [ft];
* time of fall constant (TFC): the time it takes to fall the VD [s];
* exit time (ET): the time from the green light to the load's exit [s];
* deceleration quotient (DQ): the load's forward travel after exit in still
  air, as seconds at the aircraft's ground speed [s];

and the form's arithmetic: stabilisation altitude = altitude above the point
of impact - VD; time of fall = TFC + stabilisation altitude / RF; forward
travel = (ET + DQ) x ground speed; drift = ballistic wind x time of fall.

Here each entry is measured on one still-air JSBSim drop of the scenario's load,
from the scenario's deployment, in the scenario's air (a sounding's, or the
standard atmosphere): the load is stabilised at the first step of its steady
descent under the canopy it lands under, fully open (its acceleration within
0.2 g of none, as the drop's ``descending`` phase begins, after the last
opening's full inflation: a reefed canopy's after its last disreef, a main's
after its own opening, never the steady descent under a reefed stage or a
drogue); RF is the mean descent rate from there to the ground; DQ is the
landing's distance along the track from the exit over the ground speed (the
true airspeed, in still air). The drops release each load where it exits: the
extraction from the aircraft is not simulated, so ET is that of the stick's
centre, (N - 1) / 2 exit intervals (0 for a single load).

A drop that is a result but not an opened landing (its canopy does not fill, it
lands before full inflation or under a drogue whose main did not fill) is a row
with that status and no ballistic data: the form cannot be flown from it; a table
of which no drop lands open is refused in one line, naming the first one's reason.
"""

import math
import tempfile
from dataclasses import fields, replace
from pathlib import Path

import numpy as np

from ..coupling.drop import MIN_RELEASE_HEIGHT_FT, Status
from ..coupling.pool import ModelPool
from ..errors import DropError, InputError, Limit
from ..opening.model import VELOCITY_LIMIT
from .carp import why_not_landed
from .geodesy import track_axes
from .results import BallisticEntry
from .scenario import LIMITS, knots_to_fps
from .spec import DropSpec

#: The columns of the ballistic table, in order.
BALLISTIC_COLUMNS = tuple(f.name for f in fields(BallisticEntry))
#: Heights above the drop zone and airspeeds, as multiples of and additions to the scenario's, by default.
DEFAULT_HEIGHT_FACTORS = (0.5, 1.0, 1.5, 2.0)
DEFAULT_AIRSPEED_CHANGES_KT = (-10.0, 0.0, 10.0)
#: Heights above the drop zone the table accepts [ft].
HEIGHT_LIMIT = Limit(MIN_RELEASE_HEIGHT_FT, 60000.0, "ft")
#: The status of a table's row whose drop landed open but before it was stabilised under its last canopy.
UNSTABILISED = "landed before it was stabilised under its last canopy"
#: At most this many drops in one table.
MAX_DROPS = 400


def default_grid(scenario):
    """The heights above the drop zone [ft] and true airspeeds [kt] of the default table.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.

    Returns
    -------
    tuple of list of float
        Heights [ft] (the scenario's times :data:`DEFAULT_HEIGHT_FACTORS`, those
        the sounding reaches, above a main's deployment height) and airspeeds [kt] (the scenario's plus
        :data:`DEFAULT_AIRSPEED_CHANGES_KT`).
    """
    height = scenario.altitude_ft - scenario.dz_elevation_ft
    top = _top_ft(scenario)
    # A main deployed at a height above the drop zone needs a release above it.
    lowest = max(HEIGHT_LIMIT.low, math.nextafter(scenario.main_height_ft or 0.0, math.inf))
    heights = [round(height * f) for f in DEFAULT_HEIGHT_FACTORS
               if height * f >= lowest and scenario.dz_elevation_ft + height * f <= top]
    airspeed = scenario.true_airspeed_fps / scenario.knot_fps
    return heights, [round(airspeed + change, 1) for change in DEFAULT_AIRSPEED_CHANGES_KT]


def _top_ft(scenario):
    """The highest release altitude the scenario's air describes [ft]: the sounding's top, or any."""
    tops = [scenario.wind.altitude_ft[-1]] if scenario.sounding else []
    if scenario.air is not None:
        tops.append(scenario.air.altitude_ft[-1])
    return min(tops) if tops else math.inf


def checked_grid(scenario, heights_ft=None, airspeeds_kt=None):
    """The heights and airspeeds of a table, the defaults where not given, checked.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    heights_ft : sequence of float, optional
        Heights of the release above the drop zone [ft]; default :func:`default_grid`'s.
    airspeeds_kt : sequence of float, optional
        True airspeeds [kt]; default :func:`default_grid`'s.

    Returns
    -------
    tuple of list of float
        The heights [ft] and the airspeeds [kt].

    Raises
    ------
    InputError
        For no height or airspeed, too many drops, a height or airspeed out of range or above the sounding.
    """
    default_heights, default_airspeeds = default_grid(scenario)
    heights_ft = list(default_heights if heights_ft is None else heights_ft)
    airspeeds_kt = list(default_airspeeds if airspeeds_kt is None else airspeeds_kt)
    if not heights_ft or not airspeeds_kt:
        raise InputError("ballistics: give at least one height and one airspeed")
    if len(heights_ft) * len(airspeeds_kt) > MAX_DROPS:
        raise InputError(f"ballistics: {len(heights_ft)} heights x {len(airspeeds_kt)} airspeeds are more than "
                         f"{MAX_DROPS} drops; give fewer")
    top = _top_ft(scenario)
    for height in heights_ft:
        HEIGHT_LIMIT.check("height above the drop zone", height)
        if scenario.main_height_ft is not None and height <= scenario.main_height_ft:
            raise InputError(f"ballistics: a height of {height:g} ft above the drop zone is at or below the main's "
                             f"deployment (deployment.main_height_ft = {scenario.main_height_ft:g} ft); give higher "
                             "heights")
        if scenario.dz_elevation_ft + height > top:
            raise InputError(f"ballistics: a height of {height:g} ft above the drop zone is a release at "
                             f"{scenario.dz_elevation_ft + height:g} ft, above the top of sounding "
                             f"{scenario.sounding} ({top:.0f} ft); give lower heights")
    for airspeed in airspeeds_kt:
        LIMITS["aircraft.true_airspeed_kt"].check("true airspeed", airspeed)
        if VELOCITY_LIMIT.violated(knots_to_fps(airspeed)):
            raise InputError(f"ballistics: a true airspeed of {airspeed:g} kt is outside the opening model's "
                             f"{VELOCITY_LIMIT.describe()}")
    return heights_ft, airspeeds_kt


def ballistic_entry(scenario, height_ft, airspeed_kt, directory, spec=None):
    """The ballistic data of one still-air drop of the scenario's load.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission: its load, deployment, air and stick.
    height_ft : float
        The release's height above the drop zone [ft].
    airspeed_kt : float
        The release's true airspeed [kt].
    directory : Path
        Where the drop's run script is written.
    spec : jsbchute.mission.spec.DropSpec, optional
        The scenario's drop as flown (default :meth:`~jsbchute.mission.spec.DropSpec.from_scenario`'s; one
        setting further properties, a reefing stage's delay, say), released here in still air.

    Returns
    -------
    jsbchute.mission.results.BallisticEntry
        RF [ft/s], VD [ft], TFC [s], ET [s], DQ [s], and the drop's time of fall
        [s] and forward travel from the green light (ET + DQ times the airspeed) [ft]; for a drop that is
        not an opened, stabilised landing (a result of another status, :data:`UNSTABILISED`, a drop that ran
        and failed), its status and None for the data.
    """
    return _flown_entry(scenario, height_ft, airspeed_kt, directory, spec)[0]


def _flown_entry(scenario, height_ft, airspeed_kt, directory, spec, pool=None):
    """:func:`ballistic_entry`'s entry and, for a drop that did not land open, why not (else None)."""
    speed = knots_to_fps(airspeed_kt)
    release = replace((spec or DropSpec.from_scenario(scenario)).in_still_air(),
                      altitude_ft=scenario.dz_elevation_ft + height_ft, true_airspeed_fps=speed)
    what = f"the drop from {height_ft:g} ft above the drop zone at {airspeed_kt:g} kt"
    exit_time = (scenario.stick_loads - 1) / 2 * scenario.stick_interval_s
    try:
        result = release.fly(directory, pool=pool)
    except DropError as error:  # this height or airspeed cannot be flown: its own row, the table goes on
        status = error.status.value if error.status else "failed"
        return (BallisticEntry(height_ft, airspeed_kt, None, None, None, exit_time, None, None, None, status=status),
                f"ballistics: {what} failed: {error}")
    history, summary = result.history, result.summary
    fall = None if summary.landing_time_s is None else summary.landing_time_s - summary.release_time_s
    if result.status is not Status.OK:
        return (BallisticEntry(height_ft, airspeed_kt, None, None, None, exit_time, None, fall, None,
                               status=result.status.value), f"ballistics: {what} {why_not_landed(summary)}")
    stabilised = _stabilised(history, summary)
    if stabilised is None:
        return (BallisticEntry(height_ft, airspeed_kt, None, None, None, exit_time, None, fall, None,
                               status=UNSTABILISED),
                f"ballistics: {what} {UNSTABILISED}, fully open; release higher")
    time_stabilised = history["time_s"][stabilised] - summary.release_time_s
    altitude_stabilised = history["altitude_ft"][stabilised]
    along, _ = track_axes(scenario.heading_deg)
    throw = summary.landing_north_ft * along[0] + summary.landing_east_ft * along[1]
    fall = summary.landing_time_s - summary.release_time_s
    return BallisticEntry(
        height_ft=height_ft, true_airspeed_kt=airspeed_kt,
        rate_of_fall_fps=(altitude_stabilised - scenario.dz_elevation_ft) / (fall - time_stabilised),
        vertical_distance_ft=release.altitude_ft - altitude_stabilised,
        time_of_fall_constant_s=time_stabilised,
        exit_time_s=exit_time,
        deceleration_quotient_s=throw / speed,
        time_of_fall_s=fall,
        forward_travel_ft=exit_time * speed + throw,
    ), None


def full_inflation_time_s(summary):
    """When the last opening reached full inflation [s from the script's start]: its snatch plus its t_f.

    Parameters
    ----------
    summary : jsbchute.coupling.drop.DropSummary
        A drop that landed open.

    Returns
    -------
    float or None
        None for a drop with no opening that filled.
    """
    filled = [stage for stage in summary.stages if stage.get("filling_time_s") is not None]
    if not filled:
        return None
    return filled[-1]["snatch_time_s"] + filled[-1]["filling_time_s"]


def _stabilised(history, summary):
    """The row where the load is stabilised under its last canopy fully open (None: it never is)."""
    full = full_inflation_time_s(summary)
    if full is None:
        return None
    steady = np.flatnonzero((history["phase"] == "descending") & (history["time_s"] >= full))
    return steady[0] if len(steady) else None


def ballistic_table(scenario, heights_ft=None, airspeeds_kt=None, progress=None, spec=None):
    """The ballistic data of the scenario's load over heights and airspeeds.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    heights_ft : sequence of float, optional
        Heights of the release above the drop zone [ft]; default :func:`default_grid`'s.
    airspeeds_kt : sequence of float, optional
        True airspeeds [kt]; default :func:`default_grid`'s.
    progress : callable, optional
        Called with no argument after each drop.
    spec : jsbchute.mission.spec.DropSpec, optional
        The scenario's drop as flown (see :func:`ballistic_entry`).

    Returns
    -------
    list of jsbchute.mission.results.BallisticEntry
        A :func:`ballistic_entry` per height and airspeed, by height then airspeed.

    Raises
    ------
    InputError
        For a height or airspeed out of range or above the sounding, a drop that lands open but unstabilised,
        or a table of which no drop lands open (the first one's reason).
    """
    heights, airspeeds = checked_grid(scenario, heights_ft, airspeeds_kt)
    rows, reasons = [], []
    # The table's drops differ only in their release: one model, loaded once.
    with tempfile.TemporaryDirectory(prefix="jsbchute-ballistics-") as scratch, ModelPool() as pool:
        for height in heights:
            for airspeed in airspeeds:
                row, reason = _flown_entry(scenario, height, airspeed, Path(scratch) / "drop", spec, pool)
                rows.append(row)
                reasons.append(reason)
                if progress is not None:
                    progress()
    if all(reasons):  # no row to fly the form from: the scenario's fault, said as the CARP says it
        raise InputError(reasons[0])
    return rows


def form_time_of_fall(entry, height_ft):
    """The CARP form's time of fall: TFC + (height above the point of impact - VD) / RF.

    Parameters
    ----------
    entry : jsbchute.mission.results.BallisticEntry
        Ballistic data.
    height_ft : float
        The release's height above the point of impact [ft].

    Returns
    -------
    float
        Time of fall [s].
    """
    return entry.time_of_fall_constant_s + (height_ft - entry.vertical_distance_ft) / entry.rate_of_fall_fps


def form_forward_travel(entry, ground_speed_fps):
    """The CARP form's forward travel: (ET + DQ) x ground speed.

    Parameters
    ----------
    entry : jsbchute.mission.results.BallisticEntry
        Ballistic data.
    ground_speed_fps : float
        The aircraft's ground speed [ft/s].

    Returns
    -------
    float
        Forward travel from the green light [ft].
    """
    return (entry.exit_time_s + entry.deceleration_quotient_s) * ground_speed_fps
