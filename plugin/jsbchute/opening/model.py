"""What every opening model shares: the checked snatch conditions and the model interface.

A model solves openings at :class:`OpeningConditions` (one flat batch of
cases), gives the history of a solution, and gives its inflation schedule
(:class:`~jsbchute.opening.schedule.InflationSchedule`) for a trajectory.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..errors import InputError, Limit
from ..physics import porosity as porosity_module
from ..physics.atmosphere import check_density_ratio, density_ratio
from ..physics.canopy import Canopy
from .schedule import InflationSchedule

#: Suspended weight under one canopy [lb]: from a 1 lb sonde or small store to past
#: the heaviest loads one canopy has carried (the Space Shuttle's boosters came down
#: on three 136 ft mains, over 50,000 lb each; heavy-drop platforms ride on clusters).
WEIGHT_LIMIT = Limit(1.0, 100000.0, "lb")
#: Snatch velocity [ft/s]. The theory is incompressible: the paper tests it at
#: 170-500 ft/s. Compressibility starts to matter above about Mach 0.3 (335 ft/s at
#: sea level, 290 ft/s above 36,000 ft, where the stagnation density differs from the
#: free stream's by 4.6 %; by 13 % at Mach 0.5), and results beyond are extrapolations.
#: 800 ft/s still takes a store retarder deployed at 600 ft/s and keeps every opening
#: subsonic, below Mach 0.83 even where sound is slowest in the accepted atmosphere
#: (968 ft/s). At the other end the theory leaves gravity out, which is wrong near a
#: loaded canopy's rate of descent (15-30 ft/s): 10 ft/s is the lowest accepted.
VELOCITY_LIMIT = Limit(10.0, 800.0, "ft/s")
#: A filling time given rather than predicted (a ramp's, or one the numerical model
#: follows) [s]: from an opening all but instant, 1 ms, to ten minutes, far past any
#: canopy's (the largest fill in seconds, their reefed stages in tens of seconds).
FILLING_TIME_LIMIT = Limit(0.001, 600.0, "s")


@dataclass(frozen=True)
class OpeningConditions:
    """Checked snatch conditions of a batch of openings, flattened to 1-D.

    Attributes
    ----------
    weight_lb : numpy.ndarray
        Suspended weight W [lb].
    velocity_fps : numpy.ndarray
        Snatch velocity v_o [ft/s].
    sigma : numpy.ndarray
        Density ratio [-].
    porosity : numpy.ndarray
        Effective porosity c [-] at these conditions.
    canopy : Canopy
        The canopy, each field a 1-D array of the same length.
    shape : tuple
        The broadcast shape of the inputs, to which results are reshaped.
    """

    weight_lb: np.ndarray
    velocity_fps: np.ndarray
    sigma: np.ndarray
    porosity: np.ndarray
    canopy: Canopy
    shape: tuple

    @classmethod
    def from_inputs(cls, weight_lb, velocity_fps, canopy, porosity, sigma=None, altitude_ft=None):
        """Check and broadcast the inputs of :func:`~jsbchute.opening.solve_opening`.

        Parameters
        ----------
        weight_lb : array_like
            Suspended weight [lb], 1 to 100,000 (:data:`WEIGHT_LIMIT`).
        velocity_fps : array_like
            Snatch velocity [ft/s], 10 to 800 (:data:`VELOCITY_LIMIT`; the theory is
            incompressible, tested by the paper at 170-500 ft/s).
        canopy : Canopy
            May hold arrays.
        porosity : array_like or callable
            c [-], or ``c(sigma, velocity_fps)``, evaluated at the snatch conditions.
        sigma : array_like, optional
            Density ratio [-]; give this or ``altitude_ft``.
        altitude_ft : array_like, optional
            Altitude [ft], converted with the 1976 standard atmosphere.

        Returns
        -------
        OpeningConditions
        """
        if (sigma is None) == (altitude_ft is None):
            raise InputError("give exactly one of sigma and altitude_ft")
        weight = WEIGHT_LIMIT.check("weight_lb", weight_lb)
        velocity = VELOCITY_LIMIT.check("velocity_fps", velocity_fps)
        sigma = density_ratio(altitude_ft) if sigma is None else check_density_ratio(sigma)
        c = porosity_module.evaluate(porosity, sigma, velocity)
        fields = tuple(getattr(canopy, name) for name in _CANOPY_FIELDS)
        shapes = {x.shape for x in (weight, velocity, sigma, c)} | {np.shape(f) for f in fields}
        # Most often every input has one shape (one case): np.broadcast_shapes would cost some 3 us.
        shape = next(iter(shapes)) if len(shapes) == 1 else np.broadcast_shapes(*shapes)
        weight, velocity, sigma, c = (_flat(x, shape) for x in (weight, velocity, sigma, c))
        return cls(weight, velocity, sigma, c, _flat_canopy(canopy, fields, shape), shape)


def _flat_canopy(canopy, fields, shape):
    """``canopy`` with its ``fields`` (the values of :data:`_CANOPY_FIELDS`) broadcast to ``shape`` and
    flattened.

    A :class:`Canopy` checked its fields when it was made: its copy is not checked again (that would be
    a third of a solve's input handling); anything else that has the fields is made a Canopy, checked.
    """
    flat = [_flat(x, shape) for x in fields]
    if type(canopy) is not Canopy:
        return Canopy(*flat)
    copy = object.__new__(Canopy)
    for name, value in zip(_CANOPY_FIELDS, flat):
        object.__setattr__(copy, name, value)
    return copy


#: The fields of a :class:`Canopy`, in the order of its arguments.
_CANOPY_FIELDS = tuple(field.name for field in dataclasses.fields(Canopy))


def _flat(array, shape):
    """``array`` broadcast to ``shape`` and flattened, read-only as :func:`numpy.broadcast_to` makes it.

    An array of that shape already is only flattened: broadcast_to costs some 2 us, most of a solve's
    input handling, and the inputs are most often of one shape (one case).
    """
    if np.shape(array) != shape:
        return np.broadcast_to(array, shape).ravel()
    flat = np.asarray(array).reshape(-1)
    flat.flags.writeable = False
    return flat


class OpeningModel:
    """The interface of an opening model; subclasses register under :attr:`name`.

    A model's :meth:`solve` returns 1-D arrays of ``filling_time_s`` (NaN where
    the canopy cannot fill), ``peak_force_lbs`` and ``peak_time_s``, and
    optionally ``nodes``, an :class:`~jsbchute.opening.results.OpeningHistory`
    that its :meth:`history` reads back.
    """

    #: The name the registry knows the model by.
    name = ""
    #: One line for listings and help texts.
    description = ""
    #: Keyword options :meth:`solve` accepts.
    options = ()
    #: Whether :meth:`solve` gives the peak's time (a peak-load method may not: NaN).
    gives_peak_time = True
    #: Whether the model predicts the filling time (the theories) or is given it (the baselines).
    predicts_filling_time = True
    #: Whether the model gives an inflation schedule a drop can fly (a peak-load method does not).
    flies_drops = True

    def check_options(self, options):
        """Raise :class:`InputError` for an option this model does not take."""
        unknown = sorted(set(options) - set(self.options))
        if unknown:
            accepted = ", ".join(self.options) or "none"
            raise InputError(f"options {unknown} do not apply to the {self.name} model; it takes: {accepted}")

    def solve(self, conditions, **options):
        """Filling time and peak force at ``conditions`` (an :class:`OpeningConditions`); see the class."""
        raise NotImplementedError

    def history(self, solution, T):
        """The :class:`~jsbchute.opening.results.OpeningHistory` of ``solution`` at times ``T`` [-]."""
        raise NotImplementedError

    def schedule(self, canopy, filling_time_s, start_area_fraction=0.0, end_area_fraction=1.0,
                 start_drag_area_ft2=0.0):
        """The inflation schedule of ``canopy`` filling in ``filling_time_s`` [s].

        The theories grow the drag area linearly in T with the air masses of
        eqns 8 and 9.

        Parameters
        ----------
        canopy : Canopy
            The canopy that opens (for a reefed stage, the reefed canopy).
        filling_time_s : float or numpy.ndarray
            Its filling time [s].
        start_area_fraction, end_area_fraction : float
            Projected-area fraction of the full canopy at snatch and at the
            end of the stage [-] (see :class:`InflationSchedule`).
        start_drag_area_ft2 : float
            Drag area at snatch [ft^2] (the reefed one for a disreef).

        Returns
        -------
        InflationSchedule
        """
        return InflationSchedule(canopy.drag_area_ft2, canopy.diameter_ft, filling_time_s,
                                 start_area_fraction=start_area_fraction, end_area_fraction=end_area_fraction,
                                 start_drag_area_ft2=start_drag_area_ft2)

    def __repr__(self):
        return f"<opening model {self.name!r}: {self.description}>"


class PeakLoadMethod:
    """What a peak-load method is (a mix-in before its :class:`OpeningModel`): it predicts the filling time and
    the peak force at snatch conditions, but gives no history and flies no drop."""

    flies_drops = False

    def history(self, solution, T):
        """Refused: the method gives the peak, not a history."""
        raise InputError(f"the {self.name} model gives the peak force only, no history; use a model that flies "
                         "drops for one (jsbchute.opening.THEORIES)")

    def schedule(self, canopy, filling_time_s, *args, **kwargs):
        """Refused: a peak-load method cannot fly a drop."""
        raise InputError(f"the {self.name} model gives the peak force only and cannot fly a drop; use a model that "
                         "flies drops (jsbchute.opening.THEORIES)")
