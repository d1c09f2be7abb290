"""JSBSim property access for a drop: bound accessors of the property nodes the loop reads and writes.

A bound accessor (``node.get_double_value``) costs a fraction of ``fdm[name]``, which looks the name up
at every call; the drop reads a few of them between JSBSim's steps and many at each history row.
"""

import math
import numbers
import re
from types import SimpleNamespace

from ..errors import InputError
from .contract import ATTACH, LEGACY_AIRCRAFT_DISTANCE, contact_height, ground_contact
from .reactions import (
    DISTANCE_WANTED,
    FORCES,
    MAGNITUDE,
    OTHER_ALONG_PATH,
    RISER,
    TOTAL_AIR_MASS,
    WIND,
    WIND_ALTITUDE,
    WIND_FOLLOWS,
)

#: What the drop reads: short name -> JSBSim property.
READS = {
    "time": "simulation/sim-time-sec", "dt": "simulation/dt",
    "latitude": "position/lat-geod-deg", "longitude": "position/long-gc-deg", "altitude": "position/h-sl-ft",
    "height": "position/h-agl-ft",
    "north": "position/from-start-neu-n-ft", "east": "position/from-start-neu-e-ft",
    "v_north": "velocities/v-north-fps", "v_east": "velocities/v-east-fps", "v_down": "velocities/v-down-fps",
    "wind_north": "atmosphere/total-wind-north-fps", "wind_east": "atmosphere/total-wind-east-fps",
    "wind_down": "atmosphere/total-wind-down-fps",
    "density": "atmosphere/rho-slugs_ft3", "sea_level_density": "atmosphere/rho-sl-slugs_ft3",
    "alpha": "aero/alpha-rad", "beta": "aero/beta-rad", "vt": "velocities/vt-fps", "epa": "position/epa-rad",
    "aero_drag": "forces/fwx-aero-lbs", "air_mass": TOTAL_AIR_MASS,
    "phi": "attitude/phi-rad", "theta": "attitude/theta-rad",
    "p": "velocities/p-rad_sec", "q": "velocities/q-rad_sec", "r": "velocities/r-rad_sec",
    "qdot": "accelerations/qdot-rad_sec2", "rdot": "accelerations/rdot-rad_sec2",
    "latitude_gc": "position/lat-gc-rad", "radius": "position/radius-to-vehicle-ft",
    **{f"magnitude_{k}": f"{force}/{MAGNITUDE}" for k, force in enumerate(FORCES)},
    **{f"external_{axis}": f"forces/fb{axis}-external-lbs" for axis in "xyz"},
    **{f"aero_{axis}": f"forces/fb{axis}-aero-lbs" for axis in "xyz"},
    "riser_peak": RISER["peak-lbs"], "riser_peak_time": RISER["peak-time-sec"],
}
#: What the drop writes: short name -> JSBSim property.
WRITES = {
    "wind_north": "atmosphere/wind-north-fps", "wind_east": "atmosphere/wind-east-fps",
    "other_along_path": OTHER_ALONG_PATH, "distance_wanted": DISTANCE_WANTED, "riser_peak": RISER["peak-lbs"],
}
#: A property path JSBSim's property tree takes: names of letters, digits, '-', '_' and '.', an index in [].
PROPERTY_NAME = re.compile(r"[A-Za-z_][\w.-]*(\[\d+\])?(/[A-Za-z_][\w.-]*(\[\d+\])?)*")


def seeds(properties):
    """The random seeds among ``properties`` (``.../randomseed``): set once the initial conditions are final.

    JSBSim's initial conditions draw from its random generator; a seed set after them starts the flight's
    turbulence where a run script's event at the first step would (the realisation a seed gave before).

    Returns
    -------
    tuple of dict
        The properties that are not seeds, and the seeds.
    """
    chosen = {name: value for name, value in (properties or {}).items() if name.rsplit("/", 1)[-1] == "randomseed"}
    return {name: value for name, value in (properties or {}).items() if name not in chosen}, chosen


def nodes(fdm, names, accessor):
    """Bound accessors (``get_double_value`` or ``set_double_value``) of JSBSim property nodes, by short name.

    Raises
    ------
    InputError
        When the model lacks one of the properties.
    """
    manager = fdm.get_property_manager()
    accessors = {}
    for short, name in names.items():
        node = manager.get_node(name)
        if node is None:
            raise InputError(f"the model has no property {name}")
        accessors[short] = getattr(node, accessor)
    return SimpleNamespace(**accessors)


def check_properties(properties, what):
    """Check ``properties`` (name -> value): names JSBSim's property tree takes, values that are numbers.

    Raises
    ------
    InputError
        Naming the first property that is not.
    """
    for name, value in (properties or {}).items():
        if not isinstance(name, str) or not PROPERTY_NAME.fullmatch(name):
            raise InputError(f"{what}: {name!r} is not a JSBSim property name (names of letters, digits, "
                             "'-', '_' and '.', separated by '/')")
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise InputError(f"{what}: {name} = {value!r} is not a number")


def set_properties(fdm, properties, what):
    """Set ``properties`` (name -> value) in JSBSim's property tree, as exact floats.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A JSBSim with its run script loaded, before ``run_ic``.
    properties : dict
        Property name -> value.
    what : str
        What they are, for the error (``properties``, ``loaded_properties``).

    Raises
    ------
    InputError
        For a name JSBSim's property tree cannot take (naming it), or a value that is not a number.
    """
    check_properties(properties, what)
    for name, value in (properties or {}).items():
        fdm[name] = float(value)


class Probe:
    """The drop's bound property access: :attr:`read` and :attr:`write` namespaces, and the wind profile's and the
    single canopy's static-line writers where the model has them.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded, initialised model.
    """

    def __init__(self, fdm):
        manager = fdm.get_property_manager()
        self.read = nodes(fdm, READS, "get_double_value")
        # Any ground contact, BOGEY or STRUCTURE, each named by its type.
        self.read.on_ground = ground_contact(fdm)
        self.read.contact_height = contact_height(fdm)
        self.write = nodes(fdm, WRITES, "set_double_value")
        self.magnitudes = tuple(getattr(self.read, f"magnitude_{k}") for k in range(len(FORCES)))
        #: The reactions file's wind profile (altitude, north and its gradient, east and its gradient, follows),
        #: None for a file of before it.
        self.wind_profile = tuple(manager.get_node(name).set_double_value for name in (
            WIND_ALTITUDE, *WIND["north"], *WIND["east"], WIND_FOLLOWS)) if manager.hasNode(WIND_FOLLOWS) else None
        self.write_legacy_distance = (manager.get_node(LEGACY_AIRCRAFT_DISTANCE).set_double_value
                                      if manager.hasNode(LEGACY_AIRCRAFT_DISTANCE) else None)
        self.other_reactions = bool(other_reactions(fdm))
        self.propagate = fdm.get_propagate()
        # The forces' directions are fixed in the reactions file.
        self.directions = tuple(tuple(fdm[f"{force}/{axis}"] for axis in "xyz") for force in FORCES)

    def air_velocity(self):
        """Air-relative velocity of the present state: north, east, down and the speed [ft/s]."""
        read = self.read
        north = read.v_north() - read.wind_north()
        east = read.v_east() - read.wind_east()
        down = read.v_down() - read.wind_down()
        return north, east, down, math.sqrt(north**2 + east**2 + down**2)


def other_reactions(fdm):
    """Names of the model's external reactions other than the parachute's three."""
    catalog = fdm.query_property_catalog("external_reactions/")
    names = set(re.findall(r"^external_reactions/([^/\s]+)/", catalog, re.MULTILINE))
    return sorted(names - {force.split("/")[-1] for force in FORCES})


def attach(fdm, source):
    """Put the parachute's forces at the model's riser attachment (``parachutes/attach-*-in``), else at its CG.

    Raises
    ------
    InputError
        When the model declares the attachment only in part.
    """
    manager = fdm.get_property_manager()
    present = [manager.hasNode(ATTACH[axis]) for axis in "xyz"]
    if any(present) and not all(present):
        missing = [ATTACH[axis] for axis, given in zip("xyz", present) if not given]
        raise InputError(f"{source}: the model declares the riser attachment only in part; it lacks "
                         f"{', '.join(missing)} (declare all of {', '.join(ATTACH.values())}, or none for its CG)")
    declared = all(present)
    for axis in "xyz":
        where = fdm[ATTACH[axis] if declared else f"inertia/cg-{axis}-in"]
        for force in FORCES:
            fdm[f"{force}/location-{axis}-in"] = where
