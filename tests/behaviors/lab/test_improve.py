"""``improve`` on fakes: rounds learn from every earlier log, solve, resume without re-running."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest
import yaml

from behaviors.cli import main
from behaviors.episodes.episode_log import read_log
from behaviors.episodes.scenario import load_scenario
from behaviors.episodes.session import run_scenario
from behaviors.errors import ExecutiveInputError
from behaviors.lab.experiments import EpisodeJob, episode_row
from behaviors.lab.improve import improve, round_seeds
from behaviors.lab.improve_solve import solve_policy
from behaviors.lab.resume import finished_row
from planning.loading import load_model
from planning.policy_files import read_policy
from tests.behaviors.conftest import write_scenario
from tests.behaviors.fakes import FAKE_MODEL, fake_builder
from tests.behaviors.lab.learning_logs import zero_base


class FakeRounds:
    """The round's parts on fakes: episodes in this process, a 0.3 s real solve; counted."""

    def __init__(self) -> None:
        self.episodes_run: list[tuple[str, int]] = []
        self.solved: list[Path] = []

    def experiment(self, scenario: Path, seeds: Sequence[int], folder: Path) -> list[Any]:
        rows = []
        for seed in seeds:
            job = EpisodeJob(str(scenario), seed, str(folder / f"fake-seed{seed}.jsonl"))
            row = finished_row(job)  # the experiment's resume rule
            if row is None:
                with Path(job.log).open("w") as log:
                    summary = run_scenario(
                        load_scenario(scenario, {"seed": seed}), fake_builder, log=log
                    )
                self.episodes_run.append((folder.name, seed))
                row = episode_row(job, summary, read_log(Path(job.log)))
            rows.append(row)
        return rows

    def solve(self, model: Path, policy: Path) -> None:
        self.solved.append(model)
        solve_policy(model, policy, 0.3)


@pytest.fixture
def scenario(tmp_path: Path) -> Path:
    """A fake scenario whose model is a count base with the fakes' four actions."""
    path = write_scenario(tmp_path, step_budget=12)
    actions = [
        {"name": a.name, "kind": a.kind, "source": a.source, "point": a.grasp_point,
         "depth": a.depth, "hand": a.hand}
        for a in FAKE_MODEL.actions
    ]  # fmt: skip
    zero_base(tmp_path / "model.yaml", actions=actions)
    return path


def _run(scenario: Path, out: Path, parts: FakeRounds) -> list[Any]:
    return improve(
        scenario,
        rounds=2,
        episodes=3,
        out=out,
        first_seed=5,
        experiment=parts.experiment,
        solve=parts.solve,
    )


def test_rounds_learn_from_all_earlier_logs_and_run_on_fresh_seeds(
    scenario: Path, tmp_path: Path
) -> None:
    out = tmp_path / "improve"
    parts = FakeRounds()
    rounds = _run(scenario, out, parts)
    assert [r.index for r in rounds] == [0, 1, 2]
    assert round_seeds(5, 3, 2) == [11, 12, 13]
    assert [seed for _, seed in parts.episodes_run] == list(range(5, 14))
    assert [r.rows[0]["scenario"] for r in rounds] == ["fake-three", *(
        f"fake-three-round{i}" for i in (1, 2)
    )]  # fmt: skip
    assert rounds[0].learned is None
    assert [len(r.learned.logs) for r in rounds[1:] if r.learned] == [3, 6]
    assert parts.solved == [out / "round-1" / "model.yaml", out / "round-2" / "model.yaml"]
    for i in (1, 2):
        folder = out / f"round-{i}"
        model = load_model(folder / "model.yaml")
        read_policy(str(folder / "model.policy"), model)  # solved for this very model
        data = yaml.safe_load((folder / "scenario.yaml").read_text())
        assert (data["model"], data["policy"]) == ("model.yaml", "model.policy")
        # every log of the round's episodes names the round's model
        header = read_log(folder / f"fake-seed{round_seeds(5, 3, i)[0]}.jsonl")[0]
        assert header["scenario"]["name"] == f"fake-three-round{i}"
    provenance = yaml.safe_load((out / "round-2" / "model.yaml").read_text())["provenance"]
    assert provenance.count("log sha256") == 6 and " fake-seed8.jsonl (episode)" in provenance
    assert str(out) not in provenance  # logs named by file name: no machine's paths


def test_a_resumed_improve_reruns_nothing_done_and_keeps_the_policies(
    scenario: Path, tmp_path: Path
) -> None:
    out = tmp_path / "improve"
    first = FakeRounds()
    _run(scenario, out, first)
    models = {i: (out / f"round-{i}" / "model.yaml").read_bytes() for i in (1, 2)}
    policies = {i: (out / f"round-{i}" / "model.policy").read_bytes() for i in (1, 2)}
    again = FakeRounds()
    _run(scenario, out, again)
    assert again.episodes_run == [] and again.solved == []
    # a killed batch: one log cut short
    cut = out / "round-1" / "fake-seed9.jsonl"
    cut.write_text(cut.read_text().splitlines(keepends=True)[0])
    resumed = FakeRounds()
    _run(scenario, out, resumed)
    assert resumed.episodes_run == [("round-1", 9)] and resumed.solved == []
    # round 2's policy lost: its episodes ran that policy, so they are refused ...
    (out / "round-2" / "model.policy").unlink()
    with pytest.raises(ExecutiveInputError, match="round-2: episode logs: 3 were run with"):
        _run(scenario, out, FakeRounds())
    # ... until moved away: then round 2 is solved and run again
    for log in (out / "round-2").glob("*.jsonl"):
        log.unlink()
    resumed = FakeRounds()
    _run(scenario, out, resumed)
    assert resumed.solved == [out / "round-2" / "model.yaml"]
    assert resumed.episodes_run == [("round-2", s) for s in (11, 12, 13)]
    for i in (1, 2):
        assert (out / f"round-{i}" / "model.yaml").read_bytes() == models[i]
    assert (out / "round-1" / "model.policy").read_bytes() == policies[1]


def test_improve_arguments_are_checked_before_anything_runs(
    scenario: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "improve"
    args = ["improve", str(scenario), "--out", str(out), "--rounds", "1"]
    assert main([*args, "--episodes", "0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["clothsep: error: improve: --episodes: expected >= 1, found 0"]
    assert main([*args, "--solve-timeout", "0"]) == 2
    assert "--solve-timeout" in capsys.readouterr().err
    assert main(["improve", str(tmp_path / "none.yaml"), "--out", str(out)]) == 2
    assert "none.yaml: no such scenario file" in capsys.readouterr().err
    assert not list(out.glob("round-*/*.jsonl"))


def _percent_base(path: Path) -> None:
    """The fake scenario's base, its tables in percent (as the paper's are)."""
    doc = yaml.safe_load(path.read_text())
    for table in [*doc["grasp"].values(), *doc["observe"].values()]:
        table["units"] = "percent"
        table["table"] = [[100 if j == min(i, 1) else 0 for j in range(5)] for i in range(5)]
    for table in doc["observe"].values():
        table["table"] = [[100 if j == i else 0 for j in range(5)] for i in range(5)]
    path.write_text(yaml.safe_dump(doc, sort_keys=False))


def test_a_percent_base_model_improves_with_a_prior_weight(
    scenario: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _percent_base(tmp_path / "model.yaml")
    parts = FakeRounds()
    with pytest.raises(ExecutiveInputError, match="--prior-weight N"):
        _run(scenario, tmp_path / "without", parts)
    assert parts.episodes_run == []  # refused before round 0 ran
    out = tmp_path / "with"
    rounds = improve(
        scenario, rounds=1, episodes=2, out=out, first_seed=5,
        experiment=parts.experiment, solve=parts.solve, prior_weight=20,
    )  # fmt: skip
    assert rounds[1].learned is not None and rounds[1].solved
    learned = (out / "round-1" / "model.yaml").read_text()
    assert "counted as 20 trials per row (--prior-weight)" in learned
    load_model(out / "round-1" / "model.yaml")  # passes the model checks
    assert main(["improve", str(scenario), "--out", str(out), "--prior-weight", "0"]) == 2
    assert "improve: --prior-weight: expected >= 1, found 0" in capsys.readouterr().err
