"""The chunk arithmetic: how many JSBSim steps, and how long, fly a stretch so that it ends on its next stop.

A stretch's stop is the earliest of its history row, its wind write, its timed event (the cutters' time)
and, for the fitted step, where the step is chosen again. The steps are shortened to land on it, so that
the wind and the timers change where they would at any step.
"""

import math

from .parachute import TIME_TOLERANCE_S


def fitted_chunk(now, end, event_s, step, script_dt):
    """The steps to ``end`` [s] from ``now`` [s] at about ``step`` [s]: (their number, their length [s]).

    Parameters
    ----------
    now, end : float
        The stretch [s].
    event_s : float
        The next timed event [s] (inf for none).
    step : float
        The step wanted [s] (:func:`~jsbchute.coupling.steps.fitted_step`).
    script_dt : float
        The run script's step [s].

    Returns
    -------
    tuple of (int, float)
        A fitted step ends the stretch on its end; the script's step stays the script's, but for the last
        steps to a timed event, which land on it.
    """
    steps = max(1, math.ceil((end - now) / step - 1e-9))
    if step > script_dt:
        return steps, (end - now) / steps
    if now + steps * step > event_s + TIME_TOLERANCE_S or end == event_s:
        steps = max(1, math.ceil((event_s - now) / step - 1e-9))
        return steps, (event_s - now) / steps
    return steps, step


def grid_chunk(now, end, event_s, step, script_dt):
    """The steps to about ``end`` [s] from ``now`` [s] while a canopy is stowed: (their number, their length [s]).

    One length, a whole number of the script's steps no longer than ``step`` [s], to the nearest of ``end`` (at
    least one step) but never past ``event_s``: the flight stays on the script's time grid, where its events
    fire as at the fixed step, and the steps do not alternate (JSBSim's Adams-Bashforth integrator keeps its
    equal-step coefficients; a free fall stepped 0.05, 0.0083, 0.05 s... to its deployment height reached it
    0.025 s after the fixed step's). For a step shorter than two of the script's, or a timed event nearer than
    one such step, the script's step, as :func:`fitted_chunk` takes it.

    Examples
    --------
    >>> grid_chunk(0.0, 0.5, math.inf, 0.05, 0.01)
    (10, 0.05)
    >>> grid_chunk(0.0, 0.5, 0.12, 0.05, 0.01)
    (2, 0.05)
    >>> grid_chunk(0.0, 1e-7, math.inf, 0.05, 0.01)
    (1, 0.05)
    """
    whole = math.floor(step / script_dt + 1e-9)
    to_event = math.floor((event_s - now) / script_dt + 1e-9) if event_s < math.inf else math.inf
    if whole < 2 or to_event < whole:
        return fitted_chunk(now, end, event_s, script_dt, script_dt)
    dt = whole * script_dt
    return max(1, min(round((end - now) / dt), to_event // whole)), dt


def coast_chunk(now, end, step):
    """Whole steps of ``step`` [s] from ``now`` to ``end`` [s], at least one (a busy step never overshoots its
    stops: :meth:`~jsbchute.coupling.flight.Flight.busy_step` lands on them)."""
    return max(1, math.floor((end - now) / step + 1e-9))
