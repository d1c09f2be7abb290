"""The drop's events: what happens between JSBSim's steps, when it is due, and whether it ends the drop.

An :class:`Event` is either timed (:meth:`Event.next_time`: a fill's end, the cutters' time) or watched
(:meth:`Event.watch`: a cheap read between steps, a command property), or both; :meth:`Event.fire` does
what it does and returns a :class:`~jsbchute.coupling.result.Status` when the drop ends there. A fired
event is no longer due at the same time, so the flight's loop (:class:`~jsbchute.coupling.flight.Flight`),
which fires every due event or else steps JSBSim, always advances.

The canopies' events (:func:`canopy_events`) are fired by the loop in the canopies' order, at most one
move of a canopy per pass (a deployment and its cut-away may come together). :class:`GroundContact`,
:class:`TimeLimit`, :class:`Divergence` and :class:`Settled` are watched by the step policies where the
state is new (:mod:`jsbchute.coupling.policies`).
"""

import math

from ..physics.atmosphere import STANDARD_GRAVITY
from .contract import DEPLOY, RELEASE
from .parachute import DEPLOYING, INFLATING, OPEN, RELEASED, STOWED, TIME_TOLERANCE_S
from .record import Impact
from .result import Status
from .steps import RELEASE_SCRIPT_STEPS
from .waits import script_events

#: After full inflation every step is recorded until the transient has settled: the
#: acceleration within this many g of the steady descent's (none).
SETTLED_ACCELERATION_G = 0.2


#: How often the drop's mechanical energy is checked for a gain nothing gives (:class:`Divergence`) [s].
ENERGY_CHECK_S = 0.5
#: The part of the release's energy a drop may gain (rounding, the gravity's change with height) [-].
ENERGY_GAIN_FRACTION = 0.05


class Event:
    """Something that happens to a drop between JSBSim's steps (see the module).

    Attributes
    ----------
    flight : Flight
        The drop it happens to.
    canopy : Parachute or None
        The canopy it moves, None for the drop's own events.
    joins : bool
        Whether it may fire in the same pass as another move of its canopy.
    """

    canopy = None
    joins = False

    def __init__(self, flight):
        self.flight = flight

    def next_time(self):
        """When it is next due [s]; inf for an event that is not timed (or not now)."""
        return math.inf

    def watch(self):
        """A cheap check to make after every JSBSim step (a callable, true when it is due), or None."""
        return

    def due(self, now):
        """Whether it is due at ``now`` [s]: by default at its :meth:`next_time`, to :data:`TIME_TOLERANCE_S`."""
        return now >= self.next_time() - TIME_TOLERANCE_S

    def fire(self, now):
        """Do what it does at ``now`` [s]; a Status when the drop ends here, else None."""
        raise NotImplementedError


class CanopyEvent(Event):
    """An event of one canopy."""

    def __init__(self, flight, canopy):
        super().__init__(flight)
        self.canopy = canopy


class Deployment(CanopyEvent):
    """A stowed canopy's deploy command is set: its lines begin to pay out."""

    def watch(self):
        return self.canopy.deploy_commanded if self.canopy.state is STOWED else None

    def due(self, now):
        return self.canopy.state is STOWED and self.canopy.deploy_commanded()

    def fire(self, now):
        self.canopy.start_deployment(now)
        self.flight.check_ratings(self.canopy)
        self.flight.deployed = True
        self.flight.probe.write.distance_wanted(0.0)


class Release(CanopyEvent):
    """A canopy's release command is set: it is cut away, its mass leaving the model (a canopy never deployed
    cannot be)."""

    joins = True

    def watch(self):
        canopy = self.canopy
        return canopy.release_commanded if canopy.state is not RELEASED and canopy.releasable else None

    def due(self, now):
        return self.canopy.state is not RELEASED and self.canopy.release_commanded()

    def fire(self, now):
        canopy = self.canopy
        if canopy.state is STOWED:
            self.flight.detail = (f"canopy {canopy.name}: {canopy.system.property(RELEASE)} was set before its "
                                  f"{canopy.system.property(DEPLOY)}: a canopy never deployed cannot be released")
            return Status.INVALID_COMMAND
        self.flight.shed(canopy, canopy.release())
        self.flight.script_steps_until_s = now + RELEASE_SCRIPT_STEPS * self.flight.script_dt


class Snatch(CanopyEvent):
    """The lines are out: the canopy's first stage opens."""

    def due(self, now):
        return self.canopy.state is DEPLOYING and self.canopy.stretched

    def fire(self, now):
        return self.flight.open(self.canopy, now, self.canopy.snatch)


class FullInflation(CanopyEvent):
    """An inflation reaches T = 1: the canopy is open, the system settles (or the drop stops, if asked to)."""

    def next_time(self):
        canopy = self.canopy
        return canopy.inflation_start_s + canopy.filling_time_s if canopy.state is INFLATING else math.inf

    def due(self, now):
        return self.canopy.state is INFLATING and self.canopy.filled(now)

    def fire(self, now):
        flight = self.flight
        self.canopy.hold(now, flight.probe.read.density())
        flight.settled.start()
        if flight.stop_after_inflation and not any(p.pending for p in flight.parachutes):
            return Status.INFLATED


class Disreef(CanopyEvent):
    """A reefed stage's cutters fire at their time: the next stage opens from the reefed state reached, the
    stage filled or not."""

    def next_time(self):
        canopy = self.canopy
        return canopy.disreef_time_s if canopy.reefed else math.inf

    def due(self, now):
        return self.canopy.disreef_due(now)

    def fire(self, now):
        return self.flight.open(self.canopy, now, self.canopy.disreef)


def canopy_events(flight, parachute):
    """One canopy's events, in the order they are looked at in a pass."""
    return [kind(flight, parachute) for kind in (Deployment, Release, Snatch, FullInflation, Disreef)]


class GroundContact(Event):
    """The load touches the ground: the impact state is kept, and the drop ends (OK only under an open canopy)."""

    def watch(self):
        return self.flight.probe.read.on_ground

    def due(self, now):
        return self.flight.probe.read.on_ground() >= 0.5

    def fire(self, now):
        flight = self.flight
        read = flight.probe.read
        flight.impact = Impact(
            time_s=now, latitude_deg=read.latitude(), longitude_deg=read.longitude(), north_ft=read.north(),
            east_ft=read.east(), velocity_fps=(read.v_north(), read.v_east(), read.v_down()),
            attitude_deg=tuple(flight.fdm[f"attitude/{angle}-deg"] for angle in ("phi", "theta", "psi")),
            descent_rate_fps=flight.recorder.last_descent_rate())
        opened = any(p.openings for p in flight.parachutes)
        # The contact step is no opening: its force (a stiff gear's bounce) is in the history, not the peaks.
        flight.recorder.record(label="landed" if opened and not flight.busy() else None, opening=False)
        if not opened:
            return not_deployed(flight, now) if not flight.deployed else Status.LANDED_BEFORE_SNATCH
        if flight.unfilled:
            flight.detail = "; ".join(flight.unfilled)
            return Status.CANOPY_DID_NOT_FILL
        unopened = not_fully_open(flight, flight.impact)
        if unopened is not None:
            flight.detail = unopened
            return Status.NOT_FULLY_OPEN
        return Status.OK


def deploy_events(source, commands):
    """The events of a run script that set a deploy command: their names and conditions.

    Parameters
    ----------
    source : str or Path
        The run script.
    commands : collection of str
        The canopies' deploy commands (``parachute/deploy-cmd``...).

    Returns
    -------
    list of tuple of str or None
        ``(name, condition)`` of each event setting one of ``commands`` to 0.5 or more (a command is set at
        0.5 or more); None when the script cannot be read.
    """
    events = script_events(source)
    if events is None:
        return None
    found = []
    for event in events:
        for setting in event.iter("set"):
            try:
                value = float(setting.get("value", "nan"))
            except ValueError:
                continue
            if setting.get("name") in commands and value >= 0.5:
                condition = " ".join(" ".join("".join(c.itertext()).split()) for c in event.iter("condition"))
                found.append((event.get("name", "unnamed"), condition or "none"))
    return found


def not_deployed(flight, now):
    """How a drop ends that lands before any canopy deployed, its ``detail`` set: never commanded (no event
    of its script sets a deploy command) or commanded too late (the events that would have, and when)."""
    commands = [p.system.property(DEPLOY) for p in flight.parachutes]
    watched = ", ".join(f"{name} = {flight.fdm[name]:g}" for name in commands)
    events = deploy_events(flight.source, commands)
    if events is None:
        flight.detail = f"the load landed at {now:.1f} s with no canopy deployed ({watched})"
        return Status.LANDED_BEFORE_SNATCH
    if events:
        setting = "; ".join(f"event {name!r} when {condition}" for name, condition in events)
        flight.detail = f"the load landed at {now:.1f} s before {setting} set its deploy command ({watched})"
        return Status.LANDED_BEFORE_SNATCH
    flight.detail = (f"the load landed at {now:.1f} s with no canopy deployed: no event of the script sets "
                     f"{' or '.join(commands)} to 1 (watched {watched}; a command is set at 0.5 or more)")
    return Status.NEVER_DEPLOYED


def not_fully_open(flight, impact):
    """Why the load landed unopened (its last deployed canopy not fully inflated, or none open), else None.

    Parameters
    ----------
    flight : Flight
        The drop at ground contact.
    impact : Impact
        The state at ground contact.

    Returns
    -------
    str or None
        The canopy, the fraction of its full drag area reached and the impact speed, in one line.
    """
    deployed = [p for p in flight.parachutes if p.deploy_time_s is not None]
    last = max(deployed, key=lambda p: p.deploy_time_s)
    speed = math.sqrt(sum(v * v for v in impact.velocity_fps))
    if last.state is OPEN and not last.pending:
        return None
    if last.state is RELEASED and any(p.state is OPEN and not p.pending for p in deployed):
        return None
    if last.state is RELEASED:
        return f"no canopy open at ground contact (canopy {last.name} was released), impact {speed:.1f} ft/s"
    # A canopy still deploying has no stages yet, and no drag area.
    full = last.count * float(last.stage_canopies[-1].drag_area_ft2) if last.stage_canopies else math.inf
    return (f"canopy {last.name} not fully open at ground contact ({last.label()}): {last.applied()[0] / full:.0%} "
            f"of its full drag area, impact {speed:.1f} ft/s")


class TimeLimit(Event):
    """The drop's time limit passes before ground contact."""

    def __init__(self, flight, max_time_s):
        super().__init__(flight)
        self.max_time_s = max_time_s

    def due(self, now):
        return now > self.max_time_s

    def fire(self, now):
        return Status.TIME_LIMIT


class Divergence(Event):
    """The state is no number (JSBSim's integration blew up), or it has gained energy nothing in the drop gives:
    the drop stops at its first such step (the energy is looked at every :data:`ENERGY_CHECK_S`).

    Without engines or other external reactions, a load under drag only loses mechanical energy
    e = |v|^2 / 2 + g h per unit mass, but for what the wind gives it: more than
    :data:`ENERGY_GAIN_FRACTION` of its energy at release plus (W + 50 ft/s)^2 / 2, W the strongest wind seen,
    is an integration that creates energy (a canopy's figures it cannot fly at the step), not a drop.
    """

    def __init__(self, flight):
        super().__init__(flight)
        read = flight.probe.read
        fdm = flight.fdm
        self._bounded = not flight.probe.other_reactions and fdm.get_propulsion().get_num_engines() == 0
        self._release_energy = self._energy()
        self._next_check_s = read.time()
        self._wind = 0.0
        self._gained = None

    def _energy(self):
        read = self.flight.probe.read
        return (0.5 * (read.v_north() ** 2 + read.v_east() ** 2 + read.v_down() ** 2)
                + STANDARD_GRAVITY * read.altitude())

    def watch(self):
        return self.flight.probe.read.vt

    def due(self, now):
        speed = self.flight.probe.read.vt()
        if speed - speed != 0.0:
            return True
        if not self._bounded or now < self._next_check_s:
            return False
        self._next_check_s = now + ENERGY_CHECK_S
        read = self.flight.probe.read
        self._wind = max(self._wind, math.hypot(read.wind_north(), read.wind_east(), read.wind_down()))
        gained = self._energy() - self._release_energy
        allowed = ENERGY_GAIN_FRACTION * abs(self._release_energy) + 0.5 * (self._wind + 50.0) ** 2
        self._gained = gained if gained > allowed else None
        return self._gained is not None

    def fire(self, now):
        if self._gained is not None:
            self.flight.detail = (f"it gained {self._gained:,.0f} ft^2/s^2 of energy per unit mass by t = {now:.1f} s, "
                                  "which nothing in the drop gives (a canopy's figures it cannot fly at this step?)")
        else:
            self.flight.detail = f"no number from t = {now:.1f} s"
        return Status.DIVERGED


class Settled(Event):
    """After a full inflation the system settles: its acceleration falls within :data:`SETTLED_ACCELERATION_G`.

    Watched over the last step of a stretch (:meth:`measure`); while it is not, the flight is busy.
    """

    def __init__(self, flight):
        super().__init__(flight)
        self.settling = False
        #: The velocity (north, east, down) [ft/s] and time [s] of the last step measured.
        self.last_velocity = None
        self.acceleration = math.inf

    def start(self):
        """A canopy is full: the system settles from here."""
        self.settling = True
        self.last_velocity = None
        self.acceleration = math.inf

    def measure(self):
        """The acceleration over the last step [ft/s^2], from JSBSim's velocities; fires when settled."""
        read = self.flight.probe.read
        velocity, time = (read.v_north(), read.v_east(), read.v_down()), read.time()
        if self.last_velocity is not None:
            (north, east, down), then = self.last_velocity
            self.acceleration = math.sqrt((velocity[0] - north) ** 2 + (velocity[1] - east) ** 2
                                          + (velocity[2] - down) ** 2) / (time - then)
        self.last_velocity = velocity, time
        if self.due(time):
            self.fire(time)

    def due(self, now):
        # Not while an inflation still has a say in the step (its fine steps after T = 1 carry the jump of the
        # acceleration there: a main near its steady rate at the fill had settled after 3 of its 16).
        return (self.settling and self.acceleration < SETTLED_ACCELERATION_G * STANDARD_GRAVITY
                and not any(p.state is INFLATING or p.step_wanted(now) is not None for p in self.flight.parachutes))

    def fire(self, now):
        self.settling = False

