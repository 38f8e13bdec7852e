"""geardyn.dataset: the library's data set as a pyarrow Table / pandas DataFrame, chunk for chunk
the bytes `geardyn dataset` writes (so the same records, seeds and splits as the CLI), and bad
specs raising CaseError with the spec key."""

from pathlib import Path

import pytest

import geardyn as gd
from geardyn import _geardyn

ROOT = Path(__file__).resolve().parents[3]

SPEC = """
base = "examples/paper.toml"
seed = 5
realisations = 2
records_per_chunk = 3
set = ["stiffness.model=potential_energy", "simulation.duration_s=0.05",
       "simulation.settle_revolutions=0.5", "simulation.rtol=1e-6", "simulation.atol=1e-10"]
[signal]
channel = "dte_m"
sample_rate_hz = 20000.0
[[label]]
kind = "healthy"
[[label]]
kind = "stiffness_reduction"
severity = [0.3]
[speed_rpm]
values = [1200.0, 1500.0]
[noise_snr_db]
values = [25.0]
"""


def test_chunks_are_the_bytes_the_cli_writes(cli, tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC.replace('"examples/paper.toml"', f'"{ROOT / "examples" / "paper.toml"}"'))
    cli("dataset", spec, "--out", tmp_path / "out")
    plan = _geardyn.DatasetPlan.load(text=SPEC, root=str(ROOT))
    assert (plan.records, plan.chunks) == (8, 3)
    for c in range(plan.chunks):
        written = (tmp_path / "out" / "data" / f"part-{c:06d}.parquet").read_bytes()
        assert plan.run_chunk(c) == written, f"chunk {c}"


def test_the_table_and_the_frame():
    table = gd.dataset(SPEC, jobs=2, root=ROOT)
    assert table.num_rows == 8
    assert table.column("record_id").to_pylist() == list(range(8))
    assert table.schema.field("signal").type.value_type == "float"
    assert set(table.column("split").to_pylist()) <= {"train", "validation", "test"}
    assert b"geardyn" in table.schema.metadata
    frame = gd.dataset(SPEC, jobs=1, root=ROOT, pandas=True)
    assert list(frame.columns) == table.column_names
    assert frame["label"].tolist()[:4] == ["healthy"] * 4
    assert frame["label"].tolist()[4:] == ["stiffness_reduction fraction=0.3"] * 4
    assert len(frame["signal"][0]) == 1001  # 0.05 s at 20 kHz, both ends written
    # One physical case (label, speed) is in one split only.
    assert (frame.groupby("group_id")["split"].nunique() == 1).all()


def test_a_bad_spec_names_its_key():
    with pytest.raises(gd.CaseError) as e:
        gd.dataset(SPEC.replace("severity = [0.3]", "severity = [1.5]"), root=ROOT)
    assert e.value.key == "label.1.severity"
    with pytest.raises(gd.CaseError) as e:
        gd.dataset(SPEC.replace('channel = "dte_m"', 'channel = "nope"'), root=ROOT)
    assert e.value.key == "signal.channel"


def test_the_accelerometer_example_is_the_cli_bytes(cli, tmp_path):
    # The shipped sensor spec (signal.channel = "sensor": the base case's [sensor] record at
    # 20 kHz behind a 4 kHz housing resonance): the same records from Python as from the CLI.
    spec = ROOT / "examples" / "dataset-accelerometer.toml"
    cli("dataset", spec, "--out", tmp_path / "out")
    plan = _geardyn.DatasetPlan.load(path=str(spec))
    assert (plan.records, plan.chunks) == (48, 3)
    for c in range(plan.chunks):
        written = (tmp_path / "out" / "data" / f"part-{c:06d}.parquet").read_bytes()
        assert plan.run_chunk(c) == written, f"chunk {c}"
    frame = gd.dataset(spec, jobs=2, pandas=True)
    assert (frame["sample_rate_hz"] == 20000.0).all()
    assert plan.manifest()["signal"] == {"channel": "sensor", "unit": "m/s^2", "sample_rate_hz": 20000.0}
