"""Fixtures for the lab's tests: a real one-node Ray cluster, a small solved policy."""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def ray_cluster() -> Iterator[str]:
    """A real one-node Ray cluster (``ray start --head``), stopped afterwards."""
    ray = shutil.which("ray", path=str(Path(sys.executable).parent))
    if ray is None:
        pytest.fail("ray is not installed: bin/test installs the dev extras, which include it")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    start = [ray, "start", "--head", f"--port={port}", "--num-cpus=2", "--include-dashboard=false"]
    started = subprocess.run(start, capture_output=True, text=True, env=env, timeout=180)
    if started.returncode != 0:  # e.g. another Ray already runs on this machine
        pytest.fail(f"ray start failed: {started.stderr.strip()[-1500:]}")
    try:
        yield f"127.0.0.1:{port}"
    finally:
        subprocess.run([ray, "stop", "--force"], capture_output=True, env=env, timeout=120)


@pytest.fixture(scope="session")
def coarse_twin_policy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A real policy for ``models/twin.yaml``, solved only to a gap of 5 at b0: some 70
    vectors instead of the bundled policy's 746, so a report draws its Fig. 5 in well
    under a second.  For tests about the report, not about the policy."""
    from planning.loading import load_model
    from planning.policy import AlphaVectorPolicy, save_policy
    from planning.solver import SolverSettings, solve

    model = load_model(Path(__file__).resolve().parents[3] / "models" / "twin.yaml")
    result = solve(model, SolverSettings(precision=5.0, timeout=60.0))
    path = tmp_path_factory.mktemp("coarse-policy") / "twin-coarse.policy"
    save_policy(AlphaVectorPolicy.for_model(model, result.alphas, result.actions), path)
    return path
