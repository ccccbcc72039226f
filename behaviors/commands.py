"""Subcommands contributed by ``behaviors`` (the executive)."""

from __future__ import annotations

import argparse
from typing import Any


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add the executive's subcommands to ``clothsep``."""
