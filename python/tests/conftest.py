"""Shared fixtures: the CLI (to compare against its files) and the scenarios folder."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"


def cli_binary():
    return os.environ.get("UNTHROTTLED_BINARY", str(ROOT / "build" / "unthrottled"))


def run_cli(*args, expect=0):
    """Runs the CLI; returns its stdout. Fails the test on another exit code."""
    r = subprocess.run([cli_binary(), *map(str, args)], capture_output=True, text=True)
    assert r.returncode == expect, r.stderr
    return r.stdout


def read_json(path):
    with open(path) as f:
        return json.load(f)


def read_csv(path):
    """Column name -> float64 array (the CLI writes shortest round-trip decimals, so the
    values read back are the doubles it computed)."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(names)}


STATE_COLUMNS = ["px", "pz", "vx", "vz", "theta", "q"]


@pytest.fixture(scope="session")
def paper_landing():
    return SCENARIOS / "paper_landing.yaml"


@pytest.fixture(scope="session")
def cli_fly(tmp_path_factory, paper_landing):
    """`unthrottled fly scenarios/paper_landing.yaml` in a temporary folder."""
    out = tmp_path_factory.mktemp("cli_fly")
    run_cli("fly", paper_landing, "--out", out)
    return out
