"""The command line as a whole: every part's subcommands are wired in."""

from __future__ import annotations

import subprocess
import sys

import pytest

from behaviors.cli import build_parser, main


def test_help_lists_bench() -> None:
    assert "bench" in build_parser().format_help()


def test_unknown_command_exits_nonzero() -> None:
    with pytest.raises(SystemExit) as raised:
        main(["no-such-command"])
    assert raised.value.code != 0


def test_building_the_command_line_loads_no_simulator_and_no_point_clouds() -> None:
    # clothsep --help and clothsep model check must not pay for open3d (0.5 s) or PyBullet,
    # and --help not for numpy either (0.14-0.25 s on this machine)
    code = (
        "import sys; from behaviors.cli import build_parser; build_parser(); "
        "print(sorted(m for m in ('open3d', 'pybullet', 'py_trees', 'matplotlib', 'numpy') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
    assert "pybullet build time" not in out.stderr
