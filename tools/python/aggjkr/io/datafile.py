# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Read the LAMMPS data files written by aggjkr-build (atom_style sphere,
Atoms: id type diameter density x y z ix iy iz; Molecules: id mol)."""
import numpy as np


class DataFile:
    """box (3x2 lo/hi), id, type, diameter, density, x (N x 3), image (N x 3), mol."""

    def __init__(self, path):
        with open(path) as f:
            lines = f.read().splitlines()
        self.title = lines[0]
        self.box = np.zeros((3, 2))
        natoms = None
        sections = {}
        i = 1
        while i < len(lines):
            words = lines[i].split()
            if len(words) >= 2 and words[1] == "atoms":
                natoms = int(words[0])
            for d, ax in enumerate("xyz"):
                if len(words) == 4 and words[2] == ax + "lo":
                    self.box[d] = float(words[0]), float(words[1])
            if words and words[0] in ("Atoms", "Molecules", "Velocities"):
                sections[words[0]] = i + 2
            i += 1
        if natoms is None or "Atoms" not in sections:
            raise ValueError(f"{path}: not a LAMMPS data file with an Atoms section")
        a = np.loadtxt(lines[sections["Atoms"]:sections["Atoms"] + natoms], ndmin=2)
        order = np.argsort(a[:, 0])
        a = a[order]
        self.id = a[:, 0].astype(np.int64)
        self.type = a[:, 1].astype(int)
        self.diameter = a[:, 2]
        self.density = a[:, 3]
        self.x = a[:, 4:7]
        self.image = a[:, 7:10].astype(np.int64) if a.shape[1] >= 10 else np.zeros((natoms, 3), int)
        if "Molecules" in sections:
            m = np.loadtxt(lines[sections["Molecules"]:sections["Molecules"] + natoms], ndmin=2)
            m = m[np.argsort(m[:, 0])]
            self.mol = m[:, 1].astype(np.int64)
        else:
            self.mol = None

    @property
    def lengths(self):
        return self.box[:, 1] - self.box[:, 0]

    def unwrapped(self):
        return self.x + self.image * self.lengths
