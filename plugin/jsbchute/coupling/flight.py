"""One drop flown: the loop over the drop's events and JSBSim's steps.

Each pass of :meth:`Flight.fly` fires the canopies' events that are due (:mod:`jsbchute.coupling.events`),
then lets a step policy (:mod:`jsbchute.coupling.policies`) fly the stretch to the next stop: a canopy
event due (a command watched between steps, a fill's end, the cutters' time), or the end of the drop
(ground contact, the time limit, a state that is no number). A fired event is no longer due, and a policy
hands back only once it has stepped or an event is due, so every pass or the next one advances.
"""

import math
import re

import jsbsim

from ..errors import DropError, InputError
from ..opening.model import WEIGHT_LIMIT
from ..physics.atmosphere import STANDARD_GRAVITY
from .air import WIND_INTERVAL_S, Air, release_air
from .assessment import rating_warnings
from .contract import canopy_pointmasses
from .events import Divergence, GroundContact, Settled, TimeLimit, canopy_events
from .forces import Forces
from .hang import Hang
from .parachute import (
    DEPLOYING,
    INFLATING,
    MAX_INFLATION_STEP_S,
    STOWED,
    TIME_TOLERANCE_S,
    Parachute,
    payload_weight,
    suspended_weight,
)
from .policies import Coast, EveryStep, Fitted, HeldBound, settling_step
from .probe import Probe, attach, set_properties
from .reactions import AIRCRAFT_DISTANCE, RELEASE_CONSTANTS
from .record import Recorder
from .result import Status
from .swing import Swing
from .waits import Waits, script_waits


def one_line(text):
    """``text`` with its lines joined by '; ' (JSBSim's messages span several)."""
    return "; ".join(line.strip() for line in text.splitlines() if line.strip())


class Flight:
    """The state and the loop of one drop (see the module).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded, initialised model.
    canopies : list of CanopySystem
        Its canopies (:func:`~jsbchute.coupling.contract.find_canopies`).
    source : Path
        The run script, for messages.
    options : dict
        :class:`~jsbchute.coupling.drop.Drop`'s and its ``run``'s: ``solver``, ``wind``, ``air``,
        ``fixed_step``, ``max_time_s``, ``stop_after_inflation``, ``every_step``, ``observer``, ``seeds`` (the
        random seeds, set once the initial conditions are final).

    Raises
    ------
    InputError
        When a canopy's figures, the model's properties or its mass cannot be flown.
    """

    def __init__(self, fdm, canopies, source, options):
        self.fdm, self.source = fdm, source
        self.solver = options["solver"]
        self.fixed_step, self.every_step = options["fixed_step"], options["every_step"]
        self.stop_after_inflation = options["stop_after_inflation"]
        try:
            pointmasses = canopy_pointmasses(fdm, canopies)
            longest_inflation_step = fdm.get_delta_t() if self.fixed_step else MAX_INFLATION_STEP_S
            self.parachutes = [Parachute(system, fdm, self.solver, slot, longest_inflation_step,
                                         pointmasses.get(system.name, ()))
                               for slot, system in enumerate(canopies, start=1)]
            self.probe = probe = Probe(fdm)
        except InputError as error:
            raise InputError(f"{source}: {error}") from None
        read = probe.read
        # sigma is over the standard sea-level density, which writing a measured air changes in JSBSim.
        self.sea_level_density = read.sea_level_density()
        if options["air"] is not None:
            release_air(fdm, options["air"])
        set_properties(fdm, options.get("seeds"), "properties")
        attach(fdm, source)
        self._weigh()
        self.release = (read.latitude(), read.longitude(), read.altitude(), read.time())
        self.release_velocity = (read.v_north(), read.v_east())
        air_north, air_east, *_ = probe.air_velocity()
        #: The release heading through the air [rad] (the forward throw is along it).
        self.release_heading_rad = math.atan2(air_east, air_north)
        #: The canopies' ratings exceeded (:mod:`jsbchute.coupling.assessment`) and the releases whose mass
        #: stayed in the model (:meth:`shed`), one line each.
        self.ratings_warnings = []
        for name, value in zip(RELEASE_CONSTANTS, (read.time(), read.altitude(), *self.release_velocity)):
            fdm[f"parachutes/{name}"] = value
        # run_ic evaluated the distance before the release was known; the first step's events read it.
        fdm[AIRCRAFT_DISTANCE] = 0.0
        self.forces = Forces(probe, self.parachutes, self.body_mass)
        #: The load's hang: its tilt, the risers' swing, its body rates (coupling/hang.py).
        #: The canopies' pendulum under which the load swings (coupling/swing.py).
        self.swing = Swing(fdm, probe, self.parachutes)
        self.hang = Hang(probe, self.swing)
        self.air = Air(fdm, probe, options["wind"], options["air"], self.fixed_step)
        self.recorder = Recorder(self, options.get("observer"))
        self.settled = Settled(self)
        self.ground, self.divergence = GroundContact(self), Divergence(self)
        self.time_limit = TimeLimit(self, options["max_time_s"])
        #: The canopies' events, fired in this order (a new event is one more here).
        self.events = [event for parachute in self.parachutes for event in canopy_events(self, parachute)]
        #: The run script's events the stowed canopies wait for, as the fitted step sees them coming.
        self.waits = Waits(self, script_waits(source))
        self.policies = {"every step": EveryStep(), "coast": Coast(), "fitted": Fitted()}
        self.inflation_bound = HeldBound()
        self.script_dt = self.dt = read.dt()
        self.deployed, self.detail = False, None
        #: What did not fill while another canopy held the load, one line each (status CANOPY_DID_NOT_FILL).
        self.unfilled = []
        #: The state at ground contact (:class:`~jsbchute.coupling.record.Impact`), None before it.
        self.impact = None
        #: Events fired so far (the loop's progress, with the time).
        self.fired = 0
        #: Until when [s] the fitted step is the script's (a release: steps.RELEASE_SCRIPT_STEPS).
        self.script_steps_until_s = -math.inf

    def _weigh(self):
        #: The body's mass M_b [slug], JSBSim's; less what each release sheds (:meth:`shed`).
        self.body_mass = self.fdm["inertia/mass-slugs"]
        weight = payload_weight(self.body_mass, self.parachutes)
        if weight < WEIGHT_LIMIT.low:
            total = self.body_mass * STANDARD_GRAVITY
            raise InputError(f"{self.source}: the canopies weigh {total - weight:g} lb of the model's {total:g} lb, "
                             "leaving no payload; weight-lbs is one canopy with its lines, and the model's mass "
                             "balance includes every canopy")
        #: The payload's mass, the load without any canopy [slug].
        self.payload_mass = weight / STANDARD_GRAVITY

    def shed(self, parachute, weight_lb):
        """``parachute`` was released and ``weight_lb`` [lb] of its pointmasses left JSBSim's mass balance
        (:meth:`~jsbchute.coupling.parachute.Parachute.release`): the body's mass from the next step on, as
        JSBSim sums it then; a canopy whose mass could not leave (no pointmass of its name) is said."""
        if weight_lb:
            self.body_mass -= weight_lb / STANDARD_GRAVITY
            self.forces.body_mass = self.body_mass
        elif parachute.weight_lbs:
            self.ratings_warnings.append(
                f"canopy {parachute.name} was released but its {parachute.weight_lbs:g} lb stay in the load's mass: "
                f"the model's mass balance has no pointmass named {parachute.name!r} (the canopy is in its empty "
                f"weight, which JSBSim cannot change); declare it as <pointmass name=\"{parachute.name}\">")

    def run(self):
        """Fly from release to the drop's end.

        Returns
        -------
        DropResult
            For a drop that landed, inflated or cannot fill.

        Raises
        ------
        DropError
            For any other end, with the result and the status attached.
        """
        try:
            status = self.fly()
        except jsbsim.BaseError as error:
            # JSBSim evaluates a script's events as it runs, and raises for one it cannot.
            self.detail = one_line(str(error))
            stranger = re.search(r'"parachutes?/([^/"]+)/', self.detail)
            names = [p.name for p in self.parachutes]
            if stranger and stranger.group(1) not in names:
                self.detail += f" - the model has no canopy {stranger.group(1)}; its canopies: {', '.join(names)}"
            status = Status.SCRIPT_FAILED
        result = self.recorder.result(status, self.detail)
        if status.is_result:
            return result
        what = f"{status} ({self.detail})" if self.detail else str(status)
        raise DropError(f"{self.source}: {what}; {status.advice}", result, status)

    def fly(self):
        """The loop: fire the due events, else fly the stretch to the next stop; the Status of the drop's end.

        A pass that neither fires nor steps is followed by one that fires (the policy handed back for an event
        that is due); two in a row would be a fault of jsbchute, and stop the drop saying where.
        """
        last = None
        while True:
            now = self.probe.read.time()
            status = self.fire_due(now)
            if status is not None:
                return status
            status = self.policy().fly(self)
            if status is not None:
                return status
            progress = (self.probe.read.time(), self.fired)
            if progress == last:
                raise DropError(f"{self.source}: the drop stopped advancing at t = {progress[0]:.6f} s (the "
                                f"canopies {', '.join(p.label() for p in self.parachutes)}): a jsbchute fault, "
                                "please report it with the script")
            last = progress

    def fire_due(self, now):
        """Fire the canopies' events due at ``now`` [s], at most one move per canopy (see the events module).

        An event that fired is no longer due (the loop could not advance otherwise): one that is would be a
        fault, stopped here."""
        moved = set()
        for event in self.events:
            if (id(event.canopy) in moved and not event.joins) or not event.due(now):
                continue
            status = event.fire(now)
            self.fired += 1
            self.recorder.fired_event(event, now)
            if status is not None:
                return status
            if event.due(now):
                raise DropError(f"{self.source}: the event {type(event).__name__} is still due at t = {now:.6f} s "
                                "after it fired: a jsbchute fault, please report it with the script")
            moved.add(id(event.canopy))
        if moved:
            self.swing.update()
        return None

    def policy(self):
        """The step policy for the present state."""
        if not self.busy():
            return self.policies["fitted"]
        return self.policies["coast" if self.coasting() else "every step"]

    def busy(self):
        """Whether a canopy deploys or inflates, or the system settles: every step has Python in it."""
        return self.settled.settling or any(p.state in (DEPLOYING, INFLATING) for p in self.parachutes)

    def coasting(self):
        """Whether a busy phase can be flown without Python at every step: a drop kept for its summary
        (``every_step=False``), one canopy pulling, none deploying and no other external reactions (JSBSim
        then tracks the riser force's peak itself)."""
        return (not self.every_step and not self.probe.other_reactions
                and not any(p.state is DEPLOYING for p in self.parachutes)
                and sum(p.pulling for p in self.parachutes) == 1)

    def next_event_time(self):
        """When the next timed event is due [s] (inf when none is waiting)."""
        return min(event.next_time() for event in self.events)

    def watches(self):
        """The checks to make between JSBSim's steps for the events (their accessors)."""
        return [watch for watch in (event.watch() for event in self.events) if watch is not None]

    def any_stowed(self):
        """Whether a canopy is still stowed."""
        return any(p.state is STOWED for p in self.parachutes)

    def set_step(self, dt):
        """JSBSim's step for the coming steps [s] (set only when it changes)."""
        if dt != self.dt:
            self.fdm.set_dt(dt)
            self.dt = dt

    def busy_step(self, now):
        """The coming busy step [s]: the inflations' (:meth:`~jsbchute.coupling.parachute.Parachute.step_wanted`;
        one longer than the script's as the motion allows, :class:`~jsbchute.coupling.policies.HeldBound`), else the
        script's, or the settling's fitted one (:func:`~jsbchute.coupling.policies.settling_step`);
        shorter where it would pass a timed event (a reefed stage's cutters), so that the event comes at its
        time."""
        wanted = [step for step in (p.step_wanted(now) for p in self.parachutes) if step is not None]
        fitted = settling_step(self, now) if self.settled.settling and not wanted else None
        if fitted is not None:
            return fitted
        dt = min(wanted, default=self.script_dt)
        if dt > self.script_dt:
            # An inflation's own step, longer than the script's: no longer than the motion allows.
            dt = self.inflation_bound.step(self, now, dt)
        until = self.next_event_time() - now
        return until if TIME_TOLERANCE_S < until < dt else dt

    def update_air(self, now):
        """At a busy step: the wind and the measured air, and the along-path forces that a_t counts, every
        :data:`~jsbchute.coupling.air.WIND_INTERVAL_S` (the forces at every step for a model with other external
        reactions)."""
        air = self.air
        if now >= air.next_s - TIME_TOLERANCE_S:
            if air.follows:
                air.write(now)
            else:
                air.next_s = now + WIND_INTERVAL_S
            if not self.probe.other_reactions:
                self.probe.write.other_along_path(self.forces.other_along_path())
        if self.probe.other_reactions:
            self.probe.write.other_along_path(self.forces.other_along_path())

    def check_ratings(self, parachute):
        """A canopy deploys: the ratings it declares that the deployment exceeds, kept for the summary."""
        if parachute.figures.ratings:
            self.ratings_warnings += rating_warnings(
                parachute.name, parachute.figures.ratings, parachute.count,
                suspended_weight(self.body_mass, parachute, self.parachutes),
                self.fdm["velocities/ve-kts"], self.fdm["position/h-agl-ft"])

    def write_legacy_distance(self):
        """The single canopy's own static-line distance: from the releasing aircraft, flying on level [ft]."""
        read = self.probe.read
        release_north, release_east = self.release_velocity
        elapsed = read.time() - self.release[3]
        self.probe.write_legacy_distance(math.sqrt((read.north() - release_north * elapsed) ** 2
                                                   + (read.east() - release_east * elapsed) ** 2
                                                   + (read.altitude() - self.release[2]) ** 2))

    def open(self, parachute, now, how):
        """An opening at the present conditions (``how``: the canopy's snatch or disreef); a Status if the drop ends."""
        *_, down, speed = self.probe.air_velocity()
        read = self.probe.read
        conditions = {"altitude_ft": read.altitude(), "velocity_fps": speed,
                      "sigma": read.density() / self.sea_level_density,
                      "flight_path_deg": math.degrees(math.asin(max(-1.0, min(1.0, down / speed)))),
                      "gravity_fps2": self.fdm["accelerations/gravity-ft_sec2"]}
        try:
            opening = how(now, conditions, suspended_weight(self.body_mass, parachute, self.parachutes))
        except InputError as error:
            self.detail = str(error)
            return Status.INVALID_CANOPY
        if opening.filling_time_s is None:
            holding = [p.name for p in self.parachutes if p is not parachute and p.pulling]
            if holding and opening.stage != "disreefed":
                # Another canopy holds the load: the drop goes on under it, and ends saying which did not fill.
                parachute.fail()
                self.unfilled.append(f"canopy {parachute.name} ({opening.stage}) did not fill at "
                                     f"{opening.snatch_velocity_fps:.0f} ft/s; the load came down under "
                                     f"{', '.join(holding)}")
                return None
            self.detail = f"canopy {parachute.name}, {opening.stage}"
            return Status.DOES_NOT_FILL
        self.recorder.latest = parachute
        return None
