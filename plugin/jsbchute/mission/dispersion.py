"""Dispersion of Monte Carlo drops: impact points, CEP, ellipses and percentiles.

Every function takes the rows of ``samples.csv`` (dicts of strings, as read
back) or the dispersion they give; positions are north and east of the target
[ft] on the local tangent plane at the drop zone.
"""

import math
from typing import NamedTuple

import numpy as np

from .carp import offset_position

#: Fewest finished samples that give a dispersion.
MIN_IMPACTS = 3
#: Probabilities of the dispersion ellipses.
ELLIPSE_PROBABILITIES = (0.50, 0.95)
#: Percentiles of the peak force and the filling time.
PERCENTILES = (5, 50, 95, 99)


class Impacts(NamedTuple):
    """The finished samples, one entry each: where they landed and how they opened."""

    sample: np.ndarray
    latitude_deg: np.ndarray
    longitude_deg: np.ndarray
    north_ft: np.ndarray
    east_ft: np.ndarray
    peak_force_lbs: np.ndarray
    filling_time_s: np.ndarray


def impact_arrays(rows):
    """The impacts of the samples that finished.

    Parameters
    ----------
    rows : list of dict
        Rows of ``samples.csv``; those whose status is not ``"ok"`` are left out.

    Returns
    -------
    Impacts
        Sample numbers, impact latitude and longitude [deg], north and east of the
        target [ft], peak force [lb] and filling time [s].
    """
    ok = [r for r in rows if r["status"] == "ok"]
    return Impacts(np.array([int(r["sample"]) for r in ok], dtype=int),
                   *(np.array([float(r[key]) for r in ok]) for key in
                     ("impact_latitude_deg", "impact_longitude_deg", "impact_north_ft", "impact_east_ft",
                      "peak_force_lbs", "filling_time_s")))


def dispersion(rows):
    """Circular error probable, dispersion ellipses and percentiles of the finished samples.

    Parameters
    ----------
    rows : list of dict
        Rows of ``samples.csv``.

    Returns
    -------
    dict
        ``samples``, ``ok``, ``failed``; with :data:`MIN_IMPACTS` finished samples or more also the
        mean point of impact [ft], the CEP about the target and about the mean
        point [ft], the 50 % and 95 % ``ellipses`` (semi-axes [ft], bearing of the
        major axis [deg]) and the percentiles of peak force [lb] and filling time [s].
    """
    impacts = impact_arrays(rows)
    north, east = impacts.north_ft, impacts.east_ft
    failures = len(rows) - len(north)
    if len(north) < MIN_IMPACTS:
        return {"samples": len(rows), "ok": len(north), "failed": failures}
    centre = (float(north.mean()), float(east.mean()))
    covariance = np.cov(np.vstack([east, north]))
    eigenvalues, eigenvectors = np.linalg.eigh(covariance)
    major = eigenvectors[:, 1]
    ellipses = {}
    for probability in ELLIPSE_PROBABILITIES:
        # Gaussian scatter: the ellipse holding `probability` is sqrt(-2 ln(1 - p)) standard deviations out.
        scale = math.sqrt(-2.0 * math.log(1.0 - probability))
        ellipses[f"{probability:.0%}"] = {
            "semi_major_ft": float(scale * math.sqrt(max(eigenvalues[1], 0.0))),
            "semi_minor_ft": float(scale * math.sqrt(max(eigenvalues[0], 0.0))),
            "major_axis_bearing_deg": float(math.degrees(math.atan2(major[0], major[1])) % 180.0),
        }
    return {
        "samples": len(rows), "ok": len(north), "failed": failures,
        "mean_point_of_impact_north_ft": centre[0], "mean_point_of_impact_east_ft": centre[1],
        "cep_about_target_ft": float(np.median(np.hypot(north, east))),
        "cep_about_mean_point_ft": float(np.median(np.hypot(north - centre[0], east - centre[1]))),
        "ellipses": ellipses,
        "peak_force_percentiles_lbs": {f"p{p}": float(np.percentile(impacts.peak_force_lbs, p)) for p in PERCENTILES},
        "filling_time_percentiles_s": {f"p{p}": float(np.percentile(impacts.filling_time_s, p)) for p in PERCENTILES},
    }


def ellipse_points(ellipse, centre_north_ft, centre_east_ft, points=72):
    """Points around one dispersion ellipse.

    Parameters
    ----------
    ellipse : dict
        ``semi_major_ft``, ``semi_minor_ft`` [ft] and ``major_axis_bearing_deg`` [deg from north, clockwise].
    centre_north_ft, centre_east_ft : float
        Its centre [ft].
    points : int
        How many points (the first and the last coincide).

    Returns
    -------
    tuple of numpy.ndarray
        North and east [ft] of the points.
    """
    bearing = math.radians(ellipse["major_axis_bearing_deg"])
    angle = np.linspace(0.0, 2 * np.pi, points)
    u = ellipse["semi_major_ft"] * np.cos(angle)
    v = ellipse["semi_minor_ft"] * np.sin(angle)
    # Major axis along the bearing (from north, clockwise); minor axis 90 degrees to it.
    north = centre_north_ft + u * math.cos(bearing) - v * math.sin(bearing)
    east = centre_east_ft + u * math.sin(bearing) + v * math.cos(bearing)
    return north, east


def ellipse_outlines(result):
    """The outline of each dispersion ellipse, about the mean point of impact.

    Parameters
    ----------
    result : dict
        A :func:`dispersion`.

    Returns
    -------
    dict of str to tuple
        Label (``"50%"``) -> north and east [ft] of the target of the points
        around that ellipse; empty with fewer than 3 finished samples.
    """
    return {label: ellipse_points(ellipse, result["mean_point_of_impact_north_ft"],
                                  result["mean_point_of_impact_east_ft"])
            for label, ellipse in result.get("ellipses", {}).items()}


def outline_positions(outlines, latitude_deg, longitude_deg):
    """Ellipse outlines as geographic positions.

    Parameters
    ----------
    outlines : dict of str to tuple
        From :func:`ellipse_outlines`: label -> north and east [ft] of the target.
    latitude_deg, longitude_deg : float
        The target [deg].

    Returns
    -------
    dict of str to list of tuple
        Label -> the (latitude, longitude) of each point [deg].
    """
    return {label: [offset_position(latitude_deg, longitude_deg, n, e) for n, e in zip(north, east)]
            for label, (north, east) in outlines.items()}
