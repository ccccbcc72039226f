"""``solve_to_policy`` keeps its budget: phases end at their deadlines (a fake clock)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from planning.budget import Budget
from planning.policy import load_policy, save_policy
from planning.solved_policy import solve_to_policy
from planning.solver import SolverSettings
from tests.planning.test_compaction import Ticks
from tests.planning.test_solver import TIGER_VALUE, tiger

#: Clock reads a phase may take after its deadline before it returns (steps it
#: finishes, the sweep and corner loops noticing the deadline, the final prune).
SLACK_READS = 20


@pytest.mark.parametrize("budget", [2.0, 80.0])
def test_every_phase_ends_at_its_deadline_and_a_valid_policy_is_written(
    tmp_path: Path, budget: float
) -> None:
    model = tiger()
    clock = Ticks(0.01)  # every read of the clock is 10 ms: behaviour, not speed, is tested
    out = tmp_path / "tiger.json"
    solved = solve_to_policy(
        model,
        SolverSettings(precision=1e-12, timeout=budget),  # never converges: runs to the deadline
        2000,
        "test",
        lambda policy: save_policy(policy, out),
        clock=clock,
    )
    phases, plan, slack = solved.phases, solved.budget, SLACK_READS * clock.tick
    assert plan == Budget(budget)
    assert phases.search <= plan.search_seconds + slack
    assert phases.search + phases.compaction <= plan.compaction_end + slack
    assert phases.budgeted <= budget + slack
    assert phases.writing <= 2 * clock.tick and phases.setup <= 2 * clock.tick
    written = load_policy(out, model)
    assert np.array_equal(written.alphas, solved.policy.alphas)
    lower, upper = solved.result.lower, solved.result.upper
    assert lower <= written.value(model.initial_belief) + 1e-9 <= upper + 2e-9
    assert written.value(model.initial_belief) == pytest.approx(lower, abs=1e-9)
    assert lower <= TIGER_VALUE + 0.01 and upper >= TIGER_VALUE - 0.01
    assert solved.compaction is not None
    # Tiger never ends an episode before the horizon (~280 steps, one read each): 10 % of
    # 2 s (20 reads) cannot finish a wave; 10 % of 80 s and what the search left can
    assert solved.compaction.complete is (budget == 80.0)


def test_no_compaction_keeps_every_vector() -> None:
    model = tiger()
    solved = solve_to_policy(
        model, SolverSettings(precision=1e-2, timeout=3.0), 0, "test", clock=Ticks(0.01)
    )
    assert solved.compaction is None and solved.phases.compaction <= 0.02
    assert len(solved.policy.alphas) == len(solved.result.alphas)


def test_a_budget_split_that_leaves_no_search_is_refused() -> None:
    with pytest.raises(ValueError, match="share"):
        Budget(10.0, compaction_share=0.9, writing_share=0.1)
    with pytest.raises(ValueError, match="positive"):
        Budget(0.0)
