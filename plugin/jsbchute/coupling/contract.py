"""The property contract between a JSBSim model's parachute system and jsbchute.

A parachute system (``systems/parachute-flat28.xml`` is one) declares the canopy's
figures and a deployment command; ``systems/parachute-reactions.xml`` applies the
forces from the inflation schedule that jsbchute writes. These are the names of
both, in JSBSim's way: a path in the property tree with the unit as a suffix.
"""

from ..errors import DropError

#: Canopy properties every parachute model must declare.
CANOPY_PROPERTIES = {
    "diameter_ft": "parachute/diameter-ft",
    "cd": "parachute/cd",
    "max_diameter_ratio": "parachute/max-diameter-ratio",
    "line_length_ft": "parachute/line-length-ft",
    "porosity": "parachute/porosity",
    "weight_lbs": "parachute/weight-lbs",
}
DEPLOY_COMMAND = "parachute/deploy-cmd"
AIRCRAFT_DISTANCE = "parachute/aircraft-distance-ft"
DRAG_AREA = "parachute/drag-area-ft2"
AIR_MASS = "parachute/air-mass-slugs"
AIR_MASS_RATE = "parachute/air-mass-rate-slugs_sec"
#: The parachute's external forces, in the order of systems/parachute-reactions.xml
#: (JSBSim sums them in that order). Drag and mass act in JSBSim's WIND frame with
#: the fixed direction (-1, 0, 0); the normal force in the LOCAL frame with the
#: direction (x, y, z) that jsbchute writes.
DRAG_FORCE = "external_reactions/parachute-drag"
MASS_FORCE = "external_reactions/parachute-mass"
NORMAL_FORCE = "external_reactions/parachute-normal"
#: Under each force: its magnitude as JSBSim last evaluated it [lb] (the function's
#: ``copyto``; JSBSim itself publishes no per-force value).
MAGNITUDE = "magnitude-lbs"


def read_canopy(fdm, source):
    """The canopy figures a parachute system declares, by :data:`CANOPY_PROPERTIES` key.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded model.
    source : str or Path
        The run script, named in the message when a property is missing.

    Returns
    -------
    dict
        diameter_ft [ft], cd [-], max_diameter_ratio [-], line_length_ft [ft], porosity [-], weight_lbs [lb].

    Raises
    ------
    DropError
        When the model lacks a property of the contract.
    """
    missing = [name for name in CANOPY_PROPERTIES.values() if not fdm.get_property_manager().hasNode(name)]
    forces = [f"{force}/{MAGNITUDE}" for force in (DRAG_FORCE, MASS_FORCE, NORMAL_FORCE)]
    for name in (DEPLOY_COMMAND, AIRCRAFT_DISTANCE, DRAG_AREA, AIR_MASS, AIR_MASS_RATE, NORMAL_FORCE + "/x", *forces):
        if not fdm.get_property_manager().hasNode(name):
            missing.append(name)
    if missing:
        raise DropError(
            f"{source}: the model lacks the parachute propert{'y' if len(missing) == 1 else 'ies'} "
            f"{', '.join(missing)}; include systems/parachute-flat28.xml (or a copy with your canopy's figures) "
            "and the external reactions of systems/parachute-reactions.xml"
        )
    return {key: fdm[name] for key, name in CANOPY_PROPERTIES.items()}
