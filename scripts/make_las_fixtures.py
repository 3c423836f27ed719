#!/usr/bin/env python3
"""LAS 2.0 directional surveys for the LAS reader's tests, and their expected trajectories
from an independent implementation: wellpathpy's minimum curvature on the curves lasio
reads from each file.

    python3 -m pip install -r scripts/requirements.txt
    python3 scripts/make_las_fixtures.py fixtures/las

Writes, into the folder given:
- vendor_ft.las: the vendor MWD listing of fixtures/reference/wellpathpy_well-9H_full.csv as
  a vendor sends it (feet; `DEPT.F INC.deg AZI.deg TVD.ft +N/-S.ft +E/-W.ft DLS`, positions
  rounded to 0.01 ft as listings print them, NULL in the first DLS), with the magnetic field,
  declination, grid correction and site in ~Well (MFLD, MDIP, MDEC, GRDC, LATI, LONG);
- wrapped_m.las: a well in metres, angles in radians, WRAP YES (the depth on a line of its
  own, the other curves after it), comment lines and the sections in another order;
- vendor_ft.listing.csv: the positions the vendor's listing prints (md, tvd, north, east);
- *.expected.csv: md, tvd, north, east by wellpathpy from the curves lasio read (degrees,
  the file's own length unit).
"""

import csv
import math
import sys
from pathlib import Path

import lasio
import numpy as np
import wellpathpy as wp

ROOT = Path(__file__).resolve().parent.parent


def vendor_rows():
    rows = []
    with open(ROOT / "fixtures/reference/wellpathpy_well-9H_full.csv", newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    for r in csv.DictReader(lines):
        rows.append(
            (
                float(r["Measured Depth ( ft )"]),
                float(r["Inclination ( deg )"]),
                float(r["Azimuth Grid ( deg )"]),
                float(r["TVD ( ft )"]),
                float(r["NS Grid North ( ft )"]),
                float(r["EW Grid North ( ft )"]),
                float(r["DLS ( deg/100 ft )"]),
            )
        )
    return rows


def write_vendor(path):
    rows = vendor_rows()
    out = [
        "~Version Information",
        " VERS.   2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0",
        " WRAP.   NO  : One line per depth step",
        "~Well Information",
        f" STRT.F   {rows[0][0]:.2f} : START DEPTH",
        f" STOP.F   {rows[-1][0]:.2f} : STOP DEPTH",
        " STEP.F   0.00 : STEP",
        " NULL.    -999.25 : NULL VALUE",
        " COMP.    Example Drilling : COMPANY",
        " WELL.    9H : WELL",
        " SRVC.    Example MWD : SERVICE COMPANY",
        " MFLD.nT  32150.0 : Magnetic field strength",
        " MDIP.deg -12.5 : Magnetic dip angle",
        " MDEC.deg -1.8 : Magnetic declination",
        " GRDC.deg 0.42 : Grid correction",
        " LATI.deg 4.36179 : Latitude",
        " LONG.deg 8.36616 : Longitude",
        "~Curve Information",
        " DEPT.F      : Measured depth",
        " INC.deg     : Inclination",
        " AZI.deg     : Azimuth (grid)",
        " TVD.ft      : True vertical depth",
        " +N/-S.ft    : North-south displacement",
        " +E/-W.ft    : East-west displacement",
        " DLS.deg/100ft : Dog-leg severity",
        "~ASCII",
    ]
    listing = ["md,tvd,north,east"]
    for k, (md, inc, azi, tvd, ns, ew, dls) in enumerate(rows):
        dls_text = "-999.25" if k == 0 else f"{dls:.2f}"
        out.append(f" {md!r} {inc!r} {azi!r} {tvd:.2f} {ns:.2f} {ew:.2f} {dls_text}")
        listing.append(f"{md!r},{tvd:.2f},{ns:.2f},{ew:.2f}")
    path.write_text("\n".join(out) + "\n")
    # The listing's own positions, as printed, to hold the tool's against.
    path.with_suffix(".listing.csv").write_text("\n".join(listing) + "\n")


def synthetic_metres():
    """Vertical to 300 m, a build of 3 deg / 30 m turning right, then a hold to 1500 m."""
    md, inc, azi = [], [], []
    for k in range(0, 51):
        m = 30.0 * k
        i = 0.0 if m <= 300 else min(60.0, (m - 300) / 30 * 3)
        a = 20.0 + max(0.0, m - 300) * 0.05
        md.append(m)
        inc.append(i)
        azi.append(a % 360.0)
    return md, inc, azi


def write_wrapped(path):
    md, inc, azi = synthetic_metres()
    out = [
        "# A survey in metres, angles in radians, wrapped",
        "~Curve Information",
        " MD.M        : Measured depth",
        " INCL.RAD    : Inclination",
        " HAZI.RAD    : Hole azimuth",
        "~Version Information",
        " VERS.   2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0",
        " WRAP.   YES : Several lines per depth step",
        "~Well Information",
        " NULL.    -999.25 : NULL VALUE",
        " WELL.    W-1 : WELL",
        "~Parameter Information",
        " RUN.     1 : Run number",
        "~Other",
        " Made by scripts/make_las_fixtures.py",
        "~A",
    ]
    for m, i, a in zip(md, inc, azi):
        out.append(f"{m!r}")
        out.append(f"  {math.radians(i)!r} {math.radians(a)!r}")
    path.write_text("\n".join(out) + "\n")


def expected(las_path, out_path):
    las = lasio.read(str(las_path))
    keys = [c.mnemonic for c in las.curves]
    md = np.array(las.index, dtype=float)
    inc = np.array(las[keys[1]], dtype=float)
    azi = np.array(las[keys[2]], dtype=float)
    if las.curves[1].unit.upper().startswith("RAD"):
        inc, azi = np.degrees(inc), np.degrees(azi)
    tvd, north, east, _ = wp.mincurve.minimum_curvature(md, inc, azi)
    with open(out_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["md", "tvd", "north", "east"])
        for row in zip(md, tvd, north, east):
            w.writerow([repr(float(x)) for x in row])


def main():
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "fixtures/las")
    folder.mkdir(parents=True, exist_ok=True)
    write_vendor(folder / "vendor_ft.las")
    write_wrapped(folder / "wrapped_m.las")
    for name in ("vendor_ft", "wrapped_m"):
        expected(folder / f"{name}.las", folder / f"{name}.expected.csv")
    print(f"LAS fixtures written to {folder}")


if __name__ == "__main__":
    main()
