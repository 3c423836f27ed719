#!/usr/bin/env python3
"""The peer of `boresight trajectory SURVEY --error-model A001Mc -o OUT.csv`: read the
station list, compute the MWD+SRGM (A001Mc) covariances with welleng, write md, inc, azi,
tvd, north, east and the NEV and HLA covariances as CSV.

    python3 scripts/bench/welleng_uncertainty.py SURVEY.csv OUT.csv [MODEL]

MODEL is welleng's name of the model (default MWD+SRGM; GYRO-NS-CT for A021Gc, ...).
"""
import sys
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import welleng as we  # noqa: E402

src, out = sys.argv[1], sys.argv[2]
model = sys.argv[3] if len(sys.argv) > 3 else "MWD+SRGM"
data = np.loadtxt(src, delimiter=",", skiprows=1)
h = we.survey.SurveyHeader(latitude=60, longitude=2, G=9.80665, b_total=50000.0, dip=72.0,
                           declination=-4.0, convergence=0, azi_reference="true")
s = we.survey.Survey(md=data[:, 0], inc=data[:, 1], azi=data[:, 2], header=h,
                     error_model=model)
c = s.cov_nev
hla = s.cov_hla
cols = [data[:, 0], data[:, 1], data[:, 2], s.tvd, s.n, s.e,
        c[:, 0, 0], c[:, 1, 1], c[:, 2, 2], c[:, 0, 1], c[:, 0, 2], c[:, 1, 2],
        hla[:, 0, 0], hla[:, 1, 1], hla[:, 2, 2], hla[:, 0, 1], hla[:, 0, 2], hla[:, 1, 2]]
np.savetxt(out, np.column_stack(cols), delimiter=",", fmt="%.17g",
           header="md,inc,azi,tvd,north,east,nn,ee,vv,ne,nv,ev,hh,ll,aa,hl,ha,la", comments="")
