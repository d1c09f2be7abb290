"""The payload's momentum lost over the fill: F_max = K m v_s / t_f, t_f the porous fill distance's.

The 76 field drops of Tables I-III are light loads for their canopy (mass
ratio R_m = rho (C_D S)_o^1.5 / m of 0.48 to 3.2): the payload loses most of
its speed while the canopy fills, and the peak force is then set by the
payload's momentum and the time it takes to lose it, not by the dynamic
pressure on the full canopy. In that mass-dominated limit the force on the
payload is its deceleration times its mass, m (-dv/dt), and the mean
deceleration over the fill is about v_s / t_f, so

    F_max = K m v_s / t_f,   m = W / g,

K [-] the ratio of the peak to m v_s / t_f (one constant for a canopy type),
t_f the porous fill distance's filling time (:mod:`.porous`):

    t_f = n D_o / v_s (sigma v_s / v_ref)^p,   v_ref = 300 ft/s.

The law is the light-load end of the opening-load factor methods: Pflanz's
drag-area growth (C_D S)_o T^j with no added mass gives, as A = 2 m /
(rho (C_D S)_o v_s t_f) -> 0, F_max -> C_x X_1 q_s (C_D S)_o with X_1 ~
A^(j/(j+1)), i.e. F_max ~ m v_s / t_f times A^(-1/(j+1)), which tends to
m v_s / t_f for a drag area that grows late (large j). The drops' own
opening-shock factor C_k = F_max / (q_s (C_D S)_o) falls as R_m^-0.88 (least
squares in log over the 76 drops), near the 1 / R_m of F_max ~ m v_s^2 / D_o,
a momentum law at a fill distance fixed by the canopy. It cannot hold for
heavy loads (small R_m), whose peak tends to the infinite-mass opening force C_x q_s (C_D S)_o: the law is
capped there,

    F_max = min(K m v_s / t_f, C_x q_s (C_D S)_o),

C_x = 1.7 (:data:`~jsbchute.opening.pflanz.PFLANZ_FORCE_COEFFICIENT`, assumed
from Knacke's range for solid flat canopies). The cap never binds on the
field drops (their K m v_s / t_f is at most 0.72 q_s (C_D S)_o).

Notes
-----
K is not published: :data:`MOMENTUM_FORCE_CONSTANT` is the geometric-mean
fit of the 76 drops' peak forces at the porous law's t_f (n and p fitted on
the filling times, :data:`~jsbchute.opening.porous.POROUS_FILL_CONSTANT`,
:data:`~jsbchute.opening.porous.POROUS_FLOW_EXPONENT`), and ``jsbchute
validate`` refits n and p (on the filling times) and K (on the forces)
without the held-out drops when it scores the model out of sample. Its
median force error is 13.4 % in sample, 14.1 % leaving one weight x
altitude group out and 18.7 % leaving one weight out (pressure-porosity,
the best before: 16.9, 17.0 and 17.4 %), its filling time porous-distance's
(7.8, 8.0 and 8.4 %). The force target of issue 18 (14 % out of sample) is
thus not quite met, and the law was chosen among about a dozen forms scored
on the same drops: choosing the form by an inner leave-one-group-out inside
each outer fold gives 16.1 %, the honest figure for that choice. The
field drops' own floor is about 14.3 % (:mod:`jsbchute.studies.floor`).

The peak time is eqn 13's at this t_f. It is a peak-load method, as Pflanz's is: it flies no drop. A
drop would fly some drag-area schedule, whose flown peak is that schedule's dynamics, not this law's
(the porous-distance schedule at the same t_f gives the G-12/A-22 at 700-2,200 lb, released level 1,500 ft
above the drop zone at 130 kt with a 15 ft static line, flown peaks of 4,851-11,354 lb against this law's
1,932-8,394 lb at the same snatch conditions, measured), and a drop's summary would then carry a peak
other than the model's own. It predicts the peak of an opening at given snatch conditions
(``jsbchute opening``, the batch); every G-12 load lies outside the field drops' R_m (extrapolated).

References
----------
.. [1] H. G. Heinrich, "A linearised theory of parachute opening dynamics",
   The Aeronautical Journal, vol. 76, December 1972, eqns 11-13, Tables I-III.
.. [2] T. W. Knacke, "Parachute Recovery Systems Design Manual", NWC TP 6575,
   1992, section 5.5 (the Pflanz method, C_x and the fill constant).
"""

import numpy as np

from ..errors import Limit
from ..physics.atmosphere import SEA_LEVEL_DENSITY, STANDARD_GRAVITY
from .distance import theory_peak_force
from .model import FILLING_TIME_LIMIT, PeakLoadMethod
from .pflanz import PFLANZ_FORCE_COEFFICIENT
from .porous import POROUS_FILL_CONSTANT, POROUS_FLOW_EXPONENT, PorousDistanceModel, porous_filling_time

#: K of F_max = K m v_s / t_f, fitted on the 76 field drops [-] (see the module's notes).
MOMENTUM_FORCE_CONSTANT = 1.51
#: Accepted K [-]: a tenth of the momentum rate to five times it.
FORCE_CONSTANT_LIMIT = Limit(0.1, 5.0)


def momentum_peak_force(weight_lb, velocity_fps, filling_time_s, sigma, drag_area_ft2,
                        force_constant=MOMENTUM_FORCE_CONSTANT):
    """F_max = min(K m v_s / t_f, C_x q_s (C_D S)_o) [lb].

    Parameters
    ----------
    weight_lb : array_like
        Suspended weight W [lb] (m = W / g).
    velocity_fps : array_like
        Snatch velocity v_s [ft/s].
    filling_time_s : array_like
        t_f [s], within :data:`~jsbchute.opening.model.FILLING_TIME_LIMIT`.
    sigma : array_like
        Density ratio [-].
    drag_area_ft2 : array_like
        (C_D S)_o of the full canopy [ft^2].
    force_constant : float
        K [-], 0.1 to 5.

    Returns
    -------
    numpy.ndarray

    Examples
    --------
    200 lb at 250 ft/s filling in 0.805 s (the porous law's t_f at 13,000 ft):
    1.51 (200 / 32.174) 250 / 0.805 = 2,915 lb, far below the cap C_x q_s (C_D S)_o:

    >>> round(float(momentum_peak_force(200.0, 250.0, 0.805, 0.6715, 461.8)))
    2915
    """
    K = float(FORCE_CONSTANT_LIMIT.check("force_constant", force_constant))
    t_f = FILLING_TIME_LIMIT.check("filling_time_s", filling_time_s)
    v = np.asarray(velocity_fps, dtype=float)
    momentum_rate = K * np.asarray(weight_lb, dtype=float) / STANDARD_GRAVITY * v / t_f
    infinite_mass = PFLANZ_FORCE_COEFFICIENT * 0.5 * SEA_LEVEL_DENSITY * np.asarray(sigma) * v**2 * drag_area_ft2
    return np.minimum(momentum_rate, infinite_mass)


class MomentumModel(PeakLoadMethod, PorousDistanceModel):
    """F_max = min(K m v_s / t_f, C_x q_s (C_D S)_o), t_f the porous fill distance's; gives no trajectory."""

    name = "momentum"
    description = ("peak K m v_s/t_f (the payload's momentum over the fill), t_f = porous-distance's "
                   "(a peak-load method: flies no drop)")
    options = ("fill_constant", "flow_exponent", "force_constant")
    gives_peak_time = False

    def solve(self, conditions, *, fill_constant=POROUS_FILL_CONSTANT, flow_exponent=POROUS_FLOW_EXPONENT,
              force_constant=MOMENTUM_FORCE_CONSTANT):
        """t_f [s] and the peak force [lb] at ``conditions``; no peak time (NaN: the law gives none, and eqn
        13's would be another model's)."""
        c = conditions
        t_f = porous_filling_time(c.canopy.diameter_ft, c.velocity_fps, c.sigma, fill_constant, flow_exponent)
        out = theory_peak_force(c, t_f)
        out["peak_force_lbs"] = momentum_peak_force(c.weight_lb, c.velocity_fps, t_f, c.sigma,
                                                    c.canopy.drag_area_ft2, force_constant)
        out["peak_time_s"] = np.full_like(np.asarray(out["peak_force_lbs"], dtype=float), np.nan)
        return out
