"""Subcommands contributed by ``twin``: ``clothsep scene``.

``clothsep scene --garments 3 --seed 1 --occlusion partial --out scene/`` builds
a pile and writes ``camera.png`` (the Kinect's colour image), ``depth.png``
(its depth, near = bright), ``side.png`` (a view from the right-hand side)
and ``frame.npz`` (perception's frame format).  With ``--grasp DEPTH:CONFIG
--leave TARGET`` it then grasps at the pile's highest point, lifts, leaves,
settles, and writes the same pictures again as ``after_*``.  Scenario files
do not exist yet: the pile comes from these options.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from twin.actions import GraspDepth, Target
from twin.config import MAX_GARMENTS, Occlusion, SoftWorld, TwinConfig, make_config
from twin.errors import TwinFault, TwinInputError

if TYPE_CHECKING:  # the simulator (and numpy) is imported only when a scene is built
    import numpy as np

    from twin.camera import RgbdCapture
    from twin.scene import Twin


def _depth_picture(capture: RgbdCapture) -> np.ndarray:
    import numpy as np

    depth = capture.depth
    hit = depth > 0
    out = np.zeros((*depth.shape, 3), dtype=np.uint8)
    if hit.any():
        near, far = float(depth[hit].min()), float(depth[hit].max())
        scaled = 1.0 - (depth - near) / max(far - near, 1e-6)
        out[hit] = (40 + 215 * scaled[hit])[:, None].astype(np.uint8)
    return out


def _write_pictures(twin: Twin, out: Path, prefix: str) -> None:
    from perception.frame import save_frame
    from twin import layout
    from twin.camera import side_view
    from twin.images import write_png

    capture = twin.capture_rgbd()
    write_png(out / f"{prefix}camera.png", capture.color)
    write_png(out / f"{prefix}depth.png", _depth_picture(capture))
    write_png(out / f"{prefix}side.png", side_view(twin.client))
    save_frame(out / f"{prefix}frame.npz", capture.to_frame(layout.table_geometry()))


def _parse_grasp(text: str) -> tuple[GraspDepth, str]:
    from twin.hand import CONFIGURATIONS

    depth, _, config = text.partition(":")
    depths = [d.value for d in GraspDepth]
    if depth not in depths or config not in CONFIGURATIONS:
        raise TwinInputError(
            f"options: --grasp: expected DEPTH:CONFIG with DEPTH in {depths} and CONFIG in "
            f"{sorted(CONFIGURATIONS)}, found {text!r}"
        )
    return GraspDepth(depth), config


def _scene(args: argparse.Namespace) -> int:
    if not (1 <= args.garments <= MAX_GARMENTS):
        raise TwinInputError(
            f"options: --garments: expected 1..{MAX_GARMENTS}, found {args.garments}"
        )
    config = make_config(
        args.garments,
        0 if args.seed is None else args.seed,
        Occlusion(args.occlusion),
        depth_noise_m=args.depth_noise,
        world=SoftWorld(args.world),
        gui=args.gui,
    )
    return run_scene(args, config)


def run_scene(args: argparse.Namespace, config: TwinConfig) -> int:
    """Build ``config``'s pile, do the ``--grasp``/``--leave`` action if asked, write pictures.

    The ``scene`` command's body, for callers that make the config another way
    (the executive builds it from a scenario file).
    """
    grasp = _parse_grasp(args.grasp) if args.grasp else None
    try:
        return _build_and_write(args, config, grasp)
    except TwinFault as fault:
        print(f"clothsep: scene aborted: {fault}", file=sys.stderr)
        return 1


def _build_and_write(
    args: argparse.Namespace, config: TwinConfig, grasp: tuple[GraspDepth, str] | None
) -> int:
    import numpy as np

    from twin.scene import Twin

    out = Path(args.out)
    with Twin(config) as twin:
        report = twin.make_pile()
        _write_pictures(twin, out, "")
        summary: dict[str, Any] = {
            "seed": config.seed,
            "pile": {
                "attempts": report.attempts,
                "settle_steps": report.settle_steps,
                "hidden_garment": report.hidden,
            },
            "truth_before": twin.ground_truth().__dict__,
        }
        if grasp is not None:
            nodes = np.concatenate(twin.node_positions())
            point = nodes[int(np.argmax(nodes[:, 2]))]
            statuses = {}
            for name, motion in (
                ("grasp", twin.grasp(point, *grasp)),
                ("lift", None),
                ("leave", None),
            ):
                if motion is None:
                    motion = twin.lift() if name == "lift" else twin.leave(Target(args.leave))
                twin.run(motion)
                statuses[name] = f"{motion.status.state.value}: {motion.status.reason}"
                if not motion.status.succeeded:
                    break
            twin.run(twin.settle())
            _write_pictures(twin, out, "after_")
            summary["grasp_point"] = [float(v) for v in point]
            summary["motions"] = statuses
            summary["truth_after"] = twin.ground_truth().__dict__
    print(json.dumps(summary, indent=2))
    print(f"wrote {out}/")
    return 0


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add this package's subcommands to ``clothsep``."""
    scene = subparsers.add_parser(
        "scene", help="build a garment pile in the twin; write camera/side PNGs and frame.npz"
    )
    scene.add_argument(
        "--garments", type=int, default=3, help=f"1..{MAX_GARMENTS} garments (default 3)"
    )
    scene.add_argument("--seed", type=int, default=None, help="pile seed (default 0)")
    scene.add_argument("--occlusion", choices=[o.value for o in Occlusion], default="partial")
    scene.add_argument("--depth-noise", type=float, default=0.0, help="depth std at 1 m, metres")
    scene.add_argument("--world", choices=[w.value for w in SoftWorld], default="deformable")
    scene.add_argument("--grasp", help="then grasp the highest point: DEPTH:CONFIG")
    scene.add_argument("--leave", choices=[t.value for t in Target], default="left")
    scene.add_argument("--out", default="scene", help="output directory")
    scene.add_argument("--gui", action="store_true", help="show PyBullet's GUI (needs a display)")
    scene.set_defaults(func=_scene)
