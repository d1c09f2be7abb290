"""Drop trajectories: a JSBSim payload model stepped through release, deployment,
snatch, inflation and descent, with the opening model's forces injected.

Canopies, phases and steps
--------------------------
A model carries one or more canopies (:mod:`jsbchute.coupling.contract`), each
flown by a :class:`~jsbchute.coupling.parachute.Parachute`: stowed until its
deploy command, deploying (the bag is taken to stay with the air, so the lines
pay out at the air-relative speed; snatch comes when the air-relative distance
since the command reaches the line length), inflating for the filling time t_f
that the opening model gives at the conditions JSBSim reports then (sigma,
air-relative speed, flight-path angle, gravity), open (a reefed stage until its
cutters fire, then inflating again), released at its release command. JSBSim
evaluates each inflation schedule itself in the canopy's slot of the reactions
file (:mod:`jsbchute.coupling.reactions`), from constants written once per opening.

The history's ``phase`` is what the busiest canopy does: ``freefall``,
``deploying``, ``inflating``, ``settling`` (after a full inflation, until the
acceleration is within :data:`SETTLED_ACCELERATION_G` of none), ``descending``,
``landed``. Two loops fly it (:meth:`_Simulation._fly`): while a canopy deploys or
inflates and until the system settles, every step is prepared and recorded in
Python, at the script's step or the finer one an inflation needs; otherwise
JSBSim is stepped with only the ground and the watched commands checked between
steps, a history row every :data:`COARSE_RECORD_INTERVAL_S` (every
:data:`DESCENT_RECORD_INTERVAL_S` with nothing left to deploy). Once nothing is left to
deploy, the transient after each full inflation and the settled descent are flown
at a step fitted to the motion (:mod:`jsbchute.coupling.steps`; ``fixed_step`` keeps
the script's).

The force on the system during inflation
----------------------------------------
Payload (mass m_s), canopy (m_p) and the included and apparent air masses
(m_i, m_a of eqns 8 and 9, together m_air) are taken to move with one velocity
v (eqn 1's assumption). JSBSim integrates the rigid body of mass
M_b = m_s + m_p under gravity, its own aerodynamics F_b (the payload's drag)
and the parachute's external forces E. Eqn 1 extended by gravity and the
payload's drag, for the whole system, reads in vector form

    (M_b + m_air) a = M_b g + F_b - D e_v - (dm_air/dt) v e_v,

with e_v the unit vector of the air-relative velocity, D = 1/2 rho v^2 (C_D S)(T)
the canopy drag and (dm_air/dt) v the momentum given per second to air that
starts at rest relative to the wind. For JSBSim's body to have that same
acceleration a, the parachute must apply

    E = -(D + (dm_air/dt) v) e_v - m_air a,

where a follows, from the instantaneous state, from the first equation. Split
along and across the path (a = a_t e_v + a_n):

* along the path (JSBSim WIND frame, against the air-relative velocity):
  ``parachute-drag`` = D and ``parachute-mass`` = (dm_air/dt) v + m_air a_t, with
  a_t = (M_b g.e_v - D_b - D - (dm_air/dt) v) / (M_b + m_air);
* across the path (LOCAL north-east-down frame): ``parachute-normal`` =
  -m_air a_n, with a_n = M_b g_n / (M_b + m_air), g_n the part of g normal to e_v
  (the payload's aerodynamic side force is neglected here).

JSBSim evaluates these forces itself, as functions in
``systems/parachute-reactions.xml``, from its state within each step: it
integrates first and then evaluates the forces at the new state and time, with
the schedules (drag area (C_D S)(T), the air mass m_i + m_a of eqns 8 and 9 and
its rate) at T = (t - t_snatch) / t_f of that time. The normal force is applied
as its north, east and down parts; a_t also counts the model's other external
reactions and the planet rotation's inertial forces, which jsbchute writes.

The force on the payload
------------------------
The riser tension F is what accelerates the canopy side (m_p) along with the
rest: m_p a = E + m_p g - F, with M_b (a - g) = F_b + E + X, X the model's other
external reactions (a tow force, a rocket motor), which act, like its
aerodynamics, on the payload. Hence

    F = (m_s / M_b) E - (m_p / M_b) (F_b + X),

from the forces JSBSim applied in the last step: E from the parachutes' own
forces (:meth:`_Simulation._parachute_forces`), X = (all external reactions) - E;
ground reactions and engines are not counted in X. With several canopies each
one's risers pull F_i = E_i - (m_p,i / M_b) (F_b + E + X), and F is their sum.
With no canopy mass (m_p = 0) F is the parachute's force E alone; with gravity
off and no payload drag it is eqn 1's -m_s dv/dt. With m_air = 0 the equations
are those of a point mass with drag, and with g = 0 and a horizontal path they
are eqn 1 itself. After t_f a canopy keeps its drag area and its air masses at
their T = 1 values (the air inside moves with it); only the inflow term
(dm_air/dt) v ends.
"""

import contextlib
import enum
import io
import math
import os
import re
import sys
import tempfile
import warnings
from dataclasses import asdict, dataclass, field
from pathlib import Path
from types import SimpleNamespace

import jsbsim
import numpy as np

from ..errors import DropError, InputError, Limit
from ..opening.model import VELOCITY_LIMIT, WEIGHT_LIMIT
from ..physics.atmosphere import STANDARD_GRAVITY
from .atmosphere import release_air, write_air
from .contract import ATTACH, DEPLOY, LEGACY, LEGACY_AIRCRAFT_DISTANCE, RELEASE, find_canopies
from .parachute import DEPLOYING, INFLATING, OPEN, RELEASED, STOWED, TIME_TOLERANCE_S, Parachute, payload_weight
from .reactions import (
    AIRCRAFT_DISTANCE,
    DISTANCE_WANTED,
    FORCES,
    MAGNITUDE,
    OTHER_ALONG_PATH,
    RELEASE_CONSTANTS,
    RISER,
    TOTAL_AIR_MASS,
    WIND,
    WIND_ALTITUDE,
    WIND_FOLLOWS,
)
from .scripts import drop_script, jsbsim_root, release_initialization, script_root
from .steps import (
    MAX_FITTED_STEP_S,
    STEP_REVIEW_STEPS,
    attitude_frequency,
    could_reach_ground,
    fitted_step,
    ground_approach_s,
)

#: Columns of a drop's time history.
HISTORY_COLUMNS = (
    "time_s", "phase", "canopies", "latitude_deg", "longitude_deg", "altitude_ft", "north_ft", "east_ft",
    "v_north_fps", "v_east_fps", "v_down_fps",
    "airspeed_fps", "dynamic_pressure_psf", "sigma", "T", "drag_area_ft2", "parachute_force_lbs", "load_factor_g",
)
#: History rows are kept at every step while a canopy deploys or inflates and until
#: the system settles, and every this many seconds otherwise.
COARSE_RECORD_INTERVAL_S = 0.5
#: A row every this many seconds in a descent with nothing left to deploy or disreef, where the
#: trajectory is smooth (a row per 20 to 40 ft of fall).
DESCENT_RECORD_INTERVAL_S = 1.0
#: A wind profile (and a measured air) is written to JSBSim every WIND_UPDATE_FT of descent (at
#: least every WIND_INTERVAL_S, at most every COARSE_RECORD_INTERVAL_S; every WIND_INTERVAL_S
#: with ``fixed_step``): the wind where the load is and the profile's gradient to where it will be
#: at the next write, which JSBSim follows at every step (the reactions file's wind functions).
WIND_INTERVAL_S = 0.1
WIND_UPDATE_FT = 25.0
#: After full inflation every step is recorded until the transient has settled: the
#: acceleration within this many g of the steady descent's (none).
SETTLED_ACCELERATION_G = 0.2
#: A drop whose loops hand over this many times in a row without a step or an event is stopped.
STALLED_HANDOVERS = 100
#: While the system settles in a drop kept for its summary, its acceleration is checked this often [s].
SETTLE_CHECK_S = 0.05

#: Releases that :meth:`Drop.from_options` accepts: at least this high above the
#: ground [ft], at most this high [ft], and these speeds and deployment delays.
MIN_RELEASE_HEIGHT_FT = 50.0
MAX_RELEASE_ALTITUDE_FT = 100000.0
DEPLOY_DELAY_LIMIT = Limit(0.0, 600.0, "s")
HEADING_LIMIT = Limit(-360.0, 360.0, "deg")
#: A canopy's name, as its property namespace parachutes/NAME/ takes it.
CANOPY_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_-]*")
#: Run-script steps jsbchute flies with: JSBSim's models run at 50 to 1,000 Hz; a step of
#: 0 never advances (the drop would never end) and one coarser than 0.05 s cannot follow
#: a canopy's inflation.
STEP_LIMIT = Limit(1e-4, 0.05, "s")


class Status(str, enum.Enum):
    """How a drop ended; the values are the summary's ``status`` strings."""

    OK = "ok"
    INFLATED = "inflated"
    DOES_NOT_FILL = "does not fill"
    LANDED_BEFORE_SNATCH = "landed before snatch"
    NEVER_DEPLOYED = "deployment never commanded"
    SCRIPT_ENDED = "script ended before ground contact"
    TIME_LIMIT = "time limit reached before ground contact"
    INVALID_CANOPY = "invalid canopy at snatch"
    INVALID_COMMAND = "invalid parachute command"
    SCRIPT_FAILED = "JSBSim stopped the run script"
    DIVERGED = "the state diverged"

    def __str__(self):
        return self.value

    @property
    def is_result(self):
        """True for the ends that are results (landed, inflated, or cannot fill), not failures.

        Returns
        -------
        bool
        """
        return self in (Status.OK, Status.DOES_NOT_FILL, Status.INFLATED)


@dataclass
class DropSummary:
    """What a drop did, in the units of the names; None where it did not happen.

    :meth:`to_dict` gives the summary JSON's keys and values.

    Parameters
    ----------
    status : Status
        How the drop ended.
    script : str
        The run script's path.
    solver : str
        The opening model's name.
    release_time_s, deploy_time_s, snatch_time_s, peak_time_s, landing_time_s : float or None
        Times from the start of the run script [s].
    release_latitude_deg, release_longitude_deg, landing_latitude_deg, landing_longitude_deg : float or None
        Geodetic latitude and longitude [deg].
    release_altitude_ft, snatch_altitude_ft : float or None
        Altitude above sea level [ft].
    snatch_velocity_fps : float or None
        Air-relative speed at snatch [ft/s].
    snatch_sigma : float or None
        Density ratio rho / rho_0 at snatch [-].
    snatch_flight_path_deg : float or None
        Air-relative flight-path angle below the horizontal at snatch [deg].
    filling_time_s : float or None
        t_f of the first opening [s]; None when the canopy does not fill.
    peak_force_lbs : float or None
        Largest force on the payload [lb], over all openings.
    peak_load_factor_g : float or None
        ``peak_force_lbs`` over the payload's weight [g].
    descent_rate_fps : float or None
        Downward speed at the last row under the full canopy [ft/s].
    landing_north_ft, landing_east_ft, drift_ft : float or None
        Landing point from the release point, and its distance [ft].
    weight_lb : float
        The payload's weight m_s g_0 [lb].
    canopy : dict
        The canopy that opened first, as it declares itself: diameter_ft [ft],
        cd [-], max_diameter_ratio [-], porosity [-], line_length_ft [ft],
        weight_lbs [lb].
    stages : list of dict
        Every opening event in order: a :class:`~jsbchute.coupling.parachute.Opening`
        as a dict (the canopy's name, its stage, the conditions, the filling time,
        the peak).
    detail : str or None
        What was wrong (statuses INVALID_CANOPY, INVALID_COMMAND, DOES_NOT_FILL), else None.
    """

    status: Status
    script: str
    solver: str
    release_time_s: float
    release_latitude_deg: float
    release_longitude_deg: float
    release_altitude_ft: float
    deploy_time_s: float | None
    snatch_time_s: float | None
    snatch_altitude_ft: float | None
    snatch_velocity_fps: float | None
    snatch_sigma: float | None
    snatch_flight_path_deg: float | None
    filling_time_s: float | None
    peak_force_lbs: float | None
    peak_load_factor_g: float | None
    peak_time_s: float | None
    descent_rate_fps: float | None
    landing_time_s: float | None
    landing_latitude_deg: float | None
    landing_longitude_deg: float | None
    landing_north_ft: float | None
    landing_east_ft: float | None
    drift_ft: float | None
    weight_lb: float
    canopy: dict
    stages: list = field(default_factory=list)
    detail: str | None = field(default=None, repr=False)

    def to_dict(self):
        """The summary as the JSON object's keys and plain values.

        Returns
        -------
        dict
            Every field but ``detail``, ``status`` as its string.
        """
        values = asdict(self)
        values["status"] = self.status.value
        del values["detail"]
        return values


@dataclass
class DropResult:
    """A finished (or stopped) drop: its summary and its time history.

    Parameters
    ----------
    summary : DropSummary
        What the drop did.
    history : dict of numpy.ndarray
        One array per :data:`HISTORY_COLUMNS` name, in the units of the names.
    """

    summary: DropSummary
    history: dict = field(repr=False)

    @property
    def status(self):
        """The drop's :class:`Status`.

        Returns
        -------
        Status
        """
        return self.summary.status


class Drop:
    """A parachute drop in JSBSim, from a run script.

    Parameters
    ----------
    script : str or Path
        A JSBSim run script (``<runscript>`` using a model with a parachute
        system); relative paths are taken from the current directory, then
        from the JSBSim root.
    solver : {"closed", "numerical"}
        Opening model giving t_f at snatch and the inflation schedule:
        ``closed`` (default), the paper's closed form; ``numerical``, eqns 1 and
        3 integrated with the drop's own mass terms and gravity along the
        snatch flight path (about 0.1 s more per drop).
    root : Path, optional
        The JSBSim root (the folder of ``aircraft/``, ``systems/``, ``scripts/``)
        the script's model is found in; by default the script's folder's parent
        when it holds ``aircraft/`` (:func:`~jsbchute.coupling.scripts.script_root`),
        else :func:`~jsbchute.coupling.scripts.jsbsim_root`.
    planet : Path, optional
        A JSBSim planet file to load instead of the Earth (for example one with
        a tiny GM, to check a gravity-free deployment).
    wind : callable, optional
        ``wind(altitude_ft) -> (north_fps, east_fps)``: a wind [ft/s] that changes
        with altitude [ft], written to JSBSim's ``atmosphere/wind-north-fps`` and
        ``-east-fps`` as the load descends. Without it the wind is what the run
        script sets.
    air : callable, optional
        ``air(altitude_ft) -> (temperature_R, pressure_psf)``: the air's temperature
        [degR] and pressure [psf] at an altitude [ft] (a sounding's), written to
        JSBSim's atmosphere before the first step and with the wind
        (:func:`~jsbchute.coupling.atmosphere.write_air`). Without it JSBSim's
        standard atmosphere.
    fixed_step : bool
        Fly the whole drop at the run script's step, the wind profile followed
        every :data:`WIND_INTERVAL_S`: the reference for accuracy. By default,
        once nothing is left to deploy, the transient after a full inflation and
        the settled descent are flown at a longer step fitted to the motion
        (:func:`~jsbchute.coupling.steps.fitted_step`, the script's again near the
        ground), and the wind written every :data:`WIND_UPDATE_FT` of descent.

    Raises
    ------
    DropError
        When the run script does not exist, or the root has no ``aircraft/``.

    Examples
    --------
    >>> result = Drop("scripts/flat28-200lb-13000ft.xml").run()
    >>> result.status.value, round(result.summary.descent_rate_fps)
    ('ok', 19)
    """

    def __init__(self, script, solver="closed", root=None, planet=None, wind=None, fixed_step=False, air=None):
        path = Path(script)
        search = Path(root) if root else jsbsim_root()
        if not path.is_file() and (search / path).is_file():
            path = search / path
        if path.is_dir() or (search / path).is_dir():
            raise DropError(f"run script {script} is a folder; give a JSBSim run script (.xml)")
        if not path.is_file():
            raise DropError(f"run script {script} does not exist (looked in . and {search})")
        self.script = path.resolve()
        self.root = Path(root).resolve() if root else script_root(self.script)
        if not (self.root / "aircraft").is_dir():
            raise DropError(f"JSBSim root {self.root} has no aircraft/ folder; give the folder that holds "
                            "aircraft/, systems/ and scripts/")
        self.solver = solver
        self.planet = planet
        self.wind = wind
        self.fixed_step = fixed_step
        self.air = air
        # The temporary folder of a drop built by from_options without a directory; run() removes it.
        self._scratch = None

    @classmethod
    def from_options(cls, model, altitude_ft, velocity_fps, heading_deg=0.0, deploy_delay_s=1.0,
                     directory=None, properties=None, static_line_ft=None, latitude_deg=0.0, longitude_deg=0.0,
                     ground_elevation_ft=0.0, canopy=LEGACY, main=None, main_height_agl_ft=None, release_first=True,
                     loaded_properties=None, **kwargs):
        """A drop released level at ``altitude_ft`` and ``velocity_fps``.

        Parameters
        ----------
        model : str
            A model under the JSBSim root's ``aircraft/``, for example ``flat28-200lb``.
        altitude_ft : float
            Release altitude above sea level [ft], at least
            :data:`MIN_RELEASE_HEIGHT_FT` above the ground and at most
            :data:`MAX_RELEASE_ALTITUDE_FT`.
        velocity_fps : float
            Release true airspeed [ft/s], within :data:`VELOCITY_LIMIT`: the load
            leaves at this speed through the air along the heading (with a
            ``wind``, its velocity over the ground is that plus the wind at the
            release altitude).
        heading_deg : float
            Release heading [deg], 0 north, 90 east.
        deploy_delay_s : float
            Deployment after release, or after the static line is stretched [s],
            within :data:`DEPLOY_DELAY_LIMIT`.
        directory : str or Path, optional
            Folder for the run script and the initialization file. By default
            a temporary folder, which :meth:`run` removes when it returns (such
            a drop runs once).
        properties : dict, optional
            Property name -> value set by an event at release, for example
            ``{"parachute/porosity": 0.054}``.
        static_line_ft : float, optional
            Deploy when the load is this far from the aircraft [ft] (plus
            ``deploy_delay_s``) instead of at a time.
        latitude_deg, longitude_deg : float
            Release point [deg].
        ground_elevation_ft : float
            Ground elevation above sea level [ft].
        canopy : str
            The canopy deployed first: ``parachute`` (a model with
            ``systems/parachute-flat28.xml``), or NAME of its ``parachutes/NAME/``.
        main : str, optional
            A second canopy, deployed as the load passes ``main_height_agl_ft``
            above the ground [ft] (an automatic activation device), which must
            be below the release.
        release_first : bool
            Whether the first canopy is released then (a drogue), or stays on.
        loaded_properties : dict, optional
            Property name -> value set as JSBSim loads the run script, before the
            initial conditions: a mass (``inertia/pointmass-weight-lbs[i]``), which
            the drop reads as it starts. ``properties`` act at the first step.
        **kwargs
            Passed to :class:`Drop` (``solver``, ``root``, ``planet``, ``wind``).

        Returns
        -------
        Drop
            The drop, not yet run.

        Raises
        ------
        DropError
            When the altitude, velocity or deployment delay is outside its range.
        """
        altitude_limit = Limit(ground_elevation_ft + MIN_RELEASE_HEIGHT_FT, MAX_RELEASE_ALTITUDE_FT, "ft")
        for name, value, limit in (("altitude_ft", altitude_ft, altitude_limit),
                                   ("velocity_fps", velocity_fps, VELOCITY_LIMIT),
                                   ("heading_deg", heading_deg, HEADING_LIMIT),
                                   ("deploy_delay_s", deploy_delay_s, DEPLOY_DELAY_LIMIT)):
            if limit.violated(value):
                raise DropError(limit.message(name, value))
        for name, value in (("canopy", canopy), ("main", main)):
            if value is not None and not CANOPY_NAME.fullmatch(str(value)):
                raise DropError(f"{name} {value!r} is not a canopy name: give NAME of parachutes/NAME/ (letters, "
                                "digits, - and _), or parachute for the single canopy")
        if main is not None:
            if main == canopy:
                raise DropError(f"main {main!r} is the canopy deployed first; give the main another canopy's name")
            height_limit = Limit(MIN_RELEASE_HEIGHT_FT, altitude_ft - ground_elevation_ft, "ft", high_inclusive=False)
            if main_height_agl_ft is None or height_limit.violated(main_height_agl_ft):
                raise DropError(height_limit.message("main height", math.nan if main_height_agl_ft is None
                                                     else main_height_agl_ft) + " (above the ground, below the release)")
        scratch = None
        if directory is None:
            scratch = tempfile.TemporaryDirectory(prefix="jsbchute-")
            directory = scratch.name
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        init = directory / "release.xml"
        # Released at velocity_fps through the air: over the ground, the aircraft's velocity plus the wind.
        wind_north, wind_east = kwargs["wind"](altitude_ft) if kwargs.get("wind") is not None else (0.0, 0.0)
        init.write_text(release_initialization(altitude_ft, velocity_fps, heading_deg, latitude_deg, longitude_deg,
                                               ground_elevation_ft, wind_north, wind_east))
        script = directory / "drop.xml"
        script.write_text(drop_script(model, init, deploy_delay_s, properties, static_line_ft, canopy, main,
                                      main_height_agl_ft, release_first, loaded_properties))
        drop = cls(script, **kwargs)
        drop._scratch = scratch
        return drop

    def _load(self):
        if not self.script.is_file():
            raise DropError(f"run script {self.script} no longer exists (a drop from options without a directory "
                            "runs once)")
        # JSBSim prints a banner when it starts unless told not to.
        os.environ.setdefault("JSBSIM_DEBUG", "0")
        fdm = jsbsim.FGFDMExec(str(self.root))
        fdm.set_debug_level(0)
        if self.planet is not None and not fdm.load_planet(str(self.planet), False):
            raise DropError(f"planet file {self.planet} could not be loaded")
        # JSBSim's logger prints what it finds wrong with a file: kept for the one-line error.
        said = io.StringIO()
        try:
            with contextlib.redirect_stdout(said):
                loaded = fdm.load_script(str(self.script))
        except Exception as error:  # noqa: BLE001 - JSBSim raises its own types for XML it cannot read
            what = _one_line(str(error)) or _one_line(said.getvalue())
            raise DropError(f"run script {self.script} could not be loaded: {what}") from None
        if not loaded:
            raise DropError(f"run script {self.script} could not be loaded (does its model exist under "
                            f"{self.root / 'aircraft'}?)" + _jsbsim_said(said.getvalue()))
        said = said.getvalue()
        step = fdm.get_delta_t()
        if STEP_LIMIT.violated(step):
            raise DropError(f"{self.script}: its run step " + STEP_LIMIT.message("dt", step)
                            + "; set <run dt=...> to JSBSim's usual 0.00833333 (120 Hz)")
        fdm.run_ic()
        return fdm, said

    def run(self, max_time_s=3600.0, stop_after_inflation=False, every_step=True):
        """Run the drop to ground contact, or to full inflation.

        Parameters
        ----------
        max_time_s : float
            Simulation time [s] after which the drop stops (status TIME_LIMIT).
        stop_after_inflation : bool
            Stop at full inflation (status INFLATED) instead of at the ground.
        every_step : bool
            Keep a history row at every step while a canopy deploys or inflates
            and the system settles (the default). False keeps rows every
            :data:`COARSE_RECORD_INTERVAL_S` throughout, for a drop wanted for its
            summary (a Monte Carlo sample): the peaks are still taken over every step.

        Returns
        -------
        DropResult
            The summary and the time history of a drop that landed, inflated or
            cannot fill.

        Raises
        ------
        DropError
            With the partial result and its status attached, when the model
            lacks a parachute, the deployment never comes, the payload lands
            before snatch, the canopy is invalid at snatch, or the script or the
            time limit ends the drop before ground contact.
        """
        try:
            fdm, said = self._load()
            canopies = find_canopies(fdm, self.script, said)
            # What JSBSim said while loading, once the model is known to be flyable.
            sys.stdout.write(said)
            simulation = _Simulation(fdm, canopies, self.solver, self.script, self.wind, max_time_s,
                                     stop_after_inflation, self.fixed_step, self.air, every_step)
            return simulation.run()
        finally:
            if self._scratch is not None:
                self._scratch.cleanup()


def _one_line(text):
    """``text`` with its lines joined by '; ' (JSBSim's messages span several)."""
    return "; ".join(line.strip() for line in text.splitlines() if line.strip())


def _jsbsim_said(said):
    """What JSBSim printed while loading, as a clause of a one-line message ('' if nothing)."""
    text = _one_line(said)
    return f" (JSBSim: {text})" if text else ""


def _nodes(fdm, names, accessor):
    """Bound accessors (``get_double_value`` or ``set_double_value``) of JSBSim property nodes, by short name."""
    manager = fdm.get_property_manager()
    accessors = {}
    for short, name in names.items():
        node = manager.get_node(name)
        if node is None:
            raise DropError(f"the model has no property {name}")
        accessors[short] = getattr(node, accessor)
    return SimpleNamespace(**accessors)


def _to_body(magnitude, direction, to_body):
    """JSBSim's FGExternalForce: ``to_body`` (3 x 3, rows) times magnitude x direction [lb].

    The operations are those of FGMatrix33 * FGColumnVector3, in its order, so
    that the result is JSBSim's to the last bit.
    """
    x, y, z = magnitude * direction[0], magnitude * direction[1], magnitude * direction[2]
    first, second, third = to_body
    return (x * first[0] + y * first[1] + z * first[2],
            x * second[0] + y * second[1] + z * second[2],
            x * third[0] + y * third[1] + z * third[2])


def _wind_to_body(alpha, beta):
    """The wind-to-body matrix of angle of attack ``alpha`` and sideslip ``beta`` [rad], as rows.

    FGAuxiliary::UpdateWindMatrices' definition of JSBSim's WIND frame (its
    first column is the air-relative velocity's direction in body axes). Built
    here from ``aero/alpha-rad`` and ``aero/beta-rad`` rather than read with
    ``get_Tw2b()``, which makes a numpy.matrix (4 us, and a warning) per call.
    """
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    return ((ca * cb, -ca * sb, -sa),
            (sb, cb, 0.0),
            (sa * cb, -sa * sb, ca))


def _other_reactions(fdm):
    """Names of the model's external reactions other than the parachute's three."""
    catalog = fdm.query_property_catalog("external_reactions/")
    names = set(re.findall(r"^external_reactions/([^/\s]+)/", catalog, re.MULTILINE))
    return sorted(names - {force.split("/")[-1] for force in FORCES})


class _Simulation:
    """The step loop of one drop: JSBSim stepped; the canopies' commands, openings and step in between.

    Two loops share the work (see :meth:`_fly`): :meth:`_busy_steps`, every step
    with Python in it, while a canopy deploys or inflates and until the system
    settles; :meth:`_quiet_steps`, JSBSim stepped with only the ground and the
    watched commands checked between steps, in chunks that end at the next row,
    wind update or timer, at a step fitted to the descent (:meth:`_fitted_step`).
    """

    def __init__(self, fdm, canopies, solver, source, wind, max_time_s, stop_after_inflation, fixed_step, air=None,
                 every_step=True):
        self.fdm = fdm
        self.air = air
        self.every_step = every_step
        self.solver = solver
        self.source = source
        self.wind = wind
        self.max_time_s = max_time_s
        self.stop_after_inflation = stop_after_inflation
        self.fixed_step = fixed_step
        manager = fdm.get_property_manager()
        try:
            self.parachutes = [Parachute(system, fdm, solver, slot, fdm.get_delta_t())
                               for slot, system in enumerate(canopies, start=1)]
        except InputError as error:
            raise DropError(f"{source}: {error}") from None
        # What the loops read and write, as bound property-node accessors.
        self.read = _nodes(fdm, {
            "time": "simulation/sim-time-sec", "dt": "simulation/dt", "on_ground": "contact/unit/WOW",
            "latitude": "position/lat-geod-deg", "longitude": "position/long-gc-deg", "altitude": "position/h-sl-ft",
            "height": "position/h-agl-ft",
            "north": "position/from-start-neu-n-ft", "east": "position/from-start-neu-e-ft",
            "v_north": "velocities/v-north-fps", "v_east": "velocities/v-east-fps", "v_down": "velocities/v-down-fps",
            "wind_north": "atmosphere/total-wind-north-fps", "wind_east": "atmosphere/total-wind-east-fps",
            "wind_down": "atmosphere/total-wind-down-fps",
            "density": "atmosphere/rho-slugs_ft3", "sea_level_density": "atmosphere/rho-sl-slugs_ft3",
            "alpha": "aero/alpha-rad", "beta": "aero/beta-rad", "vt": "velocities/vt-fps", "epa": "position/epa-rad",
            "aero_drag": "forces/fwx-aero-lbs", "air_mass": TOTAL_AIR_MASS,
            "p": "velocities/p-rad_sec", "q": "velocities/q-rad_sec", "r": "velocities/r-rad_sec",
            "qdot": "accelerations/qdot-rad_sec2", "rdot": "accelerations/rdot-rad_sec2",
            "latitude_gc": "position/lat-gc-rad", "radius": "position/radius-to-vehicle-ft",
            **{f"magnitude_{k}": f"{force}/{MAGNITUDE}" for k, force in enumerate(FORCES)},
            **{f"external_{axis}": f"forces/fb{axis}-external-lbs" for axis in "xyz"},
            **{f"aero_{axis}": f"forces/fb{axis}-aero-lbs" for axis in "xyz"},
        }, "get_double_value")
        self.magnitudes = tuple(getattr(self.read, f"magnitude_{k}") for k in range(len(FORCES)))
        # sigma is over the standard sea-level density, which writing a measured air changes in JSBSim.
        self.sea_level_density = self.read.sea_level_density()
        if air is not None:
            release_air(fdm, air)
        self.write = _nodes(fdm, {
            "wind_north": "atmosphere/wind-north-fps", "wind_east": "atmosphere/wind-east-fps",
            "other_along_path": OTHER_ALONG_PATH, "distance_wanted": DISTANCE_WANTED,
        }, "set_double_value")
        self.wind_profile = tuple(manager.get_node(name).set_double_value for name in (
            WIND_ALTITUDE, *WIND["north"], *WIND["east"], WIND_FOLLOWS)) if manager.hasNode(WIND_FOLLOWS) else None
        self.write_legacy_distance = (manager.get_node(LEGACY_AIRCRAFT_DISTANCE).set_double_value
                                      if manager.hasNode(LEGACY_AIRCRAFT_DISTANCE) else None)
        self.other_reactions = bool(_other_reactions(fdm))
        self._attach(manager)
        self.propagate = fdm.get_propagate()
        # The forces' directions are fixed in the reactions file.
        self.directions = tuple(tuple(fdm[f"{force}/{axis}"] for axis in "xyz") for force in FORCES)

        self.body_mass = fdm["inertia/mass-slugs"]
        weight = payload_weight(self.body_mass, self.parachutes)
        if weight < WEIGHT_LIMIT.low:
            raise DropError(f"{source}: the canopies weigh {self.body_mass * STANDARD_GRAVITY - weight:g} lb of the "
                            f"model's {self.body_mass * STANDARD_GRAVITY:g} lb, leaving no payload; weight-lbs is one "
                            "canopy with its lines, and the model's mass balance includes every canopy")
        self.payload_mass = weight / STANDARD_GRAVITY
        read = self.read
        self.release = (read.latitude(), read.longitude(), read.altitude(), read.time())
        self.release_velocity = (read.v_north(), read.v_east())
        for name, value in zip(RELEASE_CONSTANTS, (read.time(), read.altitude(), *self.release_velocity)):
            fdm[f"parachutes/{name}"] = value
        # run_ic evaluated the distance before the release was known; the first step's events read it.
        fdm[AIRCRAFT_DISTANCE] = 0.0
        # The planet's rotation rate [rad/s], measured from the Earth position angle once time has run.
        self.rotation_start = (read.epa(), read.time())
        self.rotation_rate = None

        self.rows = []
        self.detail = None
        self.peak = (0.0, math.nan)
        self.script_dt = self.dt = read.dt()
        self.deployed = False
        #: The canopy opened last (its T is the history's).
        self.latest = None
        self.settling = False
        #: The velocity (north, east, down) [ft/s] and time [s] of the last step while settling.
        self.last_velocity = None
        self.acceleration = math.inf
        self.next_record_s = read.time()
        self.next_wind_s = read.time()
        #: When the quiet loop chooses its step again (at each row, and where the ground approach begins),
        #: and the step it chose [s].
        self.next_step_s = read.time()
        self.fitted_dt = self.script_dt
        #: The history's ``canopies`` text, and the canopies' states and stages it was made for.
        self.label_key = None
        self.label = ""

    def _attach(self, manager):
        """The forces at the model's riser attachment (``parachutes/attach-*-in``), else at its CG."""
        present = [manager.hasNode(ATTACH[axis]) for axis in "xyz"]
        if any(present) and not all(present):
            missing = [ATTACH[axis] for axis, given in zip("xyz", present) if not given]
            raise DropError(f"{self.source}: the model declares the riser attachment only in part; it lacks "
                            f"{', '.join(missing)} (declare all of {', '.join(ATTACH.values())}, or none for its CG)")
        declared = all(present)
        for axis in "xyz":
            where = self.fdm[ATTACH[axis] if declared else f"inertia/cg-{axis}-in"]
            for force in FORCES:
                self.fdm[f"{force}/location-{axis}-in"] = where

    # The loops.

    def run(self):
        """Fly from release to the drop's end; returns its :class:`DropResult` (see :meth:`Drop.run`)."""
        try:
            status = self._fly()
        except jsbsim.BaseError as error:
            # JSBSim evaluates a script's events as it runs, and raises for one it cannot.
            self.detail = _one_line(str(error))
            stranger = re.search(r'"parachutes?/([^/"]+)/', self.detail)
            if stranger and stranger.group(1) not in {p.name for p in self.parachutes}:
                self.detail += (f" - the model has no canopy {stranger.group(1)}; its canopies: "
                                f"{', '.join(p.name for p in self.parachutes)}")
            status = Status.SCRIPT_FAILED
        return self._finish(status)

    def _fly(self):
        """The canopies' events, then the busy, coasting or quiet loop, until the drop ends; its Status.

        A loop that hands over without a step or an event, over and over, would hang the drop: after
        :data:`STALLED_HANDOVERS` such hand-overs the drop stops with a DropError saying where.
        """
        stalled, last = 0, None
        while True:
            outcome = self._canopy_events(self.read.time())
            if outcome is None:
                if not self._busy():
                    outcome = self._quiet_steps()
                elif self._coasting():
                    outcome = self._coast_steps()
                else:
                    outcome = self._busy_steps()
            if outcome is not None:
                return outcome
            state = (self.read.time(), self.settling, *((p.state, p.stage) for p in self.parachutes))
            stalled = stalled + 1 if state == last else 0
            last = state
            if stalled > STALLED_HANDOVERS:
                raise DropError(f"{self.source}: the drop stopped advancing at t = {state[0]:.6f} s (the canopies "
                                f"{', '.join(p.label() for p in self.parachutes)}): a jsbchute fault, please report it "
                                "with the script")

    def _coasting(self):
        """Whether a busy phase can be flown without Python at every step: a drop kept for its summary
        (``every_step=False``), one canopy pulling, none deploying and no other external reactions (JSBSim
        then tracks the riser force's peak itself)."""
        return (not self.every_step and not self.other_reactions
                and not any(p.state == DEPLOYING for p in self.parachutes)
                and sum(p.pulling for p in self.parachutes) == 1)

    def _coast_steps(self):
        """A busy phase in chunks of steps with nothing in Python between them but the ground and the commands.

        The chunks end where the step changes (the inflation's fine start, full
        inflation, the fine steps after it), at the rows, the wind updates, a
        disreef, and every :data:`SETTLE_CHECK_S` while the system settles (the
        acceleration over a chunk's last step); the peak of the riser force over
        the chunk's steps is JSBSim's (``parachutes/riser/peak-lbs``).

        Returns
        -------
        Status or None
            How the drop ended, or None when it must be flown otherwise.
        """
        parachute = next(p for p in self.parachutes if p.pulling)
        tracker = self.fdm
        tracker[RISER["canopy-share"]] = parachute.weight_lbs / (self.body_mass * STANDARD_GRAVITY)
        tracker[RISER["peak-lbs"]] = 0.0
        tracker[RISER["tracking"]] = 1.0
        read, run, on_ground, time = self.read, self.fdm.run, self.read.on_ground, self.read.time
        watched = self._watched_commands()
        try:
            while True:
                self._harvest_peak(parachute)
                now = time()
                outcome = self._look(now)
                if outcome is not None:
                    return outcome
                outcome = self._canopy_events(now)
                if outcome is not None or not self._busy() or not self._coasting():
                    return outcome
                self._update_air(now)
                dt = self._busy_step(now)
                self._set_step(dt)
                end = min(self.next_record_s, self.next_wind_s, parachute.step_changes_at(now),
                          self._next_disreef(),
                          now + SETTLE_CHECK_S if self.settling else math.inf)
                steps = max(1, math.floor((end - now) / dt + 1e-9))
                for step in range(steps):
                    if on_ground() >= 0.5:
                        break
                    if step == steps - 1 and self.settling:
                        before = (read.v_north(), read.v_east(), read.v_down()), time()
                    if not run():
                        return Status.SCRIPT_ENDED
                    if any(commanded() for commanded in watched):
                        break
                else:
                    if self.settling:
                        self.last_velocity = before
                        self._measure_acceleration()
        finally:
            self._harvest_peak(parachute)
            tracker[RISER["tracking"]] = 0.0

    def _harvest_peak(self, parachute):
        """The riser force's peak JSBSim kept since it was last read: the opening's and the drop's; reset."""
        peak = self.fdm[RISER["peak-lbs"]]
        if peak > 0.0:
            time = self.fdm[RISER["peak-time-sec"]]
            parachute.openings[-1].observe(peak, time)
            if peak > self.peak[0]:
                self.peak = (peak, time)
            self.fdm[RISER["peak-lbs"]] = 0.0

    def _busy(self):
        return self.settling or any(p.state in (DEPLOYING, INFLATING) for p in self.parachutes)

    def _busy_steps(self):
        """Every step recorded and prepared in Python, until nothing deploys, inflates or settles.

        Returns
        -------
        Status or None
            How the drop ended, or None when the quiet or the coasting loop takes over.
        """
        run, time = self.fdm.run, self.read.time
        while True:
            now = time()
            outcome = self._look(now)
            if outcome is not None:
                return outcome
            outcome = self._canopy_events(now)
            if outcome is not None:
                return outcome
            if not self._busy():
                # The quiet loop's rows come every COARSE_RECORD_INTERVAL_S from this state's.
                if self.every_step:
                    self.next_record_s = now + COARSE_RECORD_INTERVAL_S
                return None
            if self._coasting():
                return None
            self._prepare_step(now)
            if not run():
                return Status.SCRIPT_ENDED if self.deployed else Status.NEVER_DEPLOYED
            if self.settling:
                self._measure_acceleration()

    def _look(self, now):
        """A busy or coasting state at ``now``: its row (every step, or when one is due) or its force's share of
        the peaks, then the time limit and the ground; the Status when the drop ends here."""
        if self.every_step or now >= self.next_record_s - TIME_TOLERANCE_S:
            self._record()
            self.next_record_s = now + COARSE_RECORD_INTERVAL_S
        else:
            self._riser_force()
        if now > self.max_time_s:
            return Status.TIME_LIMIT
        if self.read.on_ground() >= 0.5:
            return self._landed()
        return None

    def _set_step(self, dt):
        """JSBSim's step for the coming steps [s] (set only when it changes)."""
        if dt != self.dt:
            self.fdm.set_dt(dt)
            self.dt = dt

    def _watched_commands(self):
        """The commands a loop checks between JSBSim's steps: stowed canopies' deploy-cmd, unreleased ones'
        release-cmd (their accessors)."""
        return ([p.deploy_commanded for p in self.parachutes if p.state == STOWED]
                + [p.release_commanded for p in self.parachutes if p.state != RELEASED and p.releasable])

    def _quiet_steps(self):
        """JSBSim stepped with as little Python as a step allows, until something needs Python.

        Between steps only the ground and the watched commands (a stowed canopy's
        deploy-cmd, any unreleased canopy's release-cmd) are checked; in between chunks
        of steps, a history row every :data:`COARSE_RECORD_INTERVAL_S`, or :data:`DESCENT_RECORD_INTERVAL_S`
        with nothing left to deploy or disreef (with the
        step and the along-path forces a_t counts), and the wind profile and the
        measured air every :data:`WIND_UPDATE_FT` of descent.

        Returns
        -------
        Status or None
            How the drop ended, or None when a command is set or a disreef is due.
        """
        watched = self._watched_commands()
        disreef = self._next_disreef()
        winds = self.wind is not None or self.air is not None
        legacy_distance = self.write_legacy_distance is not None and not self.deployed
        settled = disreef == math.inf and not any(p.state == STOWED for p in self.parachutes)
        record_interval = DESCENT_RECORD_INTERVAL_S if settled else COARSE_RECORD_INTERVAL_S
        run, on_ground, time = self.fdm.run, self.read.on_ground, self.read.time
        # The step is chosen as the loop begins (a busy loop may have left an inflation's).
        self.next_step_s = time()
        while True:
            now = time()
            if now >= disreef - TIME_TOLERANCE_S:
                return None
            if now >= self.next_record_s - TIME_TOLERANCE_S:
                self._record()
                self.next_record_s = now + record_interval
                if now > self.max_time_s:
                    return Status.TIME_LIMIT
                if not math.isfinite(self.read.altitude()):
                    self.detail = f"no number from t = {now:.1f} s"
                    return Status.DIVERGED
                self.write.other_along_path(self._other_along_path())
                self.next_step_s = now
            if now >= self.next_step_s - TIME_TOLERANCE_S:
                self.fitted_dt = fitted = self._fitted_step()
                read = self.read
                # Chosen again at the ground approach, and after a few steps while the step is still growing.
                self.next_step_s = (now + min(ground_approach_s(read.height(), read.v_down()),
                                              STEP_REVIEW_STEPS * fitted if fitted < MAX_FITTED_STEP_S else math.inf)
                                    if fitted > self.script_dt else math.inf)
            if winds and now >= self.next_wind_s - TIME_TOLERANCE_S:
                self._write_wind(now)
            end = min(self.next_record_s, self.next_wind_s if winds else math.inf, disreef, self.next_step_s)
            steps = max(1, math.ceil((end - now) / self.fitted_dt - 1e-9))
            if self.fitted_dt > self.script_dt:
                # Fitted steps end the chunk on its end (a row, a wind update, the cutters' time).
                self._set_step((end - now) / steps)
            elif now + steps * self.fitted_dt > disreef + TIME_TOLERANCE_S or end == disreef:
                # The script's step stays the script's, but for the last steps to the cutters' time.
                steps = max(1, math.ceil((disreef - now) / self.fitted_dt - 1e-9))
                self._set_step((disreef - now) / steps)
            else:
                self._set_step(self.fitted_dt)
            if on_ground() >= 0.5:
                return self._landed()
            # The ground is looked for at every step only where the chunk could reach it.
            read = self.read
            near_ground = could_reach_ground(read.height(), read.v_down(), steps * self.dt)
            for _ in range(steps):
                if near_ground and on_ground() >= 0.5:
                    return self._landed()
                if legacy_distance:
                    self._write_legacy_distance()
                if not run():
                    return Status.SCRIPT_ENDED if self.deployed else Status.NEVER_DEPLOYED
                for commanded in watched:
                    if commanded():
                        return None

    def _next_disreef(self):
        """When the next reefed stage's cutters fire [s] (inf when none is waiting)."""
        return min((p.disreef_time_s for p in self.parachutes if p.state == OPEN and p.pending), default=math.inf)

    def _fitted_step(self):
        """The step [s] with nothing deploying or inflating: :func:`~jsbchute.coupling.steps.fitted_step` of
        the present state, or the script's with ``fixed_step``, while a canopy is stowed (its run-script
        events, at an altitude or a speed, must fire where they would) and in the ground approach."""
        if self.fixed_step or any(p.state == STOWED for p in self.parachutes):
            return self.script_dt
        read = self.read
        if ground_approach_s(read.height(), read.v_down()) == 0.0:
            return self.script_dt
        rate = math.sqrt(read.p() ** 2 + read.q() ** 2 + read.r() ** 2)
        frequency = attitude_frequency(read.alpha(), read.beta(), read.qdot(), read.rdot())
        return fitted_step(self.script_dt, self._air_velocity()[3], read.magnitude_0() + read.aero_drag(),
                           self.body_mass + read.air_mass(), rate, frequency)

    def _busy_step(self, now):
        """The coming busy step [s]: the inflations' (:meth:`~jsbchute.coupling.parachute.Parachute.step_wanted`),
        else the script's; shorter where it would pass a reefed stage's cutters, so that a disreef comes at its
        time."""
        dt = min([self.script_dt, *(step for step in (p.step_wanted(now) for p in self.parachutes)
                                    if step is not None)])
        until = self._next_disreef() - now
        return until if TIME_TOLERANCE_S < until < dt else dt

    def _prepare_step(self, now):
        """The coming busy step: its length (:meth:`_busy_step`), the lines paid out, the air."""
        dt = self._busy_step(now)
        self._set_step(dt)
        deploying = [p for p in self.parachutes if p.state == DEPLOYING]
        if deploying:
            distance = self._air_velocity()[3] * dt
            for parachute in deploying:
                parachute.pay_out(distance)
        if not self.deployed and self.write_legacy_distance is not None:
            self._write_legacy_distance()
        self._update_air(now)

    def _update_air(self, now):
        """At a busy step: the wind profile's wind, the measured air and the along-path forces that a_t counts,
        every :data:`WIND_INTERVAL_S` (the forces at every step for a model with other external reactions)."""
        if now >= self.next_wind_s - TIME_TOLERANCE_S:
            if self.wind is not None or self.air is not None:
                self._write_wind(now)
            else:
                self.next_wind_s = now + WIND_INTERVAL_S
            if not self.other_reactions:
                self.write.other_along_path(self._other_along_path())
        if self.other_reactions:
            self.write.other_along_path(self._other_along_path())

    def _write_wind(self, now):
        """The wind profile's wind and the measured air, for the time until the next update.

        The wind where the load is and the profile's secant to where it will be at the next
        update, which JSBSim follows at every step (with a reactions file of before that, the wind
        halfway, held), the air where the load is (JSBSim carries it on with its lapse rates): every
        :data:`WIND_UPDATE_FT` of descent, at least every :data:`WIND_INTERVAL_S` and at most every
        :data:`COARSE_RECORD_INTERVAL_S`; every :data:`WIND_INTERVAL_S` with ``fixed_step``.
        """
        read = self.read
        interval = WIND_INTERVAL_S
        if not self.fixed_step:
            interval = min(COARSE_RECORD_INTERVAL_S, max(WIND_INTERVAL_S, WIND_UPDATE_FT / max(abs(read.v_down()), 1.0)))
        altitude = read.altitude()
        if self.wind is not None and self.wind_profile is None:
            # A reactions file of before the profile's following: the wind halfway, held.
            north, east = self.wind(altitude - 0.5 * interval * read.v_down())
            self.write.wind_north(north)
            self.write.wind_east(east)
        elif self.wind is not None:
            # JSBSim follows the profile's secant to the altitude of the next update from here on.
            coming = altitude - interval * read.v_down()
            now_north, now_east = self.wind(altitude)
            north, east = self.wind(coming) if abs(coming - altitude) > 1e-6 else (now_north, now_east)
            rise = coming - altitude if abs(coming - altitude) > 1e-6 else 1.0
            self.write.wind_north(now_north)
            self.write.wind_east(now_east)
            for write, value in zip(self.wind_profile, (altitude, now_north, (north - now_north) / rise, now_east,
                                                         (east - now_east) / rise, 1.0)):
                write(value)
        if self.air is not None:
            # JSBSim carries the air on with its own lapse rates from where it is set: at the load.
            write_air(self.fdm, *self.air(altitude))
        self.next_wind_s = now + interval

    # The canopies' events.

    def _canopy_events(self, now):
        """Each canopy's commands, timers and full inflation at ``now``; a Status when the drop ends here."""
        for parachute in self.parachutes:
            state = parachute.state
            if state == RELEASED:
                continue
            if state == STOWED and parachute.deploy_commanded():
                # Deployed first: commands that come together are a deployment and its cut-away.
                parachute.start_deployment(now)
                self.deployed = True
                self.write.distance_wanted(0.0)
                state = DEPLOYING
                if not parachute.release_commanded():
                    continue
            if parachute.release_commanded():
                if state == STOWED:
                    self.detail = (f"canopy {parachute.name}: {parachute.system.property(RELEASE)} was set before its "
                                   f"{parachute.system.property(DEPLOY)}: a canopy never deployed cannot be released")
                    return Status.INVALID_COMMAND
                parachute.release()
                continue
            if state == DEPLOYING and parachute.stretched:
                outcome = self._open(parachute, now, parachute.snatch)
                if outcome is not None:
                    return outcome
            elif state == INFLATING and parachute.filled(now):
                parachute.hold(now, self.read.density())
                self._start_settling()
                if self.stop_after_inflation and not any(p.pending for p in self.parachutes):
                    return Status.INFLATED
            elif state == OPEN and parachute.pending and parachute.disreef_due(now):
                outcome = self._open(parachute, now, parachute.disreef)
                if outcome is not None:
                    return outcome
        return None

    def _open(self, parachute, now, how):
        """An opening at the present conditions (``how``: the canopy's snatch or disreef); a Status if the drop ends."""
        *_, down, speed = self._air_velocity()
        conditions = {"altitude_ft": self.read.altitude(), "velocity_fps": speed,
                      "sigma": self.read.density() / self.sea_level_density,
                      "flight_path_deg": math.degrees(math.asin(max(-1.0, min(1.0, down / speed)))),
                      "gravity_fps2": self.fdm["accelerations/gravity-ft_sec2"]}
        try:
            opening = how(now, conditions, self.payload_mass * STANDARD_GRAVITY)
        except InputError as error:
            self.detail = str(error)
            return Status.INVALID_CANOPY
        if opening.filling_time_s is None:
            self.detail = f"canopy {parachute.name}, {opening.stage}"
            return Status.DOES_NOT_FILL
        self.latest = parachute
        return None

    def _write_legacy_distance(self):
        """The single canopy's own static-line distance: from the releasing aircraft, flying on level [ft]."""
        read = self.read
        release_north, release_east = self.release_velocity
        elapsed = read.time() - self.release[3]
        self.write_legacy_distance(math.sqrt((read.north() - release_north * elapsed) ** 2
                                             + (read.east() - release_east * elapsed) ** 2
                                             + (read.altitude() - self.release[2]) ** 2))

    def _start_settling(self):
        """A canopy is full: every step is recorded until the system settles."""
        self.settling = True
        self.last_velocity = None
        self.acceleration = math.inf

    def _measure_acceleration(self):
        """The acceleration over the last step [ft/s^2], from JSBSim's velocities; settled below the threshold."""
        read = self.read
        velocity, time = (read.v_north(), read.v_east(), read.v_down()), read.time()
        if self.last_velocity is not None:
            (north, east, down), then = self.last_velocity
            self.acceleration = math.sqrt((velocity[0] - north) ** 2 + (velocity[1] - east) ** 2
                                          + (velocity[2] - down) ** 2) / (time - then)
        self.last_velocity = velocity, time
        if self.acceleration < SETTLED_ACCELERATION_G * STANDARD_GRAVITY and not any(
                p.state == INFLATING for p in self.parachutes):
            self.settling = False

    def _landed(self):
        """The status at ground contact, with its row recorded."""
        opened = any(p.openings for p in self.parachutes)
        deploying = [p.name for p in self.parachutes if p.state == DEPLOYING]
        self._record(label="landed" if opened and not self._busy() else None)
        if not opened or deploying:
            if deploying and opened:
                self.detail = f"canopy {', '.join(deploying)}"
            return Status.LANDED_BEFORE_SNATCH
        return Status.OK

    # The state, the forces and the record.

    def _air_velocity(self):
        """Air-relative velocity of the present state.

        Returns
        -------
        tuple of float
            North, east and down components and the speed [ft/s], from JSBSim's
            north-east-down velocity and total wind.
        """
        read = self.read
        north = read.v_north() - read.wind_north()
        east = read.v_east() - read.wind_east()
        down = read.v_down() - read.wind_down()
        return north, east, down, math.sqrt(north**2 + east**2 + down**2)

    def _parachute_forces(self):
        """Each pulling canopy's force on the body E_i, as JSBSim applied it in the last step, in body axes [lb].

        With one canopy pulling and no other external reactions it is JSBSim's
        sum of all of them, ``forces/fb*-external-lbs``; else the rebuild of
        :meth:`_rebuilt_forces`.

        Returns
        -------
        list of (Parachute, tuple of float)
            x, y, z in body axes [lb], for each canopy that pulls.
        """
        if not self.other_reactions:
            pulling = [p for p in self.parachutes if p.pulling]
            if len(pulling) == 1:
                read = self.read
                return [(pulling[0], (read.external_x(), read.external_y(), read.external_z()))]
        return self._rebuilt_forces()

    def _rebuilt_forces(self):
        """Each pulling canopy's force on the body E_i, rebuilt from the reactions' magnitudes, body axes [lb].

        JSBSim publishes only the sum of all external reactions, so each of the
        parachutes' forces is rebuilt as JSBSim built it (FGExternalForce,
        FGExternalReactions): its magnitude (the function's ``copyto``) times its
        direction, turned into body axes with its frame's matrix of the present
        state, at which JSBSim evaluated the forces - WIND: from alpha and beta
        (:func:`_wind_to_body`), LOCAL: FGPropagate's Tl2b - and summed in the
        file's order. The canopies' shares follow from what each contributed to
        the sums, as JSBSim's slots hold them: its drag area of the drag; its
        inflow (dm_i/dt) v and its part m_i a_t of the air masses' term (a_t from
        the mass force less the whole inflow) of ``parachute-mass``; its air mass's
        share of the normal force.

        Returns
        -------
        list of (Parachute, tuple of float)
            x, y, z in body axes [lb], for each canopy that pulls.
        """
        pulling = [(p, p.applied()) for p in self.parachutes if p.pulling]
        if not pulling:
            return []
        read = self.read
        drag, mass, *normal = (magnitude() for magnitude in self.magnitudes)
        single = len(pulling) == 1
        total_drag_area = math.fsum(values[0] for _, values in pulling)
        total_air_mass = math.fsum(values[1] for _, values in pulling)
        inflow = read.vt() * math.fsum(values[2] for _, values in pulling)
        wind_to_body = _wind_to_body(read.alpha(), read.beta()) if drag or mass else None
        local_to_body = None
        if any(normal):
            with warnings.catch_warnings():
                # get_Tl2b() makes a numpy.matrix, which numpy warns about.
                warnings.simplefilter("ignore", PendingDeprecationWarning)
                local_to_body = self.propagate.get_Tl2b().tolist()
        forces = []
        for parachute, (drag_area, air_mass, air_mass_rate) in pulling:
            x = y = z = 0.0
            if drag:
                share = drag if single else drag * drag_area / total_drag_area
                x, y, z = _to_body(share, self.directions[0], wind_to_body)
            if mass:
                along = mass if single else (read.vt() * air_mass_rate
                                             + (air_mass / total_air_mass * (mass - inflow) if total_air_mass else 0.0))
                force_x, force_y, force_z = _to_body(along, self.directions[1], wind_to_body)
                x, y, z = x + force_x, y + force_y, z + force_z
            if air_mass or single:
                for magnitude, direction in zip(normal, self.directions[2:]):
                    if magnitude:
                        share = magnitude if single else magnitude * air_mass / total_air_mass
                        force_x, force_y, force_z = _to_body(share, direction, local_to_body)
                        x, y, z = x + force_x, y + force_y, z + force_z
            forces.append((parachute, (x, y, z)))
        return forces

    def _parachute_force(self):
        """The canopies' force on the body E = sum of E_i, as JSBSim applied it in the last step, body axes [lb]."""
        x = y = z = 0.0
        for _, (own_x, own_y, own_z) in self._rebuilt_forces():
            x, y, z = x + own_x, y + own_y, z + own_z
        return x, y, z

    def _other_along_path(self):
        """The forces along the air-relative path that the reactions' a_t cannot see [lb].

        The model's other external reactions X in the last step, and the inertial
        forces of the planet's rotation on M_b (centrifugal -w x (w x r) and
        Coriolis -2 w x v, in the local north-east-down frame of the geocentric
        latitude): at the equator these are some 0.11 ft/s^2, enough, times an air
        mass held after inflation, to show as a spurious riser force in steady descent.
        """
        read = self.read
        north, east, down, speed = self._air_velocity()
        along = 0.0
        if self.other_reactions:
            own = self._parachute_force()
            other = (read.external_x() - own[0], read.external_y() - own[1], read.external_z() - own[2])
            wind_to_body = _wind_to_body(read.alpha(), read.beta())
            # The path's direction in body axes is the WIND frame's first column.
            along = other[0] * wind_to_body[0][0] + other[1] * wind_to_body[1][0] + other[2] * wind_to_body[2][0]
        rate = self._rotation_rate()
        if rate and speed:
            latitude, radius = read.latitude_gc(), read.radius()
            w = (rate * math.cos(latitude), 0.0, -rate * math.sin(latitude))
            v = (read.v_north(), read.v_east(), read.v_down())
            # r = (0, 0, -radius): w x r, then -w x (w x r), and -2 w x v.
            w_r = (-w[1] * radius, w[0] * radius, 0.0)
            rotation = (-(w[1] * w_r[2] - w[2] * w_r[1]) - 2.0 * (w[1] * v[2] - w[2] * v[1]),
                        -(w[2] * w_r[0] - w[0] * w_r[2]) - 2.0 * (w[2] * v[0] - w[0] * v[2]),
                        -(w[0] * w_r[1] - w[1] * w_r[0]) - 2.0 * (w[0] * v[1] - w[1] * v[0]))
            along += self.body_mass * (rotation[0] * north + rotation[1] * east + rotation[2] * down) / speed
        return along

    def _rotation_rate(self):
        """The planet's rotation rate [rad/s], from the Earth position angle's change since release."""
        if self.rotation_rate is None:
            angle, time = self.rotation_start
            elapsed = self.read.time() - time
            if elapsed <= 0.0:
                return 0.0
            self.rotation_rate = (self.read.epa() - angle) / elapsed
        return self.rotation_rate

    def _riser_force(self):
        """Force on the payload at the present state [lb]; see the module's derivation.

        Each canopy's risers pull F_i = E_i - (m_p,i / M_b) (F_b + E + X): E_i its
        force, F_b the model's aerodynamic force and E + X all its external
        reactions, as JSBSim applied them in the last step; the payload takes
        their sum. The drop's peak and each opening's are kept as they go.
        """
        read = self.read
        time = read.time()
        if not self.other_reactions:
            pulling = [p for p in self.parachutes if p.pulling]
            if len(pulling) == 1:
                # One canopy and no other reactions: E is JSBSim's sum of the external reactions (the common
                # case, every step of an opening), F = E - (m_p / M_b) (F_b + E), without the rebuild.
                parachute, share = pulling[0], pulling[0].weight_lbs / (self.body_mass * STANDARD_GRAVITY)
                x, y, z = read.external_x(), read.external_y(), read.external_z()
                x, y, z = x - share * (read.aero_x() + x), y - share * (read.aero_y() + y), z - share * (read.aero_z() + z)
                force = math.sqrt(x * x + y * y + z * z)
                parachute.openings[-1].observe(force, time)
                if force > self.peak[0]:
                    self.peak = (force, time)
                return force
        rest = (read.aero_x() + read.external_x(), read.aero_y() + read.external_y(),
                read.aero_z() + read.external_z())
        x = y = z = 0.0
        for parachute, (own_x, own_y, own_z) in self._parachute_forces():
            share = parachute.weight_lbs / (self.body_mass * STANDARD_GRAVITY)
            force = (own_x - share * rest[0], own_y - share * rest[1], own_z - share * rest[2])
            parachute.openings[-1].observe(math.sqrt(force[0] ** 2 + force[1] ** 2 + force[2] ** 2), time)
            x, y, z = x + force[0], y + force[1], z + force[2]
        force = math.sqrt(x**2 + y**2 + z**2)
        if force > self.peak[0]:
            self.peak = (force, time)
        return force

    def _phase(self):
        """The drop's phase for the history: what its busiest canopy does."""
        states = {p.state for p in self.parachutes}
        if INFLATING in states:
            return "inflating"
        if DEPLOYING in states:
            return "deploying"
        if self.settling:
            return "settling"
        return "descending" if OPEN in states else "freefall"

    def _record(self, label=None):
        """Keep a history row of the present state.

        Parameters
        ----------
        label : str, optional
            The row's phase; by default :meth:`_phase`.
        """
        riser_force = self._riser_force()
        read = self.read
        time = read.time()
        airspeed = self._air_velocity()[3]
        rho = read.density()
        key = tuple((p.state, p.stage) for p in self.parachutes)
        if key != self.label_key:
            self.label_key = key
            self.label = "; ".join(p.label() for p in self.parachutes if p.state != STOWED)
        canopies = self.label
        self.rows.append((
            time, label or self._phase(), canopies, read.latitude(), read.longitude(), read.altitude(),
            read.north(), read.east(), read.v_north(), read.v_east(), read.v_down(),
            airspeed, 0.5 * rho * airspeed**2, rho / self.sea_level_density,
            self.latest.T(time) if self.latest is not None else 0.0,
            math.fsum(p.applied()[0] for p in self.parachutes if p.pulling),
            riser_force, riser_force / (self.payload_mass * STANDARD_GRAVITY),
        ))

    def _finish(self, status):
        # The history reaches the state the drop ended in.
        if not self.rows or self.rows[-1][0] < self.read.time():
            self._record()
        history = {name: np.asarray(values) for name, values in zip(HISTORY_COLUMNS, zip(*self.rows))}
        result = DropResult(self._summary(status, history), history)
        if status.is_result:
            return result
        what = f"{status} ({self.detail})" if self.detail else str(status)
        raise DropError(f"{self.source}: {what}; {_ADVICE[status]}", result, status)

    def _summary(self, status, history):
        read = self.read
        lat0, lon0, h0, t0 = self.release
        weight = self.payload_mass * STANDARD_GRAVITY
        landed = status is Status.OK
        # At ground contact: the last row before the landed one (whatever flies then: a cut-away main, an inflation).
        descent_rate = float(history["v_down_fps"][-2]) if landed and len(history["v_down_fps"]) > 1 else None
        north, east = read.north(), read.east()
        openings = sorted((opening for p in self.parachutes for opening in p.openings),
                          key=lambda opening: opening.snatch_time_s)
        first = openings[0] if openings else None
        deployed = [p.deploy_time_s for p in self.parachutes if p.deploy_time_s is not None]
        # The figures of the canopy that opened first (or of the first declared, if none did).
        canopy = next((p for p in self.parachutes if first is not None and first in p.openings), self.parachutes[0])
        return DropSummary(
            status=status,
            script=str(self.source),
            solver=self.solver,
            release_time_s=t0, release_latitude_deg=lat0, release_longitude_deg=lon0, release_altitude_ft=h0,
            deploy_time_s=min(deployed) if deployed else None,
            **{key: getattr(first, key) if first is not None else None
               for key in ("snatch_time_s", "snatch_altitude_ft", "snatch_velocity_fps", "snatch_sigma",
                           "filling_time_s")},
            snatch_flight_path_deg=first.snatch_flight_path_deg if first is not None else None,
            peak_force_lbs=self.peak[0] if self.peak[0] > 0 else None,
            peak_load_factor_g=self.peak[0] / weight if self.peak[0] > 0 else None,
            peak_time_s=None if math.isnan(self.peak[1]) else self.peak[1],
            descent_rate_fps=descent_rate,
            landing_time_s=read.time() if landed else None,
            landing_latitude_deg=read.latitude() if landed else None,
            landing_longitude_deg=read.longitude() if landed else None,
            landing_north_ft=north if landed else None,
            landing_east_ft=east if landed else None,
            drift_ft=math.hypot(north, east) if landed else None,
            weight_lb=weight,
            canopy=dict(canopy.figures.values),
            stages=[asdict(opening) for opening in openings],
            detail=self.detail,
        )




#: What to do about each way a drop can fail.
_ADVICE = {
    Status.NEVER_DEPLOYED: "add an <event> that sets a canopy's deploy-cmd (parachute/deploy-cmd) to 1",
    Status.LANDED_BEFORE_SNATCH: "deploy earlier or release higher",
    Status.SCRIPT_ENDED: "raise the script's end time",
    Status.TIME_LIMIT: "check the model's drag and the release altitude",
    Status.INVALID_CANOPY: "check the parachute properties the script sets",
    Status.INVALID_COMMAND: "set a canopy's release-cmd only after its deploy-cmd",
    Status.SCRIPT_FAILED: "check the script's events: each property they set or test must be one the model declares",
    Status.DIVERGED: "fly it with --fixed-step, or at a shorter run step (dt), and check the model",
}
