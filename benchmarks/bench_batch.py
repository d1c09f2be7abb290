"""Benchmark: the opening batch as a whole process, CSV and Parquet.

Run with ``PYTHONPATH=plugin python benchmarks/bench_batch.py [--rows 100000 1000000]
[--formats csv parquet] [--repeats 5] [--compare OTHER/plugin]``. For each number of
rows it generates a cases file of random valid cases (100 to 1,000 lb, 0 to 30,000
ft, 150 to 500 ft/s, the paper's 28 ft canopy) in each format, in a temporary
folder, then runs ``python -m jsbchute opening --cases FILE --output FILE`` as a
child process (Parquet in, Parquet out; CSV in, CSV out), the variants in an
order that rotates from round to round (the machine is shared: its speed
drifts). With ``--compare``, the jsbchute in another source folder (an older
checkout's ``plugin/``) runs the same files in the same rounds, for a before and
after in one run. Printed per row count, format (and tree): the medians over
the rounds of the wall time per case [us], of the CPU time per case (user +
system: steadier than the wall time on a busy machine) and of the child's peak
resident memory [MB] (``ru_maxrss`` of that child alone, from ``os.wait4``);
first the same for a one-row batch, which is mostly the process's start-up and
imports. A run that fails prints the last line of its stderr instead.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

EXTENSIONS = {"csv": ".csv", "parquet": ".parquet"}


def write_cases(n, paths, seed=1):
    """Write ``n`` random valid cases to each of ``paths`` (CSV or Parquet by extension)."""
    import numpy as np
    import pyarrow as pa
    import pyarrow.csv
    import pyarrow.parquet

    rng = np.random.default_rng(seed)
    table = pa.table({
        "weight_lb": rng.uniform(100.0, 1000.0, n),
        "altitude_ft": rng.uniform(0.0, 30000.0, n),
        "velocity_fps": rng.uniform(150.0, 500.0, n),
        "diameter_ft": np.full(n, 28.0),
        "cd": np.full(n, 0.75),
        "porosity": rng.uniform(0.03, 0.08, n),
        "max_diameter_ratio": np.full(n, 0.70),
    })
    for path in paths:
        if Path(path).suffix == ".csv":
            pyarrow.csv.write_csv(table, path)
        else:
            pyarrow.parquet.write_table(table, path)


def generate(n, paths):
    """:func:`write_cases` in a child process: this one stays small, as the batches it starts inherit its
    size in their peak memory (Linux counts a child's resident memory before its exec too)."""
    subprocess.run([sys.executable, __file__, "--write", str(n), *map(str, paths)], check=True)


def run_batch(cases, output, pythonpath=None):
    """Run the batch as a child process; its wall and CPU times [s], peak memory [MB] and stderr.

    ``pythonpath``, if given, is the child's PYTHONPATH (the jsbchute it runs); else it inherits ours.
    """
    command = [sys.executable, "-m", "jsbchute", "opening", "--cases", str(cases), "--output", str(output)]
    environment = None if pythonpath is None else {**os.environ, "PYTHONPATH": str(pythonpath)}
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=environment)
    stderr = child.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(child.pid, 0)
    elapsed = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    child.stderr.close()
    if child.returncode != 0:
        return None, None, None, stderr.strip().splitlines()[-1] if stderr.strip() else f"exit {child.returncode}"
    cpu = usage.ru_utime + usage.ru_stime
    return elapsed, cpu, usage.ru_maxrss / 1024, stderr.strip()  # ru_maxrss is in KiB on Linux


def report(label, runs, n=None):
    """One line: the medians of ``runs`` (wall, CPU, peak memory), per case if ``n`` is given."""
    done = [run for run in runs if run[0] is not None]
    if not done:
        return f"{label}: failed: {runs[0][-1]}"
    wall, cpu, peak = (statistics.median(run[k] for run in done) for k in range(3))
    if n is None:
        return f"{label}: {wall:.3f} s wall, {cpu:.3f} s CPU, peak memory {peak:.0f} MB"
    return (f"{label}: {wall / n * 1e6:.2f} us per case ({wall:.2f} s wall), CPU {cpu / n * 1e6:.2f} us per case, "
            f"peak memory {peak:.0f} MB, medians of {len(done)} runs")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, nargs="+", default=[100_000, 1_000_000])
    parser.add_argument("--formats", nargs="+", choices=list(EXTENSIONS), default=list(EXTENSIONS))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--compare", type=Path, help="another jsbchute source folder (the folder holding the "
                        "jsbchute package, such as an older checkout's plugin/) run in the same rounds")
    parser.add_argument("--write", nargs="+", help=argparse.SUPPRESS)  # N PATH...: the child of generate()
    args = parser.parse_args()
    if args.write:
        write_cases(int(args.write[0]), args.write[1:])
        return
    trees = [("this", None)] + ([("compared", args.compare.resolve())] if args.compare else [])
    variants = [(tree, path, fmt) for tree, path in trees for fmt in args.formats]
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        for n in [1, *args.rows]:
            generate(n, [folder / f"cases-{n}{EXTENSIONS[fmt]}" for fmt in args.formats])
            runs = {variant: [] for variant in variants}
            for round_ in range(args.repeats):
                shift = round_ % len(variants)
                for tree, path, fmt in variants[shift:] + variants[:shift]:
                    runs[tree, path, fmt].append(run_batch(folder / f"cases-{n}{EXTENSIONS[fmt]}",
                                                           folder / f"results-{n}{EXTENSIONS[fmt]}", path))
            for tree, path, fmt in variants:
                label = f"{'one-row batch (start-up)' if n == 1 else f'{n} rows'}, {fmt}" + (
                    f", {tree} tree" if args.compare else "")
                print(report(label, runs[tree, path, fmt], None if n == 1 else n), flush=True)


if __name__ == "__main__":
    main()
