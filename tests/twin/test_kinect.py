"""Kinect v1 errors on synthetic frames, against known answers (no pybullet but the last test)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from numpy.typing import NDArray

from perception.frame import Intrinsics
from twin import layout
from twin._pybullet import pb
from twin.camera import render
from twin.errors import TwinInputError
from twin.kinect import (
    CLEAN,
    KINECT_V1,
    KinectNoise,
    apply_kinect_noise,
    depth_edges,
    illumination,
    kinect_noise_from_mapping,
    quantise_depth,
)

H, W = 41, 61
K = Intrinsics(589.4, 611.0, 30.0, 20.0)  # principal point on the centre pixel
FB = KINECT_V1.focal_px * KINECT_V1.baseline_m
ONLY_QUANTISE = replace(CLEAN, subpixel=8)
ONLY_SHADOW = replace(CLEAN, projector_shadow=True)


def _grey(level: int = 128) -> NDArray[np.uint8]:
    return np.full((H, W, 3), level, np.uint8)


def _plane(z: float) -> NDArray[np.float32]:
    return np.full((H, W), z, np.float32)


def _raised_square(z_far: float, z_near: float, rows: slice, cols: slice) -> NDArray[np.float32]:
    depth = _plane(z_far)
    depth[rows, cols] = z_near
    return depth


def _apply(
    depth: NDArray[np.float32], noise: KinectNoise, seed: int = 0
) -> tuple[NDArray[np.uint8], NDArray[np.float32]]:
    return apply_kinect_noise(_grey(), depth, K, noise, np.random.default_rng(seed))


@pytest.mark.parametrize("z", [1.0, 0.9, 1.234, 2.5])
def test_a_flat_plane_quantises_to_its_disparity_level(z: float) -> None:
    _, depth = _apply(_plane(z), ONLY_QUANTISE)
    z32 = float(np.float32(z))
    expected = np.float32(FB / (round(FB / z32 * 8) / 8))
    assert np.all(depth == expected)


def _step_at(z: float) -> float:
    """Distance between neighbouring quantised depths near ``z`` (metres)."""
    ramp = np.linspace(z - 0.05, z + 0.05, 20001)
    levels = np.unique(quantise_depth(ramp, 580.0, 0.075, 8))
    return float(np.median(np.diff(levels)))


def test_the_quantisation_step_grows_with_range_squared() -> None:
    step_1 = _step_at(1.0)
    assert abs(step_1 - 1.0 / (8 * FB)) < 2e-5  # 2.87 mm at 1 m
    assert 3.9 < _step_at(2.0) / step_1 < 4.1
    assert 2.2 < _step_at(1.5) / step_1 < 2.3


def _shadow_expected(
    z_far: float, z_near: float, rows: slice, c0: int, c1: int, on_right: bool
) -> NDArray[np.bool_]:
    width = K.fx * KINECT_V1.baseline_m * (1 / np.float32(z_near) - 1 / np.float32(z_far))
    expected = np.zeros((H, W), bool)
    # pixel centres strictly inside the shadow interval beside the edge
    n = int(np.ceil(width)) - 1
    if on_right:
        expected[rows, c0 - n : c0] = True
    else:
        expected[rows, c1 + 1 : c1 + 1 + n] = True
    return expected


@pytest.mark.parametrize("on_right", [True, False])
def test_the_projector_shadow_lies_beside_the_edge_away_from_the_projector(
    on_right: bool,
) -> None:
    rows, c0, c1 = slice(10, 30), 25, 40
    z_far, z_near = 1.2, 1.1  # shadow 589.4 * 0.075 * (1/1.1 - 1/1.2) = 3.35 px wide
    depth = _raised_square(z_far, z_near, rows, slice(c0, c1 + 1))
    _, out = _apply(depth, replace(ONLY_SHADOW, projector_on_right=on_right))
    expected = _shadow_expected(z_far, z_near, rows, c0, c1, on_right)
    assert int(expected.sum()) == 3 * 20
    np.testing.assert_array_equal(out == 0, expected)
    np.testing.assert_array_equal(out[~expected], depth[~expected])


def test_a_small_cloth_step_casts_no_whole_pixel_of_shadow() -> None:
    depth = _raised_square(1.2, 1.19, slice(10, 30), slice(25, 41))  # 0.31 px wide
    _, out = _apply(depth, ONLY_SHADOW)
    np.testing.assert_array_equal(out, depth)


def _edge_ring(rows: tuple[int, int], cols: tuple[int, int]) -> NDArray[np.bool_]:
    """Pixels whose 3x3 neighbourhood holds both the square and the floor."""
    (r0, r1), (c0, c1) = rows, cols
    ring = np.zeros((H, W), bool)
    ring[r0 - 1 : r1 + 2, c0 - 1 : c1 + 2] = True
    ring[r0 + 1 : r1, c0 + 1 : c1] = False
    return ring


def test_edge_dropout_zero_keeps_all_one_drops_exactly_the_jump_pixels() -> None:
    depth = _raised_square(1.2, 1.15, slice(10, 31), slice(20, 41))
    ring = _edge_ring((10, 30), (20, 40))
    keep = replace(CLEAN, edge_dropout=0.0, edge_jump_m=0.02)
    np.testing.assert_array_equal(_apply(depth, keep)[1], depth)
    _, dropped = _apply(depth, replace(keep, edge_dropout=1.0))
    np.testing.assert_array_equal(dropped == 0, ring)
    _, below = _apply(depth, replace(keep, edge_dropout=1.0, edge_jump_m=0.06))
    np.testing.assert_array_equal(below, depth)  # a 5 cm step under a 6 cm threshold
    _, half = _apply(depth, replace(keep, edge_dropout=0.5))
    assert not np.any(half[~ring] == 0)
    assert 0.3 < float(np.mean(half[ring] == 0)) < 0.7


def test_a_depth_edge_is_a_3x3_range_of_returns_above_the_jump_holes_and_border_included() -> None:
    rng = np.random.default_rng(4)
    depth = np.where(rng.random((H, W)) < 0.1, 0.0, rng.uniform(0.9, 1.1, (H, W)))
    padded = np.pad(depth, 1)  # the border's outside returns nothing, as a hole
    want = np.zeros((H, W), bool)
    for y in range(H):
        for x in range(W):
            window = padded[y : y + 3, x : x + 3]
            returns = window[window > 0]
            want[y, x] = depth[y, x] > 0 and float(returns.max() - returns.min()) > 0.05
    np.testing.assert_array_equal(depth_edges(depth, 0.05), want)


def test_nothing_returns_nearer_than_the_minimum_range() -> None:
    depth = _raised_square(1.0, 0.45, slice(5, 10), slice(5, 10))
    _, out = _apply(depth, replace(CLEAN, min_range_m=0.5))
    assert np.all(out[5:10, 5:10] == 0) and np.count_nonzero(out == 0) == 25


def test_colour_noise_has_the_asked_std_and_zero_is_identity() -> None:
    rng = np.random.default_rng(1)
    grey = np.full((200, 200, 3), 128, np.uint8)
    k = Intrinsics(589.4, 611.0, 100.0, 100.0)
    noisy, _ = apply_kinect_noise(
        grey, np.ones((200, 200), np.float32), k, replace(CLEAN, color_std=5.0), rng
    )
    assert noisy.dtype == np.uint8 and noisy.shape == grey.shape
    assert abs(float(noisy.std()) - 5.0) < 0.1 and abs(float(noisy.mean()) - 128.0) < 0.1
    picture = rng.integers(0, 256, size=(H, W, 3), dtype=np.uint8)
    same, _ = apply_kinect_noise(picture, _plane(1.0), K, CLEAN, None)
    np.testing.assert_array_equal(same, picture)


def test_vignetting_darkens_the_corners_by_the_fraction_and_spares_the_centre() -> None:
    colour, _ = apply_kinect_noise(
        _grey(200), _plane(1.0), K, replace(CLEAN, vignetting=0.25), None
    )
    assert np.all(colour[20, 30] == 200)
    for r, c in [(0, 0), (0, W - 1), (H - 1, 0), (H - 1, W - 1)]:
        assert np.all(colour[r, c] == 150)
    assert np.all(np.diff(colour[20, 30:, 0].astype(int)) <= 0)


def test_the_light_gradient_is_a_plane_through_the_centre_in_a_seeded_direction() -> None:
    noise = replace(CLEAN, light_gradient=0.2)
    a = illumination((H, W), K, noise, np.random.default_rng(3))
    b = illumination((H, W), K, noise, np.random.default_rng(3))
    c = illumination((H, W), K, noise, np.random.default_rng(4))
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    assert a[20, 30] == pytest.approx(1.0)
    np.testing.assert_allclose(a + a[::-1, ::-1], 2.0)  # odd about the centre: linear
    assert 0.8 - 1e-12 <= a.min() < 1.0 < a.max() <= 1.2 + 1e-12


def _scene() -> NDArray[np.float32]:
    depth = _raised_square(1.2, 1.08, slice(10, 30), slice(20, 45))
    depth[0:3, 0:5] = 0.0  # already no return
    return depth


def test_the_same_seed_gives_the_same_frame_and_inputs_stay_untouched() -> None:
    depth, colour = _scene(), _grey()
    depth_before, colour_before = depth.copy(), colour.copy()
    a = apply_kinect_noise(colour, depth, K, KINECT_V1, np.random.default_rng(7))
    b = apply_kinect_noise(colour, depth, K, KINECT_V1, np.random.default_rng(7))
    c = apply_kinect_noise(colour, depth, K, KINECT_V1, np.random.default_rng(8))
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert not np.array_equal(a[1], c[1]) and not np.array_equal(a[0], c[0])
    np.testing.assert_array_equal(depth, depth_before)
    np.testing.assert_array_equal(colour, colour_before)
    assert a[1].dtype == np.float32 and a[0].dtype == np.uint8
    assert np.all(a[1][0:3, 0:5] == 0)


def test_kinect_depth_is_noisy_yet_on_disparity_levels() -> None:
    _, out = _apply(_plane(1.0), replace(KINECT_V1, edge_dropout=0.0), seed=2)
    steps = FB / out.astype(np.float64) * 8
    np.testing.assert_allclose(steps, np.round(steps), atol=1e-3)
    assert len(np.unique(out)) >= 3  # the noise (1.4 mm) spans levels 2.9 mm apart


def test_clean_changes_nothing_but_its_gaussian_depth_noise() -> None:
    depth, colour = _scene(), _grey()
    same_colour, same_depth = apply_kinect_noise(colour, depth, K, CLEAN, None)
    np.testing.assert_array_equal(same_depth, depth)
    np.testing.assert_array_equal(same_colour, colour)
    noisy = replace(CLEAN, depth_std_m=0.01)
    _, out = apply_kinect_noise(colour, depth, K, noisy, np.random.default_rng(5))
    z = depth.astype(np.float64)
    hit = z > 0
    z[hit] += np.random.default_rng(5).normal(0.0, 1.0, int(hit.sum())) * 0.01 * z[hit] ** 2
    np.testing.assert_array_equal(out, z.astype(np.float32))


def test_bad_values_name_the_source_and_the_field() -> None:
    with pytest.raises(
        TwinInputError,
        match=r"^s\.yaml: camera\.edge_dropout: expected a probability 0\.\.1, found 1\.5$",
    ):
        replace(KINECT_V1, edge_dropout=1.5).validate("s.yaml")
    with pytest.raises(TwinInputError, match=r"camera\.subpixel: expected an integer"):
        kinect_noise_from_mapping({"subpixel": 2.5}, "s.yaml")
    with pytest.raises(
        TwinInputError,
        match=r"camera\.colour_std: unknown field; expected one of preset, depth_std_m",
    ):
        kinect_noise_from_mapping({"colour_std": 3}, "s.yaml")
    with pytest.raises(
        TwinInputError, match=r"camera\.preset: expected one of clean, kinect_v1, found 'v2'"
    ):
        kinect_noise_from_mapping({"preset": "v2"}, "s.yaml")
    with pytest.raises(TwinInputError, match=r"camera\.projector_shadow: expected true or false"):
        kinect_noise_from_mapping({"projector_shadow": "yes"}, "s.yaml")
    with pytest.raises(
        TwinInputError, match=r"camera\.vignetting: expected a fraction 0\.\.0\.9, found nan"
    ):
        kinect_noise_from_mapping({"vignetting": float("nan")}, "s.yaml")


def test_a_mapping_starts_from_its_preset() -> None:
    assert kinect_noise_from_mapping({}, "s.yaml") == KINECT_V1
    noise = kinect_noise_from_mapping({"preset": "clean", "color_std": 4}, "s.yaml")
    assert noise == replace(CLEAN, color_std=4.0) and isinstance(noise.color_std, float)
    assert not CLEAN.is_random and KINECT_V1.is_random


def test_render_applies_the_kinect_after_rendering() -> None:
    client = pb.connect(pb.DIRECT)
    try:
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[1, 1, 0.05], physicsClientId=client)
        pb.createMultiBody(0, col, basePosition=[0.5, 0, -0.05], physicsClientId=client)
        pose = layout.camera_pose()
        exact = render(client, pose, segmentation=False)
        clean = render(client, pose, segmentation=False, kinect=CLEAN)
        np.testing.assert_array_equal(clean.depth, exact.depth)
        np.testing.assert_array_equal(clean.color, exact.color)
        a = render(client, pose, rng=np.random.default_rng(1), segmentation=False, kinect=KINECT_V1)
        b = render(client, pose, rng=np.random.default_rng(1), segmentation=False, kinect=KINECT_V1)
        np.testing.assert_array_equal(a.depth, b.depth)
        assert not np.array_equal(a.color, exact.color)
        with pytest.raises(ValueError, match="not both"):
            render(client, pose, noise_m=0.01, rng=np.random.default_rng(1), kinect=KINECT_V1)
        with pytest.raises(ValueError, match="needs a numpy Generator"):
            render(client, pose, segmentation=False, kinect=KINECT_V1)
    finally:
        pb.disconnect(client)
