"""Benchmark: Monte Carlo drops on Dask against a plain loop.

Run with ``python benchmarks/bench_montecarlo.py [--samples 1000] [--rounds 5]``.
Samples of ``examples/g12-a22-carp.toml`` run in rounds; in each round the same
samples run as a plain loop over the chunks without Dask, on a Dask cluster of
one worker, and on one of a worker per core, in an order that rotates from round
to round (the machine is shared: its speed drifts). Each cluster is started
before its run's clock starts and closed after it stops, so that no idle
cluster shares the machine with another run; start-up is reported apart. Printed:
the median over rounds of the time per sample, the parallel efficiency
T(1 worker) / (n T(n workers)) and the Dask layer's overhead T(1 worker) /
T(loop) - 1, both from the medians; and whether every run gave the same rows.
"""

import argparse
import csv
import os
import statistics
import tempfile
import time
from pathlib import Path

from dask.distributed import LocalCluster
from jsbchute.mission.montecarlo import run_montecarlo
from jsbchute.mission.scenario import load_scenario

SCENARIO = Path(__file__).resolve().parents[1] / "examples" / "g12-a22-carp.toml"


def rows(path):
    with open(path, newline="") as handle:
        return sorted(csv.DictReader(handle), key=lambda r: int(r["sample"]))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=1000, help="samples in all (split over the rounds)")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    scenario = load_scenario(SCENARIO)
    cores = os.cpu_count()
    per_round = args.samples // args.rounds
    modes = ["loop", "dask, 1 worker", f"dask, {cores} workers"]
    per_sample = {mode: [] for mode in modes}
    startups = []
    identical = True
    with tempfile.TemporaryDirectory() as scratch:
        for round_number in range(args.rounds):
            order = modes[round_number % len(modes):] + modes[:round_number % len(modes)]
            results = {}
            for mode in order:
                output = Path(scratch) / f"{round_number}-{mode.replace(' ', '').replace(',', '')}"
                cluster = None
                options = {"executor": "loop"}
                if mode != "loop":
                    began = time.perf_counter()
                    cluster = LocalCluster(n_workers=1 if "1 worker" in mode else cores, threads_per_worker=1,
                                           dashboard_address=None)
                    startups.append(time.perf_counter() - began)
                    options = {"scheduler": cluster.scheduler_address}
                try:
                    began = time.perf_counter()
                    # Seed per round: every round flies new samples, every mode the same ones.
                    paths, _, _ = run_montecarlo(scenario, per_round, round_number, output, progress=False,
                                                 **options)
                    per_sample[mode].append((time.perf_counter() - began) / per_round)
                finally:
                    if cluster is not None:
                        cluster.close()
                results[mode] = rows(paths["samples"])
            identical &= all(r == results["loop"] for r in results.values())
    startup = statistics.median(startups)
    medians = {mode: statistics.median(values) for mode, values in per_sample.items()}
    print(f"{args.rounds} rounds of {per_round} samples; cluster start-up {startup:.1f} s (median, not counted)")
    for mode, value in medians.items():
        spread = ", ".join(f"{1e3 * v:.0f}" for v in per_sample[mode])
        print(f"  {mode:<18} median {1e3 * value:6.1f} ms per sample (rounds: {spread} ms)")
    one, many = medians["dask, 1 worker"], medians[f"dask, {cores} workers"]
    print(f"parallel efficiency on {cores} workers: {one / (cores * many):.0%}")
    print(f"Dask overhead against the plain loop: {one / medians['loop'] - 1:+.1%}")
    print(f"rows identical across the three modes in every round: {identical}")


if __name__ == "__main__":
    main()
