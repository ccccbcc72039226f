"""Test-wide settings: property tests draw the same examples on every run.

Hypothesis is derandomized so the suite is reproducible (a failure seen once
is seen again); set ``HYPOTHESIS_PROFILE=explore`` to draw fresh examples.
"""

from __future__ import annotations

import os

from hypothesis import settings

settings.register_profile("reproducible", derandomize=True, deadline=None)
settings.register_profile("explore", deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "reproducible"))
