"""Runs as pandas and xarray tables (pure Python over the arrays of a run)."""

from typing import Any


def run_to_pandas(run: Any) -> Any:
    """The run's channels as a DataFrame, one column per channel in the order of
    ``run.columns`` (the columns of the CLI's timeseries.csv), one row per sample."""
    import pandas as pd

    return pd.DataFrame({name: run[name] for name in run.columns}, columns=list(run.columns))


def run_to_xarray(run: Any) -> Any:
    """The run as an ``xarray.Dataset``: the time ``t`` (s) as the coordinate, every other
    channel a data variable of the same name, each with its unit in ``attrs["units"]``; the
    summary is in ``attrs["summary"]`` as JSON text (netCDF attributes cannot hold dicts)."""
    import json

    try:
        import xarray as xr
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("Run.to_xarray() needs xarray: pip install xarray") from e
    units = run.units
    time = xr.Variable("t", run["t_s"], attrs={"units": units["t_s"], "long_name": "time"})
    data = {
        name: xr.Variable("t", run[name], attrs={"units": units[name]})
        for name in run.columns
        if name != "t_s"
    }
    return xr.Dataset(data, coords={"t": time}, attrs={"summary": json.dumps(run.summary)})
