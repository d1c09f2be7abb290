"""The run script's events a stowed canopy waits for, seen coming: how long a step may be until one could fire.

JSBSim tests a run script's event conditions at the start of every step, so an event whose condition comes
true during a long step fires late. While a canopy is stowed the drop therefore flies the script's step, but
where it waits for a height only: a main under a drogue, deployed (and the drogue cut away) as the load
passes a height, for minutes of descent. Where every event of the script has a threshold on a time, a height
or the static line's distance from the aircraft among its lines, combined by AND (:func:`script_waits`; its
other lines, a speed, a command, can only delay it), every canopy is deployed by one, and the events still to
come wait for a height, the fitted step is flown, no longer than
half the time :meth:`Waits.step_bound_s` finds before the first height could be reached (twice the worst
fall at the present descent rate and 2 g, :func:`approach_time`) nor :data:`MAX_STOWED_STEP_S`; the steps
shrink as the height nears, the script's again within two of its steps of it, and they are whole numbers of
the script's steps (:func:`~jsbchute.coupling.schedule.grid_chunk`), so that the events fire where they do
with ``fixed_step``.

A time or a distance from the aircraft waited for keeps the script's step: such events come within seconds
of the release, and the fitted free flight before them moved a retarded mk82 released at 600 ft/s to land
2.1 ft from the fixed step's (its deployment at the same step). So such a line may compare with a property
as well as a number (``simulation/sim-time-sec ge jsbchute/deploy-time-sec``: the static line's chain of
:func:`~jsbchute.coupling.scripts.drop_script`). An event that alone gives a command of no canopy (sets a property
that was below 0.5 to 0.5 or more: the static line stretched) is done once it is seen given, but for a
persistent one, which may fire again (where two events give it, the first seen does not tell the second).
"""

import math
import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass

from ..physics.atmosphere import STANDARD_GRAVITY
from .contract import DEPLOY, LEGACY_AIRCRAFT_DISTANCE, RELEASE
from .parachute import RELEASED, STOWED, TIME_TOLERANCE_S
from .probe import PROPERTY_NAME
from .reactions import AIRCRAFT_DISTANCE

#: While a canopy is stowed the step is at most this [s]. Under a drogue the descent is long and fast, and
#: the fitted step's error there is first order in the step: a22-halo's landing moved 2.03 ft from the fixed
#: step's at the descent's 0.17 s chunks, 1.28 ft at 0.1 s, 0.37 ft at 0.05 s; it comes from the drogue's
#: pendulum, stepped at the descent's step while it swings less than swing.RESOLVED_SWING_RAD (with the
#: pendulum's phase bound at every amplitude and no cap: 0.001 ft, in 6,191 steps where the cap takes 4,142).
MAX_STOWED_STEP_S = 0.05
#: The properties a condition's line is read on, by kind (of which only a height is approached; see the module).
KINDS = {"simulation/sim-time-sec": "time", "position/h-agl-ft": "height", "position/h-sl-ft": "height",
         AIRCRAFT_DISTANCE: "distance", LEGACY_AIRCRAFT_DISTANCE: "distance"}
#: JSBSim's comparison operators (FGCondition, either case): True for a threshold approached from below.
RISING = {"ge": True, "gt": True, ">=": True, ">": True, "le": False, "lt": False, "<=": False, "<": False}
#: The strict ones (a time of ``gt`` is not yet passed at a step that starts on it).
STRICT = {"gt", ">", "lt", "<"}


@dataclass(frozen=True)
class Threshold:
    """A line of an event's condition, ``name`` rising to (or falling to) ``value``, ``strict`` past it; a value
    that is a property's (a time or a distance only) is NaN, and ``against`` names the property."""

    kind: str
    name: str
    value: float
    rising: bool
    strict: bool = False
    against: str | None = None


@dataclass(frozen=True)
class Wait:
    """An event of the run script: the properties it sets, those it sets at 0.5 or more (a command given), the
    thresholds of its condition (all must hold: JSBSim's default logic), and its delay [s]; ``bounded`` is
    whether every line is a threshold, ``persistent`` whether it may fire again."""

    sets: frozenset
    commands: frozenset
    thresholds: tuple
    delay_s: float
    bounded: bool
    persistent: bool = False


def approach_time(gap, rate, acceleration):
    """The time [s] before twice the worst progress, at ``rate`` and ``acceleration`` (their signs ignored),
    covers ``gap``: tau with 2 (|rate| tau + |acceleration| tau^2 / 2) = gap; 0 for a gap closed.

    Examples
    --------
    >>> approach_time(15.0, 0.0, 32.174) > 0.68, approach_time(-1.0, 5.0, 32.174)
    (True, 0.0)
    """
    if gap <= 0.0:
        return 0.0
    rate, acceleration = abs(rate), abs(acceleration)
    if acceleration == 0.0:
        return gap / (2.0 * rate) if rate > 0.0 else math.inf
    return (math.sqrt(rate * rate + acceleration * gap) - rate) / acceleration


def script_waits(source):
    """The events of a run script as :class:`Wait` s, or None where one cannot be seen coming.

    None when the script cannot be read, or has an event that is continuous, that has a condition JSBSim
    combines otherwise than by AND or nests, or that has no line :data:`KINDS` knows (its firing could not
    be told from the state).

    Returns
    -------
    tuple of Wait or None
    """
    events = script_events(source)
    if events is None:
        return None
    waits = []
    for event in events:
        condition = event.find("condition")
        if (event.get("continuous", "").lower() == "true" or condition is None or len(condition)
                or condition.get("logic", "AND").upper() != "AND"):
            return None
        thresholds, lines = [], [line.split() for line in (condition.text or "").splitlines() if line.strip()]
        for line in lines:
            threshold = _threshold(line)
            if threshold is not None:
                thresholds.append(threshold)
        if not thresholds:
            return None
        sets = [(s.get("name"), _number(s.get("value"))) for s in event.iter("set")]
        delay = event.find("delay")
        waits.append(Wait(frozenset(name for name, _ in sets), frozenset(name for name, value in sets if value >= 0.5),
                          tuple(thresholds), _number(delay.text if delay is not None else "0"),
                          len(thresholds) == len(lines), event.get("persistent", "").lower() == "true"))
    return tuple(waits)


def script_events(source):
    """The ``<event>`` elements of a run script, in order; None when it cannot be read."""
    try:
        return list(ET.parse(source).getroot().iter("event"))
    except (OSError, ET.ParseError, TypeError):
        return None


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def _threshold(line):
    """A line ``PROPERTY OP NUMBER`` on a property of :data:`KINDS` as a Threshold (``PROPERTY OP PROPERTY`` on a
    time or a distance, which only bound the step to the script's), else None."""
    operator = line[1].lower() if len(line) == 3 else ""
    if len(line) != 3 or line[0] not in KINDS or operator not in RISING:
        return None
    kind, value = KINDS[line[0]], _number(line[2])
    against = line[2] if math.isnan(value) and kind != "height" and PROPERTY_NAME.fullmatch(line[2]) else None
    if math.isnan(value) and against is None:
        return None
    return Threshold(kind, line[0], value, RISING[operator], operator in STRICT, against)


class Waits:
    """A drop's run-script events as the stowed canopies wait for them (see the module)."""

    def __init__(self, flight, waits):
        self.flight = flight
        # The commands whose events are done once their canopy has moved on.
        self._deploys = {p.system.property(DEPLOY): p for p in flight.parachutes}
        self._releases = {p.system.property(RELEASE): p for p in flight.parachutes}
        self._commands = frozenset(self._deploys) | frozenset(self._releases)
        commanded = set().union(*(wait.commands for wait in waits)) if waits is not None else set()
        # A canopy no event of the script deploys may be deployed by its model's own systems, unseen.
        self.waits = waits if set(self._deploys) <= commanded else None
        # The other commands, by their properties' accessors, that one event alone gives and that are not yet
        # given: that event has not fired.
        givers = Counter(name for wait in waits or () for name in wait.commands)
        others = {name for name in commanded - self._commands if givers[name] == 1}
        manager = flight.fdm.get_property_manager() if others else None
        nodes = {name: manager.get_node(name) for name in others}
        self._others = {name: node.get_double_value for name, node in nodes.items()
                        if node is not None and node.get_double_value() < 0.5}

    def step_bound_s(self, now):
        """The longest step [s] from ``now`` [s] at which no pending event can fire late: half the time before
        the first could be crossed, at most :data:`MAX_STOWED_STEP_S` (that when none is pending; 0 when an event cannot be seen coming, or a
        canopy is deployed by no event of the script)."""
        if self.waits is None:
            return 0.0
        tau = min((self._time_to(wait, now) for wait in self.waits if self._pending(wait, now)), default=math.inf)
        return min(0.5 * tau, MAX_STOWED_STEP_S)

    def _pending(self, wait, now):
        """Whether ``wait`` may still fire: it deploys a stowed canopy or releases one that is not released, or
        (setting anything else) its time has not passed; an event of other lines may fire at any time."""
        for name in wait.commands:
            if name in self._deploys and self._deploys[name].state is STOWED:
                return True
            if name in self._releases and self._releases[name].state is not RELEASED:
                return True
        if wait.sets <= self._commands:
            return False
        if not wait.persistent and any(name in self._others and self._others[name]() >= 0.5 for name in wait.commands):
            return False
        timed = [t for t in wait.thresholds if t.kind == "time" and t.rising]
        if not wait.bounded or len(timed) != len(wait.thresholds) or any(t.against for t in timed):
            return True
        # A timed event fires at the start of the first step from its time, whatever that step's length: done
        # from then on; one with a delay, a script step after the time and the delay.
        time = max(t.value for t in timed)
        if wait.delay_s == 0.0:
            # A strict line (gt) at a step that starts on its time holds at the next one only.
            strict = any(t.strict and t.value == time for t in timed)
            return now <= time + TIME_TOLERANCE_S if strict else now < time - TIME_TOLERANCE_S
        return now <= time + wait.delay_s + self.flight.script_dt

    def _time_to(self, wait, now):
        """When ``wait``'s condition could hold at the earliest, from ``now`` [s]: the last of its lines."""
        return max(self._line_time(threshold, now) for threshold in wait.thresholds)

    def _line_time(self, threshold, now):
        """When the line could hold at the earliest [s from now]: a height's approach; 0 for any other line, whose
        event is flown at the script's step while it waits (see the module)."""
        if threshold.kind != "height":
            return 0.0
        read = self.flight.probe.read
        value = read.height() if threshold.name == "position/h-agl-ft" else read.altitude()
        gap = threshold.value - value if threshold.rising else value - threshold.value
        return approach_time(gap, read.v_down(), 2.0 * STANDARD_GRAVITY)
