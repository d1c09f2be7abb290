"""Monte Carlo drops on Dask: samples appended to CSV as they finish, resumable.

Without a scheduler address an embedded ``distributed.LocalCluster`` with one
single-threaded worker process per core runs the samples; with
``tcp://host:port`` an existing Dask cluster does (its workers need jsbchute
installed). The work is sent in chunks of samples; each sample's inputs depend
only on the seed and its index, so the results do not depend on the number of
workers or on the order in which chunks finish.
"""

import csv
import json
import os
from contextlib import contextmanager, nullcontext
from pathlib import Path

from ..errors import InputError
from ..output.tables import RowWriter
from ..studies.sweeps import prepare_output
from .carp import SAMPLE_COLUMNS, dispersion, find_carp, run_samples

#: Samples per Dask task: large enough to hide the scheduling, small enough to balance.
CHUNK_SAMPLES = 10


def read_samples(path):
    """Rows already in ``path`` (empty if it does not exist)."""
    if not Path(path).is_file():
        return []
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def _chunks(indices, size):
    return [indices[i:i + size] for i in range(0, len(indices), size)]


@contextmanager
def _dask_client(scheduler, workers):
    """A client of the cluster at ``scheduler``, or of an embedded local cluster."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout="5s")
        except (OSError, TimeoutError) as error:
            raise InputError(f"cannot reach the Dask scheduler {scheduler}: {error}") from None
        with client:
            yield client
        return
    with LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        yield client


def run_montecarlo(scenario, samples, seed, output, scheduler=None, resume=False, workers=None, progress=True,
                   executor="dask"):
    """Run ``samples`` drops of ``scenario``; returns (paths, carp, dispersion).

    ``executor="loop"`` runs the same chunks in this process without Dask (the
    benchmark's baseline).
    """
    if not isinstance(samples, int) or samples < 1:
        raise InputError(f"--samples = {samples!r}: give a whole number of samples, at least 1")
    directory = prepare_output(output)
    # Reach the cluster first: an unreachable scheduler fails before any drop runs.
    with nullcontext() if executor == "loop" else _dask_client(scheduler, workers) as client:
        return _montecarlo(scenario, samples, seed, directory, resume, progress, client)


def _montecarlo(scenario, samples, seed, directory, resume, progress, client):
    paths = {"samples": directory / "samples.csv", "run": directory / "run.json"}
    done = read_samples(paths["samples"])
    run_record = {"scenario": scenario.path, "seed": seed}
    if done and not resume:
        raise InputError(f"{paths['samples']} already holds {len(done)} samples; give --resume to add the "
                         "missing ones, or another --output")
    if resume and paths["run"].is_file():
        earlier = json.loads(paths["run"].read_text())
        if earlier.get("seed") != seed:
            raise InputError(f"--resume with --seed {seed}, but {paths['run']} was run with seed "
                             f"{earlier.get('seed')}; use the same seed")
        carp = earlier["carp"]
    else:
        carp = find_carp(scenario)
        if carp["status"] != "ok":
            raise InputError(f"the computed air release point {carp['status']}")
    paths["run"].write_text(json.dumps({**run_record, "carp": carp}, indent=2) + "\n")
    finished = {int(row["sample"]) for row in done}
    missing = [i for i in range(samples) if i not in finished]
    with RowWriter(paths["samples"], SAMPLE_COLUMNS, digits=10, append=bool(done)) as writer:
        _run(scenario, carp, seed, missing, writer, progress, client)
    rows = [r for r in read_samples(paths["samples"]) if int(r["sample"]) < samples]
    rows.sort(key=lambda r: int(r["sample"]))
    result = dispersion(rows)
    return paths, carp, result


def _run(scenario, carp, seed, missing, writer, progress, client):
    """Run the missing samples in chunks, on ``client`` (or in this process without one)."""
    from tqdm import tqdm

    bar = tqdm(total=len(missing), desc="samples", unit="drop", disable=not progress)
    failures = 0

    def take(rows):
        nonlocal failures
        for row in rows:
            writer.write(row)
            failures += row["status"] != "ok"
        bar.update(len(rows))
        bar.set_postfix(failures=failures)

    chunks = _chunks(missing, CHUNK_SAMPLES)
    try:
        if client is None:
            for chunk in chunks:
                take(run_samples(scenario, carp, seed, chunk))
            return
        from dask.distributed import as_completed

        futures = client.map(run_samples, [scenario] * len(chunks), [carp] * len(chunks),
                             [seed] * len(chunks), chunks, pure=False)
        for future in as_completed(futures):
            take(future.result())
    finally:
        bar.close()


def write_kml(path, scenario, carp, rows, result):
    """Impact points, the target, the release point and the dispersion ellipses as KML."""
    import xml.etree.ElementTree as ET

    from .carp import ellipse_points, offset_position

    kml = ET.Element("kml", xmlns="http://www.opengis.net/kml/2.2")
    document = ET.SubElement(kml, "Document")
    ET.SubElement(document, "name").text = f"jsbchute Monte Carlo: {Path(scenario.path).name}"

    def placemark(name, latitude, longitude, folder=document):
        mark = ET.SubElement(folder, "Placemark")
        ET.SubElement(mark, "name").text = name
        point = ET.SubElement(mark, "Point")
        ET.SubElement(point, "coordinates").text = f"{longitude:.8f},{latitude:.8f},0"

    placemark("drop zone (target)", scenario.dz_latitude_deg, scenario.dz_longitude_deg)
    placemark("computed air release point", carp["release_latitude_deg"], carp["release_longitude_deg"])
    impacts = ET.SubElement(document, "Folder")
    ET.SubElement(impacts, "name").text = "impact points"
    for row in rows:
        if row["status"] == "ok":
            placemark(f"sample {row['sample']}: {float(row['peak_force_lbs']):.0f} lb",
                      float(row["impact_latitude_deg"]), float(row["impact_longitude_deg"]), impacts)
    for label, ellipse in result.get("ellipses", {}).items():
        north, east = ellipse_points(ellipse, result["mean_point_of_impact_north_ft"],
                                     result["mean_point_of_impact_east_ft"])
        mark = ET.SubElement(document, "Placemark")
        ET.SubElement(mark, "name").text = f"{label} dispersion ellipse"
        line = ET.SubElement(mark, "LineString")
        points = [offset_position(scenario.dz_latitude_deg, scenario.dz_longitude_deg, n, e)
                  for n, e in zip(north, east)]
        ET.SubElement(line, "coordinates").text = " ".join(f"{lon:.8f},{lat:.8f},0" for lat, lon in points)
    ET.ElementTree(kml).write(path, xml_declaration=True, encoding="utf-8")
    return path


def summary_text(carp, result):
    """A readable summary of a Monte Carlo run."""
    lines = [(f"computed air release point: {carp['release_latitude_deg']:.6f}, {carp['release_longitude_deg']:.6f} "
             f"({carp['release_offset_along_track_ft']:+.0f} ft along, {carp['release_offset_cross_track_ft']:+.0f} ft "
             "across the track from the drop zone)"),
             f"samples: {result['samples']}, ok {result['ok']}, failed {result['failed']}"]
    if "cep_about_target_ft" in result:
        lines += [
            (f"mean point of impact: {result['mean_point_of_impact_north_ft']:+.0f} ft north, "
            f"{result['mean_point_of_impact_east_ft']:+.0f} ft east of the target"),
            (f"CEP about the target {result['cep_about_target_ft']:.0f} ft, about the mean point "
            f"{result['cep_about_mean_point_ft']:.0f} ft"),
        ]
        for label, e in result["ellipses"].items():
            lines.append(f"{label} ellipse: {e['semi_major_ft']:.0f} x {e['semi_minor_ft']:.0f} ft (semi-axes), "
                         f"major axis toward {e['major_axis_bearing_deg']:.0f} deg")
        p = result["peak_force_percentiles_lbs"]
        lines.append(f"peak force: median {p['p50']:.0f} lb, 95th percentile {p['p95']:.0f} lb, "
                     f"99th {p['p99']:.0f} lb")
    return "\n".join(lines)
