"""Shared fixtures: the command line (MODOPT_CLI) and the data folder (MODOPT_DATA_DIR), set by ctest."""
import json
import os
import subprocess

import pytest

import modopt

DATA = os.environ.get("MODOPT_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
PAPER_FORMS = ["rect-2x5.txt", "t-10.txt", "l-10.txt", "plus-10.txt", "corner-3.json", "fig9-1.json"]


def form_path(name):
    return os.path.join(DATA, "forms", name)


@pytest.fixture(scope="session")
def cli():
    """Runs `modopt ARGS --json` and returns its JSON (any exit code: negative outcomes print JSON too)."""
    exe = os.environ.get("MODOPT_CLI")
    if not exe:
        pytest.fail("MODOPT_CLI is not set (run through ctest)")

    def run(*args):
        done = subprocess.run([exe, *args, "--json"], capture_output=True, text=True, check=False)
        return json.loads(done.stdout)

    return run


@pytest.fixture(scope="session")
def rect():
    return modopt.Structure(modopt.load_form(form_path("rect-2x5.txt")))
