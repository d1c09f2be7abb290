"""Other ways trajectory tools open a parachute, solved exactly for comparison.

None of these has included or apparent air mass; the payload of mass m = W/g
decelerates under the canopy drag alone, with gravity neglected as in eqn 1:

* :func:`instant_opening` (model ``instant``): the full drag area at snatch
  (RocketPy, OpenRocket);
* :func:`ramped_opening` (model ``ramp``): the drag area growing linearly over a
  chosen time (JSBSim's ``ball_chute`` example), or over the theory's own t_f.

For the ramp, m dv/dt = -beta m t v^2 with beta = rho (C_D S)_max / (2 m t_r)
integrates to 1/v = 1/v_o + beta t^2 / 2, and the force F = m beta t v^2 peaks
at t* = (2 / (3 beta v_o))^(1/2) if that comes before t_r, else at t_r (after
t_r the drag area is constant and the force falls with v^2).
"""

import numpy as np

from ..errors import InputError
from ..physics.atmosphere import SEA_LEVEL_DENSITY, STANDARD_GRAVITY
from .model import FILLING_TIME_LIMIT, OpeningModel
from .results import OpeningHistory
from .schedule import InflationSchedule

#: Ramp times [s]: a ramp is a filling time given, in the same range.
RAMP_TIME_LIMIT = FILLING_TIME_LIMIT


def instant_opening(weight_lb, velocity_fps, sigma, drag_area_ft2):
    """Peak force [lb] and its time [s] with the full drag area at snatch.

    Parameters
    ----------
    weight_lb : array_like
        Suspended weight [lb].
    velocity_fps : array_like
        Snatch velocity [ft/s].
    sigma : array_like
        Density ratio [-].
    drag_area_ft2 : array_like
        Full drag area (C_D S)_max [ft^2].

    Returns
    -------
    tuple of numpy.ndarray
        The peak force, the drag at snatch q_s (C_D S)_max [lb], and its time, 0 [s].

    Examples
    --------
    >>> force, time = instant_opening(200.0, 250.0, 0.6715, 0.75 * 615.75)
    >>> round(float(force)), float(time)
    (23034, 0.0)
    """
    force, _ = np.broadcast_arrays(
        0.5 * SEA_LEVEL_DENSITY * np.asarray(sigma) * np.asarray(velocity_fps, dtype=float) ** 2 * drag_area_ft2,
        np.asarray(weight_lb))
    return force, np.zeros_like(force)


def _ramp_rate(weight_lb, sigma, drag_area_ft2, ramp_time_s):
    """beta = rho (C_D S)_max / (2 m t_r) [1/(ft s)] and the mass m [slug]."""
    mass = np.asarray(weight_lb) / STANDARD_GRAVITY
    return 0.5 * SEA_LEVEL_DENSITY * np.asarray(sigma) * drag_area_ft2 / (mass * np.asarray(ramp_time_s)), mass


def ramped_opening(weight_lb, velocity_fps, sigma, drag_area_ft2, ramp_time_s):
    """Peak force [lb] and its time [s] for a drag area ramped linearly over ``ramp_time_s``.

    Parameters
    ----------
    weight_lb : array_like
        Suspended weight [lb].
    velocity_fps : array_like
        Snatch velocity [ft/s].
    sigma : array_like
        Density ratio [-].
    drag_area_ft2 : array_like
        Full drag area (C_D S)_max [ft^2].
    ramp_time_s : array_like
        Time over which the drag area grows from zero [s] (the model checks it
        against :data:`RAMP_TIME_LIMIT`, 0.001 to 600 s).

    Returns
    -------
    tuple of numpy.ndarray
        Peak force [lb] and its time after snatch [s].
    """
    v0 = np.asarray(velocity_fps, dtype=float)
    ramp = np.asarray(ramp_time_s, dtype=float)
    beta, mass = _ramp_rate(weight_lb, sigma, drag_area_ft2, ramp)
    t_peak = np.minimum(np.sqrt(2.0 / (3.0 * beta * v0)), ramp)
    velocity = 1.0 / (1.0 / v0 + 0.5 * beta * t_peak**2)
    return mass * beta * t_peak * velocity**2, t_peak


class InstantModel(OpeningModel):
    """The full drag area at snatch, no air mass: ``filling_time_s`` is 0."""

    name = "instant"
    description = "full drag area at snatch, no air mass (RocketPy, OpenRocket)"
    predicts_filling_time = False

    def solve(self, conditions):
        """Peak force (the drag at snatch) [lb] and its time, 0 [s], at ``conditions``."""
        c = conditions
        force, time = instant_opening(c.weight_lb, c.velocity_fps, c.sigma, c.canopy.drag_area_ft2)
        return {"filling_time_s": np.zeros_like(force), "peak_force_lbs": force, "peak_time_s": time}

    def history(self, solution, T):
        """An opening that takes no time has no history in T = t / t_f."""
        raise InputError("the instant opening has no filling time, so no history in T = t / t_f; "
                         "its force is the drag at snatch, peak_force_lbs")

    def schedule(self, canopy, filling_time_s=0.0):
        """The full drag area from snatch on (s = T^0 = 1), no air mass; ``filling_time_s`` is ignored."""
        return InflationSchedule(canopy.drag_area_ft2, canopy.diameter_ft, 0.0, area_exponent=0.0, air_masses=False)


class RampModel(OpeningModel):
    """The drag area ramped linearly from zero over ``ramp_time_s``, no air mass.

    ``filling_time_s`` of its solution is the ramp time.
    """

    name = "ramp"
    description = "drag area ramped linearly over ramp_time_s, no air mass (JSBSim's ball_chute)"
    options = ("ramp_time_s",)
    predicts_filling_time = False

    def solve(self, conditions, *, ramp_time_s=None):
        """Peak force [lb] and its time [s] at ``conditions`` for a ramp of ``ramp_time_s`` [s] (required)."""
        if ramp_time_s is None:
            raise InputError("the ramp model needs ramp_time_s, the time over which the drag area grows [s]")
        ramp = np.broadcast_to(RAMP_TIME_LIMIT.check("ramp_time_s", ramp_time_s), conditions.weight_lb.shape)
        c = conditions
        force, time = ramped_opening(c.weight_lb, c.velocity_fps, c.sigma, c.canopy.drag_area_ft2, ramp)
        return {"filling_time_s": ramp.astype(float), "peak_force_lbs": force, "peak_time_s": time}

    def history(self, solution, T):
        """The exact v(t) and F(t) of the ramp at ``T`` = t / t_r [-]; the eqn 1 force is all drag."""
        T = np.asarray(T, dtype=float)
        expand = (..., None)
        t_r = solution.filling_time_s[expand]
        v0 = solution.velocity_fps[expand]
        beta, mass = _ramp_rate(solution.weight_lb[expand], solution.sigma[expand],
                                solution.canopy.drag_area_ft2[expand], t_r)
        t = T * t_r
        v = 1.0 / (1.0 / v0 + 0.5 * beta * t**2)
        force = mass * beta * t * v**2
        zero = np.zeros_like(v)
        return OpeningHistory(T=np.broadcast_to(T, v.shape), time_s=t, velocity_fps=v, force_lbs=force,
                              drag_lbs=force, mass_rate_lbs=zero, inertia_lbs=zero, weight_lbs=zero)

    def schedule(self, canopy, filling_time_s):
        """The drag area ramped over ``filling_time_s`` [s] (the ramp time), no air mass."""
        return InflationSchedule(canopy.drag_area_ft2, canopy.diameter_ft, filling_time_s, air_masses=False)
