"""One batch per output folder: a second batch on a busy --out is refused."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.lab.folder_lock import LOCK_NAME, FolderBusyError, hold_folder

HOLD = """
import fcntl, os, sys, time
fd = os.open(sys.argv[1], os.O_RDWR | os.O_CREAT)
fcntl.flock(fd, fcntl.LOCK_EX)
print("held", flush=True)
sys.stdin.readline()
"""


def _holder(folder: Path) -> subprocess.Popen[str]:
    """Another process holding ``folder``'s lock until its stdin is closed."""
    folder.mkdir(parents=True, exist_ok=True)
    proc = subprocess.Popen(
        [sys.executable, "-c", HOLD, str(folder / LOCK_NAME)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    assert proc.stdout is not None and proc.stdout.readline().strip() == "held"
    return proc


def test_a_folder_held_by_another_process_is_refused_then_free_once_it_ends(
    tmp_path: Path,
) -> None:
    out = tmp_path / "batch"
    proc = _holder(out)
    try:
        with pytest.raises(FolderBusyError, match="another batch is writing"), hold_folder(out):
            pass
    finally:
        assert proc.stdin is not None
        proc.stdin.close()
        proc.wait(timeout=30)
    with hold_folder(out):  # the lock went with the process that held it
        assert (out / LOCK_NAME).exists()


def test_experiment_on_a_busy_folder_exits_with_one_line_and_writes_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], scenario_file: Path
) -> None:
    out = tmp_path / "batch"
    proc = _holder(out)
    try:
        assert main(["experiment", str(scenario_file), "--out", str(out), "--quiet"]) == 2
    finally:
        assert proc.stdin is not None
        proc.stdin.close()
        proc.wait(timeout=30)
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(out) in err[0] and "another batch" in err[0]
    assert sorted(p.name for p in out.iterdir()) == [LOCK_NAME]
