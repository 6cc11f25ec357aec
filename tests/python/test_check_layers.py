"""scripts/check_layers.py: the repository passes (known violations allowed), and the check
finds upward includes in a synthetic tree (core module order, wake_kernels -> core, base ->
anything) and reports stale allowlist entries."""

import importlib.util
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "check_layers.py"


def load():
    spec = importlib.util.spec_from_file_location("check_layers", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def write(root: Path, rel: str, text: str) -> None:
    path = root / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def test_repository_passes():
    run = subprocess.run([sys.executable, str(SCRIPT)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_upward_includes_are_found(tmp_path):
    cl = load()
    write(tmp_path, "core/aero/a.hpp", '#include "core/rotor/r.hpp"\n#include "core/airfoil/t.hpp"\n')
    write(tmp_path, "core/io/ok.cpp", '#include "core/solvers/s.hpp"\n')  # io may include all
    write(tmp_path, "core/common/c.hpp", '#include "core/numerics/n.hpp"\n')  # same layer
    write(tmp_path, "wake_kernels/k.cpp", '#include "core/common/error.hpp"\n')
    write(tmp_path, "base/b.hpp", '#include "wake_kernels/views.hpp"\n')
    found = {(f, inc) for f, _, inc, _ in cl.violations(tmp_path)}
    assert found == {
        ("core/aero/a.hpp", "core/rotor/r.hpp"),
        ("wake_kernels/k.cpp", "core/common/error.hpp"),
        ("base/b.hpp", "wake_kernels/views.hpp"),
    }
    assert cl.main(["--root", str(tmp_path)]) == 1


def test_unknown_module_fails(tmp_path):
    cl = load()
    write(tmp_path, "core/aero/a.hpp", '#include "core/newthing/x.hpp"\n')
    assert cl.main(["--root", str(tmp_path)]) == 1


def test_known_violations_pass_unless_strict(tmp_path, capsys, monkeypatch):
    # The mechanism, with an allowlist of two entries (the project's own list is empty).
    cl = load()
    monkeypatch.setattr(cl, "KNOWN", {("core/rotor/a.hpp", "core/io/case_input.hpp"): "test",
                                      ("core/rotor/b.hpp", "core/io/case_input.hpp"): "stale"})
    (file, inc), _ = next(iter(cl.KNOWN.items()))
    write(tmp_path, file, f'#include "{inc}"\n')
    assert cl.main(["--root", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "known:" in out and "stale:" in out  # the other entries do not occur here
    assert cl.main(["--root", str(tmp_path), "--strict"]) == 1


def test_the_project_has_no_upward_includes_at_all():
    # Since the architecture change nothing is tolerated: the strict check passes on the tree.
    cl = load()
    assert cl.KNOWN == {}
    assert cl.main(["--strict"]) == 0
