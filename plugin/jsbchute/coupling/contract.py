"""The property contract between a JSBSim model's parachute systems and jsbchute.

A model carries one or more canopies, each a JSBSim ``<system>`` that declares
its figures and commands under its own namespace:

* ``parachutes/NAME/...`` for a canopy named NAME (``systems/parachute-drogue-15ft.xml``
  declares ``parachutes/drogue/...``); a model may carry several;
* ``parachute/...``, the single canopy named ``parachute`` of the first
  models (``systems/parachute-flat28.xml``), which runs as it always did.

Under its namespace a canopy declares (:data:`FIGURES` and the rest below):
``diameter-ft``, ``cd``, ``max-diameter-ratio``, ``line-length-ft``,
``porosity``, ``weight-lbs`` (one canopy with its lines) and ``deploy-cmd``;
optionally ``release-cmd`` (cut away when set to 1), ``cluster-count`` (N
canopies, default 1) and ``cluster-efficiency`` (default 1), and reefing
stages ``reef1/``, ``reef2/``, ... each with ``drag-area-ft2`` (one canopy's
reefed drag area), ``max-diameter-ratio`` (its inflated projected diameter
over D_o) and ``disreef-delay-sec`` (when its cutters fire, after snatch); and its ratings
(:data:`RATINGS`: ``rated-weight-min-lbs``, ``rated-weight-max-lbs`` of one canopy's suspended weight,
``max-deploy-speed-kt`` of equivalent airspeed, ``min-deploy-height-ft`` above the ground), which a drop
outside them flies, with a warning.

The model's mass balance includes every packed canopy: as the ``<pointmass>`` elements named as the
canopy (NAME, or ``parachute``), which weigh its ``weight-lbs`` times its ``cluster-count`` and leave the
model at its release (:func:`canopy_pointmasses`); or in its empty weight, where it stays.

``systems/parachute-reactions.xml`` (:mod:`jsbchute.coupling.reactions`)
evaluates each canopy's inflation schedule in a slot ``parachutes/slot-K/``
and applies their sum as external forces at the riser attachment: the model's
``parachutes/attach-x-in`` (``-y-in``, ``-z-in``, structural frame) when it
declares them, else its centre of gravity. It also computes
``parachutes/aircraft-distance-ft``, the distance from the releasing aircraft,
for static-line events.
"""

import functools
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import InputError, Limit
from ..physics.canopy import CD_LIMIT, DIAMETER_LIMIT, DIAMETER_RATIO_LIMIT, LINE_LENGTH_LIMIT, Canopy, nominal_area
from ..physics.porosity import MAX_POROSITY
from ..physics.reefing import CLUSTER_COUNT_LIMIT, CLUSTER_EFFICIENCY_LIMIT, reefed_canopy_cd
from .reactions import FORCES, MAGNITUDE, SLOT, SLOTS, reactions_xml

#: Namespace of the named canopies, and of the sums the reactions apply.
SYSTEMS = "parachutes"
#: Namespace of the single canopy of the first models, and its name.
LEGACY = "parachute"
#: A canopy's figures under its namespace, by the summary's ``canopy`` key.
FIGURES = {
    "diameter_ft": "diameter-ft",
    "cd": "cd",
    "max_diameter_ratio": "max-diameter-ratio",
    "line_length_ft": "line-length-ft",
    "porosity": "porosity",
    "weight_lbs": "weight-lbs",
}
DEPLOY = "deploy-cmd"
RELEASE = "release-cmd"
CLUSTER_COUNT = "cluster-count"
CLUSTER_EFFICIENCY = "cluster-efficiency"
#: Reefing stage k (1, 2, ...) and its properties.
REEF_STAGE = "reef{}"
REEF_FIGURES = {"drag_area_ft2": "drag-area-ft2", "max_diameter_ratio": "max-diameter-ratio",
                "disreef_delay_s": "disreef-delay-sec"}
#: The single canopy's own static-line distance (models with systems/parachute-flat28.xml).
LEGACY_AIRCRAFT_DISTANCE = f"{LEGACY}/aircraft-distance-ft"
#: The riser attachment, structural frame [in]; the CG when not declared.
ATTACH = {axis: f"{SYSTEMS}/attach-{axis}-in" for axis in "xyz"}
#: The legacy canopy's figures and deployment command, by full name.
CANOPY_PROPERTIES = {key: f"{LEGACY}/{leaf}" for key, leaf in FIGURES.items()}
DEPLOY_COMMAND = f"{LEGACY}/{DEPLOY}"

#: The ranges of the figures a canopy declares, by its property's leaf name.
FIGURE_LIMITS = {
    "diameter-ft": DIAMETER_LIMIT,
    "cd": CD_LIMIT,
    "max-diameter-ratio": DIAMETER_RATIO_LIMIT,
    "line-length-ft": LINE_LENGTH_LIMIT,
    "porosity": Limit(0.0, MAX_POROSITY),
    # One canopy with its lines: a 1 ft pilot chute's ounces to the largest mains' few hundred pounds.
    "weight-lbs": Limit(0.0, 2000.0, "lb"),
    CLUSTER_COUNT: CLUSTER_COUNT_LIMIT,
    CLUSTER_EFFICIENCY: CLUSTER_EFFICIENCY_LIMIT,
}
#: A cutter fires after snatch (never at or before it), within two minutes.
DISREEF_DELAY_LIMIT = Limit(0.0, 120.0, "s", low_inclusive=False)
#: Why a reefing stage's figure has the range it has.
REEF_ORDER = {
    "drag_area_ft2": " (a stage's drag area is above the stage before it and below the full canopy's C_D S_o)",
    "max_diameter_ratio": " (above the stage before it, below the full canopy's max-diameter-ratio)",
    "disreef_delay_s": " (a cutter fires after snatch, and after the stage before it)",
}
#: A canopy's optional ratings, by the summary's key: its property's leaf and range.
RATINGS = {
    "rated_weight_min_lbs": ("rated-weight-min-lbs", Limit(0.0, 100000.0, "lb")),
    "rated_weight_max_lbs": ("rated-weight-max-lbs", Limit(0.0, 100000.0, "lb")),
    "max_deploy_speed_kt": ("max-deploy-speed-kt", Limit(0.0, 1000.0, "kt")),
    "min_deploy_height_ft": ("min-deploy-height-ft", Limit(0.0, 100000.0, "ft")),
}
#: A canopy's optional figures of its pendulum under the risers (coupling/swing.py), by key: its property's leaf,
#: range and the value when not declared. The risers' length from the attachment to the lines' confluence (paid
#: out with the lines before snatch); the slope n_1 of its normal force's ratio to its drag (positive when the
#: normal force turns the canopy back into the relative wind; below -1 it outweighs the drag's own restoring part
#: and the canopy is unstable at zero angle of attack, as a solid flat canopy is); its trim angle alpha_t, where
#: its force lies along its axis (0 for none: only a canopy unstable at zero has one, and it must).
SWING_FIGURES = {
    "riser_length_ft": ("riser-length-ft", Limit(0.0, 500.0, "ft"), 0.0),
    "normal_force_slope": ("normal-force-slope", Limit(-3.0, 2.0, ""), 0.0),
    "trim_angle_deg": ("trim-angle-deg", Limit(0.0, 60.0, "deg", high_inclusive=False), 0.0),
}
#: The smallest trim angle [deg] a canopy may declare (a smaller one makes its normal force's cubic term
#: tens to thousands of times its drag).
MIN_TRIM_ANGLE_DEG = 5.0
#: The leaves a canopy's namespace may hold, from the declarations above: its figures, commands, cluster and
#: ratings, its reefing stages' figures (:data:`REEF_STAGE_LEAF`); the legacy canopy also its static line's distance.
CANOPY_LEAVES = frozenset((*FIGURES.values(), DEPLOY, RELEASE, CLUSTER_COUNT, CLUSTER_EFFICIENCY,
                           *(leaf for leaf, _ in RATINGS.values()), *(leaf for leaf, *_ in SWING_FIGURES.values())))
REEF_STAGE_LEAF = re.compile(rf"^{REEF_STAGE.format(r'[0-9]+')}/(?:{'|'.join(map(re.escape, REEF_FIGURES.values()))})$")
LEGACY_LEAVES = CANOPY_LEAVES | {LEGACY_AIRCRAFT_DISTANCE.split("/", 1)[1]}
#: Reefing stages a canopy may declare.
MAX_REEF_STAGES = 4
#: A ground contact's weight-on-wheels flag as JSBSim names it: ``gear/unit[i]/WOW`` for a BOGEY contact,
#: ``contact/unit[i]/WOW`` for a STRUCTURE one (i counts every contact of the model, in its file's order).
CONTACT_WOW = re.compile(r"^((?:gear|contact)/unit(?:\[\d+\])?/WOW) ", re.MULTILINE)
#: A pointmass's weight by its index among the model's ``<pointmass>`` elements [lb]; JSBSim's, writable.
POINTMASS_WEIGHT = "inertia/pointmass-weight-lbs[{}]"
#: A canopy's pointmasses weigh its weight-lbs times its cluster-count within this [lb]: the same figure given
#: twice (assumed: a hundredth of a pound leaves room for a weight converted from kilograms by hand).
POINTMASS_WEIGHT_TOLERANCE_LB = 0.01
#: The reactions file a model includes, as the README's recipe names it from ROOT/aircraft/MODEL/.
REACTIONS_INCLUDE = "../../systems/parachute-reactions.xml"


@dataclass(frozen=True)
class ReefStage:
    """One reefing stage of one canopy.

    Parameters
    ----------
    drag_area_ft2 : float
        Reefed drag area of one canopy (C_D S)_r [ft^2].
    max_diameter_ratio : float
        Its inflated projected diameter over the canopy's nominal diameter [-].
    disreef_delay_s : float
        When the stage's cutters fire, after the canopy's snatch [s].
    """

    drag_area_ft2: float
    max_diameter_ratio: float
    disreef_delay_s: float


@dataclass(frozen=True)
class CanopySystem:
    """A canopy a model declares: its name and property namespace.

    Parameters
    ----------
    name : str
        ``NAME`` of ``parachutes/NAME/``, or ``parachute`` for the legacy system.
    prefix : str
        Its namespace in the property tree.
    """

    name: str
    prefix: str

    def property(self, leaf):
        """The full name of the canopy's property ``leaf``, for example ``parachutes/main/cd``."""
        return f"{self.prefix}/{leaf}"


@dataclass(frozen=True)
class CanopyFigures:
    """A canopy's figures as it declares them at one moment (script events may change them).

    Parameters
    ----------
    values : dict
        diameter_ft [ft], cd [-], max_diameter_ratio [-], line_length_ft [ft],
        porosity [-], weight_lbs [lb] (one canopy with its lines).
    cluster_count : int
        Canopies in the cluster [-].
    cluster_efficiency : float
        The cluster's drag efficiency [-].
    reef_stages : tuple of ReefStage
        In the order they open; empty for an unreefed canopy.
    ratings : dict
        The :data:`RATINGS` it declares, by key (empty when none).
    swing : dict
        The :data:`SWING_FIGURES`, by key, as declared or their defaults.
    """

    values: dict
    cluster_count: int
    cluster_efficiency: float
    reef_stages: tuple
    ratings: dict = field(default_factory=dict)
    swing: dict = field(default_factory=lambda: {key: default for key, (*_, default) in SWING_FIGURES.items()})


def find_canopies(fdm, source, said=""):
    """The canopies a loaded model declares, legacy first, then named ones by name.

    A model whose checks passed is not checked again: its canopies are kept by its whole property catalog
    (every name the checks look up or for) and what JSBSim said loading it (a Monte Carlo's drops load one
    model, which the checks cost 2.7 M instructions a drop).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded model.
    source : str or Path
        The run script, named in messages.
    said : str
        What JSBSim printed while loading (a property declared twice: two canopies with one name).

    Returns
    -------
    list of CanopySystem
        An InputError when the model has no canopy, two share a name, one lacks a property of the
        contract, or the reactions cannot apply them.
    """
    key = (fdm.query_property_catalog(""), said)
    if key not in _CHECKED:
        if len(_CHECKED) >= CHECKED_MODELS:
            _CHECKED.pop(next(iter(_CHECKED)))
        _CHECKED[key] = tuple(_checked_canopies(fdm, source, said))
    return list(_CHECKED[key])


#: The models whose checks passed (:func:`find_canopies`), at most this many, the oldest dropped first.
CHECKED_MODELS = 16
_CHECKED = {}


def _checked_canopies(fdm, source, said):
    """:func:`find_canopies`'s checks and canopies."""
    twice = re.findall(rf"Property ({SYSTEMS}/[^/\s]+|{LEGACY})/\S+ is already defined", said)
    if twice:
        name = twice[0].rsplit("/", 1)[-1]
        raise InputError(f"{source}: two canopies are named {name} ({twice[0]}/... is declared twice); "
                        "give each canopy system its own parachutes/NAME/ namespace")
    manager = fdm.get_property_manager()
    catalog = fdm.query_property_catalog(f"{SYSTEMS}/")
    named = sorted(set(re.findall(rf"^{SYSTEMS}/([^/\s]+)/{FIGURES['diameter_ft']} ", catalog, re.MULTILINE)))
    _lacking_diameter(catalog, named, source)
    # A run script's event that sets a command of a canopy the model lacks creates the property.
    strangers = sorted(set(re.findall(rf"^{SYSTEMS}/([^/\s]+)/(?:{DEPLOY}|{RELEASE}) ", catalog, re.MULTILINE))
                       - set(named))
    if strangers:
        declared = ", ".join([LEGACY] * manager.hasNode(CANOPY_PROPERTIES["diameter_ft"]) + named) or "none"
        raise InputError(f"{source}: it commands canopy {strangers[0]} ({SYSTEMS}/{strangers[0]}/...), which the model "
                        f"does not declare; its canopies: {declared}")
    canopies = [CanopySystem(LEGACY, LEGACY)] if manager.hasNode(CANOPY_PROPERTIES["diameter_ft"]) else []
    canopies += [CanopySystem(name, f"{SYSTEMS}/{name}") for name in named]
    if not canopies:
        raise InputError(f"{source}: the model has no parachute; include a canopy system (systems/parachute-flat28.xml, "
                        f"or one declaring {SYSTEMS}/NAME/diameter-ft and the rest of the contract) and the external "
                        "reactions of systems/parachute-reactions.xml")
    slots = reaction_slots(manager)
    if slots and len(canopies) > slots:
        fix = (f"include systems/parachute-reactions.xml, which flies {SLOTS}" if slots < SLOTS
               else f"a model flies at most {SLOTS}")
        raise InputError(f"{source}: the model carries {len(canopies)} canopies ({', '.join(c.name for c in canopies)}); "
                        f"its reactions file flies {slots}: {fix}")
    _check_declarations(fdm, canopies, slots, source)
    ground_contact(fdm, source)
    return canopies


def _check_declarations(fdm, canopies, slots, source):
    """Refuse a canopy lacking a property of the contract, a model without this version's reactions, and a
    property under the canopies' namespaces that the contract does not declare."""
    manager = fdm.get_property_manager()
    for canopy in canopies:
        required = [*FIGURES.values(), DEPLOY]
        missing = [canopy.property(leaf) for leaf in required if not manager.hasNode(canopy.property(leaf))]
        if missing:
            raise InputError(f"{source}: canopy {canopy.name} lacks the propert{'y' if len(missing) == 1 else 'ies'} "
                            f"{', '.join(missing)}; declare them in its system (the README's Parachute systems lists them)")
    reactions = [f"{force}/{MAGNITUDE}" for force in FORCES] + [f"{SLOT.format(1)}/inflating"]
    missing = [name for name in reactions if not manager.hasNode(name)]
    if missing:
        raise InputError(f"{source}: the model lacks the parachutes' external reactions ({', '.join(missing)}); "
                        + (_merge_reactions(fdm) or "include the present systems/parachute-reactions.xml"))
    _check_reactions_version(manager, slots, source)
    _refuse_unknown(fdm.query_property_catalog(LEGACY), canopies, slots, source)


def _catalog_names(catalog):
    """The property names of a JSBSim property catalog (``name (RW)`` a line)."""
    return [line.split(" ", 1)[0] for line in catalog.splitlines() if line.strip()]


def _lacking_diameter(catalog, named, source):
    """Refuse a namespace ``parachutes/NAME/`` that holds a canopy's properties but not its diameter."""
    holders = {}
    for name in _catalog_names(catalog):
        parts = name.split("/")
        if len(parts) > 2 and parts[1] not in named and ("/".join(parts[2:]) in CANOPY_LEAVES
                                                         or REEF_STAGE_LEAF.match("/".join(parts[2:]))):
            holders.setdefault(parts[1], []).append(name)
    for canopy, names in sorted(holders.items()):
        raise InputError(f"{source}: canopy {canopy} declares {', '.join(sorted(names)[:3])} but lacks "
                         f"{SYSTEMS}/{canopy}/{FIGURES['diameter_ft']} (misspelt?); a canopy declares "
                         f"{', '.join(FIGURES.values())}")


@functools.cache
def reactions_names(slots):
    """The properties the reactions file of ``slots`` canopies of this version declares or computes.

    Made once per slot count and process (a drop checks its model against it: generating and parsing the file
    at every drop cost a Monte Carlo sample some 6 ms).

    Parameters
    ----------
    slots : int
        The canopies it flies, 1 to :data:`~jsbchute.coupling.reactions.SLOTS`.

    Returns
    -------
    frozenset of str
        Its declared properties and the named values of its functions and operations (a property's name has a
        ``/``, a force's not; JSBSim names no property by a ``<property name=...>`` reference).
    """
    root = ET.fromstring(reactions_xml(slots))
    return frozenset({element.text for element in root.findall("property")}
            | {element.get("name") for element in root.iter()
               if element.tag != "property" and "/" in element.get("name", "")})


def _check_reactions_version(manager, slots, source):
    """Refuse a reactions file that lacks a property this version's declares (one of an older jsbchute)."""
    missing = sorted(name for name in reactions_names(slots) if not manager.hasNode(name))
    if missing:
        raise InputError(f"{source}: the model's parachute reactions file is of another jsbchute version; it lacks "
                         f"{', '.join(missing[:4])}{' and more' if len(missing) > 4 else ''}: write the present "
                         "files with 'python -m jsbchute.coupling.reactions' in the JSBSim root, or copy "
                         "systems/parachute-reactions*.xml from 'jsbchute examples --copy DIR'")


def _refuse_unknown(catalog, canopies, slots, source):
    """Refuse a property under ``parachute/`` or ``parachutes/`` that no declaration of the contract or the
    reactions file names (a misspelt optional property would otherwise be ignored)."""
    known = reactions_names(slots) | set(ATTACH.values())
    prefixes = {canopy.prefix: canopy for canopy in canopies}
    for name in _catalog_names(catalog):
        if not name.startswith((f"{LEGACY}/", f"{SYSTEMS}/")) or name in known or name.startswith(f"{SYSTEMS}/slot-"):
            continue
        prefix, _, leaf = name.partition("/") if name.startswith(f"{LEGACY}/") else name.rpartition("/")
        canopy = prefixes.get(prefix) or next((c for p, c in prefixes.items() if name.startswith(p + "/")), None)
        if canopy is None:
            raise InputError(f"{source}: {name} is not a property jsbchute reads (misspelt?); under {SYSTEMS}/ it "
                             f"reads the canopies' {SYSTEMS}/NAME/..., and {', '.join(ATTACH.values())}")
        leaf = name[len(canopy.prefix) + 1:]
        leaves = LEGACY_LEAVES if canopy.prefix == LEGACY else CANOPY_LEAVES
        if leaf not in leaves and not REEF_STAGE_LEAF.match(leaf):
            raise InputError(f"canopy {canopy.name}: {name} is not a property of a canopy (misspelt?); accepted: "
                             f"{', '.join(sorted(leaves))}, and {REEF_STAGE.format('K')}/"
                             f"{{{', '.join(REEF_FIGURES.values())}}}")


def ground_contact(fdm, source="the model"):
    """A reader of whether the load touches the ground: any of the model's contacts, BOGEY or STRUCTURE.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded model.
    source : str or Path
        The run script, named in messages.

    Returns
    -------
    callable
        ``reader()``: 1.0 [-] while a contact is on the ground, else 0.0; a bound accessor of the one
        contact's ``WOW`` when the model has one (the drop reads it at every step).

    Raises
    ------
    InputError
        When the model has no ground contact, saying what to add.
    """
    if not CONTACT_WOW.search(fdm.query_property_catalog("/WOW")):
        raise InputError(f"{source}: the model has no ground contact, and a drop ends when the load touches the "
                         'ground; give its <ground_reactions> a <contact type="STRUCTURE"> at the load\'s bottom')
    return _contacts_reader(fdm, "WOW", max)


def contact_height(fdm):
    """A reader of the lowest ground contact's height above the ground [ft]: JSBSim's ``AGL-ft`` of each contact
    of :func:`ground_contact` (at the body's present attitude), the least of them.

    Returns
    -------
    callable
        ``reader()`` [ft]: the one contact's bound accessor when the model has one.
    """
    return _contacts_reader(fdm, "AGL-ft", min)


def _contacts_reader(fdm, leaf, combine):
    """A reader of ``leaf`` (``WOW``, ``AGL-ft``) of every ground contact, ``combine`` of them (``max``,
    ``min``): the one contact's bound accessor when the model has one."""
    manager = fdm.get_property_manager()
    readers = tuple(manager.get_node(name[: -len("WOW")] + leaf).get_double_value
                    for name in CONTACT_WOW.findall(fdm.query_property_catalog("/WOW")))
    if len(readers) == 1:
        return readers[0]
    return lambda: combine(read() for read in readers)


def model_file(fdm):
    """The model's XML file: ``aircraft/MODEL/MODEL.xml`` of the root JSBSim loaded it from."""
    folder = Path(fdm.get_full_aircraft_path())
    return folder / f"{folder.name}.xml"


def pointmass_names(path):
    """The names of a model file's ``<pointmass>`` elements, in the order of JSBSim's indices.

    JSBSim numbers a model's pointmasses in its ``<mass_balance>``'s order (``inertia/pointmass-weight-lbs[i]``);
    a ``<mass_balance file="...">`` is read from that file, in the model's folder, as JSBSim reads it.

    Parameters
    ----------
    path : Path
        The model's XML file (:func:`model_file`).

    Returns
    -------
    tuple of str
        '' for a pointmass without a name.

    Raises
    ------
    InputError
        If the file (or its mass balance's) cannot be read.
    """
    path = Path(path)
    try:
        return _pointmass_names(path, path.stat().st_mtime_ns)
    except (OSError, ET.ParseError) as error:
        raise InputError(f"model file {path} cannot be read: {getattr(error, 'strerror', None) or error}") from None


@functools.lru_cache(maxsize=64)
def _pointmass_names(path, stamp):
    """:func:`pointmass_names` of ``path`` as of its modification time ``stamp`` [ns] (a Monte Carlo's drops
    read one model file: parsed once)."""
    balance = ET.parse(path).getroot().find("mass_balance")
    if balance is None:
        return ()
    included = balance.get("file")
    if included:
        balance = ET.parse(path.parent / (included if included.endswith(".xml") else f"{included}.xml")).getroot()
    return tuple(element.get("name", "") for element in balance.findall("pointmass"))


def canopy_pointmasses(fdm, canopies):
    """Each canopy's pointmasses in the model's mass balance: those named as the canopy is.

    A canopy ``NAME`` (of ``parachutes/NAME/``, or ``parachute``) is packed in the model as the
    ``<pointmass name="NAME">`` elements of its ``<mass_balance>`` (one for a cluster's N canopies, or one
    each), which weigh its ``weight-lbs`` times its ``cluster-count``
    (:meth:`~jsbchute.coupling.parachute.Parachute.release` zeroes them: a released canopy's mass leaves the
    model). A canopy with no pointmass of its name is counted in the model's empty weight, which JSBSim
    cannot change: its mass stays in the model after its release.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded model.
    canopies : list of CanopySystem

    Returns
    -------
    dict of str to tuple of int
        The canopy's name -> the indices of its pointmasses (of :data:`POINTMASS_WEIGHT`); a canopy with none
        is absent.
    """
    names = pointmass_names(model_file(fdm))
    found = {canopy.name: tuple(index for index, name in enumerate(names) if name == canopy.name)
             for canopy in canopies}
    return {name: indices for name, indices in found.items() if indices}


def reaction_blocks(text):
    """The ``<external_reactions>`` elements of a model's XML text, comments left out.

    Returns
    -------
    list of tuple
        ``(line, file)`` of each, in order: its line number and its ``file`` attribute ('' without one).
    """
    # Comments blanked out, their line breaks kept, so that the line numbers stay the file's.
    bare = re.sub(r"<!--.*?-->", lambda comment: "\n" * comment.group().count("\n"), text, flags=re.DOTALL)
    return [(bare.count("\n", 0, block.start()) + 1, block.group(2) or "")
            for block in re.finditer(r"<external_reactions\b([^>]*?\bfile\s*=\s*[\"']([^\"']*)[\"'])?[^>]*>", bare)]


def _merge_reactions(fdm):
    """What to do when the model's file holds several ``<external_reactions>`` blocks ('' if it does not):
    JSBSim reads only the first (FGFDMExec::LoadModel finds one element), so the others are ignored."""
    path = model_file(fdm)
    try:
        blocks = reaction_blocks(path.read_text(errors="replace"))
    except OSError:
        return ""
    if len(blocks) < 2:
        return ""
    (first_line, first_file), others = blocks[0], blocks[1:]
    lines = ", ".join(str(line) for line, _ in others)
    include = next((name for _, name in blocks if "parachute-reactions" in name), REACTIONS_INCLUDE)
    if first_file:
        fix = (f"move the forces of the block{'s' if len(others) > 1 else ''} at line {lines} into the first one "
               "and delete the rest")
    else:
        fix = (f"delete the block at line {lines} and give the first one the file instead, "
               f'<external_reactions file="{include}"> keeping its own forces (JSBSim adds the file\'s to them)')
    return (f"{path} has {len(blocks)} <external_reactions> blocks (lines {first_line}, {lines}) and JSBSim reads only "
            f"the first: {fix}")


def reaction_slots(manager):
    """How many canopy slots the model's reactions file declares (``parachutes/slot-1/`` on).

    Parameters
    ----------
    manager : jsbsim.FGPropertyManager
        A loaded model's property manager.

    Returns
    -------
    int
        0 without the reactions.
    """
    count = 0
    while manager.hasNode(f"{SLOT.format(count + 1)}/inflating"):
        count += 1
    return count


def read_figures(fdm, canopy):
    """A canopy's figures as declared now, each checked against its range.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded model.
    canopy : CanopySystem
        Which canopy.

    Returns
    -------
    CanopyFigures

    Raises
    ------
    InputError
        Naming the canopy's property that is out of range, and what is accepted.
    """
    manager = fdm.get_property_manager()

    def value(leaf, limit, default=None, why=""):
        name = canopy.property(leaf)
        if default is not None and not manager.hasNode(name):
            return default
        number = fdm[name]
        if limit.violated(number):
            raise InputError(f"canopy {canopy.name}: {limit.message(name, number)}{why}")
        return float(number)

    values = {key: value(leaf, FIGURE_LIMITS[leaf]) for key, leaf in FIGURES.items()}
    count = value(CLUSTER_COUNT, FIGURE_LIMITS[CLUSTER_COUNT], default=1)
    if not float(count).is_integer():
        raise InputError(f"canopy {canopy.name}: {canopy.property(CLUSTER_COUNT)} = {count:g} is not a whole number of "
                         f"canopies; accepted: {FIGURE_LIMITS[CLUSTER_COUNT].describe()}, whole")
    count = int(count)
    efficiency = value(CLUSTER_EFFICIENCY, FIGURE_LIMITS[CLUSTER_EFFICIENCY], default=1.0)
    # The stages declared, by number: each needs all three figures, and they run reef1, reef2, ... without a gap.
    declared = sorted({int(number) for number in re.findall(
        rf"^{re.escape(canopy.prefix)}/reef(\d+)/", fdm.query_property_catalog(f"{canopy.prefix}/reef"), re.MULTILINE)})
    if declared and declared != list(range(1, len(declared) + 1)):
        raise InputError(f"canopy {canopy.name}: its reefing stages are {', '.join(f'reef{n}' for n in declared)}; "
                         "stages run reef1, reef2, ... in the order they open, without a gap")
    if len(declared) > MAX_REEF_STAGES:
        raise InputError(f"canopy {canopy.name}: {len(declared)} reefing stages; at most {MAX_REEF_STAGES} are accepted")
    stages = []
    for number in declared:
        stages.append(_reef_stage(canopy, REEF_STAGE.format(number), values, stages[-1] if stages else None,
                                  value, manager))
    ratings = {key: value(leaf, limit) for key, (leaf, limit) in RATINGS.items()
               if manager.hasNode(canopy.property(leaf))}
    low, high = ratings.get("rated_weight_min_lbs", 0.0), ratings.get("rated_weight_max_lbs", math.inf)
    if low > high:
        raise InputError(f"canopy {canopy.name}: its rated weight range {low:g}-{high:g} lb is empty; "
                         f"{canopy.property('rated-weight-min-lbs')} is at most {canopy.property('rated-weight-max-lbs')}")
    swing = {key: value(leaf, limit, default=default) for key, (leaf, limit, default) in SWING_FIGURES.items()}
    _check_trim(canopy, swing)
    return CanopyFigures(values, count, efficiency, tuple(stages), ratings, swing)


def _check_trim(canopy, swing):
    """A trim angle only with, and always with, a normal force that makes the canopy unstable at zero."""
    slope, trim = swing["normal_force_slope"], swing["trim_angle_deg"]
    slope_name, trim_name = canopy.property("normal-force-slope"), canopy.property("trim-angle-deg")
    if trim and trim < MIN_TRIM_ANGLE_DEG:
        raise InputError(f"canopy {canopy.name}: {trim_name} = {trim:g} deg; accepted: 0 (none) or "
                         f"{MIN_TRIM_ANGLE_DEG:g} to 60 deg")
    if trim and slope >= -1.0:
        raise InputError(f"canopy {canopy.name}: {trim_name} = {trim:g} deg with {slope_name} = {slope:g}; a trim "
                         "angle is where a canopy unstable at zero angle of attack (a slope below -1) is stable: "
                         "give a slope below -1, or no trim angle")
    if slope < -1.0 and not trim:
        raise InputError(f"canopy {canopy.name}: {slope_name} = {slope:g} makes the canopy unstable at zero angle of "
                         f"attack; declare {trim_name}, the angle where it is stable (5 to 60 deg)")


def _reef_stage(canopy, stage, values, previous, value, manager):
    """Reefing stage ``stage`` of a canopy of full figures ``values``, after ``previous`` (None for the first),
    each figure read by ``value`` and checked against the stages' order and the reefed canopy's ranges."""
    full = Canopy(values["diameter_ft"], values["cd"], values["max_diameter_ratio"], values["line_length_ft"])
    missing = [canopy.property(f"{stage}/{leaf}") for leaf in REEF_FIGURES.values()
               if not manager.hasNode(canopy.property(f"{stage}/{leaf}"))]
    if missing:
        raise InputError(f"canopy {canopy.name}: reefing stage {stage} lacks {', '.join(missing)}; a stage declares "
                         f"{', '.join(REEF_FIGURES.values())}")
    previous = previous or ReefStage(0.0, 0.0, 0.0)
    full_drag_area = values["cd"] * float(nominal_area(values["diameter_ft"]))
    limits = {
        "drag_area_ft2": Limit(previous.drag_area_ft2, full_drag_area, "ft^2", False, False),
        "max_diameter_ratio": Limit(previous.max_diameter_ratio, values["max_diameter_ratio"], "", False, False),
        "disreef_delay_s": Limit(max(previous.disreef_delay_s, DISREEF_DELAY_LIMIT.low), DISREEF_DELAY_LIMIT.high,
                                 "s", False),
    }
    figures = {key: value(f"{stage}/{leaf}", limits[key], why=REEF_ORDER[key]) for key, leaf in REEF_FIGURES.items()}
    # The stage flies as the canopy of its geometry, whose diameter and C_D must be a canopy's.
    diameter = values["diameter_ft"] * figures["max_diameter_ratio"] / values["max_diameter_ratio"]
    if DIAMETER_LIMIT.violated(diameter):
        raise InputError(
            f"canopy {canopy.name}: {canopy.property(stage + '/max-diameter-ratio')} = "
            f"{figures['max_diameter_ratio']:g} makes the reefed canopy {diameter:.3g} ft across (D_o D_pr / D_pmax); "
            f"accepted: {DIAMETER_LIMIT.describe()}")
    equivalent = reefed_canopy_cd(full, figures["drag_area_ft2"], figures["max_diameter_ratio"])
    if CD_LIMIT.violated(equivalent):
        raise InputError(
            f"canopy {canopy.name}: {canopy.property(stage + '/drag-area-ft2')} = {figures['drag_area_ft2']:g} ft^2 "
            f"through a mouth of {canopy.property(stage + '/max-diameter-ratio')} = "
            f"{figures['max_diameter_ratio']:g} makes a C_D of {float(equivalent):.3g} on the reefed canopy; "
            f"accepted: {CD_LIMIT.describe()} (a smaller drag area or a wider mouth)")
    return ReefStage(**figures)
