"""docs/gymnasium.md's examples: the model's run as shown, the twin's at least compile."""

from __future__ import annotations

import contextlib
import io
import re

import pytest

from behaviors.episodes.scenario import PROJECT_ROOT

DOC = PROJECT_ROOT / "docs" / "gymnasium.md"


def _blocks() -> tuple[list[str], str]:
    text = DOC.read_text(encoding="utf-8")
    return re.findall(r"```python\n(.*?)```", text, re.S), text


def _run(code: str, namespace: dict[str, object]) -> str:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, str(DOC), "exec"), namespace)
    return out.getvalue()


def test_the_model_examples_print_what_the_doc_shows(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(PROJECT_ROOT)  # the doc's paths are relative to the repository
    (model, twin, vector), text = _blocks()
    printed = _run(model, {})
    assert printed.splitlines() == [line for line in text.splitlines() if line.startswith("model,")]
    assert "clothsep/Twin-v0" in twin
    compile(twin, str(DOC), "exec")
    ended = int(_run(vector, {}).split(":")[1])
    assert 0 < ended < 256 * 100
