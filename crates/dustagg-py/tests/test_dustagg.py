"""The Python package against the CLI: same seeds, same bytes; round trips; errors; Ctrl-C."""

import json
import os
import signal
import threading
import time
import zipfile

import numpy as np
import pytest

import dustagg


def bits(array):
    return np.ascontiguousarray(array).view(np.uint64)


def test_grow_gives_the_positions_of_the_cli(cli, tmp_path):
    out = tmp_path / "cli.npz"
    done = cli("grow", "--mode", "pca", "--n", "10000", "--seed", "7", "-o", out)
    assert done.returncode == 0, done.stderr
    a = dustagg.grow(mode="pca", n=10_000, seed=7)
    b = dustagg.Aggregate.load(out)
    assert a.positions.shape == (10_000, 3) and a.positions.dtype == np.float64
    assert a.events.dtype == np.uint64
    assert np.array_equal(bits(a.positions), bits(b.positions))
    assert np.array_equal(a.events, b.events)
    assert a.meta["parameters"] == b.meta["parameters"]
    assert a.meta["mode"] == "pca" and a.n == 10_000
    # The file Python writes holds the same members, byte for byte.
    mine = tmp_path / "py.npz"
    a.save(mine)
    for member in ("positions.npy", "event.npy"):
        assert zipfile.ZipFile(mine).read(member) == zipfile.ZipFile(out).read(member)


def test_run_files_and_fields_are_read_as_the_cli_reads_them(cli, tmp_path):
    run = tmp_path / "run.toml"
    run.write_text('mode = "hierarchical"\nprojectile = "cca"\nprojectile_size = 8\n'
                   'projectiles = 30\nseed = 3\n')
    a = dustagg.grow(run)
    out = tmp_path / "h.npz"
    assert cli("grow", run, "-o", out).returncode == 0
    assert np.array_equal(bits(a.positions), bits(dustagg.load(out).positions))
    # Fields given in Python override the file's, as flags do.
    b = dustagg.grow(run, seed=4)
    assert b.meta["seed"] == 4 and not np.array_equal(a.positions, b.positions)


def test_save_and_load_round_trip(tmp_path):
    a = dustagg.grow(mode="cca", n=512, seed=2)
    path = tmp_path / "a.npz"
    a.save(path)
    b = dustagg.Aggregate.load(path)
    assert np.array_equal(bits(a.positions), bits(b.positions))
    assert np.array_equal(a.events, b.events)
    assert b.meta == a.meta
    with pytest.raises(dustagg.Error, match="already exists"):
        a.save(path)
    a.save(path, force=True)


def test_from_positions_and_analyze_agree_with_dustagg_analyze(cli, tmp_path):
    grown = dustagg.grow(mode="pca", n=3000, seed=5)
    a = dustagg.Aggregate.from_positions(grown.positions.copy())
    assert a.meta["mode"] == "imported"
    path = tmp_path / "imported.npz"
    a.save(path)
    done = cli("analyze", path, "--json", "-", "--orientations", "16")
    assert done.returncode == 0, done.stderr
    theirs = json.loads(done.stdout)
    ours = a.analyze(orientations=16)
    for key in ("n", "r_g", "r_out", "phi_out", "phi_c", "phi_core", "df", "df_err", "k0",
                "r_tr_over_r_out", "cross_section"):
        assert ours[key] == theirs[key], key
    assert np.allclose(ours["profile_phi"], [p["phi"] for p in theirs["profile"]])
    assert a.phi_out == pytest.approx(theirs["phi_out"], rel=0, abs=0)
    assert a.r_g == theirs["r_g"] and a.phi_c == theirs["phi_c"]


def test_cluster_cluster_tunable_runs_match_the_command_line(cli, tmp_path):
    a = dustagg.grow(mode="tunable", n=600, df=1.8, kf=1.3, tunable_method="cc", seed=2)
    out = tmp_path / "cc.npz"
    done = cli("grow", "--mode", "tunable", "--n", "600", "--df", "1.8", "--kf", "1.3",
               "--tunable-method", "cc", "--seed", "2", "-o", out)
    assert done.returncode == 0, done.stderr
    assert np.array_equal(bits(a.positions), bits(dustagg.load(out).positions))
    assert abs(a.r_g / (600 / 1.3) ** (1 / 1.8) - 1) < 1e-9
    with pytest.raises(dustagg.Error, match="subcluster_size"):
        dustagg.grow(mode="tunable", n=600, df=1.8, kf=1.3, subcluster_size=20)


def test_polydisperse_radii_are_a_numpy_array_that_round_trips(cli, tmp_path):
    a = dustagg.grow(mode="tunable", n=800, df=1.8, kf=1.3, radius_sd=1.5, seed=3)
    assert a.radii is not None and a.radii.dtype == np.float64 and a.radii.shape == (800,)
    assert abs(np.mean(np.log(a.radii))) < 1e-12
    out = tmp_path / "cli.npz"
    done = cli("grow", "--mode", "tunable", "--n", "800", "--df", "1.8", "--kf", "1.3",
               "--radius-sd", "1.5", "--seed", "3", "-o", out)
    assert done.returncode == 0, done.stderr
    b = dustagg.load(out)
    assert np.array_equal(bits(a.positions), bits(b.positions))
    assert np.array_equal(bits(a.radii), bits(b.radii))
    mine = tmp_path / "py.npz"
    a.save(mine)
    assert np.array_equal(bits(dustagg.load(mine).radii), bits(a.radii))
    # The law's R_g and the sphere volumes.
    assert abs(a.r_g / (800 / 1.3) ** (1 / 1.8) - 1) < 1e-9
    assert abs(a.phi_out - np.sum(a.radii ** 3) / a.r_out ** 3) < 1e-12
    report = a.analyze(orientations=4, tooth_samples=0)
    assert abs(report["r_g"] - a.r_g) < 1e-12
    assert dustagg.grow(mode="pca", n=50, seed=1).radii is None
    with pytest.raises(dustagg.Error, match="radius"):
        dustagg.Aggregate.from_positions(a.positions, radii=-a.radii).phi_out
    a.render(tmp_path / "p.png", size=96)
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_threads_do_not_change_the_result():
    one = dustagg.grow(mode="hierarchical", projectile="pca", projectile_size=4,
                       projectiles=400, seed=9, threads=1)
    two = dustagg.grow(mode="hierarchical", projectile="pca", projectile_size=4,
                       projectiles=400, seed=9, threads=2)
    assert np.array_equal(bits(one.positions), bits(two.positions))


def test_a_run_grown_in_pieces_with_a_resume_equals_one_grow():
    whole = dustagg.grow(mode="pca", n=5000, seed=11)
    g = dustagg.Growth.start(mode="pca", n=5000, seed=11)
    # Event 0 is the seed monomer, so the run starts at event 1.
    assert g.next_event == 1
    assert g.advance(1000) is False and g.next_event == 1001
    checkpoint = g.snapshot()
    assert isinstance(checkpoint, bytes)
    g2 = dustagg.Growth.resume(checkpoint)
    assert g2.next_event == 1001 and g2.total_events == 5000
    assert g2.advance() is True
    a = g2.finish()
    assert np.array_equal(bits(a.positions), bits(whole.positions))
    assert a.meta["resumed_from_event"] == 1001
    with pytest.raises(dustagg.Error, match="finished"):
        g2.finish()


@pytest.mark.parametrize("fields, needle", [
    (dict(mode="cca", n=1000), "not a power of two"),
    (dict(mode="pca"), "no size"),
    (dict(n=10), "no growth mode"),
    (dict(mode="pca", n=10, trajectory="diffusive"), "trajectory"),
    (dict(mode="pca", n=10, trajectory="brownian"), "mean_free_path"),
    (dict(mode="pca", n=10, monomers=5), "unknown field `monomers`"),
    (dict(mode="pca", n=10, threads=0), "threads"),
])
def test_bad_parameters_raise_one_line_errors_naming_the_field(fields, needle):
    with pytest.raises(dustagg.Error, match=needle) as raised:
        dustagg.grow(**fields)
    assert isinstance(raised.value, ValueError)
    assert "\n" not in str(raised.value)


def test_damaged_files_raise_errors(tmp_path):
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"PK\x03\x04 cut short")
    with pytest.raises(dustagg.Error, match="bad.npz"):
        dustagg.load(bad)
    with pytest.raises(dustagg.Error):
        dustagg.Growth.resume(b"not a checkpoint")
    with pytest.raises(dustagg.Error, match=r"\(N, 3\)"):
        dustagg.Aggregate.from_positions(np.zeros((4, 2)))


def test_ctrl_c_stops_a_long_run_within_about_a_second():
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    g = dustagg.Growth.start(mode="pca", n=30_000_000, seed=1)
    with pytest.raises(KeyboardInterrupt):
        g.advance()
    elapsed = time.monotonic() - started
    timer.join()
    assert elapsed < 2.0, elapsed
    # The stopped run is at an event boundary and can be snapshotted.
    assert 0 < g.next_event < g.total_events
    assert len(g.snapshot()) > 0


def test_export_render_and_disk(tmp_path):
    a = dustagg.grow(mode="pca", n=200, seed=1)
    a.export(tmp_path / "a.txt")
    rows = [l for l in (tmp_path / "a.txt").read_text().splitlines() if not l.startswith("#")]
    assert len(rows) == 200
    a.export(tmp_path / "a.ply")
    a.render(tmp_path / "a.png", size=64)
    assert (tmp_path / "a.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    gas = dustagg.disk.summary(1)
    assert gas["rho_g"] > 0 and gas["temperature"] > 0
    one = dustagg.disk.pair(1e6, 10)
    assert one["dv_total"] > 0
    many = dustagg.disk.pair(np.array([1e3, 1e6]), 10)
    assert many["dv_total"].shape == (2,) and many["dv_total"][1] == one["dv_total"]


def test_positions_in_any_layout_are_accepted():
    a = dustagg.grow(mode="pca", n=300, seed=3)
    fortran = np.asfortranarray(a.positions)
    raw = np.zeros(a.positions.nbytes + 1, dtype=np.uint8)[1:].view(np.float64).reshape(-1, 3)
    raw[:] = a.positions
    for layout in (fortran, raw, a.positions.tolist()):
        b = dustagg.Aggregate.from_positions(layout)
        assert b.r_g == a.r_g and b.phi_out == a.phi_out
