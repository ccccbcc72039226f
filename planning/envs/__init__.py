"""The clothes POMDP as gymnasium environments: ``clothsep/ClothesModel-v0``.

Importing this package registers the id (``behaviors.envs`` registers it and
``clothsep/Twin-v0``)::

    import gymnasium
    import planning.envs

    env = gymnasium.make("clothsep/ClothesModel-v0")              # models/twin.yaml
    env = gymnasium.make("clothsep/ClothesModel-v0", model="models/paper.yaml")
    envs = gymnasium.make_vec("clothsep/ClothesModel-v0", num_envs=256)

- :mod:`planning.envs.model_env`: one episode (:class:`ClothesModelEnv`);
- :mod:`planning.envs.vector_env`: many, as numpy arrays (:class:`ClothesModelVectorEnv`);
- :mod:`planning.envs.tables`: the model's distributions as inverse CDFs;
- :mod:`planning.envs.bench`: ``clothsep bench gym``.
"""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

MODEL_ENV_ID = "clothsep/ClothesModel-v0"

if MODEL_ENV_ID not in registry:
    register(
        id=MODEL_ENV_ID,
        entry_point="planning.envs.model_env:ClothesModelEnv",
        vector_entry_point="planning.envs.vector_env:ClothesModelVectorEnv",
    )
