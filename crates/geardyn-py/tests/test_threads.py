"""The GIL is released while a run integrates: two threads run two cases side by side.

Prints the throughput of two threads against one (issue 11 asks for >= 1.6x on 2 cores). Not
asserted: wall time depends on the machine's load (CI shares its cores). What is asserted is
that the threaded runs give the serial runs' numbers.
"""

import os
import time
from concurrent.futures import ThreadPoolExecutor

import geardyn as gd
from conftest import ROOT


def test_two_threads_throughput_is_printed_and_results_are_unchanged(capsys):
    case = gd.Case.from_file(ROOT / "examples" / "paper-crack-35.toml", set=["simulation.revolutions=8"])
    cases = [case.with_set({"fault.0.fraction": f}) for f in (0.1, 0.2, 0.3, 0.4)]
    gd.simulate(cases[0])  # warm up
    start, cpu = time.perf_counter(), time.process_time()
    serial = [gd.simulate(c).summary for c in cases]
    one, one_cpu = time.perf_counter() - start, time.process_time() - cpu
    start, cpu = time.perf_counter(), time.process_time()
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = [r.summary for r in pool.map(gd.simulate, cases)]
    two, two_cpu = time.perf_counter() - start, time.process_time() - cpu
    assert threaded == serial
    # CPU time / wall time: how many cores the process kept busy (2 when the GIL is released
    # and the machine has two idle cores; less when other processes hold them).
    with capsys.disabled():
        print(f"\n[throughput] 4 runs: 1 thread {one:.2f} s ({one_cpu / one:.2f} cores busy), "
              f"2 threads {two:.2f} s ({two_cpu / two:.2f} cores busy): {one / two:.2f}x; "
              f"load average {os.getloadavg()[0]:.1f}")
