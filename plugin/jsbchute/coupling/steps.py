"""Step control: how long a step JSBSim may take where nothing changes fast.

A drop is flown at its run script's step (or the finer one an inflation needs,
:meth:`~jsbchute.coupling.parachute.Parachute.step_wanted`) while a canopy
deploys or inflates, near the ground, and while a stowed canopy waits for its
script's event. Elsewhere - the transient after a full inflation, the settled
descent - the step is fitted to the motion (:func:`fitted_step`):

* a fraction :data:`DRAG_STEP_FRACTION` of the drag's time constant
  tau = (M_b + m_air) v / (2 D), with D all the drag along the path (canopies and
  payload). Drag growing as v^2 relaxes a speed error as exp(-t / tau); in the
  steady descent (D = M g) tau is v / (2 g), 0.3 s at 20 ft/s, and just after an
  opening it is short (the drag many times the weight), so the step grows from the
  script's as the system settles. JSBSim's second-order Adams-Bashforth
  integrator is stable for steps up to tau and errs by some (dt / tau)^3 / 2 of a
  step's change of speed;
* at most :data:`MAX_ANGLE_PER_STEP_RAD` of rotation per step at the body's
  present rate, and :data:`MAX_ATTITUDE_PHASE_PER_STEP_RAD` of the phase of its
  weathervaning at the frequency its aerodynamic stiffness gives,
  omega_n^2 = |qdot| / |alpha| (or |rdot| / |beta|):
  a payload swinging or tumbling is integrated as finely as its rotation needs,
  whatever its drag (the cargo boxes, free to turn, spin at about 1 rad/s after
  an opening; a retarded store's nose-forward stability, flown at the descent's
  step, would swing it ever wider until its state is no number);
* at most :data:`MAX_FITTED_STEP_S`, so that turbulence, whose Dryden filters
  JSBSim discretises at the step, is still sampled well above the gusts'
  frequencies (V / L, below 0.2 Hz for a load descending at 30 ft/s, 150 ft or more
  above the ground). In turbulence the fitted step flies another realisation of
  the turbulence than the script's step does, with the same dispersion
  (tests/acceptance/test_step_control.py).

Within these bounds a stretch of steps is shortened to end exactly on its next
event (a history row, a wind update, a reefing cutter), so that the wind and the
timers change where they would at any step.

Ground contact comes at the script's step: :data:`GROUND_APPROACH_S` before the
lowest contact reaches the ground at the present descent rate
(:func:`ground_approach_s`) the steps shrink, each at most
:data:`GROUND_APPROACH_FRACTION` of the time left (:func:`ground_approach_step_s`),
to the script's for the last two of its steps: a handful of steps where the
script's step over the whole approach took some 60, and none changing the step
twenty-fold at once (JSBSim's Adams-Bashforth integrator keeps its equal-step
coefficients).
"""

import math

from ..physics.atmosphere import STANDARD_GRAVITY

DRAG_STEP_FRACTION = 1.0 / 3.0
#: The smallest angle [rad] an attitude frequency is estimated over (:func:`attitude_frequency`).
MIN_ANGLE_RAD = 0.01
#: At most this phase of the attitude's oscillation per step [rad]: JSBSim's Adams-Bashforth
#: integrators amplify a lightly damped oscillation at a longer step (the mk82 retarded from 20,000 ft,
#: omega_n about 1.6 rad/s, tumbled to no number at 0.2 rad per step and flies as at the script's
#: step at this).
MAX_ATTITUDE_PHASE_PER_STEP_RAD = 0.03
MAX_ANGLE_PER_STEP_RAD = 0.2
MAX_FITTED_STEP_S = 0.2
#: A fitted step below MAX_FITTED_STEP_S is chosen again after this many steps (the transient decays, the
#: step grows).
STEP_REVIEW_STEPS = 10
#: Ground contact is looked for at every step of a stretch that could reach the ground
#: (:func:`could_reach_ground`): within twice its fall and this [ft].
GROUND_MARGIN_FT = 10.0
#: After a canopy's release the forces jump: the script's step for this many steps, so that JSBSim's multistep
#: integrators carry no rate of before it into a longer step (a drogue cut away over a stowed main, stepped at
#: once at 0.05 s, took 0.5 ft/s into the free fall, and the main's height came one or two script steps late).
RELEASE_SCRIPT_STEPS = 3
#: The ground approach begins this long [s] before the lowest contact reaches the ground at the present
#: descent rate; within it a step is at most this part of the time left.
GROUND_APPROACH_S = 0.6
GROUND_APPROACH_FRACTION = 1.0 / 3.0


def drag_time_constant(speed_fps, drag_lbs, mass_slugs):
    """The time constant tau = m v / (2 D) of a speed relaxing under drag D ~ v^2 [s].

    Parameters
    ----------
    speed_fps : float
        Air-relative speed v [ft/s].
    drag_lbs : float
        All the drag along the path D [lb] (its sign is ignored).
    mass_slugs : float
        The mass the drag decelerates m [slug] (the body and the air moving with it).

    Returns
    -------
    float
        tau [s]; inf without drag.

    Examples
    --------
    A steady descent at 20 ft/s, the drag equal to the weight: v / (2 g).

    >>> round(drag_time_constant(20.0, 200.0, 200.0 / 32.174), 3)
    0.311
    """
    drag = abs(drag_lbs)
    return mass_slugs * speed_fps / (2.0 * drag) if drag > 0.0 else math.inf


def fitted_step(script_dt, speed_fps, drag_lbs, mass_slugs, body_rate_rad_s, attitude_frequency_rad_s=0.0):
    """The step [s] for a stretch of flight with nothing deploying or inflating.

    Parameters
    ----------
    script_dt : float
        The run script's step [s], the shortest returned.
    speed_fps : float
        Air-relative speed [ft/s].
    drag_lbs : float
        All the drag along the path [lb].
    mass_slugs : float
        The body's mass and the air masses moving with it [slug].
    body_rate_rad_s : float
        The body's angular rate |omega| [rad/s].
    attitude_frequency_rad_s : float
        The natural frequency of its attitude's oscillation omega_n [rad/s]
        (:func:`attitude_frequency`), 0 for none.

    Returns
    -------
    float
        ``DRAG_STEP_FRACTION`` of :func:`drag_time_constant`, at most
        ``MAX_ANGLE_PER_STEP_RAD`` over the body rate,
        ``MAX_ATTITUDE_PHASE_PER_STEP_RAD`` over the attitude frequency and
        ``MAX_FITTED_STEP_S``; at least ``script_dt``.

    Examples
    --------
    >>> round(fitted_step(1 / 120, 20.0, 200.0, 200.0 / 32.174, 0.0), 3)
    0.104
    >>> round(fitted_step(1 / 120, 80.0, 3000.0, 200.0 / 32.174, 0.0), 4)
    0.0276
    >>> round(fitted_step(1 / 120, 20.0, 200.0, 200.0 / 32.174, 4.0), 3)
    0.05
    """
    step = min(MAX_FITTED_STEP_S, DRAG_STEP_FRACTION * drag_time_constant(speed_fps, drag_lbs, mass_slugs))
    if body_rate_rad_s > 0.0:
        step = min(step, MAX_ANGLE_PER_STEP_RAD / body_rate_rad_s)
    if attitude_frequency_rad_s > 0.0:
        step = min(step, MAX_ATTITUDE_PHASE_PER_STEP_RAD / attitude_frequency_rad_s)
    return max(script_dt, step)


def attitude_frequency(alpha_rad, beta_rad, qdot_rad_s2, rdot_rad_s2):
    """An estimate of a body's weathervaning frequency omega_n [rad/s] from its present state.

    An aerodynamically stiff body pitches back at qdot = -omega_n^2 alpha (yaws at
    rdot = -omega_n^2 beta): omega_n^2 is taken as the larger of |qdot| / |alpha|
    and |rdot| / |beta|, each angle at least :data:`MIN_ANGLE_RAD` (near trim, a
    small angle gives a high estimate: a shorter step, the safe side).

    Parameters
    ----------
    alpha_rad, beta_rad : float
        Angles of attack and of sideslip [rad].
    qdot_rad_s2, rdot_rad_s2 : float
        Pitch and yaw accelerations [rad/s^2].

    Returns
    -------
    float

    Examples
    --------
    >>> round(attitude_frequency(0.05, 0.0, -1.8, 0.0), 3)
    6.0
    """
    pitch = abs(qdot_rad_s2) / max(abs(alpha_rad), MIN_ANGLE_RAD)
    yaw = abs(rdot_rad_s2) / max(abs(beta_rad), MIN_ANGLE_RAD)
    return math.sqrt(max(pitch, yaw))


def ground_approach_s(height_ft, descent_rate_fps):
    """How long [s] until the load is :data:`GROUND_APPROACH_S` from the ground at its descent rate.

    Parameters
    ----------
    height_ft : float
        Height above the ground [ft].
    descent_rate_fps : float
        Downward speed [ft/s].

    Returns
    -------
    float
        0 within the approach (the script's step is due), inf when not descending.

    Examples
    --------
    >>> ground_approach_s(100.0, 20.0), ground_approach_s(5.0, 20.0), ground_approach_s(100.0, 0.0)
    (4.5, 0.0, inf)
    """
    if descent_rate_fps <= 0.0:
        return math.inf
    return max(0.0, height_ft / descent_rate_fps - GROUND_APPROACH_S)


def ground_approach_step_s(contact_height_ft, descent_rate_fps):
    """The longest step [s] toward the ground: :data:`GROUND_APPROACH_FRACTION` of the time the lowest contact
    takes to reach it at the present descent rate.

    Parameters
    ----------
    contact_height_ft : float
        The lowest contact's height above the ground [ft].
    descent_rate_fps : float
        Downward speed [ft/s].

    Returns
    -------
    float
        inf when not descending, 0 at the ground.

    Examples
    --------
    >>> ground_approach_step_s(15.0, 30.0), ground_approach_step_s(-0.1, 30.0), ground_approach_step_s(5.0, -1.0)
    (0.16666666666666666, 0.0, inf)
    """
    if descent_rate_fps <= 0.0:
        return math.inf
    return GROUND_APPROACH_FRACTION * max(0.0, contact_height_ft) / descent_rate_fps


def could_reach_ground(height_ft, descent_rate_fps, span_s):
    """Whether a load could touch the ground within ``span_s`` [s]: twice its fall at its descent rate and a g
    of acceleration, and :data:`GROUND_MARGIN_FT`, against its height.

    Parameters
    ----------
    height_ft : float
        Height above the ground [ft].
    descent_rate_fps : float
        Downward speed [ft/s] (its sign is ignored).
    span_s : float
        The stretch of flight [s].

    Returns
    -------
    bool

    Examples
    --------
    >>> could_reach_ground(1000.0, 30.0, 1.0), could_reach_ground(100.0, 30.0, 1.0)
    (False, True)
    """
    fall = abs(descent_rate_fps) * span_s + STANDARD_GRAVITY * span_s**2
    return height_ft < 2.0 * fall + GROUND_MARGIN_FT
