# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The model and the contact law on their own, without a run: the
compression model on a phi grid (CSV), its figure, and the JKR law's
figure (the paper's Fig. 3)."""
import numpy as np

from ..physics import model
from . import plots


def _model(a):
    r_agg = a.r_agg * model.DEFAULT.r
    phi = np.linspace(a.phi_min, a.phi_max, a.n)
    P, stage = model.pressure(phi, r_agg)
    s = phi / model.DEFAULT.phi_agg
    print("phi,phi_str,P,stage,P_S1,P_S2,P_S3")
    for row in zip(phi, s, P, stage, model.P_S1(s, r_agg), model.P_S2(s, r_agg),
                   model.P_S3(phi, r_agg)):
        print(",".join(f"{v:.6g}" for v in row))


def _plot_model(a):
    r_agg = a.r_agg * model.DEFAULT.r
    if a.tau is not None:
        h = model.solid_height(a.n_agg, r_agg, a.box * r_agg)
        plots.compression_curve(a.out, r_agg, tau=a.tau, solid_height=h)
    else:
        plots.compression_curve(a.out, r_agg, v_wall=a.v_wall)
    print(f"wrote {a.out}")


def _jkr_law(a):
    print(f"wrote {plots.jkr_law(a.out)}")


def register(sub):
    s = sub.add_parser("model", help="the compression model on a phi grid, as CSV")
    s.add_argument("--r-agg", type=float, required=True, help="in grain radii")
    s.add_argument("--phi-min", type=float, default=0.08)
    s.add_argument("--phi-max", type=float, default=0.9)
    s.add_argument("--n", type=int, default=200)
    s.set_defaults(run=_model)
    s = sub.add_parser("plot-model", help="the compression-curve model, shaded below the "
                       "dynamic pressure of an exp squeeze (--tau) or a constant-speed one")
    s.add_argument("--r-agg", type=float, required=True, help="in grain radii")
    s.add_argument("--out", required=True)
    g = s.add_mutually_exclusive_group()
    g.add_argument("--v-wall", type=float, default=None, help="constant wall speed (m/s)")
    g.add_argument("--tau", type=float, default=None, help="exp squeeze time scale (s)")
    s.add_argument("--n-agg", type=int, default=200, help="aggregates in the pile (for --tau)")
    s.add_argument("--box", type=float, default=12.0, help="box side in r_agg (for --tau)")
    s.set_defaults(run=_plot_model)
    s = sub.add_parser("jkr-law", help="a(delta) and F_E(delta) of the JKR law with its "
                       "hysteresis (the paper's Fig. 3)")
    s.add_argument("--out", required=True)
    s.set_defaults(run=_jkr_law)
