"""The command line as a whole: every part's subcommands are wired in."""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys
from pathlib import Path

import pytest

from behaviors.cli import COMMAND_MODULES, COMMANDS, build_parser, main

ROOT = Path(__file__).resolve().parents[1]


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


def _subcommand_help(parser: argparse.ArgumentParser, command: str) -> str:
    actions = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return str(actions[0].choices[command].format_help())


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_a_command_built_alone_is_the_command_of_the_whole_parser(command: str) -> None:
    whole = build_parser()
    alone = build_parser(command)
    assert _subcommand_help(alone, command) == _subcommand_help(whole, command)


def test_the_modules_register_every_command_the_map_names_and_no_other() -> None:
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers()
    for module in COMMAND_MODULES:
        importlib.import_module(module).register(sub)
    assert sorted(sub.choices) == sorted(COMMANDS)


def test_help_lists_every_command_and_one_command_builds_only_its_own() -> None:
    listed = build_parser().format_help()
    assert all(command in listed for command in [*COMMANDS, "bench"])
    alone = build_parser("model").format_help()
    assert "model" in alone
    assert "experiment" not in alone
    assert "bench" not in alone
    assert "experiment" not in build_parser("bench").format_help()


def test_model_check_imports_no_scenario_batch_or_scene_code() -> None:
    code = (
        "import sys; from behaviors.cli import main; "
        "status = main(['model', 'check', 'models/paper.yaml']); "
        "print(status, sorted(m for m in sys.modules if m.startswith(('behaviors.', 'twin.', "
        "'perception.')) and m not in ('behaviors.cli', 'behaviors.errors', 'twin.errors', "
        "'perception.errors')))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    )
    assert out.stdout.splitlines()[-1] == "0 []"
