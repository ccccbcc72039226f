"""clothsep's gymnasium environments: importing this package registers both ids.

::

    import gymnasium
    import behaviors.envs  # registers clothsep/ClothesModel-v0 and clothsep/Twin-v0

    model = gymnasium.make("clothsep/ClothesModel-v0")            # the POMDP, no physics
    twin = gymnasium.make("clothsep/Twin-v0", scenario="scenarios/ci-2-partial.yaml")

``gymnasium.make("behaviors.envs:clothsep/Twin-v0", ...)`` imports it itself.
Gymnasium 1.x reads no entry points, so an id is known only once its package
is imported.

- ``clothsep/ClothesModel-v0``: :mod:`planning.envs` (single and vectorised);
- ``clothsep/Twin-v0``: :mod:`behaviors.envs.twin_env`;
- :mod:`behaviors.envs.agent`: the executive's planners as agents.
"""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

from planning.envs import MODEL_ENV_ID

TWIN_ENV_ID = "clothsep/Twin-v0"

if TWIN_ENV_ID not in registry:
    register(id=TWIN_ENV_ID, entry_point="behaviors.envs.twin_env:TwinEnv")

__all__ = ["MODEL_ENV_ID", "TWIN_ENV_ID"]
