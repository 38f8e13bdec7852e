"""Crack-severity sweep on a Dask cluster, into a pandas DataFrame.

    pip install ./crates/geardyn-py "dask[distributed]"
    python examples/python/dask_sweep.py

A LocalCluster of two worker processes stands in for a real cluster: with dask-jobqueue, pass
`SLURMCluster(...)` (or PBS, SGE …) instead and the same call runs the cases on its nodes.
The numbers are those of `geardyn sweep` whatever runs them.
"""

from pathlib import Path

from distributed import Client, LocalCluster

import geardyn as gd

ROOT = Path(__file__).resolve().parents[2]


def main():
    case = gd.Case.from_file(ROOT / "examples" / "paper-crack-35.toml")
    vary = {"fault.0.fraction": [0.0, 0.1, 0.2, 0.35, 0.5]}
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        results = gd.sweep(case, vary=vary, executor=client.get_executor())
    results["dte_p2p_um"] = results["dte_m.peak_to_peak"] * 1e6
    columns = ["fault.0.fraction", "status", "dte_p2p_um", "dynamic_factor", "indicators.fm4",
               "indicators.na4"]
    print(results[columns].to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":  # worker processes import this file: run only in the parent
    main()
