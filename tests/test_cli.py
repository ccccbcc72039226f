"""The command line as a whole: every part's subcommands are wired in."""

from __future__ import annotations

import pytest

from behaviors.cli import build_parser, main


def test_help_lists_bench() -> None:
    assert "bench" in build_parser().format_help()


def test_unknown_command_exits_nonzero() -> None:
    with pytest.raises(SystemExit) as raised:
        main(["no-such-command"])
    assert raised.value.code != 0
