"""Progress bars (tqdm) for sweeps and long solves, shown by default only when someone is
watching: a terminal or a Jupyter kernel. tqdm is optional: without it there is no bar."""

from __future__ import annotations

import sys
import warnings
from typing import Any

__all__ = ["make_bar", "watching"]


def watching() -> bool:
    """True in a terminal (stderr a TTY) or when running in a Jupyter kernel (not merely with
    ipykernel imported, as a test session that executes notebooks has it)."""
    return sys.stderr.isatty() or _in_kernel()


def _in_kernel() -> bool:
    ipython = sys.modules.get("IPython")
    if ipython is None:
        return False
    try:
        shell = ipython.get_ipython()
    except Exception:  # noqa: BLE001 - any IPython oddity: not a kernel
        return False
    return shell is not None and "IPKernelApp" in getattr(shell, "config", {})


def make_bar(progress: bool | None, **tqdm_args: Any) -> Any:
    """A tqdm bar (``tqdm.auto``: a widget in Jupyter), or None when progress is False, or None
    and nobody is watching, or tqdm is missing (with a warning when progress was asked for)."""
    if progress is None:
        progress = watching()
    if not progress:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        warnings.warn("progress=True needs tqdm (pip install tqdm); running without a bar",
                      stacklevel=3)
        return None
    return tqdm(**tqdm_args)
