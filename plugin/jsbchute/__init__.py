"""jsbchute: parachute opening dynamics (Heinrich 1972) for JSBSim trajectories.

The public names are imported when first used (PEP 562), so that ``import
jsbchute``, and code that uses only part of the package (such as
``jsbchute.opening.batch``), does not load JSBSim and the rest.
"""

import importlib

#: Each public name, by the module that defines it.
_PUBLIC = {
    "Drop": "coupling.drop", "DropResult": "coupling.drop", "DropSummary": "coupling.drop", "Status": "coupling.drop",
    "DropError": "errors", "InputError": "errors",
    "MODELS": "opening", "OpeningHistory": "opening", "OpeningSolution": "opening", "get_model": "opening",
    "solve_opening": "opening",
    "drag_parameter": "opening.closed", "filling_distance": "opening.closed", "filling_time": "opening.closed",
    "filling_time_from_distance": "opening.closed", "mass_parameter": "opening.closed",
    "opening_force": "opening.closed", "velocity_ratio": "opening.closed",
    "write_outputs": "output.tables",
    "density_ratio": "physics.atmosphere",
    "Canopy": "physics.canopy",
    "TableIVPorosity": "physics.porosity", "TableVPorosity": "physics.porosity",
}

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


def __getattr__(name):
    """A public name, imported from its module at first use; ``__version__``, the installed version."""
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version

        try:
            value = version("jsbchute")
        except PackageNotFoundError:  # run from a source tree that was never installed
            value = "0+unknown"
    elif name in _PUBLIC:
        value = getattr(importlib.import_module(f"{__name__}.{_PUBLIC[name]}"), name)
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__) | {"__version__"})
