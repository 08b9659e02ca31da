# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Bad input by generation: decks written from the documented syntax of
every command of the package (pair_style and pair_coeff aggjkr, material
files, fix wall/aggjkr, the four agg/* computes, data files), and
aggjkr-build command lines, each with one argument made malformed (NaN,
inf, negative, zero, huge, missing, extra, text). Each must end with an
error message or run correctly; a signal (segfault, abort), a run past the
time limit or a NaN in thermo is a failure.

    /usr/bin/python3 tests/faults/fuzz_input.py --lmp build/bin/lmp \\
        --builder build/bin/aggjkr-build --potentials potentials -n 2000 --seed 1

Prints the counts by command and outcome; exits 1 on any failure.
Outcomes: ran (the deck finished, thermo finite), error-named (an ERROR
line that names the mutated keyword or value), error (an ERROR line that
names neither), the failures crash, hang, nan, silent (stopped without an
error message), and core-hang: LAMMPS's read_data stuck on a coordinate of
1e300 in a periodic box, before the package runs (reported, not a failure
of the package)."""
import argparse
import collections
import os
import random
import re
import subprocess
import sys
import tempfile

BAD = ["nan", "inf", "-inf", "-1", "0", "1e300", "-1e300", "abc", "1e-300", "2.5.5"]

GRAINS = """units si
atom_style sphere
atom_modify map array
boundary p p f
region box block -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7
create_box 2 box
fix mol all property/atom mol ghost yes
create_atoms 1 single 0 0 0
create_atoms 1 single 1.99e-7 0 0
create_atoms 2 single 0 2.5e-7 -2e-7
set atom 1 mol 1
set atom 2 mol 2
set atom 3 mol 3
set group all diameter 2e-7
set group all density 1000
velocity all set 0.1 0 -0.2
comm_modify vel yes
neighbor 2e-8 bin
timestep 1e-11
"""

# the documented commands, as token lists; each entry: (command, tokens,
# indices of the tokens that may be mutated)
PAIR_STYLES = [["pair_style", "aggjkr"],
               ["pair_style", "aggjkr", "tangential", "wada"],
               ["pair_style", "aggjkr", "tangential", "none", "check_cores", "no"]]
PAIR_COEFF_NUM = ["pair_coeff", "*", "*", "7e9", "0.25", "0.1", "0.7168", "8e-10"]
WALL = ["fix", "walls", "all", "wall/aggjkr", "zlo", "-5e-7", "zhi", "5e-7",
        "squeeze", "exp", "1e-6", "material", "7e9", "0.25", "0.1", "0.7168", "8e-10",
        "tangential", "none", "resume", "no"]
COMPUTES = {
    "agg/contact": ["compute", "c", "all", "agg/contact", "chunk", "1e-7", "bins", "9",
                    "dmax", "2.5e-8", "forces", "yes"],
    "agg/velocity": ["compute", "c", "all", "agg/velocity", "chunk", "walls", "1e-7"],
    "agg/coordination": ["compute", "c", "all", "agg/coordination"],
    "agg/section": ["compute", "c", "all", "agg/section", "walls", "10"],
}
MATERIAL_LINE = ["ice", "7e9", "0.25", "0.1", "0.7168", "8e-10"]
# what an error calls each material value (E nu gamma C_D xi_r_crit), by
# the value's index in PAIR_COEFF_NUM, MATERIAL_LINE and WALL
MATERIAL_WORDS = [("young", "e =", " e is"), ("poisson", "nu"), ("gamma", "surface energy"),
                  ("damping", "c_d"), ("xi_r_crit", "rolling")]
PAIR_COEFF_NAMES = {3 + i: w for i, w in enumerate(MATERIAL_WORDS)}
MATERIAL_NAMES = {1 + i: w for i, w in enumerate(MATERIAL_WORDS)}
WALL_NAMES = {12 + i: w for i, w in enumerate(MATERIAL_WORDS)}
BUILDER = {
    "cpe": ["cpe", "--r-agg", "10", "--radius", "1e-7", "--phi-agg", "0.5", "--seed", "3"],
    "rbd": ["rbd", "--n-spheres", "5", "--r-agg", "8", "--box", "6", "--seed", "3"],
    "pile": ["pile", "--n-agg", "3", "--r-agg", "10", "--box", "6", "--phi-agg", "0.5",
             "--radius", "1e-7", "--seed", "3", "--density", "1000", "--E", "7e9",
             "--nu", "0.25", "--gamma", "0.1"],
}


def mutate(tokens, rng, first, names=None):
    """One argument of tokens[first:] replaced by a bad value, dropped, or
    followed by an extra token; returns (tokens, the token it names)."""
    t = list(tokens)
    if first >= len(t):    # a command without arguments: one too many
        t.append(rng.choice(BAD + ["extra"]))
        return t, [t[-1], t[first - 1]]
    k = rng.randrange(first, len(t))
    how = rng.random()
    # the keyword before a value names it (numbers and '*' name nothing)
    named = t[k - 1] if k > first and not re.match(r"^([-+]?\.?\d|\*$)", t[k - 1]) else t[k]
    # a positional value is named by its parameter (names[k]: words an
    # error may use for it)
    words = list(names.get(k, ())) if names else []
    if named.startswith("--"):    # aggjkr-build's messages may say 'gamma' for '--gamma'
        words.append(named.lstrip("-"))
    if how < 0.7:
        bad = rng.choice(BAD)
        t[k] = bad
        return t, [named, bad, tokens[k]] + spelled(bad) + words
    if how < 0.85:
        del t[k]
        # the parser then reads the next token in its place, or misses one
        after = t[k:k + 2]
        return t, [named, tokens[k]] + after + words
    t.insert(k + 1, rng.choice(BAD + ["extra"]))
    # a value too many: the parser may stumble on the one it displaced
    return t, [named, tokens[k], t[k + 1]] + t[k + 2:k + 3] + spelled(t[k + 1])


def spelled(value):
    """How a message may print a bad number: 1e300 as 1e+300."""
    try:
        v = float(value)
    except ValueError:
        return []
    return [f"{v:g}", f"{v}"]


def deck_for(kind, rng, potentials, work):
    """A deck with one malformed argument in the command of this kind."""
    ice = os.path.join(potentials, "ice.aggjkr")
    style = rng.choice(PAIR_STYLES)
    pair = [" ".join(style), f"pair_coeff * * {ice} ice ice"]
    wall = " ".join(WALL[:11])
    computes = ["compute chunk all chunk/atom molecule"]
    thermo = ["pe", "ke"]
    needs = []
    if kind == "pair_style":
        t, needs = mutate(style, rng, 2)    # not the style's name: LAMMPS looks that up
        pair[0] = " ".join(t)
    elif kind == "pair_coeff":
        t, needs = mutate(PAIR_COEFF_NUM, rng, 3, PAIR_COEFF_NAMES)
        pair[1] = " ".join(t)
    elif kind == "material file":
        line, needs = mutate(MATERIAL_LINE, rng, 1, MATERIAL_NAMES)
        path = os.path.join(work, "bad.aggjkr")
        with open(path, "w") as f:
            f.write("# UNITS: si\n" + " ".join(line) + "\n")
        pair[1] = f"pair_coeff * * {path} ice ice"
    elif kind == "fix wall/aggjkr":
        t, needs = mutate(WALL, rng, 4, WALL_NAMES)
        wall = " ".join(t)
    elif kind.startswith("compute "):
        name = kind.split()[1]
        t, needs = mutate(COMPUTES[name], rng, 4)
        computes.append(" ".join(t))
        thermo.append("c_c[1][1]" if name == "agg/section" else "c_c[1]")    # its array
    text = GRAINS + "\n".join(pair) + "\n" + wall + "\nfix nve all nve\n"
    if kind.startswith("compute "):
        text += "\n".join(computes) + "\n"
    text += f"thermo_style custom step {' '.join(thermo)}\nthermo 10\nrun 20\n"
    return text, needs


def data_deck(rng, potentials, work):
    """A data file of grains, one of them malformed: overlapping (same
    centre), zero, negative, NaN or huge diameter, NaN or inf position."""
    rows = [[1, 1, 2e-7, 1000, 0.0, 0.0, 0.0], [2, 1, 2e-7, 1000, 1.99e-7, 0.0, 0.0],
            [3, 1, 2e-7, 1000, 0.0, 2.5e-7, 0.0]]
    k = rng.randrange(3)
    what = rng.choice(["overlap", "diameter", "position", "density"])
    if what == "overlap":
        rows[k][4:7] = rows[(k + 1) % 3][4:7]
        needs = []
    elif what == "diameter":
        rows[k][2] = rng.choice(["0", "-2e-7", "nan", "inf", "1e300", "1"])
        needs = ["diameter", "radius", str(rows[k][2])]
    elif what == "position":
        bad = rng.choice(["nan", "inf", "-inf", "1e300"])
        rows[k][4 + rng.randrange(3)] = bad
        needs = ["coord", "position", "outside", "box", f"'{bad}'"]
    else:
        bad = rng.choice(["0", "-1000", "nan", "inf"])
        rows[k][3] = bad
        needs = ["density", "mass", f"'{bad}'"]
    path = os.path.join(work, "grains.data")
    with open(path, "w") as f:
        f.write("grains\n\n3 atoms\n1 atom types\n\n-5e-7 5e-7 xlo xhi\n-5e-7 5e-7 ylo yhi\n"
                "-5e-7 5e-7 zlo zhi\n\nAtoms # sphere\n\n")
        for r in rows:
            f.write(" ".join(str(v) for v in r) + "\n")
    text = (f"units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
            f"read_data {path}\ncomm_modify vel yes\nneighbor 2e-8 bin\ntimestep 1e-11\n"
            f"pair_style aggjkr\npair_coeff * * {os.path.join(potentials, 'ice.aggjkr')} ice\n"
            "fix nve all nve\nthermo_style custom step pe ke\nthermo 10\nrun 20\n")
    return text, needs


def classify(rc, out, needs, timed_out):
    if timed_out:
        # LAMMPS's read_data puts a coordinate of 1e300 back into a periodic
        # box one box length at a time (Domain::remap), before any of the
        # package's code runs: counted apart, a LAMMPS core limit
        tail = out.strip().splitlines()[-1:] if out.strip() else [""]
        return "core-hang" if "reading atoms" in tail[0] else "hang"
    if rc < 0 or rc in (134, 136, 139):
        return "crash"
    errors = [l for l in out.splitlines() if l.startswith("ERROR") or "error:" in l]
    if errors:
        last = errors[-1].lower()
        # a name counts as a word of its own ('nu' is not in 'number')
        if not needs or any(n and re.search(r"(?<![a-z0-9_])" + re.escape(n.lower()) +
                                            r"(?![a-z0-9_])", last) for n in needs):
            return "error-named"
        return "error"
    if rc != 0:
        return "silent"
    # thermo rows: a NaN or inf in any column
    if re.search(r"^\s*\d+\s.*\b(nan|inf)\b", out, re.I | re.M):
        return "nan"
    return "ran"


def run_one(cmd, cwd, timeout):
    try:
        res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout,
                             env=dict(os.environ, OMP_NUM_THREADS="1"))
        return res.returncode, res.stdout + res.stderr, False
    except subprocess.TimeoutExpired as e:
        out = e.stdout or ""
        return 124, out.decode(errors="replace") if isinstance(out, bytes) else out, True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--builder", required=True)
    ap.add_argument("--potentials", required=True)
    ap.add_argument("-n", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=30.0)
    ap.add_argument("--keep", help="folder for the decks that failed")
    ap.add_argument("--unnamed", type=int, default=0,
                    help="print the mutation and the error line of this many decks whose error "
                         "names neither the mutated keyword nor the value")
    a = ap.parse_args()
    a.lmp, a.builder, a.potentials = (os.path.abspath(p) for p in (a.lmp, a.builder, a.potentials))
    rng = random.Random(a.seed)
    kinds = (["pair_style", "pair_coeff", "material file", "fix wall/aggjkr", "data file",
              "aggjkr-build"] + [f"compute {c}" for c in COMPUTES])
    counts = collections.defaultdict(collections.Counter)
    failures, unnamed = [], []
    with tempfile.TemporaryDirectory() as work:
        for n in range(a.n):
            kind = kinds[n % len(kinds)]
            if kind == "aggjkr-build":
                mode = rng.choice(sorted(BUILDER))
                t, needs = mutate(BUILDER[mode], rng, 1)
                cmd = [a.builder] + t + ["--out", os.path.join(work, "b.data")]
                rc, out, hung = run_one(cmd, work, a.timeout)
                text = " ".join(cmd)
            else:
                if kind == "data file":
                    text, needs = data_deck(rng, a.potentials, work)
                else:
                    text, needs = deck_for(kind, rng, a.potentials, work)
                deck = os.path.join(work, "in.fuzz")
                with open(deck, "w") as f:
                    f.write(text)
                rc, out, hung = run_one(["stdbuf", "-o0", a.lmp, "-nocite", "-log", "none",
                                         "-in", deck], work, a.timeout)
            outcome = classify(rc, out, needs, hung)
            for name in ("bad.aggjkr", "grains.data"):    # what the deck read
                path = os.path.join(work, name)
                if path in text and os.path.exists(path):
                    text += f"\n# {name}:\n# " + open(path).read().replace("\n", "\n# ")
            counts[kind][outcome] += 1
            if outcome == "error" and len(unnamed) < a.unnamed:
                last = [l for l in out.splitlines() if l.startswith("ERROR") or "error:" in l][-1]
                unnamed.append(f"{kind}: mutated {needs}: {last[:200]}")
            if outcome in ("crash", "hang", "nan", "silent"):
                failures.append((kind, outcome, text, out[-1500:]))
    outcomes = ["ran", "error-named", "error", "crash", "hang", "nan", "silent", "core-hang"]
    print("| command | " + " | ".join(outcomes) + " |")
    print("|---|" + "---|" * len(outcomes))
    total = collections.Counter()
    for kind in kinds:
        total.update(counts[kind])
        print(f"| {kind} | " + " | ".join(str(counts[kind][o]) for o in outcomes) + " |")
    print("| all | " + " | ".join(str(total[o]) for o in outcomes) + " |")
    for line in unnamed:
        print(line)
    for kind, outcome, text, out in failures[:10]:
        print(f"\n--- {outcome} in {kind}:\n{text}\n--- output:\n{out}")
    if a.keep and failures:
        os.makedirs(a.keep, exist_ok=True)
        for k, (kind, outcome, text, out) in enumerate(failures):
            with open(os.path.join(a.keep, f"{k:04d}-{outcome}.in"), "w") as f:
                f.write(text + "\n\n# output:\n# " + out.replace("\n", "\n# "))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
