"""Perception on frames rendered by the twin (PyBullet), not by the synthetic renderer.

The fixtures were produced by the twin at commit 3f95405 with

    with Twin(make_config(N, SEED, OCCLUSION)) as twin:   # exact depth
        twin.make_pile()
        frame = twin.capture()

for (N, SEED, OCCLUSION) = (3, 1, partial), (4, 4, partial) and (3, 2, total),
then saved with depth rounded to 0.1 mm (so the files are ~30 kB).  The twin's
ground truth: all N garments in the right area; the highest cloth node at
23.3, 36.1 and 24.5 mm above the table.  In the total-occlusion pile one
garment is fully hidden, so 2 are seen (a documented failure).
One more test runs the twin live (a small physics test).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from perception.frame import Frame, load_frame
from perception.perceive import perceive

DATA = Path(__file__).parent / "data"
#: (file, garments seen, highest cloth node above the table in metres)
CASES = [
    ("twin_3garments_seed1.npz", 3, 0.0233),
    ("twin_4garments_seed4.npz", 4, 0.0361),
    ("twin_3garments_seed2_total.npz", 2, 0.0245),
]


def _noisy(frame: Frame, seed: int) -> Frame:
    """Kinect-like depth noise: σ = 1.5 mm × z² (z in metres), as the twin's option."""
    rng = np.random.default_rng(seed)
    z = frame.depth
    noise = rng.normal(0.0, 1.0, z.shape) * 0.0015 * z.astype(np.float64) ** 2
    return dataclasses.replace(frame, depth=np.where(z > 0, z + noise, 0).astype(np.float32))


@pytest.mark.parametrize(("name", "n", "top_m"), CASES)
@pytest.mark.parametrize("seed", [None, 0, 1])
def test_twin_pile_is_seen_on_the_right(name: str, n: int, top_m: float, seed: int | None) -> None:
    frame = load_frame(DATA / name)
    if seed is not None:
        frame = _noisy(frame, seed)
    result = perceive(frame)
    assert result.plane.source == "ransac" and abs(result.plane.offset_m) < 1e-3
    assert result.left.raw_count == 0 and result.left.highest is None
    assert result.right.raw_count == n
    assert result.observation == (0, min(n, 4))
    # Cloth lies on the 8 cm strip between these frames' areas, all of it
    # parts of garments lying mostly on the right area.
    assert result.stray_seen == 0 and result.stray_area_m2 > 0.001
    top = result.right.highest
    assert top is not None and top.position[2] == pytest.approx(top_m, abs=0.003)
    wrinkled = result.right.wrinkled
    assert wrinkled is not None and result.right.mask[wrinkled.pixel]


@pytest.mark.physics
def test_live_twin_frame_highest_point_matches_the_cloth() -> None:
    twin_scene = pytest.importorskip("twin.scene")
    twin_config = pytest.importorskip("twin.config")
    with twin_scene.Twin(twin_config.make_config(2, 3)) as twin:
        twin.make_pile()
        frame = twin.capture()
        top_node = float(np.concatenate(twin.node_positions())[:, 2].max())
        truth = twin.ground_truth()
    result = perceive(frame)
    assert result.left.seen == len(truth.left) == 0
    assert result.right.highest is not None
    assert result.right.highest.position[2] == pytest.approx(top_node, abs=0.003)
    assert 1 <= result.right.raw_count <= len(truth.right)
