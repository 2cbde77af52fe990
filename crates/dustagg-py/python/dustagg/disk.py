"""The disk relevance model (the paper's section ch2-relevance), in cgs units: the gas of
Table mdot-model and the relative velocities of aggregates (Brownian and turbulent, Ormel &
Cuzzi 2007)."""

from __future__ import annotations

import json
from typing import Any, Dict

import numpy as np

from . import _dustagg


def summary(au: float = 1) -> Dict[str, Any]:
    """The gas of Table mdot-model at ``au`` (1 or 10): density ``rho_g``, sound speed
    ``c_s``, mean free path ``lambda``, ``temperature``, ``tau_l``, ``alpha``, ``tau_s``,
    ``reynolds``."""
    return json.loads(_dustagg.disk_summary(float(au)))


def pair(n1, n2, au: float = 1, r0_um: float = 0.5, phi: float = 0.15,
         rho_bulk: float = 2.65) -> Dict[str, Any]:
    """Masses ``m1``, ``m2`` [g], stopping times ``tau_f1``, ``tau_f2`` [s], Stokes numbers
    and relative velocities ``dv_brownian``, ``dv_turbulent``, ``dv_total`` [cm/s] of
    aggregates of ``n1`` and ``n2`` monomers (radius ``r0_um``, filling factor ``phi``).
    ``n1`` and ``n2`` may be numpy arrays (broadcast); every value is then an array."""
    a, b = np.broadcast_arrays(np.asarray(n1, dtype=float), np.asarray(n2, dtype=float))
    rows = [json.loads(_dustagg.disk_pair(float(x), float(y), float(au), float(r0_um),
                                          float(phi), float(rho_bulk)))
            for x, y in zip(a.ravel(), b.ravel())]
    if a.ndim == 0:
        return rows[0]
    return {key: np.array([r[key] for r in rows]).reshape(a.shape) for key in rows[0]}
