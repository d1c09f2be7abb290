"""Other ways trajectory tools open a parachute, solved exactly for comparison.

None of these has included or apparent air mass; the payload of mass m = W/g
decelerates under the canopy drag alone, with gravity neglected as in eqn 1:

* :func:`instant_opening`: the full drag area at snatch (RocketPy, OpenRocket);
* :func:`ramped_opening`: the drag area growing linearly over a chosen time
  (JSBSim's ``ball_chute`` example), or over the theory's own t_f.

For the ramp, m dv/dt = -beta m t v^2 with beta = rho (C_D S)_max / (2 m t_r)
integrates to 1/v = 1/v_o + beta t^2 / 2, and the force F = m beta t v^2 peaks
at t* = (2 / (3 beta v_o))^(1/2) if that comes before t_r, else at t_r (after
t_r the drag area is constant and the force falls with v^2).
"""

import numpy as np

from ..physics.atmosphere import SEA_LEVEL_DENSITY, STANDARD_GRAVITY


def instant_opening(weight_lb, velocity_fps, sigma, drag_area_ft2):
    """Peak force [lb] and its time [s] with the full drag area at snatch.

    The peak is the drag at snatch, q_s (C_D S)_max, at t = 0.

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
        Time over which the drag area grows from zero [s].

    Returns
    -------
    tuple of numpy.ndarray
        Peak force [lb] and its time after snatch [s].
    """
    mass = np.asarray(weight_lb) / STANDARD_GRAVITY
    v0 = np.asarray(velocity_fps, dtype=float)
    ramp = np.asarray(ramp_time_s, dtype=float)
    beta = 0.5 * SEA_LEVEL_DENSITY * np.asarray(sigma) * drag_area_ft2 / (mass * ramp)
    t_peak = np.minimum(np.sqrt(2.0 / (3.0 * beta * v0)), ramp)
    velocity = 1.0 / (1.0 / v0 + 0.5 * beta * t_peak**2)
    return mass * beta * t_peak * velocity**2, t_peak
