//! The Python module `dustagg._dustagg`: a thin layer over the dustagg library. Arrays cross
//! as numpy arrays (positions `(N, 3)` float64 in `r0`, events uint64), metadata and reports as
//! JSON text that the pure-Python package `dustagg` turns into dicts. No science here.

use dustagg::analysis::{Geometry, ProfileBins};
use dustagg::file_report::{file_report, FileReportOptions};
use dustagg::growth::{Advanced, Growth, Progress, RunFile};
use dustagg::io::{AggregateFile, Metadata, Overwrite};
use dustagg::math::Point;
use dustagg::Aggregate;
use numpy::{
    PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

pyo3::create_exception!(
    _dustagg,
    Error,
    PyValueError,
    "A dustagg error: bad parameters, an unreadable or damaged file, a refused write."
);

fn error(e: impl std::fmt::Display) -> PyErr {
    Error::new_err(e.to_string())
}

const _: () = assert!(std::mem::size_of::<Point>() == 3 * std::mem::size_of::<f64>());
const _: () = assert!(std::mem::align_of::<Point>() == std::mem::align_of::<f64>());

/// The positions as an `(N, 3)` numpy array that owns their memory: no copy is made.
fn positions_array(py: Python<'_>, positions: Vec<Point>) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let n = positions.len();
    let mut positions = std::mem::ManuallyDrop::new(positions);
    let (pointer, length, capacity) = (
        positions.as_mut_ptr(),
        positions.len(),
        positions.capacity(),
    );
    // SAFETY: a `Point` is three `f64`s with the alignment of one (checked above), so the
    // allocation of `capacity` points is one of `3 capacity` f64s, with `3 length` initialised.
    let flat = unsafe { Vec::from_raw_parts(pointer.cast::<f64>(), length * 3, capacity * 3) };
    PyArray1::from_vec(py, flat).reshape([n, 3])
}

/// The positions of an `(N, 3)` float64 array, borrowed.
fn positions_of<'a>(array: &'a PyReadonlyArray2<'_, f64>) -> PyResult<&'a [Point]> {
    let shape = array.shape();
    if shape[1] != 3 {
        return Err(error(format!(
            "positions have shape ({}, {}); give an (N, 3) array of monomer centres in r0",
            shape[0], shape[1]
        )));
    }
    let flat = array
        .as_slice()
        .map_err(|_| error("positions must be a C-contiguous array (numpy.ascontiguousarray)"))?;
    bytemuck::try_cast_slice(flat)
        .map_err(|_| error("positions must be an aligned float64 array (numpy.array(positions))"))
}

/// An aggregate file from arrays and metadata JSON (copies the arrays); `radii` (one per
/// monomer, units of the geometric mean radius) for polydisperse monomers.
fn file_of(
    positions: &PyReadonlyArray2<'_, f64>,
    events: &PyReadonlyArray1<'_, u64>,
    radii: Option<&PyReadonlyArray1<'_, f64>>,
    meta_json: &str,
) -> PyResult<AggregateFile> {
    let positions = positions_of(positions)?.to_vec();
    let events = events.as_slice().map_err(error)?.to_vec();
    let radii = radii
        .map(|r| r.as_slice().map(<[f64]>::to_vec))
        .transpose()
        .map_err(|_| error("radii must be a C-contiguous float64 array"))?;
    let metadata: Metadata = serde_json::from_str(meta_json).map_err(error)?;
    let aggregate = Aggregate::from_parts(positions, events)
        .and_then(|a| a.with_radii(radii))
        .map_err(error)?;
    Ok(AggregateFile {
        aggregate,
        metadata,
    })
}

type Parts<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<u64>>,
    String,
    Option<Bound<'py, PyArray1<f64>>>,
);

/// An aggregate file as (positions, events, metadata JSON, radii or `None`), moving its
/// arrays.
fn parts(py: Python<'_>, file: AggregateFile) -> PyResult<Parts<'_>> {
    let meta = serde_json::to_string(&file.metadata).map_err(error)?;
    let radii = file.aggregate.radii().map(|r| PyArray1::from_slice(py, r));
    let (positions, events) = file.aggregate.into_parts();
    Ok((
        positions_array(py, positions)?,
        PyArray1::from_vec(py, events),
        meta,
        radii,
    ))
}

fn overwrite(force: bool) -> Overwrite {
    if force {
        Overwrite::Allow
    } else {
        Overwrite::Refuse
    }
}

/// A thread pool of `threads` workers, or `None` for the global one (all cores).
fn pool(threads: Option<usize>) -> PyResult<Option<rayon::ThreadPool>> {
    match threads {
        Some(0) => Err(error("threads = 0: give threads >= 1")),
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map(Some)
            .map_err(error),
        None => Ok(None),
    }
}

fn install<R: Send>(pool: &Option<rayon::ThreadPool>, f: impl FnOnce() -> R + Send) -> R {
    match pool {
        Some(pool) => pool.install(f),
        None => f(),
    }
}

/// Counts the work of one slice of an `advance` and ends the slice at its deadline, so that
/// the interpreter can check for Ctrl-C between slices.
struct Slice {
    deadline: Instant,
    total: AtomicU64,
    done: AtomicU64,
}

impl Progress for Slice {
    fn start(&self, total: u64, done: u64) {
        self.total.store(total, Ordering::Relaxed);
        self.done.store(done, Ordering::Relaxed);
    }

    fn advance(&self, amount: u64) {
        self.done.fetch_add(amount, Ordering::Relaxed);
    }

    fn stop_requested(&self) -> bool {
        Instant::now() >= self.deadline
    }
}

/// How long the growth runs between two checks for Ctrl-C.
const SLICE: Duration = Duration::from_millis(100);

/// A growth run in progress (`dustagg.Growth` wraps it).
#[pyclass(module = "dustagg._dustagg", name = "Growth")]
struct PyGrowth {
    inner: Option<Growth>,
    pool: Option<rayon::ThreadPool>,
}

/// What a finished run says to any further call.
fn finished() -> PyErr {
    error("the run was finished; start or resume another")
}

impl PyGrowth {
    fn growth(&mut self) -> PyResult<&mut Growth> {
        self.inner.as_mut().ok_or_else(finished)
    }

    fn get(&self) -> PyResult<&Growth> {
        self.inner.as_ref().ok_or_else(finished)
    }
}

#[pymethods]
impl PyGrowth {
    /// Starts the run that `fields_json` (run-file fields, over those of `run_file_text`)
    /// describes.
    #[staticmethod]
    #[pyo3(signature = (fields_json, run_file_text=None, threads=None))]
    fn start(
        py: Python<'_>,
        fields_json: &str,
        run_file_text: Option<&str>,
        threads: Option<usize>,
    ) -> PyResult<Self> {
        let fields: RunFile = serde_json::from_str(fields_json).map_err(error)?;
        let file = match run_file_text {
            Some(text) => RunFile::parse(text).map_err(error)?,
            None => RunFile::default(),
        };
        let merged = fields.or(file);
        let params = merged.params().map_err(error)?;
        let pool = pool(threads.or(merged.threads))?;
        let growth = py
            .detach(|| install(&pool, || Growth::start(&params)))
            .map_err(error)?;
        Ok(Self {
            inner: Some(growth),
            pool,
        })
    }

    /// Continues the run of a checkpoint (the bytes of `snapshot`, or of a checkpoint file).
    #[staticmethod]
    #[pyo3(signature = (checkpoint, threads=None))]
    fn resume(py: Python<'_>, checkpoint: &[u8], threads: Option<usize>) -> PyResult<Self> {
        let checkpoint = dustagg::io::checkpoint_from_bytes(checkpoint).map_err(error)?;
        let pool = pool(threads)?;
        let growth = py
            .detach(|| install(&pool, || Growth::resume(checkpoint)))
            .map_err(error)?;
        Ok(Self {
            inner: Some(growth),
            pool,
        })
    }

    /// Runs up to `events` more events (all: `None`) with the interpreter released, checking
    /// for Ctrl-C every 0.1 s; `progress` prints the work done to stderr. Returns whether
    /// the run has finished.
    #[pyo3(signature = (events=None, progress=false))]
    fn advance(&mut self, py: Python<'_>, events: Option<u64>, progress: bool) -> PyResult<bool> {
        let pool = self.pool.take();
        let result = (|| {
            let growth = self.growth()?;
            let target = events.map_or(u64::MAX, |e| growth.next_event().saturating_add(e));
            loop {
                let slice = Slice {
                    deadline: Instant::now() + SLICE,
                    total: AtomicU64::new(0),
                    done: AtomicU64::new(0),
                };
                let remaining = target.saturating_sub(growth.next_event());
                let outcome = py.detach(|| install(&pool, || growth.advance(remaining, &slice)));
                if progress {
                    let (done, total) = (slice.done.into_inner(), slice.total.into_inner());
                    eprint!(
                        "\rdustagg: {done}/{total} ({:.0}%)",
                        100.0 * done as f64 / total.max(1) as f64
                    );
                }
                match outcome {
                    Advanced::Finished => {
                        if progress {
                            eprintln!();
                        }
                        return Ok(true);
                    }
                    Advanced::Paused => return Ok(false),
                    Advanced::Stopped => py.check_signals()?,
                }
            }
        })();
        self.pool = pool;
        result
    }

    /// The run at its current event boundary, as checkpoint bytes.
    fn snapshot<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let checkpoint = self.get()?.snapshot();
        Ok(PyBytes::new(
            py,
            &dustagg::io::checkpoint_to_bytes(&checkpoint),
        ))
    }

    /// The finished run as (positions, events, metadata JSON); the run is used up.
    fn finish<'py>(&mut self, py: Python<'py>) -> PyResult<Parts<'py>> {
        let growth = self.inner.take().ok_or_else(finished)?;
        if !growth.is_finished() {
            let e = dustagg::GrowthError::Unfinished {
                next_event: growth.next_event(),
                total: growth.total_events(),
            };
            self.inner = Some(growth);
            return Err(error(e));
        }
        let grown = growth.finish().map_err(error)?;
        parts(py, AggregateFile::from(grown))
    }

    /// The next event to run.
    #[getter]
    fn next_event(&self) -> PyResult<u64> {
        Ok(self.get()?.next_event())
    }

    /// Events of the whole run.
    #[getter]
    fn total_events(&self) -> PyResult<u64> {
        Ok(self.get()?.total_events())
    }

    /// Whether the last event has run.
    #[getter]
    fn is_finished(&self) -> PyResult<bool> {
        Ok(self.get()?.is_finished())
    }

    /// The run's parameters as JSON.
    #[getter]
    fn params_json(&self) -> PyResult<String> {
        serde_json::to_string(self.get()?.params()).map_err(error)
    }
}

/// Reads an aggregate file (`.npz`, or an `x y z r` sphere list) as (positions, events,
/// metadata JSON).
#[pyfunction]
fn load(py: Python<'_>, path: PathBuf) -> PyResult<Parts<'_>> {
    let file = py
        .detach(|| dustagg::io::read_aggregate(&path))
        .map_err(error)?;
    parts(py, file)
}

/// Writes an aggregate as the native `.npz`, atomically; an existing file only with `force`.
#[pyfunction]
#[pyo3(signature = (path, positions, events, meta_json, force, radii=None))]
fn save(
    path: PathBuf,
    positions: PyReadonlyArray2<'_, f64>,
    events: PyReadonlyArray1<'_, u64>,
    meta_json: &str,
    force: bool,
    radii: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<()> {
    let file = file_of(&positions, &events, radii.as_ref(), meta_json)?;
    dustagg::io::write_npz(&path, &file, overwrite(force)).map_err(error)
}

/// Writes an `x y z r` sphere list (`txt`, lengths in r0, or micrometres with `r0_um`) or
/// binary PLY (`ply`).
#[pyfunction]
#[pyo3(signature = (path, positions, events, meta_json, format, r0_um=None, force=false, radii=None))]
#[allow(clippy::too_many_arguments)]
fn export(
    path: PathBuf,
    positions: PyReadonlyArray2<'_, f64>,
    events: PyReadonlyArray1<'_, u64>,
    meta_json: &str,
    format: &str,
    r0_um: Option<f64>,
    force: bool,
    radii: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<()> {
    let file = file_of(&positions, &events, radii.as_ref(), meta_json)?;
    match format {
        "txt" => dustagg::io::write_text(&path, &file, r0_um, overwrite(force)).map_err(error),
        "ply" => dustagg::io::write_ply(&path, &file, overwrite(force)).map_err(error),
        other => Err(error(format!(
            "format = {other:?} is unknown; use \"txt\" or \"ply\""
        ))),
    }
}

/// Renders the aggregate as a PNG of `size` pixels square; `radii`, one per monomer, draws
/// unequal spheres.
#[pyfunction]
#[pyo3(signature = (path, positions, events, size=1024, force=false, radii=None))]
fn render(
    py: Python<'_>,
    path: PathBuf,
    positions: PyReadonlyArray2<'_, f64>,
    events: PyReadonlyArray1<'_, u64>,
    size: usize,
    force: bool,
    radii: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<()> {
    let positions = positions_of(&positions)?;
    let events = events.as_slice().map_err(error)?;
    if events.len() != positions.len() {
        return Err(error("events must have one entry per monomer"));
    }
    let radii = radii
        .as_ref()
        .map(|r| r.as_slice())
        .transpose()
        .map_err(|_| error("radii must be a C-contiguous float64 array"))?;
    let scenes = [dustagg_viz::render::Scene {
        positions,
        events,
        radii,
        label: None,
    }];
    let options = dustagg_viz::render::RenderOptions {
        size,
        ..dustagg_viz::render::RenderOptions::default()
    };
    let png =
        py.detach(|| dustagg_viz::render::render(&scenes, &options).and_then(|r| r.image.to_png()));
    let png = png.map_err(error)?;
    dustagg::io::write_atomically(&path, overwrite(force), |w| {
        std::io::Write::write_all(w, &png)
    })
    .map_err(error)
}

/// The full analysis of an aggregate (`dustagg analyze --json`), as JSON.
#[pyfunction]
#[pyo3(signature = (positions, events, meta_json, bin_width=1.0, orientations=128, stages=5, tooth_samples=64, radii=None))]
#[allow(clippy::too_many_arguments)]
fn analyze(
    py: Python<'_>,
    positions: PyReadonlyArray2<'_, f64>,
    events: PyReadonlyArray1<'_, u64>,
    meta_json: &str,
    bin_width: f64,
    orientations: usize,
    stages: usize,
    tooth_samples: usize,
    radii: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<String> {
    if !(bin_width > 0.0 && bin_width.is_finite()) {
        return Err(error(format!(
            "bin_width = {bin_width}: give a positive shell width in r0"
        )));
    }
    let file = file_of(&positions, &events, radii.as_ref(), meta_json)?;
    let options = FileReportOptions {
        bins: ProfileBins::Absolute(bin_width),
        orientations,
        stages,
        tooth_samples,
    };
    let report = py.detach(|| file_report(&file, &options)).map_err(error)?;
    serde_json::to_string(&report).map_err(error)
}

/// `(n, r_g, r_out, phi_out, phi_c)` of the positions (`phi_c` is `None` for one monomer),
/// of spheres of radii `radii` when given ([`Geometry::of_spheres`]).
#[pyfunction]
#[pyo3(signature = (positions, radii=None))]
fn geometry(
    positions: PyReadonlyArray2<'_, f64>,
    radii: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<(usize, f64, f64, f64, Option<f64>)> {
    let radii = radii
        .as_ref()
        .map(|r| r.as_slice())
        .transpose()
        .map_err(|_| error("radii must be a C-contiguous float64 array"))?;
    let g = Geometry::of_spheres(positions_of(&positions)?, radii).map_err(error)?;
    Ok((
        g.n,
        g.radius_of_gyration,
        g.outer_radius,
        g.filling_factor_outer(),
        g.filling_factor_characteristic(),
    ))
}

mod disk;

/// The compiled part of the `dustagg` package.
#[pymodule]
fn _dustagg(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("Error", m.py().get_type::<Error>())?;
    m.add_class::<PyGrowth>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(save, m)?)?;
    m.add_function(wrap_pyfunction!(export, m)?)?;
    m.add_function(wrap_pyfunction!(render, m)?)?;
    m.add_function(wrap_pyfunction!(analyze, m)?)?;
    m.add_function(wrap_pyfunction!(geometry, m)?)?;
    m.add_function(wrap_pyfunction!(disk::disk_summary, m)?)?;
    m.add_function(wrap_pyfunction!(disk::disk_pair, m)?)?;
    Ok(())
}
