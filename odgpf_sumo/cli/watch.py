"""The command line's options for watching a run: --gui, --traci, --fcd, --animate (README: Watching a run)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TypedDict

from odgpf_sumo.cli.parser import non_negative_float
from odgpf_sumo.errors import UserError
from odgpf_sumo.report.animation import render
from odgpf_sumo.sumo.connection import Backend, check_backend
from odgpf_sumo.sumo.gui import GuiOptions

WATCH_FLAGS = ("--gui", "--traci", "--fcd", "--animate", "--gui-delay", "--gui-screenshots",
               "--gui-screenshot-every", "--gui-window")


def _window(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"not WIDTHxHEIGHT: {text!r}") from None
    if w < 800 or h < 600:
        raise argparse.ArgumentTypeError(f"must be at least 800x600: {text}")
    if w > 16384 or h > 16384:
        raise argparse.ArgumentTypeError(f"must be at most 16384x16384: {text}")
    return w, h


def _delay(text: str) -> float:
    value = non_negative_float(text)
    if value > 60_000:
        raise argparse.ArgumentTypeError(f"must be at most 60000 ms: {text}")
    return value


def _every(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError("must be at least 1")
    return value


def add_watch_arguments(parser: argparse.ArgumentParser) -> None:
    """The group of watching options, on the main parser."""
    d = GuiOptions()
    g = parser.add_argument_group("watching a run (single runs only)")
    how = g.add_mutually_exclusive_group()
    how.add_argument("--gui", action="store_true",
                     help="run in sumo-gui over TraCI: the window tracks the ego, the chosen heading is drawn, "
                          "it closes when the run ends (needs a display; default: libsumo, no window)")
    how.add_argument("--traci", action="store_true",
                     help="run the headless sumo binary over TraCI instead of libsumo (the same results; "
                          "default: libsumo)")
    g.add_argument("--gui-delay", type=_delay, metavar="MS",
                   help=f"sumo-gui's delay per step [ms] (default: {d.delay_ms:g}, real time for 0.05 s steps)")
    g.add_argument("--gui-window", type=_window, metavar="WxH",
                   help=f"sumo-gui's window size, at least 800x600 (default: {d.window[0]}x{d.window[1]})")
    g.add_argument("--gui-screenshots", type=Path, metavar="DIR",
                   help="save sumo-gui screenshots <function>-<step>.png into DIR (default: none)")
    g.add_argument("--gui-screenshot-every", type=_every, metavar="N",
                   help=f"a screenshot every N steps (default: {d.screenshot_every})")
    g.add_argument("--fcd", action="store_true",
                   help="SUMO's --fcd-output of each function's run (warm-up excluded) into the results folder "
                        "as fcd-<function>.xml.gz (default: off)")
    g.add_argument("--animate", nargs="?", const="", metavar="FILE",
                   help="after the run, render it as an animation (default file: animation.gif in the results "
                        "folder; .mp4 needs the [video] extra); see also: odgpf-sumo animate RESULTS_DIR")


def check_watch_options(args: argparse.Namespace) -> None:
    """The watching options' own rules, before anything runs."""
    if args.batch is not None:
        for flag in WATCH_FLAGS:
            value = getattr(args, flag[2:].replace("-", "_"))
            if value not in (None, False):
                hint = " (it writes one run per function)" if flag == "--fcd" else ""
                raise UserError(f"{flag} is for single runs, not --batch{hint}")
    if not args.gui:
        for flag in ("--gui-delay", "--gui-screenshots", "--gui-screenshot-every", "--gui-window"):
            if getattr(args, flag[2:].replace("-", "_")) is not None:
                raise UserError(f"{flag} needs --gui")
    if args.gui:
        check_backend(Backend.GUI)  # a display, before anything is written
    if args.gui_screenshots is not None and args.gui_screenshots.exists() and not args.gui_screenshots.is_dir():
        raise UserError(f"--gui-screenshots {args.gui_screenshots} exists and is not a folder")
    if args.animate:
        suffix = Path(args.animate).suffix.lower()
        if suffix not in (".gif", ".mp4"):
            raise UserError(f"--animate {args.animate}: the file must end in .gif or .mp4")


class RunOptions(TypedDict, total=False):
    """``run_options``: ``run_prepared``'s keyword arguments for the watching options."""

    sumo: Backend
    gui: GuiOptions
    fcd: bool


def run_options(args: argparse.Namespace) -> RunOptions:
    """``run_prepared``'s keyword arguments for the watching options."""
    if not args.gui:
        return {"sumo": Backend.TRACI if args.traci else Backend.LIBSUMO, "fcd": args.fcd}
    d = GuiOptions()
    gui = GuiOptions(window=args.gui_window or d.window,
                     delay_ms=d.delay_ms if args.gui_delay is None else args.gui_delay,
                     screenshots_dir=args.gui_screenshots,
                     screenshot_every=args.gui_screenshot_every or d.screenshot_every)
    return {"sumo": Backend.GUI, "gui": gui, "fcd": args.fcd}


def animate_after(args: argparse.Namespace, out_dir: Path) -> Path | None:
    """--animate: render the finished run in ``out_dir``; the file written, or None."""
    if args.animate is None:
        return None

    target = Path(args.animate) if args.animate else out_dir / "animation.gif"
    return render(out_dir, target)
