"""No command prints PyBullet's build-time banner: not the command, not its workers."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BANNER = "pybullet build time"


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    """``python ARGS`` in the repository, this checkout first on the path (for a script too)."""
    path = os.pathsep.join(p for p in (str(ROOT), os.environ.get("PYTHONPATH", "")) if p)
    return subprocess.run(
        [sys.executable, *args],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
        timeout=300,
        env={**os.environ, "PYTHONPATH": path},
    )


def test_pybullet_itself_prints_the_banner() -> None:
    """What the twin keeps out (so the tests below would see it if it came back)."""
    done = _run("-c", "import pybullet")
    assert BANNER in done.stdout + done.stderr


def test_a_command_that_imports_pybullet_prints_no_banner() -> None:
    """``clothsep bench separation --only none``: the simulator imported, the input refused."""
    done = _run(
        "-c",
        "import sys; from behaviors.cli import main\n"
        "status = main(['bench', 'separation', '--only', 'none'])\n"
        "print(status, 'pybullet' in sys.modules)",
    )
    assert done.stdout == "2 True\n"  # it did import the simulator
    assert done.stderr.startswith("clothsep: error: bench separation: --only: expected kinds")
    assert len(done.stderr.splitlines()) == 1 and BANNER not in done.stderr


def test_scene_help_prints_no_banner() -> None:
    done = _run("-m", "behaviors.cli", "scene", "--help")
    assert "usage: clothsep scene" in done.stdout
    assert BANNER not in done.stdout and BANNER not in done.stderr


def test_a_worker_process_prints_no_banner_and_output_around_it_is_kept(
    tmp_path: Path,
) -> None:
    """A spawned worker (as the batches start them) imports the twin afresh."""
    script = tmp_path / "workers.py"
    script.write_text(
        "import multiprocessing, sys\n"
        "def job(_):\n"
        "    import twin.scene\n"
        "    return 'pybullet' in sys.modules\n"
        "if __name__ == '__main__':\n"
        "    print('before', flush=False); sys.stderr.write('err before\\n')\n"
        "    with multiprocessing.get_context('spawn').Pool(1) as pool:\n"
        "        print(pool.map(job, [0]))\n"
        "    import twin.scene\n"
        "    print('after'); sys.stderr.write('err after\\n')\n",
        encoding="utf-8",
    )
    done = _run(str(script))
    assert done.stdout.split() == ["before", "[True]", "after"]
    assert done.stderr.split("\n") == ["err before", "err after", ""]
