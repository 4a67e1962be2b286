"""Shared fixtures: the command line the package is checked against.

``scripts/test.sh`` sets ``CIRCUMNAV_BIN`` to the binary it built; without
it the default target directory's release binary is used. A missing binary
fails the tests (they compare the package with the command line), never
skips them.
"""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _binary():
    env = os.environ.get("CIRCUMNAV_BIN")
    if env:
        return pathlib.Path(env)
    target = os.environ.get("CARGO_TARGET_DIR", str(pathlib.Path.home() / ".cache/circumnav-target"))
    return pathlib.Path(target) / "release" / "circumnav"


class Cli:
    """Runs ``circumnav`` and returns its stdout."""

    def __init__(self, path):
        self.path = path

    def __call__(self, *args, cwd=None):
        out = subprocess.run(
            [str(self.path), *map(str, args)], capture_output=True, text=True, cwd=cwd
        )
        if out.returncode != 0:
            raise AssertionError(f"circumnav {' '.join(map(str, args))} failed: {out.stderr}")
        return out.stdout

    def json(self, *args):
        return json.loads(self(*args))


@pytest.fixture(scope="session")
def cli():
    path = _binary()
    assert path.is_file(), f"the circumnav binary {path} is missing: build it (cargo build --release)"
    return Cli(path)


@pytest.fixture(scope="session")
def root():
    return ROOT
