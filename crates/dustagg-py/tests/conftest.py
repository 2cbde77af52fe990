import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def cli():
    """Runs the `dustagg` binary (DUSTAGG_BIN, or the workspace's release build)."""
    binary = os.environ.get("DUSTAGG_BIN", str(ROOT / "target" / "release" / "dustagg"))
    if not os.path.exists(binary):
        pytest.fail(f"{binary} does not exist: run `cargo build --release` first or set DUSTAGG_BIN")

    def run(*args, cwd=None):
        return subprocess.run([binary, *map(str, args)], cwd=cwd, capture_output=True, text=True)

    return run
