"""Drop trajectories: a JSBSim payload model stepped through release, deployment,
snatch, inflation and descent, with the opening model's forces injected.

Phases
------
``freefall``: from release until a run-script event sets ``parachute/deploy-cmd``.
``deploying``: the deployment bag is taken to stay with the air, so the lines pay
out at the air-relative speed; snatch comes when the air-relative distance since
the command reaches the line length ``parachute/line-length-ft``.
``inflating``: from snatch for the filling time t_f, which the opening model
(:func:`jsbchute.opening.solve_opening`) gives at the snatch conditions that
JSBSim reports: sigma, air-relative speed, flight-path angle.
``descending``: the full canopy's drag until ground contact (``landed``).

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
``systems/parachute-reactions.xml``, from its state within each step. JSBSim
integrates first and then evaluates the forces at the new state, so jsbchute
writes, before each step, the schedule of the coming state: the drag area
(C_D S)_max T, the air mass m_i + m_a of eqns 8 and 9 and its rate at
T = (t + dt - t_snatch) / t_f, and the direction of ``parachute-normal``.

The force on the payload, the riser tension, is F = |m_s (a - g) - F_b|
= |(m_s / M_b) E - (m_p / M_b) F_b|, from the forces JSBSim applied; with gravity
off and no payload drag this is eqn 1's -m_s dv/dt. With m_air = 0
the equations are those of a point mass with drag, and with g = 0 and a
horizontal path they are eqn 1 itself. After t_f the air masses are taken as
settled (their rate is zero and, as in the paper, the model of the opening
ends), and only the full canopy's drag acts until ground contact.
"""

import enum
import math
import os
import tempfile
from dataclasses import asdict, dataclass, field
from pathlib import Path

import jsbsim
import numpy as np

from ..errors import DropError, InputError
from ..opening import solve_opening
from ..physics.atmosphere import STANDARD_GRAVITY
from ..physics.canopy import Canopy, apparent_mass, apparent_mass_slope, included_mass, included_mass_slope
from .contract import (
    AIR_MASS,
    AIR_MASS_RATE,
    AIRCRAFT_DISTANCE,
    DEPLOY_COMMAND,
    DRAG_AREA,
    NORMAL_FORCE,
    read_canopy,
)
from .scripts import drop_script, jsbsim_root, release_initialization

#: Columns of a drop's time history.
HISTORY_COLUMNS = (
    "time_s", "phase", "latitude_deg", "longitude_deg", "altitude_ft", "north_ft", "east_ft",
    "v_north_fps", "v_east_fps", "v_down_fps",
    "airspeed_fps", "dynamic_pressure_psf", "sigma", "T", "drag_area_ft2", "parachute_force_lbs", "load_factor_g",
)
#: History rows are kept at every step from deployment to full inflation, and
#: every this many steps otherwise.
COARSE_RECORD_EVERY = 60
#: A wind profile is written to JSBSim every this many steps (0.1 s).
WIND_UPDATE_EVERY = 12
#: JSBSim steps per run-script step from snatch until T = FINE_STEPS_UNTIL_T.
INFLATION_SUBSTEPS = 16
FINE_STEPS_UNTIL_T = 0.02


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

    def __str__(self):
        return self.value

    @property
    def is_result(self):
        """True for the ends that are results (landed, inflated, or cannot fill), not failures."""
        return self in (Status.OK, Status.DOES_NOT_FILL, Status.INFLATED)


@dataclass
class DropSummary:
    """What a drop did, in the units of the names; None where it did not happen.

    :meth:`to_dict` gives the summary JSON's keys and values.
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
    #: The canopy used: diameter_ft, cd, max_diameter_ratio, porosity, line_length_ft, weight_lbs.
    canopy: dict
    #: Why the canopy was invalid at snatch (status INVALID_CANOPY), else None.
    detail: str | None = field(default=None, repr=False)

    def to_dict(self):
        """The summary as the JSON object's keys and plain values."""
        values = asdict(self)
        values["status"] = self.status.value
        del values["detail"]
        return values


@dataclass
class DropResult:
    """A finished (or stopped) drop: its summary and its time history."""

    summary: DropSummary
    history: dict = field(repr=False)

    @property
    def status(self):
        """The drop's :class:`Status`."""
        return self.summary.status


class _Recorder:
    """Time-history rows, stored as lists and turned into arrays at the end."""

    def __init__(self):
        self.rows = {name: [] for name in HISTORY_COLUMNS}

    def add(self, **values):
        for name in HISTORY_COLUMNS:
            self.rows[name].append(values[name])

    def arrays(self):
        return {name: np.asarray(values) for name, values in self.rows.items()}


class Drop:
    """A parachute drop in JSBSim, from a run script.

    Parameters
    ----------
    script : str or Path
        A JSBSim run script (``<runscript>`` using a model with a parachute
        system); relative paths are taken from the current directory, then
        from the JSBSim root.
    solver : {"closed", "numerical"}
        Opening model giving t_f at snatch: ``closed`` (default), the paper's
        closed form; ``numerical``, eqns 1 and 3 integrated with the drop's own
        mass terms and gravity along the snatch flight path (about 0.1 s more
        per drop).
    root : Path, optional
        JSBSim root directory; defaults to :func:`jsbsim_root`.
    planet : Path, optional
        A JSBSim planet file to load instead of the Earth (for example one with
        a tiny GM, to check a gravity-free deployment).
    wind : callable, optional
        ``wind(altitude_ft) -> (north_fps, east_fps)``: a wind that changes
        with altitude, written to JSBSim's ``atmosphere/wind-north-fps`` and
        ``-east-fps`` as the load descends. Without it the wind is what the run
        script sets.

    Examples
    --------
    >>> result = Drop("scripts/flat28-200lb-13000ft.xml").run()
    >>> result.status.value, round(result.summary.descent_rate_fps)
    ('ok', 19)
    """

    def __init__(self, script, solver="closed", root=None, planet=None, wind=None):
        self.root = Path(root) if root else jsbsim_root()
        path = Path(script)
        if not path.is_file() and (self.root / path).is_file():
            path = self.root / path
        if not path.is_file():
            raise DropError(f"run script {script} does not exist (looked in . and {self.root})")
        self.script = path.resolve()
        self.solver = solver
        self.planet = planet
        self.wind = wind

    @classmethod
    def from_options(cls, model, altitude_ft, velocity_fps, heading_deg=0.0, deploy_delay_s=1.0,
                     directory=None, properties=None, static_line_ft=None, latitude_deg=0.0, longitude_deg=0.0,
                     ground_elevation_ft=0.0, **kwargs):
        """A drop released level at ``altitude_ft`` and ``velocity_fps``.

        Deployment is ``deploy_delay_s`` after release, or, with
        ``static_line_ft``, when the load is that far from the aircraft (plus
        ``deploy_delay_s``). ``properties`` (name -> value) are set by an event
        at release, for example ``{"parachute/porosity": 0.054}``. The run
        script is written to ``directory`` (a temporary one by default) and run
        like any other; ``kwargs`` go to :class:`Drop`.
        """
        for name, value, low, high in (("altitude_ft", altitude_ft, ground_elevation_ft + 50.0, 100000.0),
                                       ("velocity_fps", velocity_fps, 1.0, 2000.0),
                                       ("deploy_delay_s", deploy_delay_s, 0.0, 600.0)):
            if not low <= value <= high:
                raise DropError(f"{name} = {value:g} is outside the accepted range [{low:g}, {high:g}]")
        directory = Path(directory or tempfile.mkdtemp(prefix="jsbchute-"))
        directory.mkdir(parents=True, exist_ok=True)
        init = directory / "release.xml"
        init.write_text(release_initialization(altitude_ft, velocity_fps, heading_deg, latitude_deg, longitude_deg,
                                               ground_elevation_ft))
        script = directory / "drop.xml"
        script.write_text(drop_script(model, init, deploy_delay_s, properties, static_line_ft))
        return cls(script, **kwargs)

    def _load(self):
        # JSBSim prints a banner when it starts unless told not to.
        os.environ.setdefault("JSBSIM_DEBUG", "0")
        fdm = jsbsim.FGFDMExec(str(self.root))
        fdm.set_debug_level(0)
        if self.planet is not None and not fdm.load_planet(str(self.planet), False):
            raise DropError(f"planet file {self.planet} could not be loaded")
        try:
            loaded = fdm.load_script(str(self.script))
        except Exception as error:  # noqa: BLE001 - JSBSim raises its own types for XML it cannot read
            raise DropError(f"run script {self.script} could not be loaded: {str(error).strip()}") from None
        if not loaded:
            raise DropError(f"run script {self.script} could not be loaded (does its model exist under "
                            f"{self.root / 'aircraft'}?)")
        fdm.run_ic()
        return fdm

    def run(self, max_time_s=3600.0, stop_after_inflation=False):
        """Run the drop to ground contact (or to full inflation); returns a :class:`DropResult`.

        Raises :class:`DropError` (with the partial result attached) when the
        model lacks a parachute, the deployment never comes, or the payload
        lands before snatch.
        """
        fdm = self._load()
        canopy_values = read_canopy(fdm, self.script)
        simulation = _Simulation(fdm, canopy_values, self.solver, self.script, self.wind)
        return simulation.run(max_time_s, stop_after_inflation)


class _Simulation:
    """The step loop of one drop."""

    def __init__(self, fdm, canopy_values, solver, source, wind=None):
        self.fdm = fdm
        self.wind = wind
        self.solver = solver
        self.source = source
        self.body_mass = fdm["inertia/mass-slugs"]
        self._set_canopy(canopy_values)
        self.recorder = _Recorder()
        self.release = (fdm["position/lat-geod-deg"], fdm["position/long-gc-deg"], fdm["position/h-sl-ft"],
                        fdm["simulation/sim-time-sec"])
        self.phase = "freefall"
        self.events = {}
        self.peak = (0.0, math.nan)
        self.schedule_T = 0.0
        self.landed = False

    def _set_canopy(self, canopy_values):
        self.canopy_values = canopy_values
        self.canopy = Canopy(canopy_values["diameter_ft"], canopy_values["cd"],
                             canopy_values["max_diameter_ratio"], canopy_values["line_length_ft"])
        self.drag_area_max = float(self.canopy.drag_area_ft2)
        self.payload_mass = self.body_mass - canopy_values["weight_lbs"] / STANDARD_GRAVITY

    def run(self, max_time_s, stop_after_inflation=False):
        fdm = self.fdm
        self.max_time_s = max_time_s
        self.stop_after_inflation = stop_after_inflation
        self.step = 0
        # Free fall until a script event commands deployment.
        release_north, release_east = fdm["velocities/v-north-fps"], fdm["velocities/v-east-fps"]
        while fdm[DEPLOY_COMMAND] < 0.5:
            elapsed = fdm["simulation/sim-time-sec"] - self.release[3]
            fdm[AIRCRAFT_DISTANCE] = math.sqrt((fdm["position/from-start-neu-n-ft"] - release_north * elapsed) ** 2
                                               + (fdm["position/from-start-neu-e-ft"] - release_east * elapsed) ** 2
                                               + (fdm["position/h-sl-ft"] - self.release[2]) ** 2)
            if self._landed_or_stopped(coarse=True):
                return self._finish(Status.LANDED_BEFORE_SNATCH if self.landed else self.stop_reason)
        self.phase = "deploying"
        self.events["deploy_time_s"] = fdm["simulation/sim-time-sec"]
        line_paid_out = 0.0
        dt = fdm["simulation/dt"]
        while line_paid_out < self.canopy_values["line_length_ft"]:
            line_paid_out += math.sqrt(sum(component**2 for component in self._air_velocity())) * dt
            if self._landed_or_stopped(coarse=False):
                return self._finish(Status.LANDED_BEFORE_SNATCH if self.landed else self.stop_reason)
        try:
            filling_time = self._snatch(fdm["simulation/sim-time-sec"])
        except InputError as error:
            self._record(0.0)
            return self._finish(Status.INVALID_CANOPY, detail=str(error))
        if filling_time is None:
            self._record(0.0)
            return self._finish(Status.DOES_NOT_FILL)
        return self._inflate(filling_time)

    def _inflate(self, filling_time):
        """Step from snatch to full inflation, writing the schedule for each coming state.

        JSBSim integrates first and then evaluates the forces at the new state, so
        what is written before a step acts at the state one step later: the schedule
        is that of t + dt. Its second-order Adams-Bashforth integrator errs by dt/2
        times any jump in the acceleration; the jumps come at snatch and as eqn 8's
        rate switches on, so the start of the inflation runs at a finer step.
        """
        fdm = self.fdm
        script_dt = fdm["simulation/dt"]
        fdm.set_dt(script_dt / INFLATION_SUBSTEPS)
        fine = True
        snatch = self.events["snatch_time_s"]
        while True:
            time = fdm["simulation/sim-time-sec"]
            if fine and (time - snatch) / filling_time > FINE_STEPS_UNTIL_T:
                fdm.set_dt(script_dt)
                fine = False
            self.schedule_T = (time - snatch) / filling_time
            T_next = (time + fdm["simulation/dt"] - snatch) / filling_time
            if T_next >= 1.0:
                break
            self._write_schedule(T_next, filling_time)
            if self._landed_or_stopped(coarse=False):
                return self._finish(Status.OK if self.landed else self.stop_reason)
        fdm.set_dt(script_dt)
        self._set_full_canopy()
        if self.stop_after_inflation:
            self._record(self._riser_force())
            return self._finish(Status.INFLATED)
        return self._descend()

    def _update_wind(self):
        """Write the wind profile's wind at the present altitude to JSBSim's atmosphere."""
        north, east = self.wind(self.fdm["position/h-sl-ft"])
        self.fdm["atmosphere/wind-north-fps"] = north
        self.fdm["atmosphere/wind-east-fps"] = east

    def _descend(self):
        """The long descent under the full canopy: JSBSim alone, recorded at intervals."""
        fdm = self.fdm
        weight_on_wheels = fdm.get_property_manager().get_node("contact/unit/WOW").get_double_value
        run = fdm.run
        while True:
            self._record(self._riser_force())
            if fdm["simulation/sim-time-sec"] > self.max_time_s:
                return self._finish(Status.TIME_LIMIT)
            for step in range(COARSE_RECORD_EVERY):
                if self.wind is not None and step % WIND_UPDATE_EVERY == 0:
                    self._update_wind()
                if weight_on_wheels() >= 0.5:
                    self.phase = "landed"
                    self._record(self._riser_force())
                    return self._finish(Status.OK)
                if not run():
                    return self._finish(Status.SCRIPT_ENDED)

    def _landed_or_stopped(self, coarse):
        """Record, check for ground contact, and advance one step; True when the drop is over."""
        fdm = self.fdm
        if self.wind is not None and self.step % WIND_UPDATE_EVERY == 0:
            self._update_wind()
        if not coarse or self.step % COARSE_RECORD_EVERY == 0:
            self._record(self._riser_force())
        self.landed = fdm["contact/unit/WOW"] >= 0.5
        if self.landed:
            self._record(self._riser_force())
            if self.phase == "descending":
                self.phase = "landed"
            return True
        if fdm["simulation/sim-time-sec"] > self.max_time_s:
            self.stop_reason = Status.TIME_LIMIT
            return True
        self.step += 1
        if not fdm.run():
            self.stop_reason = Status.NEVER_DEPLOYED if self.phase == "freefall" else Status.SCRIPT_ENDED
            return True
        return False

    def _air_velocity(self):
        """Air-relative velocity (north, east, down) [ft/s]."""
        fdm = self.fdm
        return (
            fdm["velocities/v-north-fps"] - fdm["atmosphere/total-wind-north-fps"],
            fdm["velocities/v-east-fps"] - fdm["atmosphere/total-wind-east-fps"],
            fdm["velocities/v-down-fps"] - fdm["atmosphere/total-wind-down-fps"],
        )

    def _snatch(self, time):
        fdm = self.fdm
        # Script events may have changed the canopy since the model was loaded.
        self._set_canopy(read_canopy(fdm, self.source))
        air = self._air_velocity()
        speed = math.sqrt(air[0] ** 2 + air[1] ** 2 + air[2] ** 2)
        sigma = fdm["atmosphere/rho-slugs_ft3"] / fdm["atmosphere/rho-sl-slugs_ft3"]
        gamma = math.degrees(math.asin(air[2] / speed))
        options = {"gravity": True, "flight_path_angle_deg": gamma,
                   "canopy_weight_lb": self.canopy_values["weight_lbs"]} if self.solver == "numerical" else {}
        opening = solve_opening(self.payload_mass * STANDARD_GRAVITY, speed, self.canopy,
                                self.canopy_values["porosity"], sigma=sigma, solver=self.solver, **options)
        self.events.update(snatch_time_s=time, snatch_altitude_ft=fdm["position/h-sl-ft"],
                           snatch_velocity_fps=speed, snatch_sigma=sigma, snatch_flight_path_deg=gamma,
                           filling_time_s=float(opening.filling_time_s) if opening.fills else None,
                           predicted_peak_force_lbs=float(opening.peak_force_lbs) if opening.fills else None)
        if not opening.fills:
            return None
        self.phase = "inflating"
        return float(opening.filling_time_s)

    def _write_schedule(self, T, filling_time):
        """Drag area, air mass and its rate at dimensionless time T, and the normal force's direction."""
        fdm = self.fdm
        rho = fdm["atmosphere/rho-slugs_ft3"]
        D_o = self.canopy_values["diameter_ft"]
        fdm[DRAG_AREA] = self.drag_area_max * T
        fdm[AIR_MASS] = float(included_mass(rho, D_o, T) + apparent_mass(rho, D_o, T))
        fdm[AIR_MASS_RATE] = float(included_mass_slope(rho, D_o, T) + apparent_mass_slope(rho, D_o, T)) / filling_time
        # parachute-normal acts against the part of gravity normal to the path.
        north, east, down = self._air_velocity()
        speed = math.sqrt(north**2 + east**2 + down**2)
        sin_path = down / speed
        normal = (-sin_path * north / speed, -sin_path * east / speed, 1.0 - sin_path * down / speed)
        length = math.sqrt(sum(component**2 for component in normal))
        if length > 1e-9:
            for axis, component in zip("xyz", normal):
                fdm[f"{NORMAL_FORCE}/{axis}"] = -component / length

    def _set_full_canopy(self):
        fdm = self.fdm
        fdm[DRAG_AREA] = self.drag_area_max
        fdm[AIR_MASS] = 0.0
        fdm[AIR_MASS_RATE] = 0.0
        self.schedule_T = 1.0
        self.phase = "descending"
        self.events["full_inflation_time_s"] = fdm["simulation/sim-time-sec"]

    def _riser_force(self):
        """Force on the payload at the present state [lb], from the forces JSBSim applied.

        The payload (m_s) carries the model's aerodynamic force F_b and the riser
        force; the body (M_b = m_s + m_p) carries F_b and the parachute's forces E,
        so the riser force is (m_s / M_b) E - (m_p / M_b) F_b.
        """
        fdm = self.fdm
        share = self.payload_mass / self.body_mass
        components = [share * fdm[f"forces/fb{axis}-external-lbs"] - (1.0 - share) * fdm[f"forces/fb{axis}-aero-lbs"]
                      for axis in "xyz"]
        return self._track_peak(math.sqrt(sum(component**2 for component in components)))

    def _track_peak(self, force):
        if force > self.peak[0]:
            self.peak = (force, self.fdm["simulation/sim-time-sec"])
        return force

    def _record(self, force):
        fdm = self.fdm
        time = fdm["simulation/sim-time-sec"]
        # From the present velocities: velocities/vt-fps is the state's before the last step.
        airspeed = math.sqrt(sum(component**2 for component in self._air_velocity()))
        self.recorder.add(
            time_s=time, phase=self.phase, latitude_deg=fdm["position/lat-geod-deg"],
            longitude_deg=fdm["position/long-gc-deg"], altitude_ft=fdm["position/h-sl-ft"],
            north_ft=fdm["position/from-start-neu-n-ft"], east_ft=fdm["position/from-start-neu-e-ft"],
            v_north_fps=fdm["velocities/v-north-fps"], v_east_fps=fdm["velocities/v-east-fps"],
            v_down_fps=fdm["velocities/v-down-fps"], airspeed_fps=airspeed,
            dynamic_pressure_psf=0.5 * fdm["atmosphere/rho-slugs_ft3"] * airspeed**2,
            sigma=fdm["atmosphere/rho-slugs_ft3"] / fdm["atmosphere/rho-sl-slugs_ft3"], T=self.schedule_T,
            drag_area_ft2=fdm[DRAG_AREA], parachute_force_lbs=force,
            load_factor_g=force / (self.payload_mass * STANDARD_GRAVITY),
        )

    def _finish(self, status, detail=None):
        history = self.recorder.arrays()
        summary = self._summary(status, history, detail)
        result = DropResult(summary, history)
        if status.is_result:
            return result
        what = f"{status} ({detail})" if detail else str(status)
        raise DropError(f"{self.source}: {what}; {_ADVICE[status]}", result, status)

    def _summary(self, status, history, detail):
        fdm = self.fdm
        lat0, lon0, h0, t0 = self.release
        weight = self.payload_mass * STANDARD_GRAVITY
        landed = status is Status.OK
        descending = history["phase"] == "descending"
        descent_rate = float(history["v_down_fps"][descending][-1]) if landed and descending.any() else None
        return DropSummary(
            status=status,
            script=str(self.source),
            solver=self.solver,
            release_time_s=t0, release_latitude_deg=lat0, release_longitude_deg=lon0, release_altitude_ft=h0,
            deploy_time_s=self.events.get("deploy_time_s"),
            snatch_time_s=self.events.get("snatch_time_s"),
            snatch_altitude_ft=self.events.get("snatch_altitude_ft"),
            snatch_velocity_fps=self.events.get("snatch_velocity_fps"),
            snatch_sigma=self.events.get("snatch_sigma"),
            snatch_flight_path_deg=self.events.get("snatch_flight_path_deg"),
            filling_time_s=self.events.get("filling_time_s"),
            peak_force_lbs=self.peak[0] if self.peak[0] > 0 else None,
            peak_load_factor_g=self.peak[0] / weight if self.peak[0] > 0 else None,
            peak_time_s=None if math.isnan(self.peak[1]) else self.peak[1],
            descent_rate_fps=descent_rate,
            landing_time_s=fdm["simulation/sim-time-sec"] if landed else None,
            landing_latitude_deg=fdm["position/lat-geod-deg"] if landed else None,
            landing_longitude_deg=fdm["position/long-gc-deg"] if landed else None,
            landing_north_ft=fdm["position/from-start-neu-n-ft"] if landed else None,
            landing_east_ft=fdm["position/from-start-neu-e-ft"] if landed else None,
            drift_ft=math.hypot(fdm["position/from-start-neu-n-ft"], fdm["position/from-start-neu-e-ft"])
            if landed else None,
            weight_lb=weight,
            canopy={key: self.canopy_values[key] for key in
                    ("diameter_ft", "cd", "max_diameter_ratio", "porosity", "line_length_ft", "weight_lbs")},
            detail=detail,
        )


#: What to do about each way a drop can fail.
_ADVICE = {
    Status.NEVER_DEPLOYED: "add an <event> that sets parachute/deploy-cmd to 1",
    Status.LANDED_BEFORE_SNATCH: "deploy earlier or release higher",
    Status.SCRIPT_ENDED: "raise the script's end time",
    Status.TIME_LIMIT: "check the model's drag and the release altitude",
    Status.INVALID_CANOPY: "check the parachute properties the script sets",
}
