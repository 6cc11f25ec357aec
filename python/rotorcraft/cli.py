"""Command-line interface.

``rotorcraft run [CASE] [--json OUT] [--set key.path=value ...] [--no-trim]``
    Solves a case file (or a built-in example by name; none: the default example) and prints a
    summary. Exit status 0 when converged, 1 when the solution or trim did not converge, 2 for
    input errors.
``rotorcraft stability [CASE] [--set key.path=value ...] [--method auto|constant|floquet]
[--json OUT]``
    The stability analysis of a case: prints the mode table (label, frequency in Hz and per
    rev, damping ratio). Exit status 0 when analysed, 1 when the trim failed, 2 for input
    errors.
``rotorcraft examples``
    Lists the built-in cases.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from . import examples
from .analysis import solve, trim
from .case import Case, CaseError, load_case, read_yaml
from .solution import Solution
from .stability import StabilityResult, stability

__all__ = ["main"]


def _parse_set(items: Sequence[str]) -> dict[str, Any]:
    """``key.path=value`` strings -> overrides; values are read as YAML (numbers, true, lists)."""
    out: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        if not sep or not key.strip():
            raise CaseError(
                f"--set: got {item!r}; expected key.path=value, e.g. operating.advance_ratio=0.2",
                "--set",
            )
        out[key.strip()] = read_yaml(text, f"--set {key.strip()}") if text.strip() else None
    return out


def _load(case_arg: str | None, overrides: dict[str, Any]) -> Case:
    if case_arg is None:
        return load_case(examples.load(examples.default_name()), overrides)
    file = Path(case_arg)
    if file.exists() or file.suffix.lower() in (".yaml", ".yml", ".json"):
        return load_case(file, overrides)
    if case_arg in examples.names():
        return load_case(examples.load(case_arg), overrides)
    raise CaseError(
        f"case: got {case_arg!r}; expected a case file (.yaml, .yml, .json) or a "
        f"built-in example: {', '.join(examples.names())}",
        "case",
    )


def _f(x: float, digits: int = 5) -> str:
    return f"{x:.{digits}f}"


def format_summary(solution: Solution) -> str:
    """The readable summary ``rotorcraft run`` prints."""
    s = solution.summary()
    status = s["status"]
    if s["trimmed"]:
        status += f", trim {s['trim_status']}"
    iterations = (
        f"{s['iterations']} ({'trim' if s['trimmed'] else 'inflow'}; "
        f"{s['inflow_iterations']} inflow, {s['revolutions']} revolutions)"
    )
    cyclic = f"{_f(s['cyclic_cos_deg'], 3)} / {_f(s['cyclic_sin_deg'], 3)} deg"
    flapping = " / ".join(_f(s[k], 3) for k in ("beta0_deg", "beta1c_deg", "beta1s_deg"))
    rows: list[tuple[str, str]] = [
        ("case", s["name"]),
        ("status", status + ("" if s["converged"] else "  (NOT CONVERGED)")),
        ("iterations", iterations),
        ("advance ratio mu, mu_z", f"{_f(s['mu'], 4)}, {_f(s['mu_z'], 5)}"),
        ("shaft angle", f"{_f(s['shaft_angle_deg'], 3)} deg (positive aft)"),
        ("collective", f"{_f(s['collective_deg'], 3)} deg"),
        ("cyclic cos / sin", cyclic),
        ("flapping beta0 / 1c / 1s", flapping + " deg"),
    ]
    if "zeta0_deg" in s:
        lag = " / ".join(_f(s[k], 3) for k in ("zeta0_deg", "zeta1c_deg", "zeta1s_deg"))
        rows.append(("lag zeta0 / 1c / 1s", lag + " deg"))
    rows += [
        ("CT / sigma", f"{_f(s['CT_over_sigma'])}   (CT = {s['CT']:.6f})"),
        ("CP / sigma", f"{_f(s['CP_over_sigma'], 6)}   (CP = {s['CP']:.7f})"),
    ]
    # The figure of merit is a hover measure; in forward flight it would only mislead.
    if abs(s["mu"]) < 0.01:
        rows.append(("figure of merit", _f(s["figure_of_merit"], 4)))
    rows += [
        ("CP / sigma induced", _f(s["CP_induced_over_sigma"], 6)),
        ("CP / sigma profile", _f(s["CP_profile_over_sigma"], 6)),
        ("CP / sigma parasite", _f(s["CP_parasite_over_sigma"], 6)),
        ("CP / sigma climb", _f(s["CP_climb_over_sigma"], 6)),
        ("inflow ratio lambda", _f(s["inflow_ratio"])),
        ("tip Mach, solidity", f"{_f(s['tip_mach'], 4)}, {_f(s['sigma'], 4)}"),
    ]
    width = max(len(label) for label, _ in rows)
    return "\n".join(f"{label:<{width}}  {value}" for label, value in rows)


def _cmd_run(args: argparse.Namespace) -> int:
    case = _load(args.case, _parse_set(args.set or []))
    solution = solve(case) if args.no_trim else trim(case)
    print(format_summary(solution))
    if args.json:
        solution.save_json(args.json)
        print(f"wrote {args.json}")
    return 0 if solution.converged else 1


def format_stability(result: StabilityResult) -> str:
    """The readable report ``rotorcraft stability`` prints: the analysis, then the modes."""
    rows = [("case", result.name), ("status", result.status)]
    if result.converged:
        stable = result.stable
        rows += [
            ("method", result.method + (" (exact)" if result.exact_constant
                                        and result.method == "constant" else "")),
            ("coordinates", result.coordinates),
            ("modes", f"{len(result)}" + ("" if stable is None else
                                          ", stable" if stable else ", UNSTABLE (* below)")),
        ]
    else:
        rows.append(("message", result.message))
    width = max(len(label) for label, _ in rows)
    head = "\n".join(f"{label:<{width}}  {value}" for label, value in rows)
    return head + ("\n\n" + result.format_table() if result.converged else "")


def _cmd_stability(args: argparse.Namespace) -> int:
    case = _load(args.case, _parse_set(args.set or []))
    result = stability(case, method=args.method)
    print(format_stability(result))
    if args.json:
        result.save_json(args.json)
        print(f"wrote {args.json}")
    return 0 if result.converged else 1


def format_flight_dynamics(fd: Any) -> str:
    """The report ``rotorcraft flight-dynamics`` prints: the trim, the specific derivatives
    (forces over the mass, moments through the inverse inertia: 1/s, ...) and the modes."""
    import numpy as np
    s = fd.trim.summary()
    lines = [f"case  {fd.case.name}",
             f"speed {fd.speed:.2f} m/s, pitch {s['pitch_attitude_deg']:.3f} deg, "
             f"roll {s['roll_attitude_deg']:.3f} deg",
             "", "stability derivatives (specific: X/m, Y/m, Z/m; I^-1 (L, M, N)); SI, body axes"]
    D = fd.derivatives["specific"].sel(part="total")
    inputs = ["u", "v", "w", "p", "q", "r"] + [n for n in fd.input_list("pilot")]
    pilot = fd.state_space(inputs="pilot")[1]
    header = "      " + "".join(f"{n[:12]:>13}" for n in inputs)
    lines.append(header)
    states = list(fd.states())
    for k, out in enumerate(("X", "Y", "Z", "L", "M", "N")):
        vals = [float(D.sel(output=out, input=n)) for n in inputs[:6]]
        vals += list(pilot[states.index(("u", "v", "w", "p", "q", "r")[k])])
        lines.append(f"{out:<6}" + "".join(f"{v:>13.4g}" for v in vals))
    lines += ["", "(control columns: the state rates per rad of pilot control)", "",
              "modes (coupled 9-state model)"]
    e = fd.eigen()
    lines.append(f"{'mode':<26}{'eigenvalue 1/s':>24}{'freq Hz':>10}{'damping':>10}"
                 f"{'t_half/t_double s':>20}")
    for _, row in e.iterrows():
        ev = row["eigenvalue"]
        t = row["time_to_half_s"] if np.isfinite(row["time_to_half_s"]) else \
            -row["time_to_double_s"] if np.isfinite(row["time_to_double_s"]) else float("nan")
        mark = "" if row["stable"] or abs(ev) < 1e-9 else "  UNSTABLE"
        lines.append(f"{row['mode']:<26}{ev.real:>12.4f}{ev.imag:>+11.4f}i{row['frequency_hz']:>10.4f}"
                     f"{row['damping_ratio']:>10.3f}{t:>20.2f}{mark}")
    lines.append("(t < 0: time to double)")
    return "\n".join(lines)


def _cmd_flight_dynamics(args: argparse.Namespace) -> int:
    from .flight_dynamics import flight_dynamics
    case = _load(args.case or "uh60a", _parse_set(args.set or []))
    fd = flight_dynamics(case)
    print(format_flight_dynamics(fd))
    return 0


def _cmd_examples(args: argparse.Namespace) -> int:
    width = max(len(n) for n in examples.names())
    for name in examples.names():
        mark = " (default)" if name == examples.default_name() else ""
        print(f"{name:<{width}}  {examples.description(name)}{mark}")
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="rotorcraft", description="Rotorcraft analysis.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    run = sub.add_parser(
        "run",
        help="solve a case and print its summary",
        description="Solve a case (trimmed as the case says) and print a "
        "summary. Exit 1 when it did not converge.",
    )
    run.add_argument(
        "case",
        nargs="?",
        metavar="CASE",
        help="case file (.yaml/.yml/.json) or built-in example name "
        f"(default: {examples.default_name()})",
    )
    run.add_argument("--json", metavar="OUT", help="also write the solution as JSON to OUT")
    run.add_argument(
        "--set",
        action="append",
        metavar="KEY.PATH=VALUE",
        help="override a case value (repeatable), e.g. operating.advance_ratio=0.2",
    )
    run.add_argument("--no-trim", action="store_true", help="solve at the fixed controls")
    run.set_defaults(func=_cmd_run)
    st = sub.add_parser(
        "stability",
        help="stability analysis of a case: the mode table",
        description="Trim a case (or, with stability.aerodynamics false, take its blades "
        "without air loads), linearise it and print its modes: label, frequency, damping. "
        "Exit 1 when the trim failed.",
    )
    st.add_argument(
        "case",
        nargs="?",
        metavar="CASE",
        help="case file (.yaml/.yml/.json) or built-in example name "
        f"(default: {examples.default_name()})",
    )
    st.add_argument(
        "--set",
        action="append",
        metavar="KEY.PATH=VALUE",
        help="override a case value (repeatable), e.g. support.damping.x=200",
    )
    st.add_argument("--method", metavar="auto|constant|floquet",
                    help="override stability.method")
    st.add_argument("--json", metavar="OUT", help="also write the result as JSON to OUT")
    st.set_defaults(func=_cmd_stability)
    fdp = sub.add_parser(
        "flight-dynamics",
        help="flight dynamics of an aircraft case: derivatives and modes",
        description="Trim an aircraft case in free flight, take the stability and control "
        "derivatives by finite perturbations and print them with the rigid-body modes. Exit 2 "
        "when the case does not trim.",
    )
    fdp.add_argument("case", nargs="?", metavar="CASE",
                     help="aircraft case file or built-in example name (default: uh60a)")
    fdp.add_argument("--set", action="append", metavar="KEY.PATH=VALUE",
                     help="override a case value (repeatable), e.g. operating.speed=60")
    fdp.set_defaults(func=_cmd_flight_dynamics)
    ex = sub.add_parser("examples", help="list the built-in cases")
    ex.set_defaults(func=_cmd_examples)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        return int(args.func(args))
    except BrokenPipeError:  # output closed early (e.g. piped into head)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except (ValueError, OSError, RuntimeError) as exc:  # CaseError is a ValueError
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
