"""A drop of a mission as a typed spec: what the scenario releases, and a sample's changes to it.

A scenario gives the nominal spec (:meth:`DropSpec.from_scenario`): its model,
release, deployment, canopies, air and wind, released over the drop zone. A
CARP's drop is that spec released elsewhere, a still-air drop that spec with
the wind taken away, and a Monte Carlo sample a new spec made from it with the
sampled values (:meth:`SampledInputs.applied_to`). The spec makes the
:class:`~jsbchute.coupling.drop.Drop` (:meth:`DropSpec.drop`): a canopy's
sampled figures and the turbulence are JSBSim properties, the rigged weight's
ballast a property set before the initial conditions.

Samples are reproducible whatever runs them: sample i draws its inputs from
``numpy.random.default_rng([seed, i])`` and sets JSBSim's turbulence seed from
the same generator; in a stick, load 0 draws so, and load k > 0 draws its own
inputs (deployment, C_D, porosity, the exit interval before it, turbulence seed)
from ``default_rng([seed, i, k])``, sharing the sample's wind and release time.
"""

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from ..coupling.drop import Drop
from ..coupling.scripts import canopy_prefix
from .scenario import DEFAULT_DROP_SOLVER, POINTMASS_WEIGHT, TURBULENCE, WindProfile

#: The uncertain inputs a sample draws (the ``sampled_`` columns of the samples, with ``exit_interval_s``).
SAMPLE_INPUTS = ("wind_speed_kt", "wind_direction_deg", "release_time_s", "deploy_delay_s", "cd", "porosity")
#: What the loads of one sample share (the air, the green light), and what each load of a stick draws.
SHARED_INPUTS = ("wind_speed_kt", "wind_direction_deg", "release_time_s")
PER_LOAD_INPUTS = ("deploy_delay_s", "cd", "porosity", "exit_interval_s")
#: The generator's last key word of a sample's calm-wind direction (apart from its inputs' draws).
CALM_STREAM = 19
#: JSBSim's MIL-F-8785C turbulence model, and its properties.
_MILSPEC = 3
_TURBULENCE_PROPERTIES = ("atmosphere/randomseed", "atmosphere/turb-type",
                          "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps",
                          "atmosphere/turbulence/milspec/severity")


def still_air(altitude_ft):
    """No wind at any altitude: the wind of a still-air drop.

    Parameters
    ----------
    altitude_ft : float
        Altitude above sea level [ft].

    Returns
    -------
    tuple of float
        North and east [ft/s], both 0.
    """
    return 0.0, 0.0


@dataclass(frozen=True)
class ProfileWind:
    """A scenario's wind profile, turned and lengthened as a sample's: the wind a drop follows."""

    #: The scenario's wind by altitude.
    profile: WindProfile
    #: A sample's change of the wind speed [ft/s] and of its direction [deg], and where a calm wind's
    #: sample blows from [deg] (:meth:`~jsbchute.mission.scenario.WindProfile.at`).
    speed_change_fps: float = 0.0
    direction_change_deg: float = 0.0
    calm_from_deg: float = 0.0

    def __call__(self, altitude_ft):
        """The wind at an altitude above sea level [ft]: north and east [ft/s]."""
        return self.profile.at(altitude_ft, self.speed_change_fps, self.direction_change_deg, self.calm_from_deg)


@dataclass(frozen=True)
class DropSpec:
    """One JSBSim drop of a mission, released level: everything :meth:`drop` makes the Drop from."""

    #: The model under the JSBSim root's ``aircraft/``, and that root (None: jsbchute's own).
    model: str
    root: str | None
    #: The release: altitude above sea level [ft], true airspeed [ft/s], heading [deg].
    altitude_ft: float
    true_airspeed_fps: float
    heading_deg: float
    #: The release point [deg].
    latitude_deg: float
    longitude_deg: float
    #: The ground's elevation above sea level [ft].
    ground_elevation_ft: float
    #: Deployment after release, or after the static line is stretched [s] (a negative one is taken as 0).
    deploy_delay_s: float
    #: The static line's length [ft] (None: deployment at a time).
    static_line_ft: float | None
    #: The canopy deployed first, and the main deployed at ``main_height_agl_ft`` above the ground [ft].
    canopy: str
    main: str | None
    main_height_agl_ft: float | None
    #: Whether the first canopy is cut away as the main deploys.
    release_first: bool
    #: The canopy whose C_D and porosity a sample varies (the one the load descends under).
    varied_canopy: str
    #: That canopy's C_D and porosity, None where the model's own.
    cd: float | None
    porosity: float | None
    #: The wind by altitude above sea level [ft] -> north and east [ft/s].
    wind: Callable
    #: The air by altitude (a sounding's ``at``), None for the standard atmosphere.
    air: Callable | None
    #: MIL-F-8785C turbulence: severity (0: none) and wind speed at 20 ft [ft/s]; on with a seed.
    turbulence_severity: int
    turbulence_wind_fps: float
    turbulence_seed: int | None
    #: The rigged weight's ballast: the pointmass's index and weight [lb] (None: the model's own weight).
    ballast_index: int | None
    ballast_lb: float | None
    #: The opening model the drop flies (a name of :data:`~jsbchute.coupling.drop.DROP_SOLVERS`).
    solver: str = DEFAULT_DROP_SOLVER
    #: Further JSBSim properties the drop sets (a canopy's figure, ``parachutes/main/reef1/disreef-delay-sec``),
    #: after the varied canopy's: property name -> value, None for none.
    extra_properties: dict | None = None

    @classmethod
    def from_scenario(cls, scenario):
        """The scenario's nominal drop: released over the drop zone, in its mean wind, without turbulence.

        Parameters
        ----------
        scenario : jsbchute.mission.scenario.Scenario
            The mission.

        Returns
        -------
        DropSpec
        """
        severity, wind_at_20ft_kt = TURBULENCE[scenario.turbulence]
        return cls(
            model=scenario.model, root=scenario.root, altitude_ft=scenario.altitude_ft,
            true_airspeed_fps=scenario.true_airspeed_fps, heading_deg=scenario.heading_deg,
            latitude_deg=scenario.dz_latitude_deg, longitude_deg=scenario.dz_longitude_deg,
            ground_elevation_ft=scenario.dz_elevation_ft, deploy_delay_s=scenario.deploy_delay_s or 0.0,
            static_line_ft=scenario.static_line_ft, canopy=scenario.canopy, main=scenario.main,
            main_height_agl_ft=scenario.main_height_ft, release_first=scenario.release_drogue,
            varied_canopy=scenario.main_canopy, cd=None, porosity=None, wind=ProfileWind(scenario.wind),
            # A sounding's air is the air of every drop, the still-air ones too: only the wind is taken away.
            air=scenario.air.at if scenario.air is not None else None,
            turbulence_severity=severity, turbulence_wind_fps=wind_at_20ft_kt * scenario.knot_fps,
            turbulence_seed=None, ballast_index=scenario.ballast_index, ballast_lb=scenario.ballast_lb,
            solver=scenario.solver)

    def released_at(self, latitude_deg, longitude_deg):
        """The same drop released at another point.

        Parameters
        ----------
        latitude_deg, longitude_deg : float
            The release point [deg].

        Returns
        -------
        DropSpec
        """
        return replace(self, latitude_deg=latitude_deg, longitude_deg=longitude_deg)

    def in_still_air(self):
        """The same drop without wind or turbulence (in the same air).

        Returns
        -------
        DropSpec
        """
        return replace(self, wind=still_air, turbulence_seed=None)

    @property
    def properties(self):
        """The JSBSim properties the drop sets: the varied canopy's figures, the turbulence, the extra ones.

        Returns
        -------
        dict of str to float
        """
        prefix = canopy_prefix(self.varied_canopy)
        properties = {f"{prefix}/{name}": value for name, value in (("cd", self.cd), ("porosity", self.porosity))
                      if value is not None}
        if self.turbulence_severity and self.turbulence_seed is not None:
            properties.update(zip(_TURBULENCE_PROPERTIES, (self.turbulence_seed, _MILSPEC, self.turbulence_wind_fps,
                                                           self.turbulence_severity)))
        properties.update(self.extra_properties or {})
        return properties

    @property
    def loaded_properties(self):
        """The properties set before the initial conditions: the ballast of a rigged weight, so that the
        drop starts from that mass.

        Returns
        -------
        dict of str to float or None
        """
        if self.ballast_index is None:
            return None
        return {POINTMASS_WEIGHT.format(self.ballast_index): self.ballast_lb}

    def drop(self, directory, fixed_step=False, pool=None):
        """The Drop, not yet run.

        Parameters
        ----------
        directory : Path
            Where its run script is written.
        fixed_step : bool
            Fly it at the script's step (the reference for accuracy).
        pool : jsbchute.coupling.pool.ModelPool, optional
            The loaded models it may take its own from (the mission's drops share one script).

        Returns
        -------
        jsbchute.coupling.drop.Drop
        """
        return Drop.from_options(
            self.model, self.altitude_ft, self.true_airspeed_fps, self.heading_deg,
            deploy_delay_s=max(self.deploy_delay_s, 0.0), directory=directory, properties=self.properties,
            static_line_ft=self.static_line_ft, latitude_deg=self.latitude_deg, longitude_deg=self.longitude_deg,
            ground_elevation_ft=self.ground_elevation_ft, canopy=self.canopy, main=self.main,
            main_height_agl_ft=self.main_height_agl_ft, release_first=self.release_first, root=self.root,
            wind=self.wind, air=self.air, fixed_step=fixed_step, loaded_properties=self.loaded_properties,
            solver=self.solver, pool=pool)

    def fly(self, directory, fixed_step=False, every_step=True, pool=None):
        """Make the Drop and run it.

        Parameters
        ----------
        directory : Path
            Where its run script is written.
        fixed_step, pool
            As :meth:`drop`'s.
        every_step : bool
            Record every step (else rows every 0.5 s; the peaks are over every step either way).

        Returns
        -------
        jsbchute.coupling.drop.DropResult
        """
        return self.drop(directory, fixed_step, pool).run(every_step=every_step)


@dataclass(frozen=True)
class SampledInputs:
    """What one load of a Monte Carlo sample draws: changes to the nominal drop (None: not sampled)."""

    #: The change of the wind's speed [kt] and direction [deg] (the sample's, shared by its loads).
    wind_speed_kt: float | None
    wind_direction_deg: float | None
    #: The green light's error [s] (shared by the loads).
    release_time_s: float | None
    #: The change of the deployment delay [s].
    deploy_delay_s: float | None
    #: The varied canopy's C_D and porosity.
    cd: float | None
    porosity: float | None
    #: The change of the exit interval before this load [s] (a stick's load after the first).
    exit_interval_s: float | None
    #: JSBSim's turbulence seed.
    turbulence_seed: int
    #: Where the sample's wind blows from where the nominal wind is calm [deg] (uniform on 0-360, shared by the
    #: loads, from a generator of its own: :data:`CALM_STREAM`); 0 when the wind speed is not sampled.
    calm_from_deg: float = 0.0

    @classmethod
    def draw(cls, scenario, seed, index, load=0):
        """The inputs of one load of a sample, drawn from the seed and its numbers alone.

        Parameters
        ----------
        scenario : jsbchute.mission.scenario.Scenario
            The mission and its uncertainties.
        seed : int
            The run's seed.
        index : int
            The sample's number.
        load : int
            The load's number in the stick (0 for the first, or a single load).

        Returns
        -------
        SampledInputs
            In the scenario's units: kt, deg, s, C_D, porosity.
        """
        uncertain = scenario.uncertainties
        rng = np.random.default_rng([seed, index])
        drawn = {name: uncertain[name].sample(rng) for name in SAMPLE_INPUTS if name in uncertain}
        turbulence_seed = int(rng.integers(1, 2**31 - 1))
        if load > 0:
            own = np.random.default_rng([seed, index, load])
            drawn = {**{name: value for name, value in drawn.items() if name in SHARED_INPUTS},
                     **{name: uncertain[name].sample(own) for name in PER_LOAD_INPUTS if name in uncertain}}
            turbulence_seed = int(own.integers(1, 2**31 - 1))
        # Its own generator: the other draws stay those of a run made before a calm wind had a direction.
        calm = (float(np.random.default_rng([seed, index, CALM_STREAM]).uniform(0.0, 360.0))
                if "wind_speed_kt" in uncertain else 0.0)
        return cls(**{name: drawn.get(name) for name in (*SAMPLE_INPUTS, "exit_interval_s")},
                   turbulence_seed=turbulence_seed, calm_from_deg=calm)

    @property
    def columns(self):
        """The ``sampled_`` columns of the samples and the turbulence seed.

        Returns
        -------
        dict
            ``sampled_NAME`` -> value (None where not sampled), ``turbulence_seed``.
        """
        names = (*SAMPLE_INPUTS, "exit_interval_s")
        return {**{f"sampled_{name}": getattr(self, name) for name in names},
                "turbulence_seed": self.turbulence_seed}

    def wind_change(self, knot_fps):
        """The sample's change of the wind: speed [ft/s] and direction [deg] (0 where not sampled), and where a
        calm wind's sample blows from [deg].

        Parameters
        ----------
        knot_fps : float
            One knot [ft/s].

        Returns
        -------
        tuple of float
            The arguments after the altitude of :meth:`~jsbchute.mission.scenario.WindProfile.at`.
        """
        return (self.wind_speed_kt or 0.0) * knot_fps, self.wind_direction_deg or 0.0, self.calm_from_deg

    def applied_to(self, spec, wind, knot_fps):
        """The nominal drop made this sample's: its canopy figures, deployment, wind and turbulence.

        Parameters
        ----------
        spec : DropSpec
            The nominal drop, released where this load is.
        wind : jsbchute.mission.scenario.WindProfile
            The scenario's wind, which the sample turns and lengthens.
        knot_fps : float
            One knot [ft/s].

        Returns
        -------
        DropSpec
        """
        changes = {name: getattr(self, name) for name in ("cd", "porosity") if getattr(self, name) is not None}
        return replace(spec, **changes, deploy_delay_s=spec.deploy_delay_s + (self.deploy_delay_s or 0.0),
                       wind=ProfileWind(wind, *self.wind_change(knot_fps)), turbulence_seed=self.turbulence_seed)
