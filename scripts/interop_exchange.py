#!/usr/bin/env python3
"""WITSML 1.4.1.1 and LAS 2.0 outputs read back by real consumers (a check, not a
dependency: the tool never needs Python).

    python3 scripts/interop_exchange.py target/release/boresight

For the well-9H vendor listing (feet, `trajectory`) and the demo ROS 2 log (`process`):
- the WITSML document is parsed by komle-plus's WITSML 1.4.1.1 schema bindings, both the
  read bindings (`komle.bindings.v1411.read.witsml.CreateFromDocument`: element order,
  types, enumerations) and the stricter write bindings (required elements), each in a
  process of its own (the two cannot be imported together);
- every station's md, tvd, incl, azi, dispNs, dispEw, vertSect and dls equal the CSV's
  columns within 1e-6 (the issue's bound; the tool writes the shortest round-trip text, so
  the difference found is printed too), with the uom of the run's units;
- the LAS file is read by lasio: the curves equal the CSV's columns within 1e-9 relative
  (the file holds full precision), MD is the index, NULL is -999.25;
- `trajectory` reads the WITSML file back and gives the same trajectory as from the CSV.
Exits 1 on any difference.
"""

import csv
import math
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

CASES = [
    (
        "well-9H",
        ["trajectory", str(ROOT / "fixtures/reference/wellpathpy_well-9H_full.csv"),
         "--units", "ft", "--vs-azimuth", "177.43"],
        "ft",
    ),
    (
        "demo_ros2",
        ["process", str(ROOT / "fixtures/logs/demo_ros2.mcap"),
         "--calibration", str(ROOT / "fixtures/solve/probe.toml"), "--declination", "3.5",
         "--ref-b-total", "50000", "--ref-dip", "65", "--error-model", "A001Mc"],
        "m",
    ),
]

PAIRS = [("md", "md"), ("tvd", "tvd"), ("incl", "inc"), ("azi", "azi"),
         ("dispNs", "north"), ("dispEw", "east"), ("vertSect", "vsec"), ("dls", "dls")]

KOMLE = r"""
import json, sys
kind, path = sys.argv[1], sys.argv[2]
if kind == "read":
    from komle.bindings.v1411.read import witsml
else:
    from komle.bindings.v1411.write import witsml
doc = witsml.CreateFromDocument(open(path).read())
assert len(doc.trajectory) == 1, "one trajectory"
out = []
for s in doc.trajectory[0].trajectoryStation:
    row = {"type": str(s.typeTrajStation)}
    for name in %r:
        m = getattr(s, name)
        if m is not None:
            row[name] = [float(m.value()), str(m.uom)]
    if s.valid is not None:
        row["b_total"] = float(s.valid.magTotalFieldCalc.value())
    if s.rawData is not None:
        row["gz"] = float(s.rawData.gravAxialRaw.value())
    if s.matrixCov is not None:
        c = s.matrixCov
        row["cov"] = {k: [float(getattr(c, v).value()), str(getattr(c, v).uom)] for k, v in
                      [("nn", "varianceNN"), ("ne", "varianceNE"), ("nv", "varianceNVert"),
                       ("ee", "varianceEE"), ("ev", "varianceEVert"), ("vv", "varianceVertVert")]}
    out.append(row)
print(json.dumps(out))
""" % ([p[0] for p in PAIRS],)


COV = r"""
import sys
kind, path = sys.argv[1], sys.argv[2]
if kind == "read":
    from komle.bindings.v1411.read import witsml
else:
    from komle.bindings.v1411.write import witsml
doc = witsml.CreateFromDocument(open(path).read())
s = doc.trajectory[0].trajectoryStation[1]
c = s.matrixCov
assert c is not None and float(c.varianceNN.value()) == 1.5 and str(c.varianceNN.uom) == "ft2"
assert float(s.magTotalFieldReference.value()) == 50000.0
print(f"varianceNN {float(c.varianceNN.value())} {c.varianceNN.uom}, {len(doc.trajectory[0].trajectoryStation)} stations")
"""


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def number(text):
    return float(text) if text not in ("", None) else math.nan


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target/release/boresight")
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name, args, units in CASES:
            outs = {}
            for ext in ("csv", "xml", "las"):
                outs[ext] = tmp / f"{name}.{ext}"
                subprocess.run([binary, *args, "-o", str(outs[ext])], check=True,
                               stderr=subprocess.DEVNULL)
            rows = read_csv(outs["csv"])
            import json
            worst = 0.0
            for kind in ("read", "write"):
                got = subprocess.run([sys.executable, "-c", KOMLE, kind, str(outs["xml"])],
                                     check=True, capture_output=True, text=True)
                stations = json.loads(got.stdout)
                if len(stations) != len(rows):
                    print(f"{name}: komle ({kind}) found {len(stations)} stations, CSV {len(rows)}")
                    failures += 1
                    continue
                length = "ft" if units == "ft" else "m"
                for i, (s, r) in enumerate(zip(stations, rows)):
                    for element, column in PAIRS:
                        want = number(r[column])
                        if element not in s:
                            if not math.isnan(want):
                                print(f"{name}: station {i + 1} has no <{element}>")
                                failures += 1
                            continue
                        value, uom = s[element]
                        expected_uom = {"incl": "dega", "azi": "dega"}.get(
                            element, f"dega/{'100ft' if units == 'ft' else '30m'}"
                            if element == "dls" else length)
                        if uom != expected_uom:
                            print(f"{name}: station {i + 1} <{element}> uom {uom}, wanted {expected_uom}")
                            failures += 1
                        d = abs(value - want)
                        worst = max(worst, d)
                        if d > 1e-6:
                            print(f"{name}: station {i + 1} <{element}> {value} != CSV {want}")
                            failures += 1
                    if name == "demo_ros2" and i > 0 and "b_total" not in s:
                        print(f"{name}: station {i + 1} has no valid/magTotalFieldCalc")
                        failures += 1
                    # The error model's covariance, as matrixCov in m2.
                    if "nn" in r:
                        cov = s.get("cov")
                        if cov is None:
                            print(f"{name}: station {i + 1} has no matrixCov")
                            failures += 1
                            continue
                        for column, (value, uom) in cov.items():
                            want = number(r[column])
                            if uom != f"{length}2" or abs(value - want) > 1e-12 * max(1.0, abs(want)):
                                print(f"{name}: station {i + 1} matrixCov {column} {value} {uom} != CSV {want}")
                                failures += 1
                covs = sum(1 for s in stations if "cov" in s)
                print(f"{name}: WITSML parsed by komle-plus {kind} bindings, {len(stations)} stations, "
                      f"largest difference from the CSV {worst:.3g}"
                      + (f", matrixCov on {covs} of them equal to the CSV's nn..vv" if "nn" in rows[0] else ""))

            import lasio
            las = lasio.read(str(outs["las"]))
            worst = 0.0
            if las.curves[0].mnemonic != "MD" or las.well["NULL"].value != -999.25:
                print(f"{name}: LAS index {las.curves[0].mnemonic}, NULL {las.well['NULL'].value}")
                failures += 1
            columns = ["md", "inc", "azi", "tvd", "north", "east", "dls", "vsec"]
            if "nn" in rows[0]:
                columns += ["nn", "ee", "vv", "ne", "nv", "ev", "sigma_h", "sigma_l", "sigma_a"]
            for column in columns:
                curve = las[column.upper()]
                for i, r in enumerate(rows):
                    want, value = number(r[column]), float(curve[i])
                    if math.isnan(want) and math.isnan(value):
                        continue
                    d = abs(value - want)
                    worst = max(worst, d / max(1.0, abs(want)))
                    if d > 1e-9 * max(1.0, abs(want)):
                        print(f"{name}: LAS {column} row {i + 1}: {value} != CSV {want}")
                        failures += 1
            print(f"{name}: LAS read by lasio {lasio.__version__}, {len(las.index)} rows, "
                  f"{len(las.curves)} curves, largest relative difference {worst:.3g}")

            again = tmp / f"{name}-again.csv"
            extra = ["--units", units]
            if "--vs-azimuth" in args:
                extra += ["--vs-azimuth", args[args.index("--vs-azimuth") + 1]]
            subprocess.run([binary, "trajectory", str(outs["xml"]), *extra, "-o", str(again)],
                           check=True, stderr=subprocess.DEVNULL)
            back = read_csv(again)
            worst = 0.0
            for column in ("md", "inc", "azi", "tvd", "north", "east", "dls", "vsec"):
                for a, b in zip(rows, back):
                    d = abs(number(a[column]) - number(b[column]))
                    worst = max(worst, d)
            if len(back) != len(rows) or worst > 1e-9:
                print(f"{name}: trajectory of the WITSML file differs: {len(back)} rows, "
                      f"largest difference {worst}")
                failures += 1
            print(f"{name}: trajectory read back from WITSML: {len(back)} rows, "
                  f"largest difference {worst:.3g}")
        # A document with a covariance (what an error model adds: matrixCov from the nn ...
        # columns), the reference field, rawData and QC comments: the fuzz seed written by
        # the tool's own writer, through both bindings.
        seed = ROOT / "fuzz/seeds/witsml/process-ft.xml"
        for kind in ("read", "write"):
            check = subprocess.run([sys.executable, "-c", COV, kind, str(seed)],
                                   capture_output=True, text=True)
            if check.returncode != 0:
                print(f"matrixCov document ({kind} bindings): {check.stderr.strip()[-400:]}")
                failures += 1
            else:
                print(f"matrixCov document parsed by komle-plus {kind} bindings: {check.stdout.strip()}")
    if failures:
        print(f"interop: {failures} differences")
        sys.exit(1)
    print("interop: WITSML and LAS outputs read back with the CSV's numbers")


if __name__ == "__main__":
    main()
