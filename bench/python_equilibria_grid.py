"""Speed of sailcone.equilibria_grid over 10^6 spins (issue: Python module), to compare with the
C++ benchmarks BM_all_equilibria_and_margins_1e6_spins and BM_equilibrium_table_1e6_spins.
Google Benchmark cannot time a Python call; this reports the median of 7 runs the same way.

    PYTHONPATH=build/release/python python3 bench/python_equilibria_grid.py
"""

import statistics
import time

import numpy as np

import sailcone

case = sailcone.paper_example()
spins = np.linspace(-3.0, 3.0, 1_000_000)
times = []
rows = 0
for _ in range(7):
    t0 = time.perf_counter()
    t = sailcone.equilibria_grid(case, spins)
    times.append(time.perf_counter() - t0)
    rows = len(t)
    del t
print(f"equilibria_grid 1e6 spins: median {statistics.median(times) * 1e3:.1f} ms, "
      f"min {min(times) * 1e3:.1f} ms, {rows} rows")
