"""`sweep` equals `geardyn sweep`'s results.csv row for row — on threads and on a 2-worker Dask
LocalCluster (the cases run in other processes, the Case travels pickled).

Reference: results.csv of the CLI for the same case and --vary lists. The CSV holds shortest
round-trip numbers; read as text and parsed by Python's float() (correctly rounded; pandas'
fast parser is not always), equality is exact.
"""

import numpy as np
import pandas as pd
import pytest

import geardyn as gd
from conftest import ROOT

CASE = ROOT / "examples" / "paper-crack-35.toml"
SHORT = ["simulation.revolutions=1", "simulation.settle_revolutions=0.5"]
VARY = {"fault.0.fraction": [0, 0.2, 0.5], "operating.speed_rpm": [1200, 3000]}
VARY_CLI = ["fault.0.fraction=0,0.2,0.5", "operating.speed_rpm=1200,3000"]


@pytest.fixture(scope="module")
def cli_results(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    args = ["sweep", CASE, "--out", out, "--jobs", "2"]
    for s in SHORT:
        args += ["--set", s]
    for v in VARY_CLI:
        args += ["--vary", v]
    cli(*args)
    frame = pd.read_csv(out / "results.csv", dtype=str, keep_default_na=False)
    return frame.apply(lambda column: column.map(number_or_text))


def number_or_text(text):
    if text == "":
        return None
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


def same_rows(frame, reference):
    assert list(frame.columns) == list(reference.columns)
    assert len(frame) == len(reference)
    for column in reference.columns:
        got, want = frame[column].tolist(), reference[column].tolist()
        for i, (g, w) in enumerate(zip(got, want)):
            both_missing = (g is None or g != g) and (w is None or w != w)
            assert both_missing or g == w, f"row {i}, {column}: {g!r} != {w!r}"


def test_a_threaded_sweep_equals_the_cli(cli_results):
    case = gd.Case.from_file(CASE, set=SHORT)
    frame = gd.sweep(case, vary=VARY, jobs=2)
    same_rows(frame, cli_results)
    assert (frame["status"] == "ok").all()
    assert frame["dte_m.peak_to_peak"].iloc[2] > frame["dte_m.peak_to_peak"].iloc[0]


def test_a_sweep_on_a_dask_local_cluster_equals_the_cli(cli_results):
    distributed = pytest.importorskip("distributed")
    case = gd.Case.from_file(CASE, set=SHORT)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            frame = gd.sweep(case, vary=VARY, executor=client.get_executor())
    same_rows(frame, cli_results)


def test_failed_cases_are_rows_not_exceptions(cli, tmp_path):
    case = gd.Case.from_file(CASE, set=SHORT)
    frame = gd.sweep(case, vary={"fault.0.fraction": [0.2, 1.0]}, jobs=1)
    assert frame["status"].tolist() == ["ok", "failed"]
    assert "must lie in [0, 1)" in frame["error"].iloc[1]
    assert np.isnan(frame["dynamic_factor"].iloc[1])


def test_a_range_string_is_the_cli_start_stop_count():
    case = gd.Case.from_file(CASE, set=SHORT)
    frame = gd.sweep(case, vary={"fault.0.fraction": "0:0.2:3"}, jobs=1)
    assert frame["fault.0.fraction"].tolist() == pytest.approx([0, 0.1, 0.2], abs=1e-15)


def test_a_bad_vary_is_a_case_error_before_anything_runs():
    case = gd.Case.from_file(CASE, set=SHORT)
    with pytest.raises(gd.CaseError) as info:
        gd.sweep(case, vary={"fault.0.fraction": "0:1:x"})
    assert "count `x` must be a whole number" in str(info.value)
    with pytest.raises(ValueError):
        gd.sweep(case, vary={"fault.0.fraction": [0.1]}, jobs=0)
