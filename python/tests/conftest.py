"""Shared fixtures of the binding tests: the module, the CLI binary, scratch folders."""
import os
import subprocess

import pytest

import placegrasp


@pytest.fixture(scope="session")
def cli():
    """Runs the `placegrasp` executable (PLACEGRASP_CLI, set by ctest) and returns the process."""
    path = os.environ.get("PLACEGRASP_CLI")
    if not path:
        pytest.skip("PLACEGRASP_CLI is not set (run these tests through ctest / make test)")

    def run(*args):
        return subprocess.run([path, *args], capture_output=True, text=True, timeout=600)

    return run


@pytest.fixture(scope="session")
def demo_scene():
    return placegrasp.Scene.default_task("mug-hanging")


@pytest.fixture(scope="session")
def demo_run(demo_scene):
    return placegrasp.filter(demo_scene)
