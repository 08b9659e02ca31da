#!/usr/bin/env python3
"""Speed of pair aggjkr against LAMMPS's pair granular (jkr + viscoelastic
damping, no tangential force) on the same deck: one CPE ice aggregate of
r_agg = 32 r (16384 grains; --r-agg 16: 2048), 1 MPI rank, 1 OpenMP thread.

    /usr/bin/python3 bench/pair_speed/run.py [--lmp build/bin/lmp] [--steps 2000] [--reps 3]
        [--r-agg 32] [--sort-off] [--perf] [--friction] [--submodels [--stock]]
        [--plugin aggjkrplugin.so] [--temp 3e5]

The two styles run in turn, --reps times each; the medians are reported:
time per atom-step, the ratio, time per contact, and memory per grain
(LAMMPS's own estimate and the process's peak RSS). --sort-off adds
aggjkr runs without LAMMPS's spatial atom sorting (atom_modify sort 0),
to see what the memory order of the atoms is worth. --perf records one
more aggjkr run with 'perf record' and splits the time into the parts of
the force loop (pass 1: contact state and geometry; pass 2: the
vectorised contact law; pass 3: the force scatter) and the rest.
--friction compares three runs: pair aggjkr frictionless (fix nve, as a
frictionless run integrates), pair aggjkr tangential wada and pair granular
with jkr, mindlin sliding, sds rolling and marshall twisting (both with fix
nve/sphere; in.pair_speed).
--submodels compares pair aggjkr with pair granular running the package's
sub-models (normal and damping aggjkr, tangential linear_nohistory 0 0:
doc/gran_sub_mod_aggjkr.rst; LAMMPS 2Aug2023 or newer), and with --stock
also LAMMPS's own granular jkr + viscoelastic, for the framework's own cost.
--temp sets the grains' temperature (K, LAMMPS's SI): 3e7 is the hot deck,
whose neighbour list is rebuilt every few tens of steps.
--plugin loads an aggjkrplugin.so into lmp first, so that its pair aggjkr
replaces the compiled-in one: the package built with other compiler flags
(e.g. -march=native, see doc/performance.md) without rebuilding LAMMPS.
"""
import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
# perf symbol -> part of the step (first match wins)
PARTS = (("pass 1 (state, geometry)", ("contact_loop",)),
         ("pass 2 (contact law)", ("contact_forces",)),
         ("pass 3 (scatter, tally)", ("evaluate_batch",)),
         ("fix nve", ("FixNVE",)),
         ("neighbor lists, history", ("NPair", "NBin", "Neighbor::", "FixNeighHistory")),
         ("pair granular", ("PairGranular", "GranularModel", "GranSub")))


PLUGIN = None  # --plugin


TEMP = "3e5"  # --temp


def command(lmp, style, data, steps, tangential, sort, friction="no"):
    return [lmp, "-nocite", "-log", "none", "-in", os.path.join(HERE, "in.pair_speed"),
            "-var", "temp", TEMP,
            "-var", "style", style, "-var", "data", data, "-var", "steps", str(steps),
            "-var", "tangential", tangential, "-var", "sort", str(sort),
            "-var", "friction", friction, "-var", "potentials", os.path.join(ROOT, "potentials")] \
        + (["-var", "plugin", PLUGIN] if PLUGIN else [])


def run(lmp, style, data, steps, tangential, workdir, sort=1000, friction="no"):
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    env = dict(os.environ, OMP_NUM_THREADS="1")
    res = subprocess.run(command(lmp, style, data, steps, tangential, sort, friction),
                         capture_output=True, text=True, env=env, cwd=workdir)
    if res.returncode != 0:
        sys.exit(f"{style} run failed:\n{res.stdout[-3000:]}\n{res.stderr[-2000:]}")
    peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    loop = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms",
                     res.stdout)
    mem = re.search(r"Per MPI rank memory allocation \(min/avg/max\) = ([0-9.]+)", res.stdout)
    pair = re.search(r"^Pair\s+\|\s+([0-9.eE+-]+)", res.stdout, re.M)
    builds = re.search(r"Neighbor list builds = (\d+)", res.stdout)
    seconds, nsteps, natoms = float(loop.group(1)), int(loop.group(2)), int(loop.group(3))
    out = dict(us=seconds / (nsteps * natoms) * 1e6,
               pair_us=float(pair.group(1)) / (nsteps * natoms) * 1e6, pair_s=float(pair.group(1)),
               natoms=natoms, nsteps=nsteps, lammps_mb=float(mem.group(1)),
               builds=int(builds.group(1)),
               rss_kb=max(peak_kb, before))
    if style == "aggjkr":
        # contacts: the last column of the thermo rows, averaged
        rows = re.findall(r"^\s+\d+\s+\S+\s+\S+\s+(\d+)\s*$", res.stdout, re.M)
        out["contacts"] = sum(float(r) for r in rows) / len(rows)
    return out


def median_of(runs):
    keys = runs[0].keys()
    return {k: statistics.median(r[k] for r in runs) for k in keys}


def interleaved(args, builder, tangential, variants, tmp):
    """The CPE aggregate of r_agg = args.r_agg r, then args.reps rounds of the
    variants (style, sort interval, friction) in turn; medians per variant."""
    data = os.path.join(tmp, f"cpe{args.r_agg}.data")
    subprocess.run([builder, "cpe", "--r-agg", str(args.r_agg), "--seed", "1", "--out", data],
                   check=True, capture_output=True)
    runs = {v: [] for v in variants}
    for _ in range(args.reps):
        for style, sort, friction in variants:
            runs[(style, sort, friction)].append(
                run(args.lmp, style, data, args.steps, tangential, tmp, sort, friction))
    return data, {v: median_of(r) for v, r in runs.items()}, runs


def perf_breakdown(lmp, data, steps, tangential, workdir):
    if not shutil.which("perf"):
        print("--perf: no perf on PATH")
        return
    rec = os.path.join(workdir, "perf.data")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    subprocess.run(["perf", "record", "-q", "-o", rec] +
                   command(lmp, "aggjkr", data, steps, tangential, 1000),
                   capture_output=True, env=env, cwd=workdir, check=True)
    rep = subprocess.run(["perf", "report", "-i", rec, "--no-children", "--stdio",
                          "--comm", "lmp"], capture_output=True, text=True).stdout
    shares = {}
    for m in re.finditer(r"^\s+([0-9.]+)%\s+.*?\[.\]\s+(.*)$", rep, re.M):
        pct, sym = float(m.group(1)), m.group(2)
        part = next((name for name, keys in PARTS if any(k in sym for k in keys)), "rest")
        shares[part] = shares.get(part, 0.0) + pct
    print("perf, share of the aggjkr run's samples:")
    for name, _ in PARTS + (("rest", ()),):
        if name in shares:
            print(f"  {name:28s} {shares[name]:5.1f}%")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "bin", "lmp"))
    ap.add_argument("--build", default=None, help="aggjkr-build (default: next to lmp)")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--r-agg", type=int, default=32,
                    help="aggregate radius in grain radii (16: its contacts' history fits in L2)")
    ap.add_argument("--sort-off", action="store_true")
    ap.add_argument("--perf", action="store_true")
    ap.add_argument("--friction", action="store_true")
    ap.add_argument("--submodels", action="store_true",
                    help="pair granular with the package's sub-models against pair aggjkr")
    ap.add_argument("--stock", action="store_true",
                    help="with --submodels: also LAMMPS's pair granular jkr + viscoelastic")
    ap.add_argument("--temp", default="3e5",
                    help="grain temperature in K (3e7: the hot deck, a rebuild every ~45 steps)")
    ap.add_argument("--plugin", default=None,
                    help="an aggjkrplugin.so to load into lmp (its styles replace the built-in)")
    args = ap.parse_args()
    args.lmp = os.path.abspath(args.lmp)
    global TEMP
    TEMP = args.temp
    if args.plugin:
        global PLUGIN
        PLUGIN = os.path.abspath(args.plugin)
        if not os.path.isfile(PLUGIN):
            sys.exit(f"--plugin {args.plugin}: no such file")
    builder = args.build or os.path.join(os.path.dirname(args.lmp), "aggjkr-build")
    version = subprocess.run([args.lmp, "-h"], capture_output=True, text=True).stdout
    version = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.*)",
                        version).group(1).strip()
    # 29Sep2021's linear_nohistory aborts ("Neighbor history overflow")
    tangential = "linear_history 0 0 0" if "2021" in version else "linear_nohistory 0 0"
    if args.friction:
        return friction_comparison(args, builder, version, tangential)
    if args.submodels:
        return submodel_comparison(args, builder, version)
    variants = [("granular", 1000, "no"), ("aggjkr", 1000, "no")] + \
        ([("aggjkr", 0, "no")] if args.sort_off else [])
    with tempfile.TemporaryDirectory() as tmp:
        data, res, _ = interleaved(args, builder, tangential, variants, tmp)
        if args.perf:
            perf_breakdown(args.lmp, data, args.steps, tangential, tmp)
    g, a = res[("granular", 1000, "no")], res[("aggjkr", 1000, "no")]
    n = a["natoms"]
    print(f"LAMMPS {version}; {n} grains at {TEMP} K, {args.steps} steps, 1 rank, 1 thread, "
          f"medians of {args.reps} interleaved runs; neighbour list rebuilt "
          f"{a['builds']:.0f} times (aggjkr), {g['builds']:.0f} (granular)"
          + (f"; pair aggjkr from {PLUGIN}" if PLUGIN else ""))
    print(f"{'style':18s} {'us/atom-step':>13s} {'pair us/atom-step':>18s} "
          f"{'LAMMPS MB':>10s} {'bytes/grain':>12s} {'peak RSS MB':>12s}")
    for (style, sort, _), r in res.items():
        label = style + ("" if sort else " (sort off)")
        print(f"{label:18s} {r['us']:13.4f} {r['pair_us']:18.4f} {r['lammps_mb']:10.2f} "
              f"{r['lammps_mb'] * 1048576 / n:12.0f} {r['rss_kb'] / 1024:12.1f}")
    print(f"speed-up aggjkr over granular: {g['us'] / a['us']:.2f}x "
          f"(pair only: {g['pair_us'] / a['pair_us']:.2f}x)")
    print(f"aggjkr: {a['contacts']:.0f} contacts per step, "
          f"{a['pair_s'] / (a['contacts'] * a['nsteps']) * 1e9:.2f} ns of pair time per contact")


def friction_comparison(args, builder, version, tangential):
    variants = [("aggjkr", 1000, "no"), ("aggjkr", 1000, "yes"), ("granular", 1000, "yes")]
    names = dict(zip(variants, ("aggjkr (frictionless)", "aggjkr tangential wada",
                                "granular jkr+mindlin+sds+marshall")))
    with tempfile.TemporaryDirectory() as tmp:
        _, res, runs = interleaved(args, builder, tangential, variants, tmp)
    print(f"LAMMPS {version}; {res[variants[0]]['natoms']} grains, {args.steps} steps, 1 rank, "
          f"1 thread, fix nve/sphere with friction and fix nve without, medians of "
          f"{args.reps} interleaved runs"
          + (f"; pair aggjkr from {PLUGIN}" if PLUGIN else ""))
    print(f"{'style':36s} {'us/atom-step':>13s} {'pair us/atom-step':>18s} {'bytes/grain':>12s}")
    for v, r in res.items():
        print(f"{names[v]:36s} {r['us']:13.4f} {r['pair_us']:18.4f} "
              f"{r['lammps_mb'] * 1048576 / r['natoms']:12.0f}")
    plain, wada, gran = (res[v] for v in variants)
    print(f"wada / frictionless: {wada['us'] / plain['us']:.2f}x per atom-step "
          f"(pair only {wada['pair_us'] / plain['pair_us']:.2f}x; target <= 2.5x)")
    print(f"granular / wada: {gran['us'] / wada['us']:.2f}x per atom-step "
          f"(pair only {gran['pair_us'] / wada['pair_us']:.2f}x; target >= 3x)")
    # this machine's run-to-run noise (10-30%) is mostly other load, which
    # only ever adds time: the fastest of the runs is a second estimate
    fastest = {v: min(r["us"] for r in runs[v]) for v in variants}
    print(f"fastest of {args.reps} runs, us/atom-step: "
          + ", ".join(f"{names[v]} {fastest[v]:.4f}" for v in variants)
          + f"; wada / frictionless {fastest[variants[1]] / fastest[variants[0]]:.2f}x, "
          f"granular / wada {fastest[variants[2]] / fastest[variants[1]]:.2f}x")


def submodel_comparison(args, builder, version):
    variants = [("aggjkr", 1000, "no"), ("granular_aggjkr", 1000, "no")] + \
        ([("granular", 1000, "no")] if args.stock else [])
    names = dict(zip(variants, ("pair aggjkr", "granular + aggjkr sub-models",
                                "granular jkr + viscoelastic")))
    with tempfile.TemporaryDirectory() as tmp:
        _, res, runs = interleaved(args, builder, "linear_nohistory 0 0", variants, tmp)
    a = res[variants[0]]
    print(f"LAMMPS {version}; {a['natoms']:.0f} grains at {TEMP} K, {args.steps} steps, "
          f"1 rank, 1 thread, medians of {args.reps} interleaved runs; "
          f"{a['contacts']:.0f} contacts per step (aggjkr)")
    print(f"{'style':32s} {'us/atom-step':>13s} {'pair us/atom-step':>18s} {'fastest us':>11s}")
    for v in variants:
        r = res[v]
        print(f"{names[v]:32s} {r['us']:13.4f} {r['pair_us']:18.4f} "
              f"{min(x['us'] for x in runs[v]):11.4f}")
    g = res[variants[1]]
    print(f"granular + aggjkr / pair aggjkr: {g['us'] / a['us']:.2f}x per atom-step "
          f"(pair only {g['pair_us'] / a['pair_us']:.2f}x)")
    if args.stock:
        s = res[variants[2]]
        print(f"granular + aggjkr / granular jkr: {g['us'] / s['us']:.2f}x per atom-step "
              f"(pair only {g['pair_us'] / s['pair_us']:.2f}x)")


if __name__ == "__main__":
    main()
