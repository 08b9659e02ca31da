# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""How the reports' tables and summaries print a measured number."""
import numpy as np


def found(value, fmt=".3f", missing="not reached in this run"):
    """A measured phi_str or ratio, or what a run too short to have it lacks
    (never a bare nan in a summary)."""
    return format(value, fmt) if np.isfinite(value) else missing
