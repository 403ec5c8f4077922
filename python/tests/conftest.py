"""Shared fixtures: the CLI next to the module, a coarse simple map for fast runs."""
import os
import subprocess

import pytest

import exsim

# Runs on the simple map at 5 cm: a whole exploration in well under a second.
FAST = ["map.resolution_m=0.05"]


@pytest.fixture(scope="session")
def cli():
    """The exsim CLI of the same build (EXSIM_CLI, set by CTest), or skip."""
    path = os.environ.get("EXSIM_CLI")
    if not path:
        here = os.path.dirname(exsim.__file__)
        path = os.path.join(here, "..", "..", "bin", "exsim")
    if not os.path.exists(path):
        pytest.skip("the exsim CLI is not built")

    def call(*args, check=True):
        return subprocess.run([path, *args], capture_output=True, text=True, check=check)

    return call


@pytest.fixture(scope="session")
def simple_coarse():
    return exsim.load_map("simple", resolution=0.05)
