#!/usr/bin/env python3
"""Golden trajectories from the published listings (fixtures/reference/) for `check`.

The golden files hold the listings' own numbers under the tool's column names, so the
regression check in .ci/run compares the tool with the publication, not with itself.

    python3 scripts/make_reference_goldens.py
"""
import csv
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent / "fixtures"


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def write(path, header, data):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in data:
            f.write(",".join(r) + "\n")


def main():
    out = ROOT / "golden"
    out.mkdir(exist_ok=True)
    # The vendor report: every trajectory column, unrounded.
    r = rows(ROOT / "reference" / "wellpathpy_well-9H_full.csv")
    keys = ["Measured Depth ( ft )", "Inclination ( deg )", "Azimuth Grid ( deg )", "TVD ( ft )",
            "NS Grid North ( ft )", "EW Grid North ( ft )", "DLS ( deg/100 ft )", "Vertical Section ( ft )"]
    write(out / "well-9H.csv", ["md", "inc", "azi", "tvd", "north", "east", "dls", "vsec"],
          [[x[k] for k in keys] for x in r])
    # The ISCWSA examples: md, inc, azi and the workbook's TVD.
    for n in (1, 2, 3):
        r = rows(ROOT / "reference" / f"iscwsa{n}_mwd_rev5_wellpath_cov.csv")
        write(out / f"iscwsa{n}.csv", ["md", "inc", "azi", "tvd"],
              [[x["md"], x["inc_deg"], x["azi_true_deg"], x["tvd_expected"]] for x in r])
    # The clearance reference well: TVD, north and east printed to 0.1 m.
    r = rows(ROOT / "reference" / "clearance_set_reference_well.csv")
    write(out / "clearance-reference.csv", ["md", "inc", "azi", "tvd", "north", "east"],
          [[x["md"], x["inc_deg"], x["azi_grid_deg"], x["tvd"], x["north"], x["east"]] for x in r])


if __name__ == "__main__":
    main()
