"""The air written to JSBSim: a wind profile and a measured atmosphere (a sounding's temperature and pressure).

A wind profile (:class:`Air`) is written every :data:`WIND_UPDATE_FT` of descent (at least every
:data:`WIND_INTERVAL_S`, at most every :data:`COARSE_INTERVAL_S`, or in the fitted policy's stretches on its
history rows, every row or a whole fraction of its interval; every :data:`WIND_INTERVAL_S` with
``fixed_step``): the wind where the load is and the profile's gradient to where it will be at the next
write, which JSBSim follows at every step (the reactions file's wind functions).

A measured atmosphere
---------------------
JSBSim 1.3.3 flies through its 1976 standard atmosphere, which it lets be
shifted by two writable properties: ``atmosphere/delta-T``, a temperature bias
[degR] added at every altitude (the pressure profile is recomputed with the
biased temperatures), and ``atmosphere/P-sl-psf``, the sea-level pressure
[psf], which scales the pressure at every altitude. Both take effect at the
next step. Writing, at the load's present altitude h,

* ``delta-T`` += T_sounding(h) - T_JSBSim(h) (the bias is additive, so this is exact), and
* ``P-sl-psf`` *= P_sounding(h) / P_JSBSim(h) (the pressure is proportional to it),

gives JSBSim the sounding's temperature and pressure at h, hence its density
P / (R T). The ratio the pressure is scaled by is measured at the bias before
the write, which the new bias shifts slightly; written again every tenth of a
second as the load descends, each write corrects the last one's residue.
Between writes JSBSim's own lapse rates carry the air on.

Writing a bias also changes JSBSim's sea-level density
(``atmosphere/rho-sl-slugs_ft3``): the density ratio the opening model takes
must be taken over the standard sea-level density, not over that.
"""

import math

from .parachute import TIME_TOLERANCE_S

#: The wind is written at least this often [s], and every this many feet of descent [ft] (at most every
#: COARSE_INTERVAL_S, the coarse history's interval, or on the fitted policy's rows). JSBSim follows the
#: profile's secant between writes, exact within a segment of the profile; the distance bounds the secant's
#: error across a profile's point and how far JSBSim's lapse rates carry a measured air (a G-12 descending
#: at 28 ft/s is written every 1 s row).
WIND_INTERVAL_S = 0.1
WIND_UPDATE_FT = 30.0
COARSE_INTERVAL_S = 0.5
#: Writes (each followed by a re-initialisation) that put the release state in the sounding's air:
#: the first takes the bias from 0 to the sounding's, the next ones remove what the bias did to the pressure.
RELEASE_WRITES = 3


def write_air(fdm, temperature_R, pressure_psf):
    """Set JSBSim's atmosphere so that its temperature and pressure at the present altitude are those given.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded, initialised JSBSim.
    temperature_R : float
        The air's temperature at the present altitude [degR].
    pressure_psf : float
        The air's pressure at the present altitude [psf].

    Returns
    -------
    None
        ``atmosphere/delta-T`` and ``atmosphere/P-sl-psf`` are written; they take effect at the next step.
    """
    fdm["atmosphere/delta-T"] = fdm["atmosphere/delta-T"] + temperature_R - fdm["atmosphere/T-R"]
    fdm["atmosphere/P-sl-psf"] = fdm["atmosphere/P-sl-psf"] * pressure_psf / fdm["atmosphere/P-psf"]


def release_air(fdm, air):
    """Put an initialised JSBSim's release state in a measured air before its first step.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded JSBSim on which ``run_ic`` has been called.
    air : callable
        ``air(altitude_ft) -> (temperature_R, pressure_psf)`` [ft], [degR], [psf].

    Returns
    -------
    None
        The atmosphere is written and the initial conditions re-run
        (:data:`RELEASE_WRITES` times), so that the release's density is the air's.
    """
    for _ in range(RELEASE_WRITES):
        write_air(fdm, *air(fdm["position/h-sl-ft"]))
        fdm.run_ic()


class Air:
    """The wind profile and the measured air, written to JSBSim as the load descends.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded, initialised model.
    probe : Probe
        Its property access (:class:`~jsbchute.coupling.probe.Probe`).
    wind : callable or None
        ``wind(altitude_ft) -> (north_fps, east_fps)`` [ft], [ft/s].
    air : callable or None
        ``air(altitude_ft) -> (temperature_R, pressure_psf)`` [ft], [degR], [psf].
    fixed_step : bool
        Write every :data:`WIND_INTERVAL_S` (the reference for accuracy) rather than every
        :data:`WIND_UPDATE_FT` of descent.
    """

    def __init__(self, fdm, probe, wind, air, fixed_step):
        self.fdm, self.probe, self.wind, self.air, self.fixed_step = fdm, probe, wind, air, fixed_step
        #: Whether anything is written (a wind profile or a measured air).
        self.follows = wind is not None or air is not None
        #: When the next write is due [s].
        self.next_s = probe.read.time()

    def due(self, now, at_row=False):
        """Whether a write is due at ``now`` [s]: its time has come, or ``at_row`` (a history row of the fitted
        policy, on which the writes fall but with ``fixed_step``)."""
        return self.follows and (now >= self.next_s - TIME_TOLERANCE_S or (at_row and not self.fixed_step))

    def write(self, now, row_interval_s=None):
        """The wind profile's wind and the measured air at ``now`` [s], for the time until the next write.

        The wind where the load is and the profile's secant to where it will be at the next
        write, which JSBSim follows at every step (with a reactions file of before that, the wind
        halfway, held), the air where the load is (JSBSim carries it on with its lapse rates).
        With ``row_interval_s`` [s] (the fitted policy's, writing on its rows) the next write is a whole
        fraction of it away, so that it falls on a row and ends no stretch of steps of its own.
        """
        read = self.probe.read
        interval = WIND_INTERVAL_S
        if not self.fixed_step:
            wanted = max(WIND_INTERVAL_S, WIND_UPDATE_FT / max(abs(read.v_down()), 1.0))
            interval = (min(COARSE_INTERVAL_S, wanted) if row_interval_s is None
                        else row_interval_s / math.ceil(row_interval_s / wanted - TIME_TOLERANCE_S))
        altitude = read.altitude()
        if self.wind is not None:
            self._write_wind(altitude, interval)
        if self.air is not None:
            # JSBSim carries the air on with its own lapse rates from where it is set: at the load.
            write_air(self.fdm, *self.air(altitude))
        self.next_s = now + interval

    def _write_wind(self, altitude, interval):
        read, write, profile = self.probe.read, self.probe.write, self.probe.wind_profile
        if profile is None:
            # A reactions file of before the profile's following: the wind halfway, held.
            north, east = self.wind(altitude - 0.5 * interval * read.v_down())
            write.wind_north(north)
            write.wind_east(east)
            return
        # JSBSim follows the profile's secant to the altitude of the next write from here on.
        coming = altitude - interval * read.v_down()
        now_north, now_east = self.wind(altitude)
        north, east = self.wind(coming) if abs(coming - altitude) > 1e-6 else (now_north, now_east)
        rise = coming - altitude if abs(coming - altitude) > 1e-6 else 1.0
        write.wind_north(now_north)
        write.wind_east(now_east)
        for set_value, value in zip(profile, (altitude, now_north, (north - now_north) / rise, now_east,
                                              (east - now_east) / rise, 1.0)):
            set_value(value)
