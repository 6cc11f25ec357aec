"""ParaView export of the vortex wake: VTK XML PolyData (``.vtp``) polylines of the tip vortices,
one file per azimuth, and a ``.pvd`` collection that plays them as a time series.

Each file holds the tip vortex of every blade at one time, with the reference blade at
``psi_deg``: blade m (at psi + m 360 / N) carries the vortex stored for the reference blade at
that azimuth. Coordinates are in R, in the hub frame of ``Solution.wake`` (x aft, y toward
psi = 90 deg, z up); point data ``age_deg``, cell data ``blade``. Written as ASCII, readable by
ParaView 5 and by any XML reader; no VTK installation needed.

``write_passages_vtp`` writes the blade-vortex passages (``Wake.passages``) as points where the
vortex crosses the blade, with point data ``psi_deg`` (the reference blade's azimuth, for a
Threshold filter), ``blade``, ``age_deg``, ``miss`` (/ R, vortex above the blade > 0) and
``angle_deg``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from .solution import Wake

__all__ = ["write_passages_vtp", "write_wake_pvd", "write_wake_vtp"]


def _numbers(values: np.ndarray) -> str:
    return " ".join(repr(float(v)) for v in np.ravel(values))


def _write(path: str | os.PathLike[str], text: str) -> Path:
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    return out


def _azimuth_index(wake: Wake, psi_deg: float) -> int:
    J = len(wake.psi_deg)
    return int(np.floor(float(psi_deg) / (360.0 / J) + 0.5)) % J


def write_wake_vtp(wake: Wake, path: str | os.PathLike[str], psi_deg: float = 0.0) -> Path:
    """Writes the tip vortices of all blades at the stored azimuth nearest ``psi_deg``."""
    J, K1 = wake.tip_vortex.shape[:2]
    N = wake.blades
    l = _azimuth_index(wake, psi_deg)
    lines = [wake.tip_vortex[(l + m * J // N) % J] for m in range(N)]
    points = np.concatenate(lines)
    ages = np.tile(wake.age_deg, N)
    connectivity = np.arange(N * K1)
    offsets = (np.arange(N) + 1) * K1
    text = f"""<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="{N * K1}" NumberOfVerts="0" NumberOfLines="{N}" NumberOfStrips="0" NumberOfPolys="0">
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">{_numbers(points)}</DataArray>
      </Points>
      <PointData Scalars="age_deg">
        <DataArray type="Float64" Name="age_deg" format="ascii">{_numbers(ages)}</DataArray>
      </PointData>
      <CellData Scalars="blade">
        <DataArray type="Int32" Name="blade" format="ascii">{" ".join(str(m) for m in range(N))}</DataArray>
      </CellData>
      <Lines>
        <DataArray type="Int64" Name="connectivity" format="ascii">{" ".join(map(str, connectivity))}</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">{" ".join(map(str, offsets))}</DataArray>
      </Lines>
    </Piece>
  </PolyData>
</VTKFile>
"""
    return _write(path, text)


def write_wake_pvd(wake: Wake, folder: str | os.PathLike[str], name: str = "wake") -> Path:
    """Writes one ``.vtp`` per stored azimuth into ``folder`` and ``<name>.pvd`` listing them,
    with the azimuth in degrees as the time value. Returns the ``.pvd`` path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    entries: list[str] = []
    for l, psi in enumerate(wake.psi_deg):
        file = write_wake_vtp(wake, folder / f"{name}_{l:03d}.vtp", psi_deg=float(psi))
        entries.append(f'    <DataSet timestep="{float(psi)!r}" part="0" file="{file.name}"/>')
    body = "\n".join(entries)
    pvd = folder / f"{name}.pvd"
    pvd.write_text(f"""<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1">
  <Collection>
{body}
  </Collection>
</VTKFile>
""", encoding="utf-8")
    return pvd


def write_passages_vtp(wake: Wake, path: str | os.PathLike[str]) -> Path:
    """Writes every close blade-vortex passage as a vertex at the crossing: on blade m at
    radius r and azimuth psi + m 360 / N, at the vortex height (the flapped blade plus the miss
    distance), in the frame of ``write_wake_vtp``."""
    p = wake.passages
    n = len(p)
    J = len(wake.psi_deg)
    azimuth = np.radians(p["psi_deg"] + p["blade"] * 360.0 / wake.blades)
    index = np.floor(np.degrees(azimuth) / (360.0 / J) + 0.5).astype(int) % J
    blade_z = (p["r"] - wake.flap_hinge) * np.sin(np.radians(wake.flap_deg[index]))
    points = np.column_stack([p["r"] * np.cos(azimuth), p["r"] * np.sin(azimuth),
                              blade_z + p["miss"]])
    arrays = "\n".join(
        f'        <DataArray type="{kind}" Name="{name}" format="ascii">{_numbers(p[name])}'
        "</DataArray>"
        for name, kind in (("psi_deg", "Float64"), ("blade", "Float64"), ("age_deg", "Float64"),
                           ("miss", "Float64"), ("angle_deg", "Float64")))
    text = f"""<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="{n}" NumberOfVerts="{n}" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="0">
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">{_numbers(points)}</DataArray>
      </Points>
      <PointData Scalars="miss">
{arrays}
      </PointData>
      <Verts>
        <DataArray type="Int64" Name="connectivity" format="ascii">{" ".join(map(str, range(n)))}</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">{" ".join(str(i + 1) for i in range(n))}</DataArray>
      </Verts>
    </Piece>
  </PolyData>
</VTKFile>
"""
    return _write(path, text)
