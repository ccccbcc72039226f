"""How a Kinect v1 errs, applied to the twin's exact rendered RGB-D images (numpy, OpenCV).

A Kinect v1 triangulates: its IR projector, ``baseline_m`` beside the IR camera,
casts a dot pattern whose shift d = f·b/z (pixels) a correlation window finds and
stores in 1/``subpixel`` px steps.  Hence z² depth noise, a depth quantisation step
z²/(subpixel·f·b) (2.9 mm at 1 m), missing returns (depth 0) in the projector's
shadow beside foreground edges (f·b·(1/z_near − 1/z_far) px wide, on the side away
from the projector) and on depth jumps; and its colour camera is a noisy Bayer
sensor under uneven light.  :func:`apply_kinect_noise` applies all of them.
Not modelled: IR/RGB registration holes, lateral edge jitter, Bayer-correlated noise.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields, replace
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from perception.frame import Intrinsics
from twin.errors import TwinInputError


@dataclass(frozen=True)
class KinectNoise:
    """A Kinect v1's sensor errors; the defaults are the Kinect v1 (``KINECT_V1``).

    Attributes:
        depth_std_m: Gaussian depth noise std at 1 m (metres), times z² (z in m).
            1.4 mm: Khoshelham & Elberink 2012 (Sensors 12:1437) measure a random
            error growing with z² to ≈4 cm at the 5 m maximum range (1.6 mm at 1 m,
            quantisation included); less the quantisation's own share (2.9 mm/√12,
            also ∝ z²) in quadrature.  Nguyen, Izadi & Lovell 2012 fit 1.9 mm at 1 m.
        subpixel: disparity steps per pixel, 8 (the Kinect v1 interpolates its
            9x9 correlation's best match to 1/8 px: Konolige & Mihelich, ROS
            kinect_calibration notes); 0 = no quantisation.
        focal_px: IR camera focal length for the disparity, pixels: 580 (the
            calibrations of Smisek et al. 2011 and Khoshelham & Elberink 2012 find
            ≈580-586 px).
        baseline_m: IR projector to IR camera distance, metres: 0.075 (ibid.).
        projector_shadow: drop the pixels the projector's light cannot reach.
        projector_on_right: the projector lies at +x (image right) of the camera,
            so shadows fall on the left of foreground objects (Kinect v1 as seen
            from behind, unmirrored image); False mirrors it.
        edge_jump_m: a pixel whose 3x3 depth range exceeds this (metres) is on a
            depth jump: 0.02, a modelling choice (about one disparity pixel at 1 m,
            z²/(f·b) = 23 mm; Nguyen et al. 2012: edges jitter laterally by ≈0.8 px or more).
        edge_dropout: probability (0..1) that a jump pixel has no return: 0.5, a
            modelling choice (Kinect edge pixels flicker between frames).
        min_range_m: no return nearer than this (metres): 0.5 (the Kinect v1's
            commonly quoted 0.5-5 m range; the Microsoft SDK's default mode starts
            at 0.8 m); 0 = off.
        color_std: Gaussian colour noise std, 8-bit levels: 3 (assumed; a small
            Bayer sensor under indoor light).
        vignetting: fractional brightness loss at the image corners, quadratic in
            the radius: 0.25 (assumed; a bare lens's cos⁴ law gives 0.53 at the
            34° corner, webcams partly correct it).
        light_gradient: ± fractional brightness change across the image, in a
            random direction per frame: 0.1 (assumed; room lighting).
        exposure_std: per-frame gain std (fraction), auto exposure: 0.03 (assumed).
        white_balance_std: per-frame per-channel gain std (fraction), auto white
            balance: 0.02 (assumed).
    """

    depth_std_m: float = 0.0014
    subpixel: int = 8
    focal_px: float = 580.0
    baseline_m: float = 0.075
    projector_shadow: bool = True
    projector_on_right: bool = True
    edge_jump_m: float = 0.02
    edge_dropout: float = 0.5
    min_range_m: float = 0.5
    color_std: float = 3.0
    vignetting: float = 0.25
    light_gradient: float = 0.1
    exposure_std: float = 0.03
    white_balance_std: float = 0.02

    @property
    def is_random(self) -> bool:
        """Does applying this draw from a random generator?"""
        return (
            max(self.depth_std_m, self.color_std, self.light_gradient) > 0
            or max(self.exposure_std, self.white_balance_std) > 0
            or 0 < self.edge_dropout < 1
        )

    def validate(self, source: str) -> None:
        """Raise TwinInputError naming ``source`` and the field if a value is out of range."""
        for name in ("projector_shadow", "projector_on_right"):
            if not isinstance(value := getattr(self, name), bool):
                raise TwinInputError(
                    f"{source}: camera.{name}: expected true or false, found {value!r}"
                )
        for name, (lo, hi, text) in _RANGES.items():
            value = getattr(self, name)
            kind = int if name == "subpixel" else int | float
            if isinstance(value, bool) or not isinstance(value, kind) or not lo <= value <= hi:
                raise TwinInputError(f"{source}: camera.{name}: expected {text}, found {value!r}")


_RANGES: dict[str, tuple[float, float, str]] = {
    "depth_std_m": (0.0, 0.05, "0..0.05 m"),
    "subpixel": (0, 64, "an integer 0..64 (0 = off)"),
    "focal_px": (100.0, 5000.0, "100..5000 px"),
    "baseline_m": (0.001, 1.0, "0.001..1 m"),
    "edge_jump_m": (0.001, 1.0, "0.001..1 m"),
    "edge_dropout": (0.0, 1.0, "a probability 0..1"),
    "min_range_m": (0.0, 4.0, "0..4 m"),
    "color_std": (0.0, 64.0, "0..64 levels"),
    "vignetting": (0.0, 0.9, "a fraction 0..0.9"),
    "light_gradient": (0.0, 0.9, "a fraction 0..0.9"),
    "exposure_std": (0.0, 0.5, "a fraction 0..0.5"),
    "white_balance_std": (0.0, 0.5, "a fraction 0..0.5"),
}
_OFF: dict[str, Any] = {"subpixel": 0, "projector_shadow": False, "edge_dropout": 0.0}
_OFF |= {"depth_std_m": 0.0, "min_range_m": 0.0, "color_std": 0.0, "vignetting": 0.0}
_OFF |= {"light_gradient": 0.0, "exposure_std": 0.0, "white_balance_std": 0.0}

KINECT_V1 = KinectNoise()
CLEAN = replace(KINECT_V1, **_OFF)
"""Today's camera: exact colour and depth; ``replace(CLEAN, depth_std_m=...)`` for its noise."""
PRESETS: dict[str, KinectNoise] = {"clean": CLEAN, "kinect_v1": KINECT_V1}


def kinect_noise_from_mapping(data: Mapping[str, object], source: str) -> KinectNoise:
    """A KinectNoise from a scenario's ``camera:`` mapping.

    ``preset`` (``clean`` or ``kinect_v1``, default ``kinect_v1``) gives the starting
    values; any field named beside it overrides one.  Unknown keys and bad values
    raise TwinInputError naming ``source`` and ``camera.<field>``.
    """
    names = [f.name for f in fields(KinectNoise)]
    unknown = sorted(str(key) for key in data if key not in {"preset", *names})
    if unknown:
        expected = ", ".join(["preset", *names])
        raise TwinInputError(
            f"{source}: camera.{unknown[0]}: unknown field; expected one of {expected}"
        )
    preset = data.get("preset", "kinect_v1")
    if not isinstance(preset, str) or preset not in PRESETS:
        raise TwinInputError(
            f"{source}: camera.preset: expected one of {', '.join(PRESETS)}, found {preset!r}"
        )
    values: dict[str, Any] = {key: value for key, value in data.items() if key != "preset"}
    noise = replace(PRESETS[preset], **values)
    noise.validate(source)
    floats: dict[str, Any] = {n: float(getattr(noise, n)) for n in _RANGES if n != "subpixel"}
    return replace(noise, **floats)


def quantise_depth(
    depth: NDArray[np.float64], focal_px: float, baseline_m: float, subpixel: int
) -> NDArray[np.float64]:
    """(H, W) depth (m, 0 = no return) with disparity f·b/z rounded to 1/subpixel px.

    A disparity that rounds to 0 (beyond ≈ 8·f·b m) is no return.
    """
    fb = focal_px * baseline_m
    hit = depth > 0
    d_q = np.round(fb / np.where(hit, depth, np.inf) * subpixel) / subpixel
    return np.where(d_q > 0, fb / np.where(d_q > 0, d_q, 1.0), 0.0)


def projector_shadow(
    depth: NDArray[np.float64], fx: float, baseline_m: float, projector_on_right: bool = True
) -> NDArray[np.bool_]:
    """(H, W) bool: pixels the projector's light does not reach (exact depth, metres).

    A pixel's surface point lies in projector column p = u − fx·b/z.  With the
    projector at +x, pixel u is shadowed if a pixel u' > u has p(u') < p(u): a
    surface nearer the projector crosses the projector's ray to it.  Pixels with
    no return (0) occlude nothing.
    """
    z = depth if projector_on_right else depth[:, ::-1]
    hit = z > 0
    disparity = np.where(hit, fx * baseline_m / np.where(hit, z, 1.0), 0.0)
    p = np.arange(z.shape[1], dtype=np.float64)[None, :] - disparity
    right_min = np.minimum.accumulate(p[:, ::-1], axis=1)[:, ::-1]
    beyond = np.full_like(p, np.inf)
    beyond[:, :-1] = right_min[:, 1:]
    shadow = hit & (beyond < p)
    return shadow if projector_on_right else shadow[:, ::-1]


def depth_edges(depth: NDArray[np.float64], jump_m: float) -> NDArray[np.bool_]:
    """(H, W) bool: returning pixels whose 3x3 range of returning depths exceeds ``jump_m``."""
    hit = depth > 0
    window = np.ones((3, 3), np.uint8)
    top = cv2.dilate(
        np.where(hit, depth, -np.inf), window, borderType=cv2.BORDER_CONSTANT, borderValue=-np.inf
    )
    bottom = cv2.erode(
        np.where(hit, depth, np.inf), window, borderType=cv2.BORDER_CONSTANT, borderValue=np.inf
    )
    return hit & (top - bottom > jump_m)


def _missing_returns(
    exact: NDArray[np.float64], fx: float, noise: KinectNoise, rng: np.random.Generator
) -> NDArray[np.bool_]:
    """(H, W) bool: where the Kinect returns nothing (too near, shadow, unstable jump)."""
    missing = (exact > 0) & (exact < noise.min_range_m)
    if noise.projector_shadow:
        missing |= projector_shadow(exact, fx, noise.baseline_m, noise.projector_on_right)
    if noise.edge_dropout > 0:
        edges = depth_edges(exact, noise.edge_jump_m)
        if noise.edge_dropout < 1:
            edges &= rng.random(exact.shape) < noise.edge_dropout
        missing |= edges
    return missing


def illumination(
    shape: tuple[int, int], k: Intrinsics, noise: KinectNoise, rng: np.random.Generator
) -> NDArray[np.float64]:
    """(H, W) multiplicative light field: vignetting times a random-direction gradient.

    Radius r from the principal point, normalised by the farthest pixel's: the
    field is 1 − vignetting·r² (1 at the centre, 1 − vignetting at that corner)
    times 1 + light_gradient·(projection of r on a random direction).
    """
    h, w = shape
    dx = np.arange(w, dtype=np.float64)[None, :] - k.cx  # (1, W): the field is built by
    dy = np.arange(h, dtype=np.float64)[:, None] - k.cy  # broadcasting, value for value
    r_max = float(np.hypot(max(k.cx, w - 1 - k.cx), max(k.cy, h - 1 - k.cy)))
    light = 1.0 - noise.vignetting * (dx**2 + dy**2) / r_max**2
    if noise.light_gradient > 0:
        theta = rng.uniform(0.0, 2.0 * np.pi)
        light *= 1.0 + noise.light_gradient * (dx * np.cos(theta) + dy * np.sin(theta)) / r_max
    return light


def _color_effects(
    color: NDArray[np.uint8], k: Intrinsics, noise: KinectNoise, rng: np.random.Generator
) -> NDArray[np.uint8]:
    """(H, W, 3) uint8: uneven light, exposure/white-balance gain, then sensor noise."""
    if noise.vignetting > 0 or noise.light_gradient > 0:
        img = np.multiply(color, illumination(color.shape[:2], k, noise, rng)[:, :, None])
    else:
        img = color.astype(np.float64)
    gain = np.ones(3)
    if noise.exposure_std > 0:
        gain *= rng.normal(1.0, noise.exposure_std)
    if noise.white_balance_std > 0:
        gain *= rng.normal(1.0, noise.white_balance_std, size=3)
    img *= gain
    if noise.color_std > 0:
        img += rng.normal(0.0, noise.color_std, size=img.shape)
    np.rint(img, out=img)
    np.clip(img, 0, 255, out=img)
    return img.astype(np.uint8)


def apply_kinect_noise(
    color: NDArray[np.uint8],
    depth: NDArray[np.float32],
    intrinsics: Intrinsics,
    noise: KinectNoise,
    rng: np.random.Generator | None,
) -> tuple[NDArray[np.uint8], NDArray[np.float32]]:
    """The Kinect v1's view of an exact frame: new (H, W, 3) uint8 colour, (H, W) float32 depth.

    ``depth`` is metres along the optical axis, 0 = no return; inputs are not modified.
    Order: Gaussian depth noise, then quantisation: the correlation's sub-pixel
    disparity estimate is what is noisy and the firmware then stores it in 1/8 px
    steps, so every returned depth lies on a disparity level, as a real Kinect's
    does.  Then the missing returns, which the scene's geometry decides (where the
    projector's light cannot reach, where the window straddles a jump): from the
    exact depth, overriding the value.  Then colour: light falls unevenly on the
    scene, the auto exposure/white balance scale it, the sensor adds its noise.
    Draws, in this order: depth noise, edge dropout, light direction, exposure,
    white balance, colour noise (the same ``rng`` state, the same output); ``rng``
    may be None only if not ``noise.is_random``.
    """
    noise.validate("kinect noise")
    if rng is None:
        if noise.is_random:
            raise ValueError("apply_kinect_noise: this noise needs a numpy Generator (rng)")
        rng = np.random.default_rng(0)  # never drawn from
    exact = depth.astype(np.float64)
    z = exact.copy()
    hit = z > 0
    if noise.depth_std_m > 0:
        z[hit] += rng.normal(0.0, 1.0, size=int(hit.sum())) * noise.depth_std_m * z[hit] ** 2
    if noise.subpixel > 0:
        z = quantise_depth(z, noise.focal_px, noise.baseline_m, noise.subpixel)
    z[_missing_returns(exact, intrinsics.fx, noise, rng)] = 0.0
    return _color_effects(color, intrinsics, noise, rng), z.astype(np.float32)
