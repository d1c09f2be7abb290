"""The results of an opening model: the solution of a batch of openings and their histories."""

from dataclasses import dataclass, field

import numpy as np

from ..errors import Limit
from ..physics.canopy import Canopy

#: Dimensionless time t / t_f from snatch to full inflation.
T_LIMIT = Limit(0.0, 1.0)


@dataclass
class OpeningHistory:
    """Time histories of one or many openings; arrays end in the time axis.

    Attributes
    ----------
    T : numpy.ndarray
        Dimensionless time t / t_f [-].
    time_s : numpy.ndarray
        Time from snatch [s].
    velocity_fps : numpy.ndarray
        System velocity v [ft/s].
    force_lbs : numpy.ndarray
        Force on the payload F [lb].
    drag_lbs, mass_rate_lbs, inertia_lbs : numpy.ndarray
        The terms of eqn 1 (Fig. 1): canopy drag 1/2 rho C_D S v^2, the
        mass-rate term (dm_i/dt + dm_a/dt) v and the inertia term
        (m_p + m_i + m_a) dv/dt (negative while the system decelerates).
        With gravity, ``weight_lbs`` is the canopy's weight along the path,
        taken from the sum; without it, it is zero.
    """

    T: np.ndarray
    time_s: np.ndarray
    velocity_fps: np.ndarray
    force_lbs: np.ndarray
    drag_lbs: np.ndarray
    mass_rate_lbs: np.ndarray
    inertia_lbs: np.ndarray
    weight_lbs: np.ndarray


@dataclass
class OpeningSolution:
    """Result of :func:`solve_opening`; every array has the broadcast input shape.

    Attributes
    ----------
    solver : str
        The name of the opening model that solved it (see :data:`jsbchute.opening.MODELS`).
    fills : numpy.ndarray of bool
        False where eqn 12 has no root: the canopy cannot fill.
    filling_time_s : numpy.ndarray
        t_f [s].
    A, B : numpy.ndarray
        Parameters of eqn 11 [-] and [s/ft] (B from the closed solution's
        definition, at this solver's t_f).
    peak_force_lbs, peak_time_s : numpy.ndarray
        Maximum force on the payload [lb] and its time after snatch [s].
    opening_force_coefficient : numpy.ndarray
        F_max / (q_s (C_D S)_max) [-].
    filling_distance_ft : numpy.ndarray
        v_o t_f, eqn 14 [ft].
    weight_lb, velocity_fps, sigma, porosity : numpy.ndarray
        The inputs, broadcast.
    canopy : Canopy
        The canopy, as given.
    model : OpeningModel
        The model that solved it, which computes its :meth:`history`.
    nodes : OpeningHistory or None
        The history at the model's own integration nodes, where it has them.
    """

    solver: str
    fills: np.ndarray
    filling_time_s: np.ndarray
    A: np.ndarray
    B: np.ndarray
    peak_force_lbs: np.ndarray
    peak_time_s: np.ndarray
    opening_force_coefficient: np.ndarray
    filling_distance_ft: np.ndarray
    weight_lb: np.ndarray
    velocity_fps: np.ndarray
    sigma: np.ndarray
    porosity: np.ndarray
    canopy: Canopy
    model: object = field(repr=False)
    nodes: OpeningHistory | None = field(repr=False, default=None)

    def history(self, T=None):
        """Opening histories at dimensionless times ``T`` (default 201 points).

        Returns an :class:`OpeningHistory` whose arrays have the solution's
        shape followed by the length of ``T``. Cases that do not fill are NaN.
        """
        T = np.linspace(0.0, 1.0, 201) if T is None else T_LIMIT.check("T", T)
        return self.model.history(self, T)
