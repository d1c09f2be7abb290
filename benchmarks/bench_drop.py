"""Benchmark: coupled drops against the same JSBSim model flown by JSBSim alone, as whole processes.

Run with ``python benchmarks/bench_drop.py [--repeats 7] [--script scripts/flat28-200lb-21000ft.xml]``.

Three processes, alternating, each timed from start to exit (Python's start-up,
the imports, loading the model, the flight; the coupled ones also write their
history and summary):

* ``bare``: JSBSim alone on the same trajectory - the run script as it is, with an
  event at the coupled drop's snatch time that opens the canopy in the reactions
  file's slot 1 as a drag ramp over the coupled drop's filling time (no air
  masses), stepped from Python at the script's step until ground contact, as
  JSBSim's ``ball_chute`` does;
* ``fixed``: ``jsbchute drop SCRIPT --fixed-step --no-plot``, the whole drop at the
  script's step;
* ``default``: ``jsbchute drop SCRIPT --no-plot``, with the step fitted to the
  settled descent.

Before timing, jsbchute's bytecode is compiled (as ``pip install`` does): where
``PYTHONDONTWRITEBYTECODE`` is set, as on this project's machines, every jsbchute
process would otherwise compile its modules again, some 45 ms that an installed
jsbchute never spends.

It prints the medians and the issue's targets: fixed at most 1.1 x bare, default
at most 0.4 x bare; then the same three flights in this process (loading the model
and flying it, no start-up, imports or files), where the fixed costs of a process
do not hide the flight's.
"""

import argparse
import compileall
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SCRIPT = "scripts/flat28-200lb-21000ft.xml"
TARGETS = {"fixed": 1.1, "default": 0.4}


def bare_script(root, script, directory, snatch_time, filling_time, drag_area):
    """The run script with the canopy opened as a plain drag ramp in slot 1 at ``snatch_time``."""
    text = (root / script).read_text()
    ramp = f"""    <event name="drag ramp">
      <condition>simulation/sim-time-sec ge {snatch_time:.9f}</condition>
      <set name="parachutes/slot-1/start-time-sec" value="{snatch_time:.9f}"/>
      <set name="parachutes/slot-1/filling-time-sec" value="{filling_time:.9f}"/>
      <set name="parachutes/slot-1/end-drag-area-ft2" value="{drag_area:.9f}"/>
      <set name="parachutes/slot-1/inflating" value="1"/>
    </event>
  </run>"""
    model = text.split('aircraft="', 1)[1].split('"', 1)[0]
    text = text.replace("  </run>", ramp).replace('initialize="', f'initialize="{root}/aircraft/{model}/')
    path = Path(directory) / "bare.xml"
    path.write_text(text)
    return path


def fly_bare(root, script, quiet=False):
    """The bare process's work: JSBSim alone until ground contact; prints the landing time."""
    import jsbsim

    os.environ.setdefault("JSBSIM_DEBUG", "0")
    fdm = jsbsim.FGFDMExec(str(root))
    fdm.set_debug_level(0)
    fdm.load_script(str(script))
    fdm.run_ic()
    weight_on_wheels = fdm.get_property_manager().get_node("contact/unit/WOW").get_double_value
    run = fdm.run
    while run():
        if weight_on_wheels() >= 0.5:
            break
    if not quiet:
        print(fdm["simulation/sim-time-sec"])


def timed(command):
    start = time.perf_counter()
    completed = subprocess.run(command, capture_output=True, text=True, check=True)
    return time.perf_counter() - start, completed.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--script", default=SCRIPT)
    parser.add_argument("--bare", nargs=2, metavar=("ROOT", "SCRIPT"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.bare:
        fly_bare(Path(args.bare[0]), Path(args.bare[1]))
        return
    import jsbchute
    from jsbchute import Drop
    from jsbchute.coupling.scripts import jsbsim_root

    compileall.compile_dir(Path(jsbchute.__file__).parent, quiet=1)

    root = jsbsim_root()
    reference = Drop(args.script, fixed_step=True).run().summary
    drag_area = reference.canopy["cd"] * 3.141592653589793 * reference.canopy["diameter_ft"] ** 2 / 4
    python = sys.executable
    with tempfile.TemporaryDirectory() as directory:
        bare = bare_script(root, args.script, directory, reference.snatch_time_s, reference.filling_time_s, drag_area)
        commands = {
            "bare": [python, __file__, "--bare", str(root), str(bare)],
            "fixed": [python, "-m", "jsbchute", "drop", args.script, "--fixed-step", "--no-plot",
                      "--output", f"{directory}/fixed"],
            "default": [python, "-m", "jsbchute", "drop", args.script, "--no-plot", "--output", f"{directory}/default"],
        }
        landing = float(timed(commands["bare"])[1])
        times = {key: [] for key in commands}
        flights = {key: [] for key in commands}
        in_process = {"bare": lambda: fly_bare(root, bare, quiet=True),
                      "fixed": lambda: Drop(args.script, fixed_step=True).run(),
                      "default": lambda: Drop(args.script).run()}
        for _ in range(args.repeats):
            for key, command in commands.items():
                times[key].append(timed(command)[0])
                start = time.perf_counter()
                in_process[key]()
                flights[key].append(time.perf_counter() - start)
    medians = {key: statistics.median(values) for key, values in times.items()}
    print(f"{args.script}: the coupled drop lands at {reference.landing_time_s:.1f} s, the bare ramp at {landing:.1f} s "
          f"(whole processes, medians of {args.repeats})")
    for key, value in medians.items():
        ratio = value / medians["bare"]
        target = f"  (target at most {TARGETS[key]:.2f} x)" if key in TARGETS else ""
        print(f"  {key:<8} {value * 1e3:8.1f} ms  {ratio:5.2f} x bare{target}")
    print("the flights alone, in this process:")
    flown = {key: statistics.median(values) for key, values in flights.items()}
    for key, value in flown.items():
        print(f"  {key:<8} {value * 1e3:8.1f} ms  {value / flown['bare']:5.2f} x bare")


if __name__ == "__main__":
    main()
