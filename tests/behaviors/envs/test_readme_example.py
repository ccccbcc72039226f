"""README.md's agent example, run as written: the twin's Gymnasium environment driven by
the scenario's own planner separates both garments of ``ci-2-partial`` (seed 4)."""

from __future__ import annotations

import contextlib
import io
import re

import pytest

from behaviors.episodes.scenario import PROJECT_ROOT

README = PROJECT_ROOT / "README.md"


def _agent_example() -> str:
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    (example,) = [block for block in blocks if "clothsep/Twin-v0" in block]
    return example


@pytest.mark.slow
def test_the_readme_agent_example_separates_both_garments(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.chdir(PROJECT_ROOT)  # the example's paths are relative to the repository
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(_agent_example(), str(README), "exec"), {})
    printed = out.getvalue().strip().splitlines()[-1]
    assert "'basket': 2" in printed and "'places': ('basket', 'basket')" in printed
