"""Plots of drops, apart from the physics (matplotlib, no display needed)."""

import numpy as np

from ..paper import FIGURES


def plot_drop(result):
    """Altitude, airspeed, the opening force and the ground track of one drop.

    Returns a matplotlib Figure.
    """
    plt = _pyplot()
    h, s = result.history, result.summary
    t = h["time_s"]
    figure, axes = plt.subplots(2, 2, figsize=(11, 7.5), constrained_layout=True)
    title = f"{s.weight_lb:.0f} lb under a {s.canopy['diameter_ft']:.0f} ft canopy: {s.status}"
    figure.suptitle(title)

    altitude, speed, force, track = axes.ravel()
    altitude.plot(t, h["altitude_ft"], color="tab:blue")
    altitude.set(xlabel="time after release [s]", ylabel="altitude [ft]", title="Altitude")
    speed.plot(t, h["airspeed_fps"], color="tab:green")
    speed.set(xlabel="time after release [s]", ylabel="airspeed [ft/s]", title="Airspeed")
    for axis in (altitude, speed):
        if s.snatch_time_s is not None:
            axis.axvline(s.snatch_time_s, color="grey", lw=0.8, ls="--", label="snatch")
        axis.grid(alpha=0.3)
    speed.legend(loc="upper right")

    opening = np.isin(h["phase"], ["deploying", "inflating"])
    if opening.any():
        start = t[opening][0]
        end = start + 3.0 * max(s.filling_time_s or 1.0, 0.2)
        window = (t >= start - 0.2) & (t <= end)
        force.plot(t[window], h["parachute_force_lbs"][window], color="tab:red")
        if s.peak_force_lbs:
            force.plot([s.peak_time_s], [s.peak_force_lbs], "o", color="black")
            force.annotate(f"peak {s.peak_force_lbs:.0f} lb ({s.peak_load_factor_g:.1f} g)",
                           (s.peak_time_s, s.peak_force_lbs), textcoords="offset points",
                           xytext=(10, -4), va="top")
        if s.filling_time_s:
            force.axvspan(s.snatch_time_s, s.snatch_time_s + s.filling_time_s, color="tab:red",
                          alpha=0.08, label=f"filling, t_f = {s.filling_time_s:.2f} s")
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


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_validation(drops, weight, quantity, theory_curves, paper_points):
    """Measured drops and least-squares curves for one weight, as Figs 3-8: one panel per altitude.

    Parameters
    ----------
    drops : jsbchute.validation.Drops
        The measured drops (all weights; this weight's are drawn).
    weight : float
        Suspended weight [lb].
    quantity : {"force_lbs", "filling_time_s"}
        What to draw.
    theory_curves : dict
        altitude -> (velocities, values) of this project's closed solver.
    paper_points : dict
        altitude -> (velocities, values) of the paper's calculated rows (may be empty).
    """
    from ..studies.validation import least_squares_curve

    plt = _pyplot()
    altitudes = sorted(theory_curves)
    figure, axes = plt.subplots(1, len(altitudes), figsize=(4.2 * len(altitudes), 4), sharey=True,
                                constrained_layout=True)
    label = "opening force [lb]" if quantity == "force_lbs" else "filling time [s]"
    number = FIGURES[int(weight)][0 if quantity == "force_lbs" else 1]
    figure.suptitle(f"Measured and calculated {label.split(' [')[0]}s, W_s = {weight:.0f} lb (as the paper's Fig. {number})")
    for axis, altitude in zip(np.atleast_1d(axes), altitudes):
        mask = (drops.weight_lb == weight) & (drops.altitude_ft == altitude)
        v, measured = drops.velocity_fps[mask], getattr(drops, quantity)[mask]
        axis.plot(v, measured, "o", color="black", label="measured")
        if len(v) > 1:
            grid = np.linspace(v.min(), v.max(), 100)
            axis.plot(grid, np.polyval(least_squares_curve(v, measured), grid), "--", color="black",
                      label="measured, least squares")
        theory_v, theory = theory_curves[altitude]
        axis.plot(theory_v, theory, "-", color="tab:red", label="this project (closed, Table IV)")
        if altitude in paper_points:
            paper_v, paper_values = (np.asarray(x, float) for x in paper_points[altitude])
            axis.plot(paper_v, paper_values, "s", mfc="none", color="tab:blue", label="paper, calculated")
            if len(paper_v) > 1:
                grid = np.linspace(paper_v.min(), paper_v.max(), 100)
                axis.plot(grid, np.polyval(least_squares_curve(paper_v, paper_values), grid), ":",
                          color="tab:blue", label="paper, calculated, least squares")
        axis.set(title=f"{altitude:.0f} ft", xlabel="snatch velocity [ft/s]")
        axis.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel(label)
    np.atleast_1d(axes)[0].legend(fontsize=7, loc="best")
    return figure


def plot_altitude_study(points, measured_curves):
    """Peak force and filling time against snatch velocity, one panel per weight (Figs 9-11).

    ``points`` maps (weight, altitude) -> (velocities, forces, filling times);
    ``measured_curves`` maps (weight, altitude) -> (velocities, forces) of the
    measured least-squares curves.
    """
    plt = _pyplot()
    weights = sorted({w for w, _ in points})
    altitudes = sorted({h for _, h in points})
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, len(altitudes)))
    figure, axes = plt.subplots(2, len(weights), figsize=(4.5 * len(weights), 7.5), constrained_layout=True,
                                squeeze=False)
    figure.suptitle("Opening force and filling time by altitude (as the paper's Figs 9-11)")
    for column, weight in enumerate(weights):
        force_axis, time_axis = axes[0, column], axes[1, column]
        for colour, altitude in zip(colours, altitudes):
            if (weight, altitude) not in points:
                continue
            v, force, filling_time = points[(weight, altitude)]
            force_axis.plot(v, force, "-", color=colour, label=f"{altitude:.0f} ft, theory")
            time_axis.plot(v, filling_time, "-", color=colour, label=f"{altitude:.0f} ft")
            if (weight, altitude) in measured_curves:
                force_axis.plot(*measured_curves[(weight, altitude)], "--", color=colour,
                                label=f"{altitude:.0f} ft, measured (least squares)")
        force_axis.set(title=f"W_s = {weight:.0f} lb", ylabel="peak opening force [lb]")
        time_axis.set(xlabel="snatch velocity [ft/s]", ylabel="filling time t_f [s]")
        for axis in (force_axis, time_axis):
            axis.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    return figure


def plot_variations(velocities, series, title):
    """Force and filling time against velocity for named input variations.

    ``series`` maps a label to (forces, filling times) on ``velocities``.
    """
    plt = _pyplot()
    figure, (force_axis, time_axis) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    figure.suptitle(title)
    for label, (force, filling_time) in series.items():
        force_axis.plot(velocities, force, label=label)
        time_axis.plot(velocities, filling_time, label=label)
    force_axis.set(xlabel="snatch velocity [ft/s]", ylabel="peak opening force [lb]")
    time_axis.set(xlabel="snatch velocity [ft/s]", ylabel="filling time t_f [s]")
    for axis in (force_axis, time_axis):
        axis.grid(alpha=0.3)
    force_axis.legend(fontsize=8)
    return figure


def plot_method_comparison(measured, predictions):
    """Predicted against measured peak force for each opening method."""
    plt = _pyplot()
    figure, axis = plt.subplots(figsize=(6, 6), constrained_layout=True)
    for label, predicted in predictions.items():
        axis.loglog(measured, predicted, "o", ms=4, label=label)
    limits = [min(measured.min(), 1000.0), max(max(np.nanmax(p) for p in predictions.values()), measured.max())]
    axis.loglog(limits, limits, "-", color="black", lw=0.8, label="predicted = measured")
    axis.set(xlabel="measured peak force [lb]", ylabel="predicted peak force [lb]",
             title="Opening methods against the 76 field drops")
    axis.grid(alpha=0.3, which="both")
    axis.legend(fontsize=8)
    return figure


def plot_dispersion(rows, result, title):
    """Impact points with the 50 % and 95 % ellipses and the target, and histograms of force and t_f."""
    from ..mission.carp import ellipse_points, impact_arrays

    plt = _pyplot()
    north, east, force, filling_time = impact_arrays(rows)
    figure = plt.figure(figsize=(13, 5), constrained_layout=True)
    grid = figure.add_gridspec(1, 3, width_ratios=[1.3, 1, 1])
    impacts, forces, times = (figure.add_subplot(grid[0, i]) for i in range(3))
    figure.suptitle(title)
    impacts.plot(east, north, ".", color="tab:blue", ms=4, label=f"impacts ({len(north)})")
    impacts.plot([0], [0], "+", color="red", ms=14, mew=2, label="target")
    if "ellipses" in result:
        impacts.plot([result["mean_point_of_impact_east_ft"]], [result["mean_point_of_impact_north_ft"]], "x",
                     color="black", label="mean point of impact")
        for (label, ellipse), style in zip(result["ellipses"].items(), ("-", "--")):
            n, e = ellipse_points(ellipse, result["mean_point_of_impact_north_ft"],
                                  result["mean_point_of_impact_east_ft"])
            impacts.plot(e, n, style, color="black", lw=1, label=f"{label} ellipse")
        circle = np.linspace(0, 2 * np.pi, 100)
        cep = result["cep_about_target_ft"]
        impacts.plot(cep * np.sin(circle), cep * np.cos(circle), ":", color="red", label=f"CEP {cep:.0f} ft")
    impacts.set(xlabel="east of target [ft]", ylabel="north of target [ft]", title="Impact points")
    impacts.set_aspect("equal", adjustable="datalim")
    impacts.grid(alpha=0.3)
    impacts.legend(fontsize=8)
    forces.hist(force, bins=30, color="tab:red", alpha=0.8)
    forces.set(xlabel="peak opening force [lb]", ylabel="samples", title="Peak force")
    times.hist(filling_time, bins=30, color="tab:green", alpha=0.8)
    times.set(xlabel="filling time t_f [s]", ylabel="samples", title="Filling time")
    return figure
