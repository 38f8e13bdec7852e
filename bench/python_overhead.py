"""Python call overhead on the paper case: `geardyn.simulate` (every channel as numpy arrays)
and a sweep case (summary only) against the CLI process (`geardyn simulate`, which also writes
timeseries.csv and summary.json) and the library (criterion, `cargo bench -p geardyn-case
--bench pipeline`). Prints a Markdown table of the minimum and median of repeated runs.

    py=$(crates/geardyn-py/scripts/setup-venv.sh) && "$py" -m pip install ./crates/geardyn-py
    cargo build --release -p geardyn-cli
    "$py" bench/python_overhead.py            # → the table in bench/python.md
"""

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import geardyn as gd

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "examples" / "paper.toml"
REPEATS = 15


def timed(f):
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return min(times), statistics.median(times)


def main():
    cli = ROOT / "target" / "release" / "geardyn"
    case = gd.Case.from_file(PAPER)
    gd.simulate(case)  # warm up (page in the module, numpy)
    with tempfile.TemporaryDirectory() as out:
        rows = [
            ("CLI process: geardyn simulate (writes CSV + JSON)",
             timed(lambda: subprocess.run([str(cli), "simulate", str(PAPER), "--out", out],
                                          check=True, capture_output=True))),
        ]
    rows += [
        ("Python: gd.Case.from_file", timed(lambda: gd.Case.from_file(PAPER))),
        ("Python: gd.simulate(case) (channels → numpy)", timed(lambda: gd.simulate(case))),
        ("Python: one sweep case (summary only)",
         timed(lambda: gd._geardyn._sweep_case(case, 0, "c000000", []))),
        ("Python: gd.simulate(case).to_pandas()", timed(lambda: gd.simulate(case).to_pandas())),
    ]
    print(f"paper.toml, {REPEATS} runs each, Python {sys.version.split()[0]}\n")
    print("| call | min (ms) | median (ms) |\n|---|---:|---:|")
    for name, (best, median) in rows:
        print(f"| {name} | {best * 1e3:.2f} | {median * 1e3:.2f} |")


if __name__ == "__main__":
    main()
