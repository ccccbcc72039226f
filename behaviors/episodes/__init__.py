"""One episode: scenarios, wiring the real parts, running, logging, replaying and showing it."""
