"""Where a twin's physics steps go: per motion phase, and garments at rest or moving.

Every ``Twin.step`` is booked to the phase the running motion named last
(``approach``, ``carry``, ``settle``, …; ``idle`` outside motions) with the
wall seconds it took (the physics solve, placing the hand, the watchdog), and
each garment it stepped is counted as at rest (its fastest node slower than
``twin.pile.REST_SPEED_M_S``) or moving.  Only measured, never read back by
the simulation: the steps, and so the episodes, are the same with or without
it.  The step counts are deterministic; the wall seconds are not.
"""

from __future__ import annotations

from dataclasses import dataclass, field

#: The phase a step is booked to when no motion named one.
IDLE = "idle"


@dataclass
class StepLedger:
    """Running totals since the twin was made.

    Attributes:
        phase: the phase the next steps are booked to.
        steps: physics steps per phase.
        wall_s: wall seconds of those steps per phase.
        garment_steps: garments stepped, summed over steps.
        garment_steps_at_rest: of those, the ones at rest during the step.
    """

    phase: str = IDLE
    steps: dict[str, int] = field(default_factory=dict)
    wall_s: dict[str, float] = field(default_factory=dict)
    garment_steps: int = 0
    garment_steps_at_rest: int = 0

    def book(self, wall_s: float, garments: int, at_rest: int) -> None:
        """Book a step of ``wall_s`` seconds over ``garments``, ``at_rest`` of them still."""
        self.steps[self.phase] = self.steps.get(self.phase, 0) + 1
        self.wall_s[self.phase] = self.wall_s.get(self.phase, 0.0) + wall_s
        self.garment_steps += garments
        self.garment_steps_at_rest += at_rest

    def at_rest_percent(self) -> float:
        """Percent of garment-steps spent on garments at rest (0 before any garment)."""
        return 100.0 * self.garment_steps_at_rest / max(self.garment_steps, 1)
