#!/usr/bin/env python3
"""Speed of pair aggjkr against LAMMPS's pair granular (jkr + viscoelastic
damping, no tangential force) on the same deck: one CPE ice aggregate of
r_agg = 32 r (16384 grains), 1000 steps, 1 MPI rank, 1 OpenMP thread.

    /usr/bin/python3 bench/pair_speed/run.py [--lmp build/bin/lmp] [--steps 1000]

Prints the time per atom-step of each style, their ratio, and memory per
grain (LAMMPS's own estimate and the process's peak RSS).
"""
import argparse
import os
import re
import resource
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run(lmp, style, data, steps, tangential, workdir):
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    cmd = [lmp, "-nocite", "-log", "none", "-in", os.path.join(HERE, "in.pair_speed"),
           "-var", "style", style, "-var", "data", data, "-var", "steps", str(steps),
           "-var", "tangential", tangential,
           "-var", "potentials", os.path.join(ROOT, "potentials")]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    res = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=workdir)
    if res.returncode != 0:
        sys.exit(f"{style} run failed:\n{res.stdout[-3000:]}\n{res.stderr[-2000:]}")
    peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    loop = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms",
                     res.stdout)
    mem = re.search(r"Per MPI rank memory allocation \(min/avg/max\) = ([0-9.]+)", res.stdout)
    pair = re.search(r"^Pair\s+\|\s+([0-9.eE+-]+)", res.stdout, re.M)
    seconds, nsteps, natoms = float(loop.group(1)), int(loop.group(2)), int(loop.group(3))
    return dict(us=seconds / (nsteps * natoms) * 1e6, pair_us=float(pair.group(1)) /
                (nsteps * natoms) * 1e6, natoms=natoms, lammps_mb=float(mem.group(1)),
                rss_kb=max(peak_kb, before))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "bin", "lmp"))
    ap.add_argument("--build", default=None, help="aggjkr-build (default: next to lmp)")
    ap.add_argument("--steps", type=int, default=1000)
    args = ap.parse_args()
    args.lmp = os.path.abspath(args.lmp)
    builder = args.build or os.path.join(os.path.dirname(os.path.realpath(args.lmp)), "..",
                                         "bin", "aggjkr-build")
    if not os.path.exists(builder):
        builder = os.path.join(os.path.dirname(args.lmp), "aggjkr-build")
    version = subprocess.run([args.lmp, "-h"], capture_output=True, text=True).stdout
    version = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.*)",
                        version).group(1).strip()
    # 29Sep2021's linear_nohistory aborts ("Neighbor history overflow")
    tangential = "linear_history 0 0 0" if "2021" in version else "linear_nohistory 0 0"
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "cpe32.data")
        subprocess.run([builder, "cpe", "--r-agg", "32", "--seed", "1", "--out", data],
                       check=True, capture_output=True)
        res = {s: run(args.lmp, s, data, args.steps, tangential, tmp)
               for s in ("granular", "aggjkr")}
    n = res["aggjkr"]["natoms"]
    print(f"LAMMPS {version}; {n} grains, {args.steps} steps, 1 rank, 1 thread")
    print(f"{'style':10s} {'us/atom-step':>13s} {'pair us/atom-step':>18s} "
          f"{'LAMMPS MB':>10s} {'bytes/grain':>12s} {'peak RSS MB':>12s}")
    for s, r in res.items():
        print(f"{s:10s} {r['us']:13.4f} {r['pair_us']:18.4f} {r['lammps_mb']:10.2f} "
              f"{r['lammps_mb'] * 1048576 / n:12.0f} {r['rss_kb'] / 1024:12.1f}")
    print(f"speed-up aggjkr over granular: {res['granular']['us'] / res['aggjkr']['us']:.2f}x "
          f"(pair only: {res['granular']['pair_us'] / res['aggjkr']['pair_us']:.2f}x)")


if __name__ == "__main__":
    main()
