"""Makes docs/images/performance_polar.png, the README figure: the default case (the model rotor,
``rc.examples.load("model_rotor")``) trimmed over a thrust sweep, C_T/sigma = 0.02 .. 0.09, in
hover and at mu = 0.2: C_T/sigma against C_P/sigma, and the hover figure of merit (FM is a hover
measure; at mu > 0 the same ratio means nothing). A loop of rc.trim, about 1 s.

    python docs/images/make_readme_figure.py     # from the repository root
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import rotorcraft as rc

OUT = Path(__file__).resolve().parent / "performance_polar.png"
THRUST = np.round(np.arange(0.02, 0.0901, 0.01), 3)
ADVANCE_RATIOS = (0.0, 0.2)


def main() -> None:
    base = rc.examples.load("model_rotor")
    runs = {}
    for mu in ADVANCE_RATIOS:
        runs[f"$\\mu$ = {mu:g}"] = [
            rc.trim(rc.load_case(base, overrides={"operating.advance_ratio": mu,
                                                  "trim.targets.CT_over_sigma": float(ct)}))
            for ct in THRUST
        ]
    fig, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.6), layout="constrained")
    rc.plots.performance(runs, ax=left, title=r"model rotor, trimmed ($\beta_{1c}$ = 0)")
    hover = {k: v for k, v in runs.items() if k.endswith("= 0")}
    rc.plots.figure_of_merit(hover, ax=right, title="hover figure of merit")
    fig.savefig(OUT, dpi=90)
    print(f"wrote {OUT} ({OUT.stat().st_size / 1024:.0f} KB)")


if __name__ == "__main__":
    main()
