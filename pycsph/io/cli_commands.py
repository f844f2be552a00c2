"""Command-line parts of the output workflow: ``pycsph plot``, ``pycsph inspect``, and the
output and restart options of ``pycsph run``.

``register(subparsers)`` adds the subcommands ``plot`` and ``inspect`` to
the ``pycsph`` parser; ``add_run_options(parser)`` adds ``--out-dir``,
``--every``, ``--every-steps``, ``--checkpoint-every``,
``--checkpoint-every-steps``, ``--keep``, ``--restart`` and ``--verbose``
to ``pycsph run``, and ``run_session(args, case)`` is the scope in which
the case runs with them (:mod:`pycsph.io.session`), SIGTERM ending it as
Ctrl-C does (:class:`Terminated`). ``positive_int`` and
``positive_time`` are the argparse types of the counts and times of both.
"""

import argparse
import contextlib
import json
import math
import pathlib
import signal
import sys

from . import checkpoint, session
from .checkpoint import CheckpointError, Checkpoints
from .reader import load, open_run
from .snapshots import Snapshots

__all__ = ["register", "add_run_options", "run_session", "outputs_from_args", "positive_int",
           "positive_time", "Terminated"]

_PLOTS = "plots"  # subdirectory of a run directory where `pycsph plot` writes


def positive_time(text):
    """argparse type: a finite time > 0 (the error names the option)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (value > 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"{text} is not a time > 0")
    return value


def positive_int(text):
    """argparse type: an integer >= 1 (the error names the option)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text} is not an integer >= 1")
    return value


# ---------------------------------------------------------------- pycsph run options
def add_run_options(parser):
    """Add the output and restart options to the parser of ``pycsph run``."""
    group = parser.add_argument_group("output and restart")
    group.add_argument("--out-dir", type=pathlib.Path,
                       help="write snapshots (HDF5 + XDMF), checkpoints (OUT_DIR/checkpoints) "
                            "and run.log there")
    group.add_argument("--every", type=positive_time,
                       help="snapshot interval in simulated time (default: every 100 steps)")
    group.add_argument("--every-steps", type=positive_int, help="snapshot interval in steps")
    group.add_argument("--checkpoint-every", type=positive_time,
                       help="checkpoint interval in simulated time (default: at the end only)")
    group.add_argument("--checkpoint-every-steps", type=positive_int,
                       help="checkpoint interval in steps")
    group.add_argument("--keep", type=positive_int, default=2,
                       help="checkpoints kept (default 2)")
    group.add_argument("--restart", type=pathlib.Path, metavar="CHECKPOINT",
                       help="continue the case from this checkpoint (with the outputs it was "
                            "written with, unless output options are given)")
    group.add_argument("--verbose", action="store_true",
                       help="report every file written and the final state")


def _cadence_given(args):
    return any(getattr(args, k, None) is not None for k in
               ("every", "every_steps", "checkpoint_every", "checkpoint_every_steps"))


def outputs_from_args(args):
    """The output series asked for on the command line (a list, maybe empty).

    With ``--restart`` and neither ``--out-dir`` nor a cadence option, the
    series stored in the checkpoint are recreated, so that the continuation
    writes what the interrupted run would have.
    """
    restart = getattr(args, "restart", None)
    if restart is not None and args.out_dir is None and not _cadence_given(args):
        return checkpoint.stored_outputs(restart)
    out_dir = args.out_dir
    if out_dir is None:
        if _cadence_given(args):
            raise ValueError("--every, --every-steps and --checkpoint-every* need --out-dir")
        return []
    return [Snapshots(out_dir, every=args.every, every_steps=args.every_steps),
            Checkpoints(out_dir / "checkpoints", every=args.checkpoint_every,
                        every_steps=args.checkpoint_every_steps, keep=args.keep)]


class Terminated(KeyboardInterrupt):
    """SIGTERM during ``pycsph run``: raised in the main thread like Ctrl-C's
    KeyboardInterrupt, so the run stops between two library calls and writes its
    final checkpoint and log (``Checkpoints(at_end=True)``)."""

    signal = signal.SIGTERM


def _raise_terminated(signum, frame):
    raise Terminated(f"signal {signal.Signals(signum).name}")


@contextlib.contextmanager
def _sigterm_as_interrupt():
    try:
        previous = signal.signal(signal.SIGTERM, _raise_terminated)
    except ValueError:  # not the main thread, which alone receives signals: leave SIGTERM alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


@contextlib.contextmanager
def run_session(args, case, metadata=None):
    """The scope in which ``pycsph run`` runs a case: its first Simulation gets the
    outputs, the restart checkpoint, ``{"case": case}`` and ``metadata`` as metadata
    (stored in its snapshots and checkpoints) and the verbose mode of the command line;
    SIGTERM raises :class:`Terminated` (a KeyboardInterrupt) as Ctrl-C would."""
    outputs = outputs_from_args(args)
    progress = "verbose" if getattr(args, "verbose", False) else None
    if getattr(args, "quiet", False):
        progress = False
    with _sigterm_as_interrupt(), \
            session.defaults(output=outputs, restart=getattr(args, "restart", None),
                             metadata={"case": case, **(metadata or {})},
                             progress=progress) as options:
        yield options


# ---------------------------------------------------------------- pycsph plot
def _select(run, args):
    if args.all:
        return list(run)
    if args.t is not None:
        return [run.at(args.t)]
    try:
        return [run[args.snapshot]]
    except IndexError:
        raise ValueError(f"{run.directory} has {len(run)} snapshots; --snapshot {args.snapshot} "
                         "is not one") from None


def _cmd_plot(args):
    from .plots import plot_snapshot
    target = args.run
    try:
        if target.is_file() and target.suffix == ".h5":
            snaps, base = [load(target)], target.parent
        else:
            run = open_run(target)
            if not len(run):
                print(f"pycsph plot: {run.directory} holds no snapshots", file=sys.stderr)
                return 1
            snaps, base = _select(run, args), run.directory
        for snap in snaps:
            if args.out is not None and len(snaps) == 1 and args.out.suffix == ".png":
                out = args.out
            else:
                folder = args.out if args.out is not None else base / _PLOTS
                out = folder / f"{snap.path.stem}_{args.field if snap.dim > 1 else 'profiles'}.png"
            print(f"wrote {plot_snapshot(snap, out, args.field, args.component)}")
    except (FileNotFoundError, ValueError, KeyError, CheckpointError, ImportError) as err:
        print(f"pycsph plot: {err}", file=sys.stderr)
        return 1
    return 0


# ---------------------------------------------------------------- pycsph inspect
def _describe_file(path):
    snap = load(path)
    meta = snap.meta
    lines = [f"{snap.kind} {path}: t = {snap.t:.9g}, step {snap.step}, {snap.n} particles in "
             f"{snap.dim}D",
             f"written by pycsph {meta.get('csph_version')} ({meta.get('build_info')}) at "
             f"{meta.get('created')}",
             "scheme: " + ", ".join(f"{k}={v}" for k, v in (meta.get("scheme") or {}).items())]
    for b in meta.get("boundaries") or []:
        lines.append(f"axis {b['axis']}: {b['lo']} / {b['hi']}" +
                     (f" on {b['bounds']}" if b["bounds"] else ""))
    for rec in meta.get("materials") or []:
        lines.append(f"material {rec['id']}: {rec.get('label', '')} {json.dumps(rec['library'])}")
    if snap.metadata:
        lines.append(f"metadata: {json.dumps(snap.metadata, sort_keys=True)}")
    lines.append("fields: " + ", ".join(f"{k} [{snap.units.get(k, '')}] {tuple(v.shape)}"
                                        for k, v in snap.items()))
    return lines


def _describe_run(run):
    lines = [repr(run)]
    for path, step, t in zip(run.paths, run.steps, run.times):
        lines.append(f"  {path.name}  step {step}  t = {t:.9g}")
    for path in run.checkpoints:
        lines.append(f"  checkpoint {path.relative_to(run.directory)}")
    if run.index:
        lines.append(f"index (ParaView, VisIt): {run.index}")
    if run.log:
        lines.append(f"log: {run.log}")
    return lines


def _cmd_inspect(args):
    try:
        if args.path.is_file() and args.path.suffix == ".h5":
            lines = _describe_file(args.path)
        else:
            lines = _describe_run(open_run(args.path))
    except (FileNotFoundError, ValueError, CheckpointError, ImportError) as err:
        print(f"pycsph inspect: {err}", file=sys.stderr)
        return 1
    print("\n".join(lines))
    return 0


def register(subparsers):
    """Add ``plot`` and ``inspect`` to the subcommands of the ``pycsph`` parser."""
    plot = subparsers.add_parser(
        "plot", help="draw snapshots of a run to PNG",
        description="Draw 1D profiles (with the exact solution of a shock tube) or 2D maps "
                    "coloured by a field, of the last snapshot of a run (or the ones chosen).")
    plot.add_argument("run", type=pathlib.Path, help="run directory, or one snapshot file")
    plot.add_argument("--field", default="rho", help="field colouring 2D maps (default rho)")
    plot.add_argument("--component", type=int, help="component of a vector or tensor field")
    which = plot.add_mutually_exclusive_group()
    which.add_argument("--snapshot", type=int, default=-1,
                       help="index of the snapshot in the run (default -1, the last)")
    which.add_argument("--t", type=float, help="the snapshot closest to this time")
    which.add_argument("--all", action="store_true", help="every snapshot")
    plot.add_argument("--out", type=pathlib.Path,
                      help=f"PNG file, or directory (default RUN/{_PLOTS}/)")
    plot.set_defaults(func=_cmd_plot)
    inspect = subparsers.add_parser(
        "inspect", help="list a run's snapshots and checkpoints, or describe one file",
        description="List the snapshots and checkpoints of a run directory, or show the "
                    "time, settings, materials and fields of one snapshot or checkpoint.")
    inspect.add_argument("path", type=pathlib.Path, help="run directory or .h5 file")
    inspect.set_defaults(func=_cmd_inspect)
