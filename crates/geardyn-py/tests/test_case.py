"""The case model from Python: the three constructors, the round trips, and `with_set` as the
CLI's `--set` (the same override rules: key paths, `fault.N.key` indices, exclusive keys).

Reference: the CLI's `geometry --json` and `simulate` outputs for the same file and the same
`--set` arguments; equality is exact (same pipeline, same inputs).
"""

import json

import pytest

import geardyn as gd
from conftest import ROOT, sets

PAPER = ROOT / "examples" / "paper.toml"
CRACK = ROOT / "examples" / "paper-crack-35.toml"


def test_the_three_constructors_give_the_same_case():
    from_file = gd.Case.from_file(PAPER)
    from_toml = gd.Case.from_toml(PAPER.read_text(), base_path=str(PAPER))
    from_dict = gd.Case.from_dict(from_file.to_dict(), base_path=str(PAPER))
    for case in (from_toml, from_dict):
        assert case.to_dict() == from_file.to_dict()
        assert gd.geometry(case) == gd.geometry(from_file)


def test_to_toml_and_to_dict_round_trip():
    case = gd.Case.from_file(CRACK)
    again = gd.Case.from_toml(case.to_toml())
    assert again.to_dict() == case.to_dict()
    d = case.to_dict()
    assert d["pinion"]["teeth"] == 19 and d["fault"][0]["fraction"] == 0.35
    assert isinstance(json.dumps(d), str), "to_dict is plain JSON-like data"


def test_from_dict_takes_a_plain_dict_written_by_hand():
    d = gd.Case.from_file(PAPER).to_dict()
    d["operating"]["speed_rpm"] = 3000  # an int where the file has a float
    assert gd.Case.from_dict(d).to_dict() == gd.Case.from_file(PAPER, set=["operating.speed_rpm=3000"]).to_dict()


OVERRIDES = [
    ["operating.speed_rpm=3000"],
    ["fault.0.fraction=0.2"],
    ["pinion.teeth=21", "stiffness.model=rectangular"],
    ["simulation.duration_s=0.05"],  # replaces the exclusive `revolutions` of the file
]


@pytest.mark.parametrize("overrides", OVERRIDES, ids=["speed", "fault", "teeth+model", "exclusive"])
def test_with_set_strings_equal_the_cli_set(overrides, cli_json):
    case = gd.Case.from_file(CRACK).with_set(overrides)
    assert gd.geometry(case) == cli_json("geometry", CRACK, "--json", *sets(overrides))
    assert gd.stiffness(case, revolutions=1.0).keys() >= {"mean_n_per_m", "curve"}
    d = gd.stiffness(case)
    d.pop("curve")
    assert d == cli_json("stiffness", CRACK, "--json", *sets(overrides))


def test_with_set_dict_values_are_typed_like_the_cli_text(cli, tmp_path):
    case = gd.Case.from_file(CRACK)
    typed = case.with_set({"operating.speed_rpm": 3000, "fault.0.fraction": 0.2,
                           "stiffness.model": "potential_energy", "simulation.revolutions": 2})
    text = case.with_set(["operating.speed_rpm=3000", "fault.0.fraction=0.2",
                          "stiffness.model=potential_energy", "simulation.revolutions=2"])
    assert typed.to_dict() == text.to_dict()
    run = gd.simulate(typed)
    cli("simulate", CRACK, "--out", tmp_path, *sets(["operating.speed_rpm=3000", "fault.0.fraction=0.2",
                                                     "stiffness.model=potential_energy",
                                                     "simulation.revolutions=2"]))
    assert run.summary == json.loads((tmp_path / "summary.json").read_text())


def test_with_set_returns_a_new_case():
    case = gd.Case.from_file(PAPER)
    before = case.to_dict()
    faster = case.with_set({"operating.speed_rpm": 3000})
    assert case.to_dict() == before
    assert faster.to_dict()["operating"]["speed_rpm"] == 3000


def test_from_file_set_equals_with_set():
    a = gd.Case.from_file(CRACK, set=["fault.0.fraction=0.1"])
    b = gd.Case.from_file(CRACK).with_set({"fault.0.fraction": 0.1})
    assert a.to_dict() == b.to_dict()
