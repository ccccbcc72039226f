"""The batched prediction ``b T[a]``: dense and sparse matrices give the product."""

from __future__ import annotations

import numpy as np

from planning.prediction import Predictor


def test_dense_and_sparse_actions_both_give_the_product() -> None:
    rng = np.random.default_rng(3)
    n_s = 40
    dense = rng.dirichlet(np.ones(n_s), size=n_s)
    sparse = np.zeros((n_s, n_s))
    for s in range(n_s):  # two successors per state, one column never reached
        sparse[s, [s % (n_s - 1), (s + 1) % (n_s - 1)]] = [0.25, 0.75]
    predictor = Predictor.for_transition(np.stack([dense, sparse]))
    assert predictor.sparse[0] is None and predictor.sparse[1] is not None
    assert predictor.products_per_belief() == n_s * n_s
    beliefs = rng.dirichlet(np.ones(n_s), size=7)
    actions = np.array([1, 0, 1, 1, 0, 0, 1])
    predicted = predictor.predict(beliefs, actions)
    expected = np.stack([b @ (dense, sparse)[a] for b, a in zip(beliefs, actions, strict=True)])
    assert np.allclose(predicted, expected, rtol=1e-12, atol=1e-15)
    assert np.allclose(predicted.sum(axis=1), 1.0)
