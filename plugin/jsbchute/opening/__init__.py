"""Opening models behind one interface, and a registry of them by name.

Every model solves an opening at given snatch conditions and gives its
inflation schedule (:class:`~jsbchute.opening.schedule.InflationSchedule`):
the drop, the studies and the command line ask the model by name
(:func:`get_model`) and never re-derive either.
"""

from .closed import solve_opening
from .schedule import InflationSchedule


class _Model:
    def __init__(self, name, description):
        self.name = name
        self.description = description

    def schedule(self, canopy, filling_time_s):
        """The inflation schedule of ``canopy`` opening in ``filling_time_s``."""
        return InflationSchedule(canopy.drag_area_ft2, canopy.diameter_ft, filling_time_s)


MODELS = {
    "closed": _Model("closed", "the paper's eqns 10-13 with its curve fits"),
    "numerical": _Model("numerical", "eqns 1 and 3 integrated directly"),
}


def get_model(name):
    """The opening model registered as ``name``."""
    from ..errors import InputError

    if name not in MODELS:
        raise InputError(f"opening model {name!r} is not known; accepted: {', '.join(MODELS)}")
    return MODELS[name]


__all__ = ["MODELS", "InflationSchedule", "get_model", "solve_opening"]
