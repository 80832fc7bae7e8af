"""Shared fixtures: the source tree, the gdch CLI the module was built with, a runner for it."""
import os
import subprocess

import pytest

ROOT = os.environ.get("GDCH_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("GDCH_CLI", os.path.join(ROOT, "build", "app", "gdch"))


@pytest.fixture
def root():
    return ROOT


def scenario_path(name):
    return os.path.join(ROOT, "scenarios", name + ".json")


@pytest.fixture
def cli():
    """Runs the gdch CLI; returns (exit code, stdout, stderr)."""

    def run(*args):
        env = dict(os.environ)
        env.pop("DISPLAY", None)
        p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, env=env)
        return p.returncode, p.stdout, p.stderr

    return run
