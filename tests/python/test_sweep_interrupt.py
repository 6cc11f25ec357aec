"""Ctrl-C during a sweep: a subprocess runs a sweep, the test sends it SIGINT after the first
point, and the sweep must return normally with the completed points kept and the rest marked
``interrupted`` (attribute ``interrupted = 1``).

Serially the signal reaches the running C++ solve (it polls for Ctrl-C on the calling thread)
or the Python code between points; with two worker threads it reaches the waiting main thread,
which lets the running solves finish. The points are the default case at 240 azimuth steps,
about 0.1 s a trim, so that 24 of them outlast the test's reaction by far, and the whole test
takes a few seconds.
"""

from __future__ import annotations

import os
import signal
import site
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import rotorcraft as rc

xr = pytest.importorskip("xarray")
pytest.importorskip("netCDF4")
if sys.platform == "win32":  # pragma: no cover
    pytest.skip("SIGINT to a subprocess is POSIX", allow_module_level=True)

SCRIPT = textwrap.dedent(
    """
    import signal
    import sys
    import rotorcraft as rc

    # Ctrl-C raises KeyboardInterrupt as in an interactive session, even when this test runs
    # under a shell that started it with SIGINT ignored (background jobs inherit SIG_IGN).
    signal.signal(signal.SIGINT, signal.default_int_handler)

    def first(result, done=[]):
        if not done:
            done.append(result)
            print("FIRST POINT DONE", flush=True)

    if __name__ == "__main__":
        case = rc.load_case(rc.examples.load("model_rotor"), {{"solution.azimuth_steps": 240}})
        ds = rc.sweep(case, {{"operating.advance_ratio": [0.1 + 0.01 * i for i in range(24)]}},
                      workers={workers}, progress=False, callback=first)
        rc.save_sweep(ds, sys.argv[1])
        print("SAVED", flush=True)
    """
)


@pytest.mark.parametrize("workers", [None, 2])
def test_ctrl_c_keeps_completed_points(tmp_path: Path, workers: int | None) -> None:
    script = tmp_path / "slow_sweep.py"
    script.write_text(SCRIPT.format(workers=workers))
    out = tmp_path / "partial.nc"
    env = dict(os.environ)
    # The subprocess imports the same rotorcraft package as this test: an installed one from
    # site-packages as it is, a source-tree one through PYTHONPATH.
    package_root = str(Path(os.path.abspath(rc.__file__)).parent.parent)
    if package_root not in site.getsitepackages():
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [package_root, env.get("PYTHONPATH")]))
    proc = subprocess.Popen([sys.executable, str(script), str(out)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)
    try:
        line = proc.stdout.readline()
        assert line.strip() == "FIRST POINT DONE", (line, proc.stderr.read())
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, stderr
    assert "SAVED" in stdout
    assert "sweep interrupted" in stderr  # the warning says how many points were done

    ds = rc.load_sweep(out)
    assert ds.attrs["interrupted"] == 1
    status = list(ds.status.values)
    done = [s for s in status if s == "converged"]
    interrupted = [s for s in status if s == "interrupted"]
    assert len(done) >= 1 and len(interrupted) >= 1, (status, stderr)
    assert len(done) + len(interrupted) == len(status) == 24
    assert ds.CT.where(ds.status == "converged").notnull().sum() == len(done)
    assert ds.CT.where(ds.status == "interrupted").isnull().all()
