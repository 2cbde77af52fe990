"""dustagg: grow dust aggregates by hit-and-stick collisions and measure their structure.

The model is that of Dominik, Paszun & Borel, "The structure of dust aggregates in
hierarchical coagulation" (built on Paszun & Dominik 2006, Icarus 182, 274). Lengths are in
units of the monomer radius r0 (of the geometric mean radius for polydisperse monomers, whose
radii are ``Aggregate.radii``). Arrays are numpy arrays: positions (N, 3) float64, events
uint64, radii float64.

    >>> import dustagg
    >>> a = dustagg.grow(mode="pca", n=10_000, seed=7)
    >>> a.phi_out, a.r_g
    >>> report = a.analyze()
    >>> a.save("pca.npz")
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Optional, Union

import numpy as np

from . import _dustagg
from . import disk
from ._dustagg import Error

__all__ = ["Aggregate", "Error", "Growth", "analyze", "disk", "grow", "load"]
__version__ = "0.1.0"

PathLike = Union[str, "os.PathLike[str]"]

#: Run-file fields, as `dustagg grow` and TOML run files name them.
RUN_FIELDS = (
    "mode", "n", "seed", "threads", "output", "projectile", "projectile_size", "projectiles",
    "pool", "rotation", "projectile_rotation", "target_spin", "trajectory", "mean_free_path",
    "walk", "gas_density_g_cm3", "temperature_k", "r0_um", "checkpoint_every", "df", "kf",
    "radius_sd", "tunable_method", "subcluster_size",
)


class Aggregate:
    """A rigid aggregate of spheres: ``positions`` (N, 3) float64 in r0, ``events``
    (uint64, the growth event that added each monomer), ``meta`` (the file's provenance:
    mode, parameters, seed, statistics) and ``radii``: ``None`` for unit spheres, or each
    monomer's radius (float64, N) in units of the geometric mean radius, which is then the
    unit of ``positions`` (tunable runs with ``radius_sd``, polydisperse sphere lists)."""

    def __init__(self, positions: np.ndarray, events: np.ndarray, meta: Dict[str, Any],
                 radii: Optional[np.ndarray] = None):
        self.positions = positions
        self.events = events
        self.meta = meta
        self.radii = radii

    @classmethod
    def _from_parts(cls, parts) -> "Aggregate":
        positions, events, meta, radii = parts
        return cls(positions, events, json.loads(meta), radii)

    @classmethod
    def load(cls, path: PathLike) -> "Aggregate":
        """Reads an aggregate file: the native ``.npz``, or an ``x y z r`` sphere list
        (``.txt``, ``.dat``, ``.xyzr``)."""
        return cls._from_parts(_dustagg.load(os.fspath(path)))

    @classmethod
    def from_positions(cls, positions, events=None, radii=None) -> "Aggregate":
        """An aggregate made elsewhere, from an (N, 3) array of monomer centres in units of
        the monomer radius (events default to 0, 1, 2, ...; ``radii``, one per monomer, for
        spheres of unequal radii, checked when the aggregate is used)."""
        positions = np.require(positions, dtype=np.float64, requirements=["C", "A"])
        if positions.ndim != 2 or positions.shape[1] != 3:
            raise Error(f"positions have shape {positions.shape}; give an (N, 3) array in r0")
        n = positions.shape[0]
        if events is None:
            events = np.arange(n, dtype=np.uint64)
        events = np.require(events, dtype=np.uint64, requirements=["C", "A"])
        meta = json.loads(_empty_meta(n))
        if radii is not None:
            radii = np.require(radii, dtype=np.float64, requirements=["C", "A"])
        return cls(positions, events, meta, radii)

    def _meta_json(self) -> str:
        return json.dumps(self.meta)

    def _arrays(self):
        # C-contiguous and aligned, as the library reads them (no copy when they already are).
        return (np.require(self.positions, dtype=np.float64, requirements=["C", "A"]),
                np.require(self.events, dtype=np.uint64, requirements=["C", "A"]))

    def _radii(self) -> Optional[np.ndarray]:
        if self.radii is None:
            return None
        return np.require(self.radii, dtype=np.float64, requirements=["C", "A"])

    @property
    def n(self) -> int:
        """Number of monomers."""
        return int(self.positions.shape[0])

    def _geometry(self):
        return _dustagg.geometry(self._arrays()[0], self._radii())

    @property
    def r_g(self) -> float:
        """Radius of gyration (eq. r-gyr), in r0."""
        return self._geometry()[1]

    @property
    def r_out(self) -> float:
        """Outer radius: the sphere about the centre of mass enclosing every monomer, in r0."""
        return self._geometry()[2]

    @property
    def phi_out(self) -> float:
        """Filling factor within the outer radius, N / r_out^3 (eq. ff)."""
        return self._geometry()[3]

    @property
    def phi_c(self) -> Optional[float]:
        """Filling factor within the characteristic radius sqrt(5/3) r_g (None for one
        monomer)."""
        return self._geometry()[4]

    def save(self, path: PathLike, force: bool = False) -> None:
        """Writes the native ``.npz`` (the file ``dustagg grow`` writes), atomically; an
        existing file is replaced only with ``force``."""
        positions, events = self._arrays()
        _dustagg.save(os.fspath(path), positions, events, self._meta_json(), force,
                      self._radii())

    def export(self, path: PathLike, format: Optional[str] = None,
               r0_um: Optional[float] = None, force: bool = False) -> None:
        """Writes an ``x y z r`` sphere list (``format="txt"``; lengths in r0, or in
        micrometres with ``r0_um``) or binary PLY (``"ply"``); the format defaults to the
        extension."""
        path = os.fspath(path)
        if format is None:
            ext = os.path.splitext(path)[1].lower()
            format = {".txt": "txt", ".dat": "txt", ".xyzr": "txt", ".ply": "ply"}.get(ext)
            if format is None:
                raise Error(f"{path}: unknown extension; give format=\"txt\" or \"ply\"")
        positions, events = self._arrays()
        _dustagg.export(path, positions, events, self._meta_json(), format, r0_um, force,
                        self._radii())

    def render(self, path: PathLike, size: int = 1024, force: bool = False) -> None:
        """Renders the aggregate as a PNG of ``size`` pixels square (each monomer with its
        radius)."""
        positions, events = self._arrays()
        _dustagg.render(os.fspath(path), positions, events, size, force, self._radii())

    def analyze(self, bin_width: float = 1.0, orientations: int = 128, stages: int = 5,
                tooth_samples: int = 64) -> Dict[str, Any]:
        """The structure report, with the keys of ``dustagg analyze --json``; the density
        profile also as numpy arrays under ``profile_r``, ``profile_r_over_r_out`` and
        ``profile_phi``."""
        return analyze(self, bin_width=bin_width, orientations=orientations, stages=stages,
                       tooth_samples=tooth_samples)

    def __len__(self) -> int:
        return self.n

    def __repr__(self) -> str:
        mode = self.meta.get("mode", "?")
        return f"<dustagg.Aggregate of {self.n} monomers ({mode})>"


def _empty_meta(n: int) -> str:
    # The metadata of imported data, as the library writes it.
    return json.dumps({
        "format": "dustagg-aggregate", "format_version": 1, "dustagg_version": __version__,
        "mode": "imported", "n": n, "seed": None, "parameters": None, "wall_time_s": None,
        "stats": None, "event_meaning": "", "created_unix_s": None,
    })


def load(path: PathLike) -> Aggregate:
    """Reads an aggregate file (see :meth:`Aggregate.load`)."""
    return Aggregate.load(path)


def analyze(aggregate: Aggregate, bin_width: float = 1.0, orientations: int = 128,
            stages: int = 5, tooth_samples: int = 64) -> Dict[str, Any]:
    """The structure report of ``aggregate`` (see :meth:`Aggregate.analyze`)."""
    positions, events = aggregate._arrays()
    report = json.loads(_dustagg.analyze(positions, events, aggregate._meta_json(), bin_width,
                                         orientations, stages, tooth_samples,
                                         aggregate._radii()))
    profile = report.get("profile", [])
    for key in ("r", "r_over_r_out", "phi"):
        report[f"profile_{key}"] = np.array([p[key] for p in profile], dtype=np.float64)
    return report


def _fields(run_file, fields) -> tuple:
    unknown = sorted(set(fields) - set(RUN_FIELDS))
    if unknown:
        raise Error(f"unknown field `{unknown[0]}`; run-file fields are {', '.join(RUN_FIELDS)}")
    text = None
    if run_file is not None:
        with open(os.fspath(run_file), encoding="utf-8") as f:
            text = f.read()
    given = {k: v for k, v in fields.items() if v is not None}
    if given.get("trajectory") == "ballistic":
        given.pop("trajectory")
    for flag in ("rotation", "projectile_rotation"):
        if given.get(flag) is False:
            given.pop(flag)
    return json.dumps(given), text


class Growth:
    """A growth run that can be stepped, snapshotted and resumed bit for bit::

        g = dustagg.Growth.start(mode="pca", n=100_000, seed=1)
        while not g.advance(10_000):       # events at a time; True once finished
            checkpoint = g.snapshot()      # bytes: keep them anywhere
        a = g.finish()
        g2 = dustagg.Growth.resume(checkpoint)

    ``advance`` releases the interpreter and checks for Ctrl-C every 0.1 s: a
    KeyboardInterrupt leaves the run at an event boundary, to be advanced or snapshotted."""

    def __init__(self, inner):
        self._inner = inner

    @classmethod
    def start(cls, run_file: Optional[PathLike] = None, *, threads: Optional[int] = None,
              **fields: Any) -> "Growth":
        """Starts a run from run-file fields (``mode``, ``n``, ``seed``, ``projectile``, ...)
        and/or a TOML run file; fields given here override the file's."""
        fields_json, text = _fields(run_file, fields)
        return cls(_dustagg.Growth.start(fields_json, text, threads))

    @classmethod
    def resume(cls, checkpoint: Union[bytes, PathLike], threads: Optional[int] = None) -> "Growth":
        """Continues a run from ``snapshot()`` bytes or a checkpoint file."""
        if not isinstance(checkpoint, (bytes, bytearray)):
            with open(os.fspath(checkpoint), "rb") as f:
                checkpoint = f.read()
        return cls(_dustagg.Growth.resume(bytes(checkpoint), threads))

    def advance(self, events: Optional[int] = None, progress: bool = False) -> bool:
        """Runs up to ``events`` more events (all by default); returns whether the run has
        finished. ``progress`` prints the work done to stderr."""
        return self._inner.advance(events, progress)

    def snapshot(self) -> bytes:
        """The run at its current event boundary, as checkpoint bytes (the format of
        ``dustagg grow``'s ``.checkpoint`` files)."""
        return self._inner.snapshot()

    def finish(self) -> Aggregate:
        """The finished run's aggregate (an error before the last event)."""
        return Aggregate._from_parts(self._inner.finish())

    @property
    def next_event(self) -> int:
        """The next event to run."""
        return self._inner.next_event

    @property
    def total_events(self) -> int:
        """Events of the whole run."""
        return self._inner.total_events

    @property
    def is_finished(self) -> bool:
        """Whether the last event has run."""
        return self._inner.is_finished

    @property
    def params(self) -> Dict[str, Any]:
        """The run's parameters, as stored in its files."""
        return json.loads(self._inner.params_json)


def grow(run_file: Optional[PathLike] = None, *, mode: Optional[str] = None,
         n: Optional[int] = None, seed: Optional[int] = None, projectile: Optional[str] = None,
         projectile_size: Optional[int] = None, projectiles: Optional[int] = None,
         rotation: bool = False, trajectory: str = "ballistic",
         mean_free_path: Optional[float] = None, threads: Optional[int] = None,
         progress: bool = False, **fields: Any) -> Aggregate:
    """Grows an aggregate and returns it.

    The fields are those of a run file (``dustagg grow``'s flags): ``mode`` ("pca", "cca",
    "hierarchical", "bam1", "bam2" or "tunable"), ``n`` (monomers; a power of two for CCA), ``seed`` (default 1),
    ``projectile`` ("pca" or "cca"), ``projectile_size`` (N_p), ``projectiles``,
    ``rotation``, ``trajectory`` ("ballistic" or "brownian"), ``mean_free_path`` (r0), and
    further ``pool``, ``projectile_rotation``, ``target_spin``, ``walk`` ("jumps", the
    default for Brownian runs, or "steps"), ``gas_density_g_cm3``,
    ``temperature_k``, ``r0_um``, and for "tunable" ``df`` and ``kf`` (the law
    ``N = kf (R_g / r0)^df``) and ``radius_sd`` (lognormal monomers of that geometric standard
    deviation; the aggregate's ``radii``), ``tunable_method`` ("pc", the default, or "cc":
    FracVAL's cluster-cluster joins) and ``subcluster_size`` ("cc" only). ``run_file`` is a
    TOML run file whose fields these override. ``threads`` never changes the result. The run releases the interpreter, and
    Ctrl-C stops it with KeyboardInterrupt within about 0.1 s. Bad parameters raise
    :class:`dustagg.Error` (a ValueError) naming the field.
    """
    fields.update(mode=mode, n=n, seed=seed, projectile=projectile,
                  projectile_size=projectile_size, projectiles=projectiles, rotation=rotation,
                  trajectory=trajectory, mean_free_path=mean_free_path)
    growth = Growth.start(run_file, threads=threads, **fields)
    growth.advance(None, progress)
    return growth.finish()
