"""The three step policies, each flying the stretch of a drop to its next stop.

* :class:`EveryStep`: while a canopy deploys or inflates and until the system settles, every step is
  prepared in Python (the lines paid out, the air, the step an inflation needs) and recorded (or its riser
  force taken for the peaks, for a drop kept for its summary);
* :class:`Coast`: the same phases of a drop kept for its summary with one canopy pulling, in chunks of steps
  with nothing in Python between them but the watched checks; JSBSim tracks the riser force's peak;
* in both, the settling after a full inflation is flown at the descent's fitted step (:func:`settling_step`;
  chosen and the acceleration checked after every step recorded, every :data:`SETTLE_CHECK_STEPS` coasting),
  but for a reefed stage's and with ``fixed_step`` (:func:`settles_fitted`);
* :class:`Fitted`: otherwise, JSBSim stepped with only the watched checks between steps, in chunks that end
  at the next row, wind write, timed event or step review, at a step fitted to the descent
  (:mod:`jsbchute.coupling.steps`; the script's with ``fixed_step``).

Each returns the Status that ends the drop, or None to hand back once the state needs the loop: an event due,
another policy's phase.
"""

import math

from ..physics.atmosphere import STANDARD_GRAVITY
from .parachute import DEPLOYING, TIME_TOLERANCE_S
from .reactions import RISER
from .record import COARSE_RECORD_INTERVAL_S, DESCENT_RECORD_INTERVAL_S
from .result import Status
from .schedule import coast_chunk, fitted_chunk, grid_chunk
from .steps import (
    MAX_FITTED_STEP_S,
    STEP_REVIEW_STEPS,
    attitude_frequency,
    could_reach_ground,
    fitted_step,
    ground_approach_s,
    ground_approach_step_s,
)

#: While the system settles at the script's step in a drop kept for its summary, its acceleration is checked
#: this often [s]; at a fitted step, after this many steps, when the step is chosen again (as the descent's
#: is every :data:`~jsbchute.coupling.steps.STEP_REVIEW_STEPS`: the step grows as the system settles).
SETTLE_CHECK_S = 0.05
SETTLE_CHECK_STEPS = 5
#: An inflation's bound (:class:`HeldBound`) is chosen again at least this often [s]: a slow fill's drag grows
#: between reviews (a 400 lb load disreefed under a G-11 fills in 20 s, at 0.2 s steps; held for 10 of them,
#: its peak was 0.54 % above the script's step's).
INFLATION_REVIEW_S = 0.2


def look(flight, now, peak=True):
    """A busy state at ``now`` [s]: divergence, its row (every step, or when one is due) or its force's share of
    the peaks (but with ``peak`` false: a coasting chunk's, which JSBSim's tracker has), then the time limit and
    the ground; the Status when the drop ends here."""
    if flight.divergence.due(now):
        return flight.divergence.fire(now)
    touching = flight.ground.due(now)
    recorder = flight.recorder
    if flight.every_step or now >= recorder.next_s - TIME_TOLERANCE_S:
        recorder.record(opening=not touching)
        recorder.next_s = now + COARSE_RECORD_INTERVAL_S
    elif peak and not touching:
        recorder.peak()
    if flight.time_limit.due(now):
        return flight.time_limit.fire(now)
    return flight.ground.fire(now) if touching else None


def _script_ended(flight):
    return Status.SCRIPT_ENDED if flight.deployed else Status.NEVER_DEPLOYED


class EveryStep:
    """Every step recorded and prepared in Python, until nothing deploys, inflates or settles."""

    def fly(self, flight):
        run, time = flight.fdm.run, flight.probe.read.time
        while True:
            now = time()
            status = look(flight, now) or flight.fire_due(now)
            if status is not None:
                return status
            if not flight.busy():
                # The fitted policy's rows come every COARSE_RECORD_INTERVAL_S from this state's.
                if flight.every_step:
                    flight.recorder.next_s = now + COARSE_RECORD_INTERVAL_S
                return None
            if flight.coasting():
                return None
            self._prepare(flight, now)
            if not run():
                return _script_ended(flight)
            if flight.settled.settling:
                flight.settled.measure()

    @staticmethod
    def _prepare(flight, now):
        """The coming step: its length, the lines paid out, the air."""
        # The air first: a settling step lands on its next write (it writes nothing the step's length reads).
        flight.update_air(now)
        dt = flight.busy_step(now)
        flight.set_step(dt)
        deploying = [p for p in flight.parachutes if p.state is DEPLOYING]
        if deploying:
            distance = flight.probe.air_velocity()[3] * dt
            for parachute in deploying:
                parachute.pay_out(distance)
        if not flight.deployed and flight.probe.write_legacy_distance is not None:
            flight.write_legacy_distance()


def fits_step(flight):
    """Whether the step may be fitted to the motion: not with ``fixed_step``, nor while a canopy is stowed (its
    run-script events, at an altitude or a speed, must fire where they would) or deploying (its lines are paid
    out at each step's starting speed: a drogue deployed during a main's fill, at the main's inflation step,
    reached its snatch 0.01 s early and its peak 1.1 % high)."""
    return (not flight.fixed_step and not flight.any_stowed()
            and not any(p.state is DEPLOYING for p in flight.parachutes))


def settles_fitted(flight):
    """Whether a settling system's step may be fitted: where a step may be (:func:`fits_step`) and no timed
    event waits (a reefed stage's state at its cutters sets the next opening's force: flown at the script's
    step, as the fixed step flies it; g11-reefed's disreefed peak moved by 0.4 % at fitted steps)."""
    return fits_step(flight) and flight.next_event_time() == math.inf


def motion_step(flight):
    """The step [s] the present motion allows: :meth:`Fitted.step`, the script's for a state diverging to no
    number (a body rate past 1e154 rad/s squares to an overflow, a speed to a zero division), after which the
    look finds the state that is no number."""
    try:
        step = Fitted.step(flight)
    except (ArithmeticError, ValueError):
        return flight.script_dt
    # While a canopy is stowed only the fitted policy's reviews see its run-script events coming, and only
    # they follow the ground approach's shrinking steps.
    return step if fits_step(flight) and _approach_s(flight) > TIME_TOLERANCE_S else flight.script_dt


class HeldBound:
    """The motion's bound on an inflation's own step where that is longer than the script's (t_f /
    :data:`~jsbchute.coupling.parachute.MIN_INFLATION_STEPS`): :func:`motion_step`, chosen at the inflation's
    first such step and again every :data:`~jsbchute.coupling.steps.STEP_REVIEW_STEPS` steps, every
    :data:`INFLATION_REVIEW_S` and at the ground approach, held in between, so that a drop recorded at every
    step and one coasting in chunks (which end at :meth:`review_s`) fly the same steps."""

    def __init__(self):
        self._inflations, self._bound_s, self._review_s = None, math.inf, -math.inf

    def step(self, flight, now, wanted):
        """The step [s] from ``now`` [s] of an inflation that wants ``wanted`` [s]."""
        inflations = tuple(p.inflation_start_s for p in flight.parachutes)
        if inflations != self._inflations or now >= self._review_s - TIME_TOLERANCE_S:
            self._inflations, self._bound_s = inflations, motion_step(flight)
            self._review_s = now + min(STEP_REVIEW_STEPS * min(wanted, self._bound_s), INFLATION_REVIEW_S,
                                       _approach_s(flight))
        return min(wanted, self._bound_s)

    def review_s(self, now):
        """When the bound is chosen again [s], inf when that is not after ``now`` [s]."""
        return self._review_s if self._review_s > now + TIME_TOLERANCE_S else math.inf


def settling_step(flight, now):
    """The step [s] of a system settling after a full inflation, nothing inflating: the descent's fitted step
    (:meth:`Fitted.step`: the drag's time constant, the body's rotation, the swinging pendulum's phase),
    shortened to land on the next wind write as the fitted policy's chunks do; None where that is the
    script's (:func:`settles_fitted`, the ground approach), which the busy step keeps.

    Just after a fill the drag is several times the weight and the step near the script's; it grows as the
    speed falls (on g12-a22, 0.015 s at the fill to the pendulum's 0.09 s within 1 s). The peaks are still
    taken at every step (JSBSim's tracker, or :func:`look`'s); the fixed step still flies the script's."""
    if not settles_fitted(flight):
        return None
    step = motion_step(flight)
    if step <= flight.script_dt:
        return None
    air = flight.air
    end = air.next_s if air.follows else math.inf
    if not TIME_TOLERANCE_S < end - now < math.inf:
        return step
    return fitted_chunk(now, end, end, step, flight.script_dt)[1]


def _settle_check(flight, now, dt):
    """When a coasting system that settles, flying steps of ``dt`` [s] from ``now`` [s], is next checked [s]
    (inf while it does not settle)."""
    if not flight.settled.settling:
        return math.inf
    return now + (SETTLE_CHECK_STEPS * dt if settles_fitted(flight) else SETTLE_CHECK_S)


class Coast:
    """A busy phase in chunks of steps with nothing in Python between them but the watched checks.

    The chunks end where the step changes (the inflation's fine start, full inflation, the fine steps after
    it, the inflation's bound chosen again: :class:`HeldBound`), at the rows, the wind writes, a timed event,
    and every :data:`SETTLE_CHECK_S` while the system settles
    at the script's step (the acceleration over a chunk's last step), every :data:`SETTLE_CHECK_STEPS` where
    the settling's step may be fitted (:func:`settles_fitted`; chosen again then); the peak of the riser force
    over the chunk's steps is JSBSim's (``parachutes/riser/peak-lbs``), but for the step that touches the ground.
    """

    def fly(self, flight):
        parachute = next(p for p in flight.parachutes if p.pulling)
        fdm = flight.fdm
        fdm[RISER["canopy-share"]] = parachute.weight_lbs / (flight.body_mass * STANDARD_GRAVITY)
        fdm[RISER["peak-lbs"]] = 0.0
        fdm[RISER["tracking"]] = 1.0
        #: The tracker's peak before the last step, where that step could touch the ground.
        self.before_last = None
        try:
            return self._chunks(flight, parachute)
        finally:
            self._harvest(flight, parachute)
            fdm[RISER["tracking"]] = 0.0

    def _chunks(self, flight, parachute):
        read, time = flight.probe.read, flight.probe.read.time
        watched = flight.watches() + [read.vt]
        # The state coasting starts from is looked at in full; the force of every later one is in JSBSim's peak.
        first = True
        while True:
            self._harvest(flight, parachute)
            now = time()
            status = look(flight, now, peak=first) or flight.fire_due(now)
            first = False
            if status is not None or not flight.busy() or not flight.coasting():
                return status
            flight.update_air(now)
            dt = flight.busy_step(now)
            flight.set_step(dt)
            end = min(flight.recorder.next_s, flight.air.next_s, parachute.step_changes_at(now),
                      flight.next_event_time(), _settle_check(flight, now, dt), flight.inflation_bound.review_s(now))
            steps = coast_chunk(now, end, dt)
            flown = self._chunk(flight, steps, watched)
            if flown is Status.SCRIPT_ENDED:
                return flown
            if flown and flight.settled.settling:
                flight.settled.measure()

    def _chunk(self, flight, steps, watched):
        """Fly ``steps`` steps: True when all were flown, False when the ground or a watch stopped them,
        SCRIPT_ENDED when JSBSim did."""
        read, run, on_ground = flight.probe.read, flight.fdm.run, flight.probe.read.on_ground
        near_ground = could_reach_ground(read.height(), read.v_down(), steps * flight.dt)
        settling = flight.settled.settling
        *commands, speed = watched
        for step in range(steps):
            if on_ground() >= 0.5:
                return False
            if step == steps - 1 and settling:
                before = (read.v_north(), read.v_east(), read.v_down()), read.time()
            if near_ground:
                self.before_last = read.riser_peak(), read.riser_peak_time()
            if not run():
                return Status.SCRIPT_ENDED
            now_speed = speed()
            if now_speed - now_speed != 0.0 or any(commanded() for commanded in commands):
                return False
        if settling:
            flight.settled.last_velocity = before
        return True

    def _harvest(self, flight, parachute):
        """The riser force's peak JSBSim kept since it was last read: the opening's and the drop's; reset.

        At ground contact the contact step's share is left out (the tracker's peak before it)."""
        read = flight.probe.read
        peak, time = read.riser_peak(), read.riser_peak_time()
        if peak > 0.0:
            flight.probe.write.riser_peak(0.0)
        if self.before_last is not None and flight.ground.due(time):
            peak, time = self.before_last
        self.before_last = None
        if peak > 0.0:
            parachute.openings[-1].observe(peak, time)
            flight.recorder.peaks.observe(peak, time)


class Fitted:
    """JSBSim stepped with as little Python as a step allows, until something needs the loop.

    Between steps only the watches are checked (a stowed canopy's deploy-cmd, an unreleased canopy's
    release-cmd, a state that is no number; the ground where a chunk could reach it); between chunks, a
    history row every :data:`~jsbchute.coupling.record.COARSE_RECORD_INTERVAL_S` (every
    :data:`~jsbchute.coupling.record.DESCENT_RECORD_INTERVAL_S` with nothing left to deploy or disreef), with
    the time limit, the step and the along-path forces a_t counts; the wind and the measured air when due and at
    every row (:meth:`~jsbchute.coupling.air.Air.due`: the writes fall on the rows).
    """

    def fly(self, flight):
        read, recorder, air = flight.probe.read, flight.recorder, flight.air
        watched = flight.watches()
        event_s = flight.next_event_time()
        legacy_distance = flight.probe.write_legacy_distance is not None and not flight.deployed
        interval = (DESCENT_RECORD_INTERVAL_S if event_s == math.inf and not flight.any_stowed()
                    else COARSE_RECORD_INTERVAL_S)
        run, on_ground, time, speed = flight.fdm.run, read.on_ground, read.time, read.vt
        # The step is chosen as the policy begins (a busy one may have left an inflation's).
        review_s, step = time(), flight.script_dt
        while True:
            now = time()
            if now >= event_s - TIME_TOLERANCE_S:
                return None
            row = now >= recorder.next_s - TIME_TOLERANCE_S
            if row:
                recorder.record()
                recorder.next_s = now + interval
                if flight.time_limit.due(now):
                    return flight.time_limit.fire(now)
                if flight.divergence.due(now):
                    return flight.divergence.fire(now)
                flight.probe.write.other_along_path(flight.forces.other_along_path())
                review_s = now
            if now >= review_s - TIME_TOLERANCE_S:
                step, review_s = self._review(flight, now)
            if air.due(now, at_row=row):
                air.write(now, interval)
            stops = (recorder.next_s, air.next_s if air.follows else math.inf, review_s)
            end = min(*stops, event_s)
            if step > flight.script_dt:
                # Stops closer than the script's step after the first are taken with it: no step of a few
                # microseconds between them (JSBSim's integrator keeps its equal-step coefficients).
                end = min(event_s, max((stop for stop in stops if stop < end + flight.script_dt), default=end))
            # A stowed canopy's run-script events fire on the script's time grid (schedule.grid_chunk).
            steps, dt = (grid_chunk if flight.any_stowed() else fitted_chunk)(now, end, event_s, step,
                                                                             flight.script_dt)
            flight.set_step(dt)
            if on_ground() >= 0.5:
                return flight.ground.fire(now)
            # The ground is looked for at every step only where the chunk could reach it.
            near_ground = could_reach_ground(read.height(), read.v_down(), steps * flight.dt)
            for _ in range(steps):
                if near_ground and on_ground() >= 0.5:
                    return flight.ground.fire(time())
                if legacy_distance:
                    flight.write_legacy_distance()
                if not run():
                    return _script_ended(flight)
                now_speed = speed()
                if now_speed - now_speed != 0.0:
                    return flight.divergence.fire(time())
                for commanded in watched:
                    if commanded():
                        return None

    @staticmethod
    def _review(flight, now):
        """The step [s] and when to choose it again [s]: at the ground approach, and after a few steps while
        the step still grows."""
        step = Fitted.step(flight)
        if step <= flight.script_dt:
            # Chosen again when the script's steps after a release are over (else at the rows).
            return step, flight.script_steps_until_s if flight.script_steps_until_s > now else math.inf
        # Within the ground approach (or a script's step from it) the step shrinks at every step.
        approach = _approach_s(flight)
        return step, now + min(approach if approach > flight.script_dt else step, _wait_bound_s(flight, now),
                               STEP_REVIEW_STEPS * step if step < MAX_FITTED_STEP_S else math.inf)

    @staticmethod
    def step(flight):
        """The step [s] with nothing deploying or inflating: :func:`~jsbchute.coupling.steps.fitted_step` of
        the present state, no longer than the stowed canopies' run-script events allow
        (:class:`~jsbchute.coupling.waits.Waits`: the script's near one, or throughout where one cannot be
        seen coming) and than a third of the time to the ground within its approach
        (:func:`~jsbchute.coupling.steps.ground_approach_step_s`), and the script's with ``fixed_step``, while
        a canopy deploys, for a few steps after a release (:data:`~jsbchute.coupling.steps.RELEASE_SCRIPT_STEPS`)
        and for the last two of its steps before the ground."""
        # Looked at whatever the step: a swing that has died out stops the pendulum (coupling/swing.py).
        swing_limit = flight.swing.step_limit_s()
        read = flight.probe.read
        now = read.time()
        wait = _wait_bound_s(flight, now)
        if (flight.fixed_step or wait <= flight.script_dt or now < flight.script_steps_until_s - TIME_TOLERANCE_S
                or any(p.state is DEPLOYING for p in flight.parachutes)):
            return flight.script_dt
        # The script's step for the last two of its steps before the lowest contact reaches the ground.
        approach = ground_approach_step_s(read.contact_height(), read.v_down())
        if approach < 2.0 * flight.script_dt:
            return flight.script_dt
        rate = math.sqrt(read.p() ** 2 + read.q() ** 2 + read.r() ** 2)
        frequency = attitude_frequency(read.alpha(), read.beta(), read.qdot(), read.rdot())
        swing = flight.swing
        # While the canopies swing, their drag reaches the load as the risers' pull.
        drag = swing.tension_lbs() if swing.active else read.magnitude_0()
        step = fitted_step(flight.script_dt, flight.probe.air_velocity()[3], drag + read.aero_drag(),
                           flight.body_mass + read.air_mass(), rate, frequency)
        return max(flight.script_dt, min(step, swing_limit, wait, approach))


def _approach_s(flight):
    """How long [s] until the ground approach (:func:`~jsbchute.coupling.steps.ground_approach_s` of the lowest
    contact), 0 within it."""
    read = flight.probe.read
    return ground_approach_s(read.contact_height(), read.v_down())


def _wait_bound_s(flight, now):
    """The stowed canopies' events' bound on the step from ``now`` [s] (:meth:`~jsbchute.coupling.waits.Waits.
    step_bound_s`), inf with none stowed."""
    return flight.waits.step_bound_s(now) if flight.any_stowed() else math.inf
