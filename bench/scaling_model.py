# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""A scaling model for the paper's pile sizes, computed (nothing here is run).

For N grains at filling factor phi in the pile's region (L x L x H), P cores
as R = P / T MPI ranks of T OpenMP threads: LAMMPS's brick grid for R ranks
(the factorisation of least subdomain surface, as it picks it for the
starting box), each rank's subdomain a x b x c, its ghosts within the ghost
cutoff r_c of its faces, and the bytes sent per step (forward: x and v, 6
doubles per ghost; reverse: f, 3 doubles). At the start (phi = 0.075, the
RBD height) and at phi = 0.6 with fix balance keeping the same grid on the
compressed pile (the z cut planes follow the grains down).

The projected wall time of a full compression (phi 0.075 -> 0.6, exp
squeeze, dt = 2e-11 s) is c N S / P (1 + g / 2): c the core-seconds per
atom-step measured here on one core (argument --cost), S the steps, g the
ghost/owned ratio averaged over the start and end states, half of a ghost's
neighbours being pairs the rank computes (newton on). It leaves out the
network, so it is a lower bound on real machines.

    /usr/bin/python3 bench/scaling_model.py [--cost 1.0e-7] [--thread-efficiency 1.0]
"""
import argparse
import itertools
import math

R_GRAIN = 1e-7
R_CUT = 2 * R_GRAIN + 0.8255 * 1.020e-9 + 2e-8     # 2r + |delta_c| + skin
BYTES_PER_GHOST = 9 * 8                             # x, v forward; f reverse


def grid(ranks, box):
    """LAMMPS's choice: px py pz = ranks with the least subdomain surface."""
    best = None
    for px in range(1, ranks + 1):
        if ranks % px:
            continue
        for py in range(1, ranks // px + 1):
            if (ranks // px) % py:
                continue
            pz = ranks // (px * py)
            a, b, c = box[0] / px, box[1] / py, box[2] / pz
            area = a * b + b * c + a * c
            if best is None or area < best[0] - 1e-30:
                best = (area, (px, py, pz))
    return best[1]


def ghosts_per_rank(box, layout, phi):
    n = phi / (4.0 / 3.0 * math.pi * R_GRAIN ** 3)       # grains per volume
    a, b, c = (box[k] / layout[k] for k in range(3))
    owned = n * a * b * c
    # periodic in x and y; in z the walls bound the pile (no ghosts beyond)
    ex = 2 * R_CUT          # periodic: ghosts on both sides even for one rank
    ez = 2 * R_CUT if layout[2] > 1 else 0.0
    ghost = n * ((a + ex) * (b + ex) * (c + ez) - a * b * c)
    return owned, ghost


def case(n_grains, r_agg_r, cores, threads, cost, tau):
    r_agg = r_agg_r * R_GRAIN
    L = 12 * r_agg
    phi0, phi1 = 0.075, 0.6
    H0 = n_grains * 4 / 3 * math.pi * R_GRAIN ** 3 / (L * L * phi0)
    ranks = cores // threads
    layout = grid(ranks, (L, L, H0))
    out = {}
    for name, phi in (("start", phi0), ("end", phi1)):
        H = H0 * phi0 / phi
        owned, ghost = ghosts_per_rank((L, L, H), layout, phi)
        out[name] = (owned, ghost, ghost * BYTES_PER_GHOST)
    g = 0.5 * (out["start"][1] / out["start"][0] + out["end"][1] / out["end"][0])
    steps = tau * math.log(phi1 / phi0) / 2e-11
    hours = cost * n_grains * steps / cores * (1 + 0.5 * g) / 3600
    return layout, out, g, steps, hours


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cost", type=float, default=1.0e-7,
                    help="core-seconds per atom-step on one core (measured: doc/performance.md)")
    ap.add_argument("--thread-efficiency", type=float, default=1.0,
                    help="speed-up of T threads over 1, divided by T (measured: doc/performance.md)")
    a = ap.parse_args()
    print(f"ghost cutoff {R_CUT:.4g} m; {BYTES_PER_GHOST} bytes per ghost and step; "
          f"cost {a.cost:.3g} core-s per atom-step, thread efficiency {a.thread_efficiency:g}")
    print("| grains | cores | layout | ranks grid | owned/rank start, end | ghost/owned start, end "
          "| MB sent per rank-step start, end | wall time of a full compression (h) |")
    print("|---|---|---|---|---|---|---|---|")
    for n, r_agg_r, tau in ((3_276_800, 32, 2e-4), (26_214_400, 64, 4e-4)):
        for cores, threads in itertools.product((64, 512, 4096), (1, 4, 8)):
            if cores // threads < 1:
                continue
            cost = a.cost / (a.thread_efficiency if threads > 1 else 1.0)
            layout, out, g, steps, hours = case(n, r_agg_r, cores, threads, cost, tau)
            s, e = out["start"], out["end"]
            print(f"| {n:,} | {cores} | {cores // threads} x {threads} | "
                  f"{layout[0]}x{layout[1]}x{layout[2]} | {s[0]:.0f}, {e[0]:.0f} | "
                  f"{s[1] / s[0]:.2f}, {e[1] / e[0]:.2f} | {s[2] / 1e6:.3f}, {e[2] / 1e6:.3f} | "
                  f"{hours:.2f} |")
    print("steps of a full compression (phi 0.075 -> 0.6): "
          f"{2e-4 * math.log(8) / 2e-11:.3g} at tau = 2e-4 s, {4e-4 * math.log(8) / 2e-11:.3g} "
          "at 4e-4 s")


if __name__ == "__main__":
    main()
