#!/usr/bin/env python3
"""Speed of pair granular with the package's sub-models (normal aggjkr,
damping aggjkr, tangential linear_nohistory 0 0: doc/gran_sub_mod_aggjkr.rst)
against pair aggjkr (frictionless) on bench/pair_speed's deck: one CPE ice
aggregate of r_agg = 32 r (16384 grains; --r-agg 16: 2048), 1 MPI rank,
1 OpenMP thread, the two styles in turn --reps times, medians reported.
Needs LAMMPS 2Aug2023 or newer (the sub-model framework).

    /usr/bin/python3 bench/gran_sub_mod/run.py [--lmp build/bin/lmp] [--steps 1000] [--reps 3]
        [--r-agg 32] [--temp 3e5] [--stock]

--stock adds LAMMPS's own pair granular jkr + viscoelastic damping (the
deck's 'granular' style), for the cost of the framework itself.
"""
import argparse
import importlib.util
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# bench/pair_speed/run.py: its deck runner and medians
_spec = importlib.util.spec_from_file_location(
    "pair_speed", os.path.join(ROOT, "bench", "pair_speed", "run.py"))
pair_speed = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(pair_speed)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "bin", "lmp"))
    ap.add_argument("--build", default=None, help="aggjkr-build (default: next to lmp)")
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--r-agg", type=int, default=32)
    ap.add_argument("--temp", default="3e5", help="grain temperature in K")
    ap.add_argument("--stock", action="store_true",
                    help="also LAMMPS's pair granular jkr + viscoelastic")
    args = ap.parse_args()
    args.lmp = os.path.abspath(args.lmp)
    pair_speed.TEMP = args.temp
    builder = args.build or os.path.join(os.path.dirname(args.lmp), "aggjkr-build")
    version = subprocess.run([args.lmp, "-h"], capture_output=True, text=True).stdout
    version = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.*)",
                        version).group(1).strip()
    variants = [("aggjkr", 1000, "no"), ("granular_aggjkr", 1000, "no")] + \
        ([("granular", 1000, "no")] if args.stock else [])
    names = {("aggjkr", 1000, "no"): "pair aggjkr",
             ("granular_aggjkr", 1000, "no"): "granular + aggjkr sub-models",
             ("granular", 1000, "no"): "granular jkr + viscoelastic"}
    with tempfile.TemporaryDirectory() as tmp:
        _, res, runs = pair_speed.interleaved(args, builder, "linear_nohistory 0 0", variants,
                                              tmp)
    a = res[variants[0]]
    print(f"LAMMPS {version}; {a['natoms']:.0f} grains at {args.temp} K, {args.steps} steps, "
          f"1 rank, 1 thread, medians of {args.reps} interleaved runs; "
          f"{a['contacts']:.0f} contacts per step (aggjkr)")
    print(f"{'style':32s} {'us/atom-step':>13s} {'pair us/atom-step':>18s} {'fastest us':>11s}")
    for v in variants:
        r = res[v]
        fastest = min(x["us"] for x in runs[v])
        print(f"{names[v]:32s} {r['us']:13.4f} {r['pair_us']:18.4f} {fastest:11.4f}")
    g = res[variants[1]]
    print(f"granular + aggjkr / pair aggjkr: {g['us'] / a['us']:.2f}x per atom-step "
          f"(pair only {g['pair_us'] / a['pair_us']:.2f}x)")
    if args.stock:
        s = res[variants[2]]
        print(f"granular + aggjkr / granular jkr: {g['us'] / s['us']:.2f}x per atom-step "
              f"(pair only {g['pair_us'] / s['pair_us']:.2f}x)")


if __name__ == "__main__":
    sys.exit(main())
