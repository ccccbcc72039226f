"""SARSOP's ``.policy`` XML (APPL ``pomdpsol`` output) read and written.

The layout, as ``pomdpsol`` writes it for a flat POMDP::

    <?xml version="1.0" encoding="ISO-8859-1"?>
    <Policy version="0.1" type="value" model="Tiger.pomdp">
    <AlphaVector vectorLength="2" numObsValue="1" numVectors="5">
    <Vector action="0" obsValue="0">-81.5975 3.01448 </Vector>
    ...
    </AlphaVector>
    </Policy>

Each ``Vector`` holds S values (state order of the ``.pomdp`` file) and the
0-based action index; ``SparseVector`` elements (``<Entry>state value</Entry>``
children, other states 0) are read too.  The file carries no model digest:
``read_sarsop_policy`` checks the vector length and action indices against
the model it is given and stamps the policy with that model's digest.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from planning.errors import PlanningInputError
from planning.files import write_text_atomic
from planning.model import POMDP
from planning.policy import AlphaVectorPolicy


def write_sarsop_policy(policy: AlphaVectorPolicy, path: str | Path, model_name: str = "") -> None:
    """Write ``policy`` as a SARSOP ``.policy`` file, atomically."""
    n, n_s = policy.alphas.shape
    lines = [
        '<?xml version="1.0" encoding="ISO-8859-1"?>',
        f'<Policy version="0.1" type="value" model={quoteattr(model_name)}>',
        f'<AlphaVector vectorLength="{n_s}" numObsValue="1" numVectors="{n}">',
    ]
    for action, row in zip(policy.vector_actions, policy.alphas, strict=True):
        values = " ".join(repr(float(v)) for v in row)
        lines.append(f'<Vector action="{int(action)}" obsValue="0">{values} </Vector>')
    lines += ["</AlphaVector>", "</Policy>", ""]
    write_text_atomic(path, "\n".join(lines), make_parents=True)


def read_sarsop_policy(path: str | Path, model: POMDP) -> AlphaVectorPolicy:
    """Read a SARSOP ``.policy`` file as a policy for ``model``."""
    source = str(path)
    try:
        root = ET.parse(path).getroot()
    except OSError as error:
        raise PlanningInputError(
            f"{source}: cannot read the policy file: {error.strerror}"
        ) from None
    except ET.ParseError as error:
        raise PlanningInputError(f"{source}: expected SARSOP policy XML, found {error}") from None
    if root.tag != "Policy":
        raise PlanningInputError(f"{source}: root element: expected <Policy>, found <{root.tag}>")
    block = root.find("AlphaVector")
    if block is None:
        raise PlanningInputError(f"{source}: <AlphaVector>: expected one, found none")
    n_s = model.n_states
    length = block.get("vectorLength")
    if length is not None and length.strip() != str(n_s):
        raise PlanningInputError(
            f"{source}: AlphaVector.vectorLength: expected {n_s} (states), found {length}"
        )
    rows: list[np.ndarray] = []
    actions: list[int] = []
    for i, element in enumerate(block):
        where = f"{source}: vector {i}"
        if element.tag not in ("Vector", "SparseVector"):
            continue
        action_text = element.get("action", "")
        try:
            action = int(action_text)
        except ValueError:
            action = -1
        if not 0 <= action < model.n_actions:
            raise PlanningInputError(
                f"{where}: action: expected 0..{model.n_actions - 1}, found {action_text!r}"
            )
        if element.tag == "Vector":
            try:
                row = np.array([float(t) for t in (element.text or "").split()])
            except ValueError:
                raise PlanningInputError(f"{where}: expected {n_s} numbers") from None
            if row.shape != (n_s,):
                raise PlanningInputError(f"{where}: expected {n_s} numbers, found {row.size}")
        else:
            row = np.zeros(n_s)
            for entry in element.iter("Entry"):
                parts = (entry.text or "").split()
                try:
                    state, value = int(parts[0]), float(parts[1])
                except (ValueError, IndexError):
                    raise PlanningInputError(
                        f"{where}: Entry: expected 'state value', found {entry.text!r}"
                    ) from None
                if not 0 <= state < n_s:
                    raise PlanningInputError(f"{where}: Entry: state {state} outside 0..{n_s - 1}")
                row[state] = value
        if not np.all(np.isfinite(row)):
            raise PlanningInputError(f"{where}: expected finite numbers")
        rows.append(row)
        actions.append(action)
    if not rows:
        raise PlanningInputError(
            f"{source}: <AlphaVector>: expected at least one vector, found none"
        )
    return AlphaVectorPolicy.for_model(
        model,
        np.array(rows),
        np.array(actions, dtype=np.int64),
        provenance=f"read from SARSOP policy {Path(path).name}",
    )
