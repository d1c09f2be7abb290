"""jsbchute: parachute opening dynamics (Heinrich 1972) for JSBSim trajectories."""

from .atmosphere import density_ratio
from .canopy import Canopy
from .drop import Drop, DropError, DropResult
from .drop_output import write_outputs
from .errors import InputError
from .opening import (
    OpeningHistory,
    OpeningSolution,
    drag_parameter,
    filling_distance,
    filling_time,
    filling_time_from_distance,
    mass_parameter,
    opening_force,
    solve_opening,
    velocity_ratio,
)
from .porosity import TableIVPorosity, TableVPorosity

__all__ = [
    "Canopy",
    "Drop",
    "DropError",
    "DropResult",
    "InputError",
    "OpeningHistory",
    "OpeningSolution",
    "TableIVPorosity",
    "TableVPorosity",
    "density_ratio",
    "drag_parameter",
    "filling_distance",
    "filling_time",
    "filling_time_from_distance",
    "mass_parameter",
    "opening_force",
    "solve_opening",
    "velocity_ratio",
    "write_outputs",
]
