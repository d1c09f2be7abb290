"""jsbchute: parachute opening dynamics (Heinrich 1972) for JSBSim trajectories."""

from .coupling.drop import Drop, DropResult, DropSummary, Status
from .errors import DropError, InputError
from .opening import MODELS, OpeningHistory, OpeningSolution, get_model, solve_opening
from .opening.closed import (
    drag_parameter,
    filling_distance,
    filling_time,
    filling_time_from_distance,
    mass_parameter,
    opening_force,
    velocity_ratio,
)
from .output.tables import write_outputs
from .physics.atmosphere import density_ratio
from .physics.canopy import Canopy
from .physics.porosity import TableIVPorosity, TableVPorosity

__all__ = [
    "MODELS",
    "Canopy",
    "Drop",
    "DropError",
    "DropResult",
    "DropSummary",
    "InputError",
    "OpeningHistory",
    "OpeningSolution",
    "Status",
    "TableIVPorosity",
    "TableVPorosity",
    "density_ratio",
    "drag_parameter",
    "filling_distance",
    "filling_time",
    "filling_time_from_distance",
    "get_model",
    "mass_parameter",
    "opening_force",
    "solve_opening",
    "velocity_ratio",
    "write_outputs",
]
