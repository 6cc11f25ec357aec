"""Command line: ``rotorcraft examples``, ``rotorcraft run`` and their exit status.

Exit status: 0 converged, 1 not converged (after printing), 2 input errors ("error: ..." on
stderr).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

import pytest
import rotorcraft as rc
import yaml
from conftest import CONTRACT_KEYS
from rotorcraft.cli import main


def test_examples_lists_the_builtin_cases(capsys):
    assert main(["examples"]) == 0
    out = capsys.readouterr().out
    lines = out.strip().splitlines()
    assert len(lines) == len(rc.examples.names())
    for line, name in zip(lines, rc.examples.names()):
        assert line.startswith(name)
        assert rc.examples.description(name) in line
    assert "(default)" in lines[0] and lines[0].startswith(rc.examples.default_name())


def test_missing_case_file_exits_2(tmp_path, capsys):
    assert main(["run", str(tmp_path / "nothing.yaml")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: case: got ") and "no such file" in err


def test_unknown_case_name_exits_2(capsys):
    assert main(["run", "no_such_example"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: case: got 'no_such_example'") and "model_rotor" in err


def test_bad_case_exits_2_naming_the_key(tmp_path, capsys):
    data = rc.examples.load("model_rotor")
    data["rotor"]["radius"] = -0.5
    file = tmp_path / "bad.yaml"
    file.write_text(yaml.safe_dump(data))
    assert main(["run", str(file), "--json", str(tmp_path / "out.json")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: rotor.radius: got -0.5; ")
    assert not (tmp_path / "out.json").exists()


@pytest.mark.parametrize(
    "setting, text",
    [
        ("operating.advance_rat=0.2", "operating.advance_rat: got 0.2; unknown key path"),
        ("noequals", "--set: got 'noequals'; expected key.path=value"),
        ("operating.advance_ratio=fast", "operating.advance_ratio: got 'fast' (str)"),
        (
            "inflow.wake.solver=scully",
            "expected one of: relaxation, age_integration",
        ),
    ],
)
def test_bad_set_exits_2(capsys, setting, text):
    assert main(["run", "--set", setting]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and text in err


def test_usage_error_exits_2(capsys):
    with pytest.raises(SystemExit) as info:
        main(["run", "--no-such-option"])
    assert info.value.code == 2


def test_run_default_case_writes_json(tmp_path, capsys):
    out = tmp_path / "out.json"
    status = main(["run", "--json", str(out)])
    printed = capsys.readouterr().out
    data = json.loads(out.read_text())
    for key in CONTRACT_KEYS:
        assert key in data
    assert data["name"] == "model rotor (Part II section 4)"
    assert status == (0 if data["converged"] else 1)
    assert data["case"] == rc.load_case(rc.examples.load("model_rotor")).data
    assert set(data["arrays"]) == {"inflow", "sections", "motion", "hub", "trim", "info"}
    for label in (
        "status",
        "collective",
        "flapping",
        "CT / sigma",
        "CP / sigma",
        "CP / sigma induced",
        "iterations",
    ):
        assert label in printed
    # The figure of merit is a hover measure: not printed at mu = 0.15.
    assert "figure of merit" not in printed
    # The trim targets of the default case are met when it converged.
    if data["converged"]:
        assert data["CT_over_sigma"] == pytest.approx(0.08, abs=1e-4)
        assert data["beta1c_deg"] == pytest.approx(0.0, abs=1e-3)


def test_run_hover_prints_figure_of_merit(capsys):
    status = main(["run", "caradonna_tung", "--no-trim"])
    assert status == 0
    assert "figure of merit" in capsys.readouterr().out


def test_run_example_by_name_with_overrides_and_no_trim(tmp_path, capsys):
    out = tmp_path / "ct.json"
    status = main(
        [
            "run",
            "caradonna_tung",
            "--no-trim",
            "--set",
            "controls.collective_deg=5",
            "--json",
            str(out),
        ]
    )
    data = json.loads(out.read_text())
    assert status == (0 if data["converged"] else 1)
    assert data["collective_deg"] == pytest.approx(5.0)
    assert data["trimmed"] is False
    assert "Caradonna-Tung" in capsys.readouterr().out


def test_run_case_file(tmp_path, capsys):
    file = tmp_path / "case.json"
    file.write_text(json.dumps(rc.examples.load("caradonna_tung")))
    status = main(["run", str(file)])
    assert status in (0, 1)
    assert "CT / sigma" in capsys.readouterr().out


def test_not_converged_exits_1(capsys):
    status = main(["run", "--set", "trim.max_iterations=1", "--set", "trim.tolerance=1e-12"])
    printed = capsys.readouterr().out
    assert status == 1
    assert "NOT CONVERGED" in printed and "CT / sigma" in printed


def test_python_dash_m_runs_the_cli():
    env = dict(os.environ)
    result = subprocess.run(
        [sys.executable, "-m", "rotorcraft", "examples"],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    assert "model_rotor" in result.stdout


def test_console_script_when_installed():
    exe = shutil.which("rotorcraft")
    if exe is None:
        pytest.skip("the rotorcraft console script is not installed")
    result = subprocess.run(
        [exe, "examples"], capture_output=True, text=True, timeout=60, check=False
    )
    assert result.returncode == 0 and "caradonna_tung" in result.stdout
