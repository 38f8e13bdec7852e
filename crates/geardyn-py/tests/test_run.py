"""The run object: float64 channels without copies, pandas and xarray views, pickling.

References: the run's own summary (samples, columns) and the channel-name contract of SPEC §6
(snake_case with the unit as suffix); pickling must give back identical bits.
"""

import pickle

import numpy as np
import pytest

import geardyn as gd
from conftest import ROOT

CRACK = ROOT / "examples" / "paper-crack-35.toml"


@pytest.fixture(scope="module")
def run():
    return gd.simulate(gd.Case.from_file(CRACK, set=["simulation.revolutions=1"]))


def test_channels_are_float64_arrays_shared_not_copied(run):
    a, b = run["dte_m"], run["dte_m"]
    assert a.dtype == np.float64 and a.ndim == 1 and len(a) == len(run) == run.summary["run"]["samples"]
    assert np.shares_memory(a, b), "every access returns a view of the same buffer"
    assert not a.flags.writeable, "the run's data is read-only; copy it to change it"
    assert run.columns == run.summary["run"]["columns"]
    assert "dte_m" in run and "nope" not in run


def test_an_unknown_channel_is_a_key_error_naming_the_channels(run):
    with pytest.raises(KeyError) as info:
        run["dte"]
    assert "dte_m" in str(info.value)


def test_units_come_with_the_channels(run):
    units = run.units
    assert list(units) == run.columns
    assert (units["t_s"], units["dte_m"], units["mesh_force_n"], units["omega1_rad_s"]) == ("s", "m", "N", "rad/s")


def test_to_pandas_has_the_csv_columns(run):
    df = run.to_pandas()
    assert list(df.columns) == run.columns and len(df) == len(run)
    assert np.array_equal(df["dte_m"].to_numpy(), run["dte_m"])


def test_to_xarray_has_time_as_coordinate_and_units_as_attributes(run):
    pytest.importorskip("xarray")
    ds = run.to_xarray()
    assert np.array_equal(ds["t"].values, run["t_s"]) and ds["t"].attrs["units"] == "s"
    assert ds["dte_m"].dims == ("t",) and ds["dte_m"].attrs["units"] == "m"
    assert np.array_equal(ds["dte_m"].values, run["dte_m"])


def test_a_run_pickles_to_identical_bits(run):
    again = pickle.loads(pickle.dumps(run))
    assert again.summary == run.summary and again.columns == run.columns
    for name in run.columns:
        assert np.array_equal(again[name], run[name], equal_nan=True), name
    assert again.units == run.units


def test_a_case_pickles_and_gives_the_same_run():
    case = gd.Case.from_file(CRACK, set=["simulation.revolutions=1", "fault.0.fraction=0.2"])
    again = pickle.loads(pickle.dumps(case))
    assert again.to_dict() == case.to_dict()
    assert gd.simulate(again).summary == gd.simulate(case).summary


def test_a_case_with_a_relative_table_file_pickles_with_its_directory(tmp_path):
    (tmp_path / "k.csv").write_text(
        "theta1_deg,k_n_per_m\n" + "".join(f"{d},{4e8 + 1e7 * (d % 3)}\n" for d in range(0, 361, 2)))
    text = (ROOT / "examples" / "paper.toml").read_text()
    path = tmp_path / "case.toml"
    path.write_text(text)
    case = gd.Case.from_file(path, set=["stiffness.model=table", "stiffness.file=k.csv"])
    again = pickle.loads(pickle.dumps(case))
    assert gd.stiffness(again)["mean_n_per_m"] == gd.stiffness(case)["mean_n_per_m"]
