"""``odgpf-sumo animate RESULTS_DIR [--function F] [--out FILE.gif|FILE.mp4] [--fps N]``: a finished run, animated."""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path
from typing import Sequence

from odgpf_sumo.cli.parser import OneLineParser
from odgpf_sumo.errors import UserError
from odgpf_sumo.report.animation import render


def _fps(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not (math.isfinite(value) and 0 < value <= 100):
        raise argparse.ArgumentTypeError(f"must be more than 0 and at most 100: {text}")
    return value


def build_parser(prog: str) -> argparse.ArgumentParser:
    p = OneLineParser(prog=f"{prog} animate",
                description="Render a finished run (its trajectories.csv, timeseries.csv, config.toml and network) "
                            "as a top-down animation: the vehicles' boxes, the ego's path so far, the lidar's returns "
                            "and the field over the candidate headings with the chosen one, recomputed by the core.")
    p.add_argument("results", type=Path, metavar="RESULTS_DIR", help="a single run's results folder")
    p.add_argument("--function", metavar="F",
                   help="only this function (default: every function of the run, one row each, side by side)")
    p.add_argument("--out", type=Path, metavar="FILE",
                   help="FILE.gif, or FILE.mp4 with the [video] extra (default: RESULTS_DIR/animation.gif, "
                        "or animation-F.gif with --function)")
    p.add_argument("--fps", type=_fps, metavar="N",
                   help="N frames per simulated second (default: one frame per step, played in real time)")
    return p


def run_animate(argv: Sequence[str], prog: str) -> int:
    args = build_parser(prog).parse_args(list(argv))
    if not args.results.is_dir():
        raise UserError(f"RESULTS_DIR {args.results} is not a folder")
    if args.out is not None and args.out.suffix.lower() not in (".gif", ".mp4"):
        raise UserError(f"--out {args.out}: the file must end in .gif or .mp4")
    start = time.perf_counter()
    out = render(args.results, args.out, function=args.function, fps=args.fps)
    print(f"animation: {out} ({time.perf_counter() - start:.1f} s)")
    return 0
