"""Benchmark: the opening batch as a whole process, CSV and Parquet.

Run with ``PYTHONPATH=plugin python benchmarks/bench_batch.py [--rows 100000 1000000]
[--formats csv parquet] [--repeats 5]``. For each number of rows it generates a
cases file of random valid cases (100 to 1,000 lb, 0 to 30,000 ft, 150 to 500
ft/s, the paper's 28 ft canopy) in each format, in a temporary folder, then runs
``python -m jsbchute opening --cases FILE --output FILE`` as a child process
(Parquet in, Parquet out; CSV in, CSV out), the formats in an order that rotates
from round to round (the machine is shared: its speed drifts). Printed per row
count and format: the median over the rounds of the wall time per case [us] and
of its CPU time per case (user + system: steadier than the wall time on a
shared machine) and of the child's peak resident memory [MB] (``ru_maxrss`` of
that child alone, from ``os.wait4``), and the wall time of a one-row batch,
which is mostly the process's start-up and imports. A run that fails prints the
last line of its stderr instead.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv
import pyarrow.parquet

EXTENSIONS = {"csv": ".csv", "parquet": ".parquet"}


def random_cases(n, seed=1):
    """``n`` valid cases as an Arrow table of the batch's columns."""
    rng = np.random.default_rng(seed)
    return pa.table({
        "weight_lb": rng.uniform(100.0, 1000.0, n),
        "altitude_ft": rng.uniform(0.0, 30000.0, n),
        "velocity_fps": rng.uniform(150.0, 500.0, n),
        "diameter_ft": np.full(n, 28.0),
        "cd": np.full(n, 0.75),
        "porosity": rng.uniform(0.03, 0.08, n),
        "max_diameter_ratio": np.full(n, 0.70),
    })


def write_cases(table, path):
    if path.suffix == ".csv":
        pyarrow.csv.write_csv(table, path)
    else:
        pyarrow.parquet.write_table(table, path)


def run_batch(cases, output):
    """Run the batch as a child process; its wall and CPU times [s], peak memory [MB] and stderr."""
    command = [sys.executable, "-m", "jsbchute", "opening", "--cases", str(cases), "--output", str(output)]
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    stderr = child.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(child.pid, 0)
    elapsed = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    child.stderr.close()
    if child.returncode != 0:
        return None, None, None, stderr.strip().splitlines()[-1] if stderr.strip() else f"exit {child.returncode}"
    cpu = usage.ru_utime + usage.ru_stime
    return elapsed, cpu, usage.ru_maxrss / 1024, stderr.strip()  # ru_maxrss is in KiB on Linux


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, nargs="+", default=[100_000, 1_000_000])
    parser.add_argument("--formats", nargs="+", choices=list(EXTENSIONS), default=list(EXTENSIONS))
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        for fmt in args.formats:
            write_cases(random_cases(1), folder / f"one{EXTENSIONS[fmt]}")
        startup = {}
        for fmt in args.formats:
            runs = [run_batch(folder / f"one{EXTENSIONS[fmt]}", folder / f"one-out{EXTENSIONS[fmt]}")
                    for _ in range(args.repeats)]
            if runs[0][0] is None:
                startup[fmt] = f"failed: {runs[0][-1]}"
            else:
                startup[fmt] = (f"{statistics.median(run[0] for run in runs):.3f} s wall, "
                                f"{statistics.median(run[1] for run in runs):.3f} s CPU")
        print("one-row batch (start-up): " + "; ".join(f"{fmt} {value}" for fmt, value in startup.items()))
        for n in args.rows:
            table = random_cases(n)
            for fmt in args.formats:
                write_cases(table, folder / f"cases-{n}{EXTENSIONS[fmt]}")
            del table
            times = {fmt: [] for fmt in args.formats}
            cpu_times = {fmt: [] for fmt in args.formats}
            memory = {fmt: [] for fmt in args.formats}
            failures = {}
            for round_ in range(args.repeats):
                shift = round_ % len(args.formats)
                for fmt in args.formats[shift:] + args.formats[:shift]:
                    cases = folder / f"cases-{n}{EXTENSIONS[fmt]}"
                    elapsed, cpu, peak, stderr = run_batch(cases, folder / f"results-{n}{EXTENSIONS[fmt]}")
                    if elapsed is None:
                        failures[fmt] = stderr
                    else:
                        times[fmt].append(elapsed)
                        cpu_times[fmt].append(cpu)
                        memory[fmt].append(peak)
            for fmt in args.formats:
                if fmt in failures:
                    print(f"{n} rows, {fmt}: failed: {failures[fmt]}")
                    continue
                wall, cpu = statistics.median(times[fmt]), statistics.median(cpu_times[fmt])
                print(f"{n} rows, {fmt}: {wall / n * 1e6:.2f} us per case ({wall:.2f} s wall), "
                      f"CPU {cpu / n * 1e6:.2f} us per case, peak memory {statistics.median(memory[fmt]):.0f} MB, "
                      f"medians of {len(times[fmt])} runs")


if __name__ == "__main__":
    main()
