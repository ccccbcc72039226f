"""Reading a policy file in either format: ours (``clothsep-policy/1``) or SARSOP's XML.

Kept apart from both readers so that neither imports the other.
"""

from __future__ import annotations

from pathlib import Path

from planning.errors import PlanningInputError
from planning.model import POMDP
from planning.policy import AlphaVectorPolicy, load_policy
from planning.sarsop_policy import read_sarsop_policy


def read_policy(path: str | Path, model: POMDP | None = None) -> AlphaVectorPolicy:
    """A clothsep JSON policy (with ``model``: its digest checked) or a SARSOP XML policy
    (first character ``<``; needs ``model``: it has no digest, so its shape is checked)."""
    try:
        with open(path, "rb") as stream:
            head = stream.read(64).lstrip()
    except OSError as error:
        raise PlanningInputError(f"{path}: cannot read the policy file: {error.strerror}") from None
    if head.startswith(b"<"):
        if model is None:
            raise PlanningInputError(f"{path}: a SARSOP policy needs its model to be read")
        return read_sarsop_policy(path, model)
    return load_policy(path, model)
