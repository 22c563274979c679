"""Reduced campaigns from Python give the summary.json the CLI writes for the same command
(a few sets, short runs, as tests/apps/campaign_command_test.cpp runs them)."""

import json

import pytest

import freefloat as ff
from conftest import run_cli


def without_wall(summary):
    return {key: value for key, value in summary.items() if key != "wall_seconds"}


def test_planar_campaign_summary_is_the_cli_one(tmp_path):
    summary = ff.run_campaign("planar", only=[1, 33], overrides={"duration": 0.2}, jobs=2)
    out = tmp_path / "cli"
    run_cli("campaign", "planar", "--only", "1,33", "--set", "duration=0.2", "--jobs", "2", "--no-figures",
            "--quiet", "--out", out)
    cli = json.loads((out / "summary.json").read_text())
    assert without_wall(summary) == without_wall(cli)
    assert summary["sets"] == 2 and summary["duration_per_run"] == 0.2
    assert set(summary) >= {"HIL-ASR-MT", "FF-ASR", "FF2-ASR", "reduction_pct", "warnings"}


def test_spatial_campaign_into_a_kept_folder(tmp_path):
    out = tmp_path / "spatial"
    summary = ff.run_campaign("spatial", overrides={"duration": 0.2}, jobs=2, out=out)
    assert (out / "summary.md").is_file() and (out / "figures").is_dir()
    assert summary["FF-TJ"]["duration_s"] == 0.2
    assert summary == json.loads((out / "summary.json").read_text())
    for key in ("pos_rms", "euler_rms", "joint_rms", "dp_rms", "dh_rms"):
        assert summary["FF-OS"][key] >= 0.0


def test_campaign_arguments_are_checked():
    with pytest.raises(ValueError, match="campaign 'orbital'; expected planar, planar-lab or spatial"):
        ff.run_campaign("orbital")
    with pytest.raises(ValueError, match="only: set 99 is not in the campaign"):
        ff.run_campaign("planar", only=[99], overrides={"duration": 0.1})
    with pytest.raises(ValueError, match="only: a planar campaign's option"):
        ff.run_campaign("spatial", only=[1])
    # A bad override is reported as the CLI reports it, before anything runs.
    with pytest.raises(ff.ConfigError) as error:
        ff.run_campaign("planar", overrides={"duration": -1})
    assert str(error.value).startswith("--set duration=-1: duration: ")
    cli = run_cli("campaign", "planar", "--set", "duration=-1", "--no-figures", check=False)
    assert cli.returncode == 1 and cli.stderr == f"freefloat campaign: {error.value}\n"


def test_lab_run_gives_the_clis_lab_json(tmp_path):
    lab = ff.run_campaign("planar-lab", overrides={"duration": 0.5}, jobs=2)
    out = tmp_path / "cli"
    run_cli("campaign", "planar-lab", "--set", "duration=0.5", "--jobs", "2", "--no-figures", "--quiet", "--out", out)
    assert without_wall(lab) == without_wall(json.loads((out / "lab.json").read_text()))
    assert lab["duration"] == 0.5 and len(lab["runs"]) >= 2
