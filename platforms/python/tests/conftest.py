"""Shared fixtures: the repository's files (golden vectors, contract cases, the CLI)."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

# platforms/python/tests -> the repository root.
REPO = Path(os.environ.get("TRISAMPLE_REPO", Path(__file__).resolve().parents[3]))


def find_cli() -> Path | None:
    """The command-line tool: $TRISAMPLE_CLI, or a built `trisample` (cli/) or the
    older `sample` example under the repository's target directory."""
    env = os.environ.get("TRISAMPLE_CLI")
    if env:
        return Path(env)
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    for profile in ("release", "debug"):
        for rel in ("trisample", "examples/sample"):
            p = target / profile / rel
            if p.is_file() and os.access(p, os.X_OK):
                return p
    return None


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def cli() -> Path:
    """The CLI binary; built with cargo (the CLI package) when none is found."""
    p = find_cli()
    if p is None:
        cargo = shutil.which("cargo")
        if cargo is None:
            pytest.fail("no trisample CLI built and no cargo to build it (set TRISAMPLE_CLI)")
        subprocess.run(
            [cargo, "build", "--quiet", "--release", "-p", "trisample-cli"], cwd=REPO, check=True
        )
        p = find_cli()
    assert p is not None and p.is_file(), f"CLI not found after the build: {p}"
    return p
