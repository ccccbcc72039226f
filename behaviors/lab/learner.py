"""``learn``: logs + a base statistics file → a learned statistics file, and its report.

Reads the base (the planning package's checks), collects the logs, tallies
what each attests (:mod:`behaviors.lab.learning`), adds the counts to the
base's (:mod:`behaviors.lab.posterior`), checks the result by building its
model, and only then writes it, atomically.  The same logs and base give the
same file byte for byte (logs are taken in the order given, folders sorted;
nothing of the clock or the machine is written).
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import yaml

from behaviors.episodes.episode_log import package_version
from behaviors.errors import ExecutiveInputError
from behaviors.lab.calibration_tables import render_statistics
from behaviors.lab.learning import LogEvidence, Tally, collect_logs, read_evidence
from behaviors.lab.posterior import (
    check_base_counts,
    check_not_learned,
    learned_document,
    provenance,
)
from perception.files import write_text_atomic
from planning.clothes import build_clothes_model
from planning.statistics import Statistics, load_data, parse_statistics, read_statistics

COMMENT = """\
Learned by `clothsep learn` (behaviors/lab/learner.py): the base statistics
file's counts plus the grasp outcomes and observations that episode and
calibration logs attest (ground truth), a Dirichlet posterior per table row
(counts + the base's counts, smoothed with alpha below).  Grasp tables per
action (so per direction), observation tables per area.  The logs (by
sha256) and the counts added are in the provenance; samples whose truth
could not be attributed were set apart, not counted."""


@dataclass(frozen=True)
class LearnResult:
    """What one ``learn`` did.

    Attributes:
        out: the statistics file written.
        out_sha256: hex digest of its bytes.
        logs: per log, what it attested.
        skipped: ``.jsonl`` files in the folders given that are no logs.
        total: all logs' counts and samples set apart together.
    """

    out: Path
    out_sha256: str
    logs: tuple[LogEvidence, ...]
    skipped: tuple[Path, ...]
    total: Tally


def check_learnable(base_path: Path, prior_weight: int | None = None) -> Statistics:
    """The base statistics, or refuse, before any work, a base :func:`learn` would
    refuse (named, one line).

    Raises:
        ExecutiveInputError, PlanningInputError: the base or the prior weight.
    """
    base = read_statistics(base_path)
    if prior_weight is not None and prior_weight < 1:
        raise ExecutiveInputError(f"learn: --prior-weight: expected >= 1, found {prior_weight}")
    check_base_counts(base, prior_weight)
    return base


def learn(
    paths: Sequence[Path], base_path: Path, out: Path, prior_weight: int | None = None
) -> LearnResult:
    """Learn from the logs at ``paths`` (files or folders) on ``base_path``; write ``out``.

    ``prior_weight``: a base table in percent or probabilities counts as this many
    trials per row (the prior's weight); without it such a base is refused.

    Raises:
        ExecutiveInputError, PlanningInputError: bad input, named (nothing written).
    """
    base = check_learnable(base_path, prior_weight)
    base_raw = load_data(base_path)
    base_sha = hashlib.sha256(base_path.read_bytes()).hexdigest()
    files, skipped = collect_logs(paths)
    if not files:
        raise ExecutiveInputError(
            f"{' '.join(str(p) for p in paths)}: expected at least one episode or calibration log"
        )
    logs = tuple(read_evidence(path, base.actions, base.buckets) for path in files)
    unique: dict[str, LogEvidence] = {}
    for log in logs:
        unique.setdefault(log.sha256, log)  # the same bytes twice count once
    logs = tuple(unique.values())
    check_not_learned(base, logs)
    total = Tally(base.buckets)
    for log in logs:
        total.add(log.tally)
    text = render_statistics(
        learned_document(
            base_raw,
            base,
            total,
            provenance(base, base_sha, logs, total, package_version()),
            prior_weight,
        ),
        COMMENT,
    )
    build_clothes_model(parse_statistics(yaml.safe_load(text), source=str(out)))  # the checks
    write_text_atomic(out, text, make_parents=True)
    out_sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
    return LearnResult(out, out_sha, logs, tuple(skipped), total)


def report(result: LearnResult) -> str:
    """The report ``clothsep learn`` prints: samples used, set apart by reason, the file."""
    total = result.total
    kinds = [log.kind for log in result.logs]
    lines = [
        f"logs read: {len(kinds)} ({kinds.count('episode')} episode, "
        f"{kinds.count('calibration')} calibration)"
    ]
    if result.skipped:
        names = ", ".join(str(p) for p in result.skipped)
        lines.append(f"skipped (not a log): {len(result.skipped)}: {names}")
    for label, used, apart in (
        ("grasp samples", total.grasp_samples, total.grasp_apart),
        ("observation samples (one per area)", total.observation_samples, total.observe_apart),
    ):
        lines.append(f"{label}: {used} added, {sum(apart.values())} set apart")
        width = max((len(r) for r in apart), default=0)
        for reason, n in sorted(apart.items()):
            lines.append(f"  {reason:<{width}}  {n}")
    for name, table in sorted(total.grasp.items()):
        lines.append(f"  grasp[{name}]: +{int(table.sum())}")
    for area, table in sorted(total.observe.items()):
        lines.append(f"  observe[{area}]: +{int(table.sum())}")
    lines.append(f"wrote {result.out} (sha256 {result.out_sha256})")
    return "\n".join(lines)
