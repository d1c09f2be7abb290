"""Loaded JSBSim models kept for the next drop of the same run script: a Monte Carlo's samples and a CARP's drops
load their model once.

Loading a model and its run script is the most JSBSim does for a drop but for its steps: 17.7 M of the 106 M
instructions of a g12-a22 Monte Carlo sample, some 2 ms, where resetting a loaded one costs a few hundredths
of that. Two drops jsbchute writes for one mission differ only in their release (the initialization file) and
in the values of their run script's own properties (the deployment's delay,
:data:`~jsbchute.coupling.scripts.DEPLOY_DELAY`): such a drop takes the model the last one left, reset.

A reset model starts a drop in the state a new one would, to the last bit (tests/integration/test_pool.py
compares every property, and the samples' rows):

- JSBSim's reset (``reset_to_initial_conditions`` without its initial conditions) initializes its models, the
  properties the model's and the script's files declare, and the script's events;
- every writable property outside :data:`RESET_BY_JSBSIM` that a drop changed (a canopy's mass shed, the
  sounding's temperature bias and sea-level pressure, the wind) is written back to its value as loaded, and
  JSBSim's random generator is seeded as it was;
- JSBSim's initial conditions keep what the last file set (its velocity and the wind it implies, its
  position): they are first brought to those of a new JSBSim (:data:`CANONICAL_LATITUDE`,
  :data:`CANONICAL_POSITION`), then the drop's file is read. A new model takes the same path, so a drop's
  result does not depend on which drops came before it in the pool.

Pooled are the drops :meth:`~jsbchute.coupling.drop.Drop.from_options` writes (their run script and release,
every field of which it writes), keyed by the names of the properties they set as well (a property one drop
creates would stay for the next). Loaded anew each time: a drop of another script (a user's initialization
file may leave the ground's elevation of the last drop), with a planet file, with turbulence but no seed
(JSBSim's winds would draw from the generator the last drop left) or of a kind whose state JSBSim's reset
keeps (:data:`RESET_TURBULENCE`), and a model whose files draw random numbers (:data:`RANDOM_ELEMENTS`: a
function's own generator is not seeded again at a reset).
"""

import re
import tempfile
import xml.etree.ElementTree as ET
from collections import OrderedDict
from pathlib import Path

import jsbsim

from ..errors import InputError

#: The writable properties JSBSim itself sets at a reset and the initial conditions (the initial conditions
#: themselves, the state, the contacts) and the simulation's commands and counters: not written back.
RESET_BY_JSBSIM = ("ic/", "position/", "orbital/", "contact/")
SIMULATION_COMMANDS = frozenset(f"simulation/{name}" for name in (
    "frame", "reset", "do_simple_trim", "do_linearization", "terminate", "pause", "write-state-file",
    "trim-completed", "force-output"))
#: JSBSim's turbulence kinds whose state its reset clears (none, MIL-F-8785C's Dryden and Tustin forms);
#: the standard and Culp kinds keep theirs.
RESET_TURBULENCE = (0.0, 3.0, 4.0)
#: A model's XML drawing random numbers (functions' urandom and nrandom, a sensor's noise).
RANDOM_ELEMENTS = re.compile(r"<\s*(urandom|nrandom|noise)\b")
#: A file a model's XML names (systems, reactions, aerodynamics), found beside it, in aircraft/, systems/.
FILE_ATTRIBUTE = re.compile(r"""\bfile\s*=\s*["']([^"']+)["']""")
#: JSBSim's seed of its own random generator, written back at every reset (the generator has moved on).
SIMULATION_SEED = "simulation/randomseed"
#: JSBSim's reset flag: initialize the models and events, but not from the initial conditions yet.
DONT_EXECUTE_RUN_IC = 2
#: The models a pool keeps, the least recently flown dropped first (a mission flies one, or one per load).
POOL_SIZE = 4
#: The equatorial radius of JSBSim's default planet (FGInertial, WGS84) [ft]: a new JSBSim's initial position,
#: geodetic latitude, longitude and altitude 0, is (this, 0, 0) in the Earth-fixed frame.
WGS84_SEMIMAJOR_FT = 20925646.32546
#: A new JSBSim's initial conditions, in two files: a geocentric latitude (the kind of latitude a new one
#: keeps the altitude at), then the position, the attitude and no velocity, which a version 2 file sets
#: outright (a version 1 file's velocities and position are changes of the last ones).
CANONICAL_LATITUDE = """<?xml version="1.0"?>
<initialize name="jsbchute: a new JSBSim's latitude">
  <latitude unit="DEG">0</latitude>
</initialize>
"""
CANONICAL_POSITION = f"""<?xml version="1.0"?>
<initialize name="jsbchute: a new JSBSim's position" version="2.0">
  <position frame="ECEF">
    <x unit="FT">{WGS84_SEMIMAJOR_FT!r}</x>
    <y unit="FT">0</y>
    <z unit="FT">0</z>
  </position>
  <orientation unit="RAD" frame="local">
    <roll>0</roll>
    <pitch>0</pitch>
    <yaw>0</yaw>
  </orientation>
</initialize>
"""


class ModelPool:
    """Loaded models by run script, each reset for the next drop of its script (see the module).

    A context manager: its models and their output folder go when it closes. Pass it to
    :class:`~jsbchute.coupling.drop.Drop` (``pool=``); one pool serves one process, one drop at a time.

    Examples
    --------
    Two drops of one model with their deployments 0.2 s apart load it once, and the second lands where it
    does loaded anew:

    >>> from jsbchute.coupling.drop import Drop
    >>> def drop(delay_s, pool=None):
    ...     return Drop.from_options("g12-a22", 1800.0, 220.0, 90.0, ground_elevation_ft=300.0, static_line_ft=15.0,
    ...                              deploy_delay_s=delay_s, pool=pool).run(every_step=False).summary
    >>> with ModelPool() as pool:
    ...     pooled = [drop(delay_s, pool) for delay_s in (0.0, 0.2)]
    ...     loads = pool.loads
    >>> loads, pooled[1].landing_time_s == drop(0.2).landing_time_s, pooled[1].landing_north_ft == drop(0.2).landing_north_ft
    (1, True, True)
    """

    def __init__(self, size=POOL_SIZE):
        self.size = size
        #: How many models were loaded (the other drops took one of them, reset).
        self.loads = 0
        self._models = OrderedDict()
        # The scripts whose model cannot be reset exactly: loaded anew for each drop.
        self._refused = set()
        self._folder = tempfile.TemporaryDirectory(prefix="jsbchute-pool-", ignore_cleanup_errors=True)
        folder = Path(self._folder.name)
        self._canonical = [folder / "latitude.xml", folder / "position.xml"]
        for path, text in zip(self._canonical, (CANONICAL_LATITUDE, CANONICAL_POSITION)):
            path.write_text(text)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        """Let the models go, and remove their output folder."""
        self._models.clear()
        self._folder.cleanup()

    @property
    def outputs(self):
        """The folder the pool's models write their own ``<output>`` files to (none: they are disabled)."""
        return self._folder.name

    def load(self, drop, read_script):
        """JSBSim with ``drop``'s run script loaded, before its properties and initial conditions are run.

        Parameters
        ----------
        drop : jsbchute.coupling.drop.Drop
            The drop.
        read_script : callable
            ``read_script(outputs)``: a new JSBSim with the script loaded, and what JSBSim said (Drop's).

        Returns
        -------
        tuple
            The JSBSim, reset if it was the pool's, and what JSBSim said loading it.
        """
        script = _pooled_script(drop)
        if script is None or script[0] in self._refused:
            return read_script(self.outputs)
        key, values, initialization, model_name = script
        model = self._models.pop(key, None)
        if model is None:
            fdm, said = read_script(self.outputs)
            if fdm["atmosphere/turb-type"] not in RESET_TURBULENCE or _draws_random_numbers(drop.root, model_name):
                self._refused.add(key)
                return fdm, said
            model = _Loaded(fdm, said)
            self.loads += 1
        else:
            model.reset(values, drop.properties)
        self._models[key] = model
        while len(self._models) > self.size:
            self._models.popitem(last=False)
        # The canonical files by their paths; the drop's as its script names it (beside the model, or absolute).
        for path, beside_model in [(path, False) for path in self._canonical] + [(initialization, True)]:
            if not model.fdm.load_ic(str(path), beside_model):
                raise InputError(f"{drop.script}: JSBSim could not read the initialization file {path}")
        return model.fdm, model.said


class _Loaded:
    """A model as loaded: its JSBSim, what JSBSim said, its script's step and its writable properties' values."""

    def __init__(self, fdm, said):
        self.fdm, self.said, self.dt = fdm, said, fdm.get_delta_t()
        manager = fdm.get_property_manager()
        self._loaded = []
        for line in fdm.get_property_catalog():
            name = line.split(" ")[0]
            node = manager.get_node(name)
            if (node is not None and node.get_attribute(jsbsim.Attribute.WRITE) and name not in SIMULATION_COMMANDS
                    and not name.startswith(RESET_BY_JSBSIM)):
                self._loaded.append((name, node.get_double_value, node.set_double_value, node.get_double_value()))

    def reset(self, values, properties):
        """JSBSim as loaded, with the script's own properties at ``values`` (name -> value), before its initial
        conditions are read and the drop's ``properties`` (name -> value) set."""
        fdm = self.fdm
        fdm.reset_to_initial_conditions(DONT_EXECUTE_RUN_IC)
        for name, read, write, loaded in self._loaded:
            # The seed is written whatever its value: the generator has drawn since (a NaN loaded is written
            # again). The drop's own properties are set next.
            if name == SIMULATION_SEED or (name not in properties and read() != loaded):
                write(loaded)
        for name, value in values.items():
            fdm[name] = value
        fdm.set_dt(self.dt)


def _pooled_script(drop):
    """``(key, values, initialization, model)`` of a drop the pool takes: the root, the names of the properties
    it sets and the run script with its own properties' values and its initialization file left out; those
    values (name -> value), that file as the script names it and the script's model; None for a drop loaded anew
    (see the module)."""
    properties = drop.properties
    turbulence = properties.get("atmosphere/turb-type", 0.0)
    if (not drop.written or drop.planet is not None or turbulence not in RESET_TURBULENCE
            or (turbulence != 0.0 and "atmosphere/randomseed" not in properties)):
        return None
    try:
        document = ET.parse(drop.script).getroot()
    except (OSError, ET.ParseError):
        return None
    use, run = document.find("use"), document.find("run")
    if use is None or run is None or not use.get("initialize"):
        return None
    initialization = use.attrib.pop("initialize")
    values = {}
    for declared in run.findall("property"):
        name = (declared.text or "").strip()
        try:
            values[name] = float(declared.attrib.pop("value", "0"))
        except ValueError:
            return None
    return (str(drop.root), tuple(sorted(properties)), ET.tostring(document)), values, initialization, use.get("aircraft")


def _draws_random_numbers(root, model):
    """Whether the files of ``model`` under the JSBSim ``root`` (its XML and those it names, as JSBSim finds
    them) draw random numbers (:data:`RANDOM_ELEMENTS`); True where they cannot be read."""
    aircraft = Path(root) / "aircraft" / str(model)
    pending, seen = [aircraft / f"{model}.xml"], set()
    while pending:
        path = pending.pop()
        if path in seen:
            continue
        seen.add(path)
        try:
            text = path.read_text(errors="replace")
        except OSError:
            return True
        if RANDOM_ELEMENTS.search(text):
            return True
        for name in FILE_ATTRIBUTE.findall(text):
            found = [candidate for folder in (path.parent, aircraft, Path(root) / "systems")
                     for candidate in (folder / name, folder / f"{name}.xml") if candidate.is_file()]
            pending.extend(candidate.resolve() for candidate in found[:1])
    return False
