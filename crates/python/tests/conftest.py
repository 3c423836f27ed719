"""What the tests share: the repository's fixtures and the command line built from the
same checkout (BORESIGHT_BIN, else target/release/boresight), to compare with."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
FIXTURES = ROOT / "fixtures"


@pytest.fixture(scope="session")
def cli() -> Path:
    path = Path(os.environ.get("BORESIGHT_BIN", ROOT / "target" / "release" / "boresight"))
    if not path.is_file():
        pytest.fail(f"{path}: build the command line first (cargo build --release)")
    return path


def run_cli(cli: Path, *args: str) -> str:
    done = subprocess.run([str(cli), *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stderr
