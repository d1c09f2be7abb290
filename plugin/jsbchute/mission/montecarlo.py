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

import numpy as np

from ..errors import InputError, Limit
from ..output.tables import RowWriter, prepare_output, write_json
from .carp import SAMPLE_COLUMNS, find_carp, run_samples
from .dispersion import dispersion

#: Samples per Dask task: large enough to hide the scheduling, small enough to balance.
CHUNK_SAMPLES = 10
#: At least one sample and one worker.
COUNT_LIMIT = Limit(1, np.inf)


def read_samples(path):
    """The rows already in a ``samples.csv``.

    Parameters
    ----------
    path : str or Path
        The file.

    Returns
    -------
    list of dict
        Its rows as written (strings by column), in the file's order; empty if
        the file does not exist.
    """
    if not Path(path).is_file():
        return []
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def finished_samples(path, samples):
    """The rows of the first ``samples`` samples in a ``samples.csv``, by sample number.

    Parameters
    ----------
    path : str or Path
        The file.
    samples : int
        How many samples the run has (a file may hold more, from a longer run).

    Returns
    -------
    list of dict
        The rows of samples 0 to ``samples`` - 1 that are in the file, sorted.
    """
    rows = [r for r in read_samples(path) if int(r["sample"]) < samples]
    rows.sort(key=lambda r: int(r["sample"]))
    return rows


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
    """Fly the sampled drops of a scenario from its CARP, appending each to ``samples.csv``.

    Parameters
    ----------
    scenario : jsbchute.mission.scenario.Scenario
        The mission.
    samples : int
        Number of drops.
    seed : int
        Seed of the sampled inputs.
    output : str or Path
        Folder of ``samples.csv`` and ``run.json`` (the seed and the CARP, for ``resume``).
    scheduler : str, optional
        Address of a Dask scheduler; default an embedded local cluster.
    resume : bool
        Run only the samples missing from ``output`` (with the CARP found before).
    workers : int, optional
        Workers of the embedded cluster; default one per core.
    progress : bool
        Show a progress bar.
    executor : {"dask", "loop"}
        ``"loop"`` runs the same chunks in this process without Dask (the benchmark's baseline).

    Returns
    -------
    tuple
        The paths written (dict: ``samples``, ``run``), the CARP (dict, see
        :func:`~jsbchute.mission.carp.find_carp`) and the dispersion of the first
        ``samples`` samples (dict, see :func:`~jsbchute.mission.dispersion.dispersion`).

    Raises
    ------
    InputError
        For a bad count, an output that holds samples without ``resume``, a
        resume with another seed, a CARP that does not converge, or a scheduler
        that cannot be reached.
    """
    if isinstance(samples, bool) or not isinstance(samples, int):
        raise InputError(f"samples = {samples!r}: give a whole number of samples")
    COUNT_LIMIT.check_number("samples", samples)
    if workers is not None:
        COUNT_LIMIT.check_number("workers", workers)
    directory = prepare_output(output)
    # Reach the cluster first: an unreachable scheduler fails before any drop runs.
    with nullcontext() if executor == "loop" else _dask_client(scheduler, workers) as client:
        return _montecarlo(scenario, samples, seed, directory, resume, progress, client)


def _montecarlo(scenario, samples, seed, directory, resume, progress, client):
    paths = {"samples": directory / "samples.csv", "run": directory / "run.json"}
    done = read_samples(paths["samples"])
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
    write_json(paths["run"], {"scenario": scenario.path, "seed": seed, "carp": carp})
    finished = {int(row["sample"]) for row in done}
    missing = [i for i in range(samples) if i not in finished]
    with RowWriter(paths["samples"], SAMPLE_COLUMNS, digits=10, append=bool(done)) as writer:
        _run(scenario, carp, seed, missing, writer, progress, client)
    return paths, carp, dispersion(finished_samples(paths["samples"], samples))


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
