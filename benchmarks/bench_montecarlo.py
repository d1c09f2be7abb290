"""Benchmark: Monte Carlo drops on Dask against a plain loop; reading a run's samples back.

Run with ``python benchmarks/bench_montecarlo.py [--samples 1000] [--rounds 5] [--format parquet]``.
Samples of ``examples/g12-a22-carp.toml`` run in rounds; in each round the same
samples run as a plain loop over the chunks without Dask, on a Dask cluster of
one worker, and on one of a worker per core, in an order that rotates from round
to round (the machine is shared: its speed drifts). Each cluster is started
before its run's clock starts and closed after it stops, so that no idle
cluster shares the machine with another run; start-up is reported apart. A run
finds the CARP before its samples: the CARP is timed alone in each round and its
time taken off each run's, so that the time per sample is the samples'. Printed:
the median over rounds of the time per sample, the parallel efficiency
T(1 worker) / (n T(n workers)) and the Dask layer's overhead T(1 worker) /
T(loop) - 1, both from the medians; and whether every run gave the same rows.

With ``--solvers`` it measures instead the CPU time per sample on one worker (the samples flown in this
process, ``executor="loop"``: the process's CPU time, which a loaded machine changes less than the wall
clock) with the missions' default opening model and with ``closed``, side by side (``--solver NAME`` for
another than the default), in rounds alternating their order, the CARP's CPU time taken off; printed: the
medians over rounds against issue 18's target (at most 15 ms, goal 10 ms). On the shared 2-core machine,
with a chunk's samples sharing one loaded model (coupling/pool.py), a sample of the example cost 11.8-13.5 ms
in quiet minutes and 25-31 ms at a load average of 1.2-1.7 (90 M instructions by callgrind; the README's figures).

With ``--read-back N`` it measures instead what a ``--resume`` reads first: a folder
of N samples (made-up values, the real files: ``samples.csv`` written row by row,
``samples.parquet/`` in parts of 1,000) read back and checked, in rounds
alternating the formats; printed: the median time per round and per sample, and
the Arrow memory pool's peak so far in the process (reads only, no other Arrow work).
"""

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
from dask.distributed import LocalCluster
from jsbchute.mission.carp import SAMPLE_COLUMNS, find_carp
from jsbchute.mission.montecarlo import CHUNK_SAMPLES, run_montecarlo
from jsbchute.mission.runfolder import FORMATS, finished_samples, sample_store
from jsbchute.mission.scenario import DEFAULT_DROP_SOLVER, load_scenario, with_solver

SCENARIO = Path(__file__).resolve().parents[1] / "examples" / "g12-a22-carp.toml"
#: Issue 11's targets: a sample on one Dask worker, and the parallel efficiency on a worker per core.
TARGET_SAMPLE_S = 0.015
TARGET_EFFICIENCY = 0.8
#: Issue 18's target and goal for the CPU time of a sample on one worker with the default opening model [s].
TARGET_SOLVER_SAMPLE_S = 0.015
GOAL_SOLVER_SAMPLE_S = 0.010


def made_up_rows(count, seed=0):
    """Rows of samples with random values, as a run writes them."""
    rng = np.random.default_rng(seed)
    values = rng.normal(size=(count, len(SAMPLE_COLUMNS)))
    for i in range(count):
        row = dict(zip(SAMPLE_COLUMNS, values[i].tolist()))
        row.update(sample=i, load=0, status="ok", turbulence_seed=int(rng.integers(1, 2**31 - 1)), warnings=None)
        yield row


def read_back(count, rounds):
    with tempfile.TemporaryDirectory() as scratch:
        for output_format in FORMATS:
            (Path(scratch) / output_format).mkdir()
            with sample_store(Path(scratch) / output_format, output_format).writer() as write:
                chunk = []
                for row in made_up_rows(count):
                    chunk.append(row)
                    if len(chunk) == CHUNK_SAMPLES:
                        write(chunk)
                        chunk = []
                write(chunk)
        times = {f: [] for f in FORMATS}
        peaks = {}
        for round_number in range(rounds):
            for output_format in FORMATS if round_number % 2 == 0 else FORMATS[::-1]:
                pool = pa.default_memory_pool()
                began = time.perf_counter()
                table = sample_store(Path(scratch) / output_format, output_format).read()
                times[output_format].append(time.perf_counter() - began)
                assert table.num_rows == count
                peaks[output_format] = max(peaks.get(output_format, 0), pool.max_memory())
                del table
        for output_format in FORMATS:
            median = statistics.median(times[output_format])
            print(f"{output_format:<8} {count:,} samples read back in {median:.2f} s (median of {rounds}), "
                  f"{1e6 * median / count:.2f} us per sample; Arrow pool peak so far in the process {peaks[output_format] / 2**20:.0f} MiB")


def compare_solvers(samples, rounds, solver):
    """CPU time per sample on one worker with ``solver`` and with ``closed``: medians over rounds, printed."""
    scenario = load_scenario(SCENARIO)
    solvers = list(dict.fromkeys((solver, "closed")))
    per_round = samples // rounds
    cpu = {name: [] for name in solvers}
    with tempfile.TemporaryDirectory() as scratch:
        for round_number in range(rounds):
            for name in solvers if round_number % 2 == 0 else solvers[::-1]:
                flown = with_solver(scenario, name)
                began = time.process_time()
                find_carp(flown)
                carp_cpu = time.process_time() - began
                began = time.process_time()
                run_montecarlo(flown, per_round, round_number, Path(scratch) / f"{round_number}-{name}",
                               progress=False, executor="loop")
                # The run finds its CARP again before its samples: that is not the samples' time.
                cpu[name].append((time.process_time() - began - carp_cpu) / per_round)
    print(f"{rounds} rounds of {per_round} samples of {SCENARIO.name}, one worker (this process), CPU time")
    print("  " + "   ".join(f"{name}: median {1e3 * statistics.median(cpu[name]):.1f} ms per sample "
                            f"(rounds {', '.join(f'{1e3 * v:.1f}' for v in cpu[name])})" for name in solvers))
    median = statistics.median(cpu[solver])
    print(f"{solver} (the missions' default is {DEFAULT_DROP_SOLVER}): {1e3 * median:.1f} ms per sample, target "
          f"at most {1e3 * TARGET_SOLVER_SAMPLE_S:.0f} ms ({'met' if median <= TARGET_SOLVER_SAMPLE_S else 'NOT met'}),"
          f" goal {1e3 * GOAL_SOLVER_SAMPLE_S:.0f} ms ({'met' if median <= GOAL_SOLVER_SAMPLE_S else 'not met'})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=1000, help="samples in all (split over the rounds)")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--format", choices=FORMATS, default="csv", help="how the runs keep their samples")
    parser.add_argument("--read-back", type=int, metavar="N", help="measure reading N samples back instead")
    parser.add_argument("--solvers", action="store_true", help="measure the CPU time per sample on one worker "
                        "with the default opening model and with closed instead")
    parser.add_argument("--solver", default=DEFAULT_DROP_SOLVER, help="with --solvers: the model set against closed "
                        f"(default the missions' default, {DEFAULT_DROP_SOLVER})")
    args = parser.parse_args()
    if args.solvers:
        compare_solvers(args.samples, args.rounds, args.solver)
        return
    if args.read_back:
        read_back(args.read_back, args.rounds)
        return
    scenario = load_scenario(SCENARIO)
    cores = os.cpu_count()
    per_round = args.samples // args.rounds
    modes = ["loop", "dask, 1 worker", f"dask, {cores} workers"]
    per_sample = {mode: [] for mode in modes}
    startups = []
    carp_times = []
    identical = True
    with tempfile.TemporaryDirectory() as scratch:
        for round_number in range(args.rounds):
            order = modes[round_number % len(modes):] + modes[:round_number % len(modes)]
            began = time.perf_counter()
            find_carp(scenario)
            carp_times.append(time.perf_counter() - began)
            results = {}
            for mode in order:
                output = Path(scratch) / f"{round_number}-{mode.replace(' ', '').replace(',', '')}"
                cluster = None
                options = {"executor": "loop", "output_format": args.format}
                if mode != "loop":
                    began = time.perf_counter()
                    cluster = LocalCluster(n_workers=1 if "1 worker" in mode else cores, threads_per_worker=1,
                                           dashboard_address=None)
                    startups.append(time.perf_counter() - began)
                    options = {"scheduler": cluster.scheduler_address, "output_format": args.format}
                try:
                    began = time.perf_counter()
                    # Seed per round: every round flies new samples, every mode the same ones.
                    run_montecarlo(scenario, per_round, round_number, output, progress=False, **options)
                    per_sample[mode].append((time.perf_counter() - began - carp_times[-1]) / per_round)
                finally:
                    if cluster is not None:
                        cluster.close()
                results[mode] = finished_samples(output, per_round, args.format).to_pylist()
            identical &= all(r == results["loop"] for r in results.values())
    startup = statistics.median(startups)
    medians = {mode: statistics.median(values) for mode, values in per_sample.items()}
    print(f"{args.rounds} rounds of {per_round} samples; cluster start-up {startup:.1f} s, the CARP "
          f"{1e3 * statistics.median(carp_times):.0f} ms (medians, not counted)")
    for mode, value in medians.items():
        spread = ", ".join(f"{1e3 * v:.0f}" for v in per_sample[mode])
        print(f"  {mode:<18} median {1e3 * value:6.1f} ms per sample (rounds: {spread} ms)")
    one, many = medians["dask, 1 worker"], medians[f"dask, {cores} workers"]
    print(f"one worker: {1e3 * one:.1f} ms per sample (target at most {1e3 * TARGET_SAMPLE_S:.0f} ms)")
    print(f"parallel efficiency on {cores} workers: {one / (cores * many):.0%} (target at least {TARGET_EFFICIENCY:.0%})")
    print(f"Dask overhead against the plain loop: {one / medians['loop'] - 1:+.1%}")
    print(f"rows identical across the three modes in every round: {identical}")


if __name__ == "__main__":
    main()
