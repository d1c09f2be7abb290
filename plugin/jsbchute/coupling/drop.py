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
``landed``. Step policies fly it (:mod:`jsbchute.coupling.policies`): while a canopy deploys or
inflates and until the system settles, every step is prepared and recorded in
Python, at the script's step or the finer one an inflation needs (the settling,
at the fitted step below); otherwise
JSBSim is stepped with only the ground and the watched commands checked between
steps, a history row every :data:`COARSE_RECORD_INTERVAL_S` (every
:data:`DESCENT_RECORD_INTERVAL_S` with nothing left to deploy). Once nothing is left to
deploy, the transient after each full inflation (but a reefed stage's, whose state
at its cutters sets the next opening) and the settled descent are flown at a step
fitted to the motion (:mod:`jsbchute.coupling.steps`; ``fixed_step`` keeps the
script's).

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

The force on the payload is in :mod:`jsbchute.coupling.forces`; the loop in :mod:`jsbchute.coupling.flight`.
"""

import contextlib
import io
import math
import os
import re
import sys
import tempfile
from pathlib import Path

import jsbsim

from ..errors import InputError, Limit
from ..opening import THEORIES
from ..opening.model import VELOCITY_LIMIT
from ..units import in_name_units
from .contract import LEGACY, find_canopies
from .events import SETTLED_ACCELERATION_G
from .flight import Flight, one_line
from .probe import check_properties, seeds, set_properties
from .record import COARSE_RECORD_INTERVAL_S, DESCENT_RECORD_INTERVAL_S, HISTORY_COLUMNS
from .result import DropResult, DropSummary, Opening, Status
from .scripts import (
    check_release_latitude,
    drop_script,
    jsbsim_root,
    outputs_aside,
    release_initialization,
    script_root,
    where_not_a_number,
)

__all__ = [
    "COARSE_RECORD_INTERVAL_S",
    "DEFAULT_SOLVER",
    "DESCENT_RECORD_INTERVAL_S",
    "DROP_SOLVERS",
    "HISTORY_COLUMNS",
    "SETTLED_ACCELERATION_G",
    "Drop",
    "DropResult",
    "DropSummary",
    "Opening",
    "Status",
]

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


#: The opening models a drop can fly: the registered theories, which predict the filling time and give an
#: inflation schedule from it (:data:`jsbchute.opening.THEORIES`).
DROP_SOLVERS = THEORIES
#: The opening model of a drop given none: eqns 1 and 3 integrated with gravity along the flight path and the
#: local gravity JSBSim reports at snatch. Flown against every model of :data:`DROP_SOLVERS` on the G-12
#: partial loads (700-2,200 lb at 130 kt, 1,500 ft) and the a22-halo main: it fills every load in 3.1-7.3 s
#: where the gravity-free closed form takes 27 s at 1,000 lb and 1,180 s at 700 lb; the distance laws fit the
#: field drops' filling times better (11-13 % against 30 %) but not their forces (29-30 % against 19 %), and
#: their t_f knows neither gravity nor the flight path (the README's "Which opening model a drop flies").
DEFAULT_SOLVER = "numerical"


class Drop:
    """A parachute drop in JSBSim, from a run script.

    Parameters
    ----------
    script : str or Path
        A JSBSim run script (``<runscript>`` using a model with a parachute
        system); relative paths are taken from the current directory, then
        from the JSBSim root.
    solver : str, optional
        Opening model giving t_f at snatch and the inflation schedule, one of
        :data:`DROP_SOLVERS`; None (the default) is :data:`DEFAULT_SOLVER`,
        ``numerical``: eqns 1 and 3 integrated with the drop's own mass terms and
        gravity along the snatch flight path (about 3-5 ms an opening).
        ``closed`` is the paper's closed form, without gravity.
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
        (:func:`~jsbchute.coupling.air.write_air`). Without it JSBSim's
        standard atmosphere.
    fixed_step : bool
        Fly the whole drop at the run script's step, the wind profile followed
        every :data:`~jsbchute.coupling.air.WIND_INTERVAL_S`: the reference for accuracy. By default,
        once nothing is left to deploy, the transient after a full inflation and
        the settled descent are flown at a longer step fitted to the motion
        (:func:`~jsbchute.coupling.steps.fitted_step`, the script's again near the
        ground), and the wind written every :data:`~jsbchute.coupling.air.WIND_UPDATE_FT` of descent.

    properties : dict, optional
        Property name -> value, set in JSBSim's property tree after the run
        script is loaded and before its initial conditions (a canopy's figure,
        ``{"parachute/porosity": 0.054}``, a mass, a turbulence setting); a
        random seed (``atmosphere/randomseed``) once they are final
        (:func:`~jsbchute.coupling.probe.seeds`).
    pool : jsbchute.coupling.pool.ModelPool, optional
        Loaded models to take this drop's from, reset, and to keep it in for the next drop of the same run
        script (a Monte Carlo's samples): a drop of :meth:`from_options` only (see the pool's module); by
        default, and for any other, the model is loaded anew.

    Raises
    ------
    InputError
        When the run script does not exist, the root has no ``aircraft/``, the
        solver cannot fly a drop (:data:`DROP_SOLVERS`) or a property's name is
        not one JSBSim takes.

    Examples
    --------
    >>> result = Drop("scripts/flat28-200lb-13000ft.xml").run()
    >>> result.status.value, round(result.summary.descent_rate_fps)
    ('ok', 19)
    """

    def __init__(self, script, solver=None, root=None, planet=None, wind=None, fixed_step=False, air=None,
                 properties=None, pool=None):
        solver = DEFAULT_SOLVER if solver is None else solver
        if solver not in DROP_SOLVERS:
            raise InputError(f"solver = {solver!r} cannot fly a drop (it gives no inflation schedule); accepted: "
                             f"{', '.join(DROP_SOLVERS)}")
        check_properties(properties, "properties")
        path = Path(script)
        search = Path(root) if root else jsbsim_root()
        if not path.is_file() and (search / path).is_file():
            path = search / path
        if path.is_dir() or (search / path).is_dir():
            raise InputError(f"run script {script} is a folder; give a JSBSim run script (.xml)")
        if not path.is_file():
            raise InputError(f"run script {script} does not exist (looked in . and {search})")
        self.script = path.resolve()
        self.root = Path(root).resolve() if root else script_root(self.script)
        if not (self.root / "aircraft").is_dir():
            raise InputError(f"JSBSim root {self.root} has no aircraft/ folder; give the folder that holds "
                            "aircraft/, systems/ and scripts/")
        self.solver = solver
        self.planet = planet
        self.wind = wind
        self.fixed_step = fixed_step
        self.air = air
        self.properties = dict(properties or {})
        self.pool = pool
        #: Whether jsbchute wrote the run script and its release (from_options): only such a drop is pooled.
        self.written = False
        # The temporary folder of a drop built by from_options without a directory; run() removes it.
        self._scratch = None

    @classmethod
    def from_options(cls, model, altitude_ft, velocity_fps, heading_deg=0.0, deploy_delay_s=1.0,
                     directory=None, properties=None, static_line_ft=None, latitude_deg=0.0, longitude_deg=0.0,
                     ground_elevation_ft=0.0, canopy=LEGACY, main=None, main_height_agl_ft=None, release_first=True,
                     loaded_properties=None, **kwargs):
        """A drop released level at ``altitude_ft`` and ``velocity_fps``, from a run script jsbchute writes.

        Parameters
        ----------
        model : str
            A model under the JSBSim root's ``aircraft/``, for example ``flat28-200lb``.
        altitude_ft, velocity_fps, heading_deg : float or str
            Each a number in its name's unit or text with a unit (``"4000 m"``, ``"130 kt"``; so are
            ``deploy_delay_s``, ``static_line_ft``, ``ground_elevation_ft`` and ``main_height_agl_ft``).
            The release: altitude above sea level [ft] (at least :data:`MIN_RELEASE_HEIGHT_FT` above the
            ground, at most :data:`MAX_RELEASE_ALTITUDE_FT`), true airspeed along the heading [ft/s] (within
            :data:`VELOCITY_LIMIT`; with a ``wind``, the velocity over the ground is that plus the wind), and
            heading [deg], 0 north, 90 east.
        deploy_delay_s : float
            Deployment after release, or after the static line is stretched [s] (:data:`DEPLOY_DELAY_LIMIT`).
        directory : str or Path, optional
            Folder for the run script and the initialization file; by default a temporary folder, which
            :meth:`run` removes when it returns (such a drop runs once).
        properties, loaded_properties : dict, optional
            Property name -> value set in JSBSim's property tree before the initial conditions (see
            :class:`Drop`): a canopy's figure (``{"parachute/porosity": 0.054}``), a mass
            (``inertia/pointmass-weight-lbs[i]``, which the drop reads as it starts); ``loaded_properties``
            first.
        static_line_ft, latitude_deg, longitude_deg, ground_elevation_ft : float
            Deploy when the load is this far from the aircraft [ft] (plus ``deploy_delay_s``), if given; the
            release point [deg]; the ground's elevation above sea level [ft].
        canopy, main, release_first : str, str and bool
            The canopy deployed first (``parachute``, the single canopy, or NAME of ``parachutes/NAME/``), an
            optional second one deployed as the load passes ``main_height_agl_ft`` above the ground [ft] (an
            automatic activation device), and whether the first is released then (a drogue) or stays on.
        **kwargs
            Passed to :class:`Drop` (``solver``, ``root``, ``planet``, ``wind``, ``air``, ``fixed_step``, ``pool``).

        Returns
        -------
        Drop
            The drop, not yet run (an InputError for an input outside its range or a property JSBSim cannot take).
        """
        altitude_ft, velocity_fps, heading_deg, deploy_delay_s, static_line_ft, ground_elevation_ft, \
            main_height_agl_ft = in_name_units(
                altitude_ft=altitude_ft, velocity_fps=velocity_fps, heading_deg=heading_deg,
                deploy_delay_s=deploy_delay_s, static_line_ft=static_line_ft,
                ground_elevation_ft=ground_elevation_ft, main_height_agl_ft=main_height_agl_ft)
        _check_release(altitude_ft, velocity_fps, heading_deg, deploy_delay_s, ground_elevation_ft, canopy, main,
                       main_height_agl_ft)
        for given, name in ((loaded_properties, "loaded_properties"), (properties, "properties")):
            check_properties(given, name)
        scratch = tempfile.TemporaryDirectory(prefix="jsbchute-") if directory is None else None
        wind = kwargs["wind"](altitude_ft) if kwargs.get("wind") is not None else (0.0, 0.0)
        script = _write_drop_files(Path(scratch.name if scratch is not None else directory), model, (
            altitude_ft, velocity_fps, heading_deg, latitude_deg, longitude_deg, ground_elevation_ft, *wind), (
            deploy_delay_s, static_line_ft, canopy, main, main_height_agl_ft, release_first))
        drop = cls(script, properties={**(loaded_properties or {}), **(properties or {})}, **kwargs)
        drop._scratch = scratch
        drop.written = True
        return drop

    def _load(self):
        if not self.script.is_file():
            raise InputError(f"run script {self.script} no longer exists (a drop from options without a directory "
                            "runs once)")
        # JSBSim prints a banner when it starts unless told not to.
        os.environ.setdefault("JSBSIM_DEBUG", "0")
        fdm, said = (self.pool.load(self, self._read_script) if self.pool is not None
                     else self._read_script(self._outputs.name))
        set_properties(fdm, seeds(self.properties)[0], "properties")
        fdm.run_ic()
        check_release_latitude(fdm, self.script)
        return fdm, said

    def _read_script(self, outputs):
        """A new JSBSim with the run script loaded (its model, initial conditions and events), its own
        ``<output>`` files going to ``outputs``; what JSBSim said loading it."""
        fdm = jsbsim.FGFDMExec(str(self.root))
        fdm.set_debug_level(0)
        outputs_aside(fdm, outputs)
        if self.planet is not None and not fdm.load_planet(str(self.planet), False):
            raise InputError(f"planet file {self.planet} could not be loaded")
        # JSBSim's logger prints what it finds wrong with a file: kept for the one-line error.
        said = io.StringIO()
        try:
            with contextlib.redirect_stdout(said):
                loaded = fdm.load_script(str(self.script))
        except Exception as error:  # noqa: BLE001 - JSBSim raises its own types for XML it cannot read
            what = one_line(str(error)) or one_line(said.getvalue())
            where = where_not_a_number(what, self.root, self.script)
            raise InputError(f"run script {self.script} could not be loaded: {what}{where}") from None
        if not loaded:
            raise InputError(f"run script {self.script} could not be loaded (does its model exist under "
                            f"{self.root / 'aircraft'}?)" + _jsbsim_said(said.getvalue()))
        step = fdm.get_delta_t()
        if STEP_LIMIT.violated(step):
            raise InputError(f"{self.script}: its run step " + STEP_LIMIT.message("dt", step)
                            + "; set <run dt=...> to JSBSim's usual 0.00833333 (120 Hz)")
        return fdm, said.getvalue()

    def run(self, max_time_s=3600.0, stop_after_inflation=False, every_step=True, observer=None):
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
        observer : callable, optional
            ``observer(step)``, called at each history row with a read-only
            :class:`~jsbchute.coupling.record.Step` (its time, the row, the
            canopies' states, the forces read back from JSBSim).

        Returns
        -------
        DropResult
            The summary and the time history of a drop that landed, inflated or
            cannot fill.

        Raises
        ------
        InputError
            Before the first step: a ``max_time_s`` that is not a positive
            number, a script or model that cannot be loaded or flown.
        DropError
            With the partial result and its status attached, when the deployment never comes, the payload lands
            before snatch, the canopy is invalid at snatch, or the script or the
            time limit ends the drop before ground contact.
        """
        # The model's own <output> files go here, and are removed with it.
        self._outputs = tempfile.TemporaryDirectory(prefix="jsbchute-outputs-", ignore_cleanup_errors=True)
        try:
            if not (isinstance(max_time_s, (int, float)) and 0.0 < max_time_s < math.inf):
                raise InputError(f"max_time_s = {max_time_s!r}: give a positive number of seconds")
            fdm, said = self._load()
            canopies = find_canopies(fdm, self.script, said)
            # What JSBSim said while loading, once the model is known to be flyable.
            sys.stdout.write(said)
            options = {"solver": self.solver, "wind": self.wind, "air": self.air, "fixed_step": self.fixed_step,
                       "max_time_s": max_time_s, "stop_after_inflation": stop_after_inflation,
                       "every_step": every_step, "observer": observer, "seeds": seeds(self.properties)[1]}
            return Flight(fdm, canopies, self.script, options).run()
        finally:
            self._outputs.cleanup()
            if self._scratch is not None:
                self._scratch.cleanup()


def _write_drop_files(directory, model, release, deployment):
    """The release's initialization file and the run script of a drop in ``directory``; the script's path.

    ``release`` and ``deployment`` are :func:`~jsbchute.coupling.scripts.release_initialization`'s and
    :func:`~jsbchute.coupling.scripts.drop_script`'s arguments after the model and the initialization; the
    release's wind is the wind at the release, so that the load leaves at its airspeed through the air (over
    the ground, the aircraft's velocity plus the wind).
    """
    directory.mkdir(parents=True, exist_ok=True)
    init, script = directory / "release.xml", directory / "drop.xml"
    for path, text in ((init, release_initialization(*release)), (script, drop_script(model, init, *deployment))):
        # Written anew, not truncated: ext4 flushes a file truncated and rewritten as it is closed (its
        # auto_da_alloc), which cost a Monte Carlo sample, writing both at every sample, 0.3 ms of 0.4.
        path.unlink(missing_ok=True)
        path.write_text(text)
    return script


def _check_release(altitude_ft, velocity_fps, heading_deg, deploy_delay_s, ground_elevation_ft, canopy, main,
                   main_height_agl_ft):
    """Refuse a release :meth:`Drop.from_options` cannot fly (an InputError saying which input and why)."""
    altitude_limit = Limit(ground_elevation_ft + MIN_RELEASE_HEIGHT_FT, MAX_RELEASE_ALTITUDE_FT, "ft")
    for name, value, limit in (("altitude_ft", altitude_ft, altitude_limit),
                               ("velocity_fps", velocity_fps, VELOCITY_LIMIT),
                               ("heading_deg", heading_deg, HEADING_LIMIT),
                               ("deploy_delay_s", deploy_delay_s, DEPLOY_DELAY_LIMIT)):
        if limit.violated(value):
            raise InputError(limit.message(name, value))
    for name, value in (("canopy", canopy), ("main", main)):
        if value is not None and not CANOPY_NAME.fullmatch(str(value)):
            raise InputError(f"{name} {value!r} is not a canopy name: give NAME of parachutes/NAME/ (letters, "
                            "digits, - and _), or parachute for the single canopy")
    if main is not None:
        if main == canopy:
            raise InputError(f"main {main!r} is the canopy deployed first; give the main another canopy's name")
        height_limit = Limit(MIN_RELEASE_HEIGHT_FT, altitude_ft - ground_elevation_ft, "ft", high_inclusive=False)
        if main_height_agl_ft is None or height_limit.violated(main_height_agl_ft):
            raise InputError(height_limit.message("main height", math.nan if main_height_agl_ft is None
                                                 else main_height_agl_ft) + " (above the ground, below the release)")


def _jsbsim_said(said):
    """What JSBSim printed while loading, as a clause of a one-line message ('' if nothing)."""
    text = one_line(said)
    return f" (JSBSim: {text})" if text else ""


