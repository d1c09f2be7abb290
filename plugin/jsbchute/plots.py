"""Plots of drops, apart from the physics (matplotlib, no display needed)."""

import numpy as np


def plot_drop(result):
    """Altitude, airspeed, the opening force and the ground track of one drop.

    Returns a matplotlib Figure.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    h, s = result.history, result.summary
    t = h["time_s"]
    figure, axes = plt.subplots(2, 2, figsize=(11, 7.5), constrained_layout=True)
    title = f"{s['weight_lb']:.0f} lb under a {s['canopy']['diameter_ft']:.0f} ft canopy: {s['status']}"
    figure.suptitle(title)

    altitude, speed, force, track = axes.ravel()
    altitude.plot(t, h["altitude_ft"], color="tab:blue")
    altitude.set(xlabel="time after release [s]", ylabel="altitude [ft]", title="Altitude")
    speed.plot(t, h["airspeed_fps"], color="tab:green")
    speed.set(xlabel="time after release [s]", ylabel="airspeed [ft/s]", title="Airspeed")
    for axis in (altitude, speed):
        if s.get("snatch_time_s") is not None:
            axis.axvline(s["snatch_time_s"], color="grey", lw=0.8, ls="--", label="snatch")
        axis.grid(alpha=0.3)
    speed.legend(loc="upper right")

    opening = np.isin(h["phase"], ["deploying", "inflating"])
    if opening.any():
        start = t[opening][0]
        end = start + 3.0 * max(s.get("filling_time_s") or 1.0, 0.2)
        window = (t >= start - 0.2) & (t <= end)
        force.plot(t[window], h["parachute_force_lbs"][window], color="tab:red")
        if s.get("peak_force_lbs"):
            force.plot([s["peak_time_s"]], [s["peak_force_lbs"]], "o", color="black")
            force.annotate(f"peak {s['peak_force_lbs']:.0f} lb ({s['peak_load_factor_g']:.1f} g)",
                           (s["peak_time_s"], s["peak_force_lbs"]), textcoords="offset points",
                           xytext=(10, -4), va="top")
        if s.get("filling_time_s"):
            force.axvspan(s["snatch_time_s"], s["snatch_time_s"] + s["filling_time_s"], color="tab:red",
                          alpha=0.08, label=f"filling, t_f = {s['filling_time_s']:.2f} s")
            force.legend(loc="upper right")
    force.set(xlabel="time after release [s]", ylabel="force on the payload [lb]", title="Opening force")
    force.grid(alpha=0.3)

    track.plot(h["east_ft"], h["north_ft"], color="tab:purple")
    track.plot([0], [0], "^", color="black", label="release")
    track.plot([h["east_ft"][-1]], [h["north_ft"][-1]], "x", color="black", label="end")
    track.set(xlabel="east of release [ft]", ylabel="north of release [ft]", title="Ground track")
    track.set_aspect("equal", adjustable="datalim")
    track.legend(loc="best")
    track.grid(alpha=0.3)
    return figure
