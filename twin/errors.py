"""Errors raised for bad input to the twin (scene options, scenario fields)."""


class TwinInputError(ValueError):
    """An option or file given to the twin is invalid.

    The message names the file (or option), the field and what was expected.
    """


class TwinFault(RuntimeError):
    """The simulation went wrong during an episode: the caller ends it as *aborted*.

    Attributes:
        step: simulation step at which the fault was detected.
        body: the PyBullet body unique id concerned (-1 if none).
        detail: what was seen.
    """

    kind = "fault"

    def __init__(self, step: int, body: int, detail: str) -> None:
        super().__init__(f"{self.kind} at step {step}, body {body}: {detail}")
        self.step = step
        self.body = body
        self.detail = detail


class ExplodingNodesFault(TwinFault):
    """A garment's nodes became NaN, flew far away or moved impossibly fast."""

    kind = "exploding nodes"


class ThroughTableFault(TwinFault):
    """A garment's nodes sank through the table top."""

    kind = "garment through table"


class HandStuckFault(TwinFault):
    """A motion did not finish within its step budget."""

    kind = "hand stuck"


class PileFault(TwinFault):
    """No pile meeting the occlusion mode (or at rest) could be built from the seed."""

    kind = "pile not built"
