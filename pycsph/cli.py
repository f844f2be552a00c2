"""Command line: ``pycsph run [CASE]``, ``pycsph info``, ``pycsph plot RUN``,
``pycsph inspect PATH``.

``pycsph run`` runs a verification case of the ``cases/`` directory (default
``sod_1d``), prints its error norms and run time, and writes a PNG plot; with
``--out-dir`` it also writes snapshots and checkpoints, and ``--restart``
continues from one (the output commands and options are
:mod:`pycsph.io.cli_commands`). Each case script also runs stand-alone with
the options of ``pycsph run``: ``python cases/NAME/run.py --n 200``.
"""

import argparse
import inspect
import pathlib
import sys

from . import __version__, build_info, cases, materials
from .errors import PhysicsError
from .io import cli_commands
from .io.checkpoint import CheckpointError

__all__ = ["main", "script_main"]

DEFAULT_CASE = "sod_1d"
DEFAULT_OUT = pathlib.Path("csph-out")

# option -> keyword of the case's run(); a case takes only the options its run() accepts
_CASE_OPTIONS = {"scheme": "scheme", "n": "n", "t_end": "t_end", "threads": "threads",
                 "test": "test", "equal_mass": "equal_mass", "cfl": "cfl", "k_h": "k_h"}


def _positive_int(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text} is not an integer >= 1")
    return value


def _add_run_options(parser):
    parser.add_argument("--scheme", choices=list(cases.SCHEMES),
                        help="numerical scheme (default: the case's, tkc-muscl)")
    parser.add_argument("--n", type=_positive_int,
                        help="resolution: particle spacings across the case's unit length")
    parser.add_argument("--test", type=int, help="test number (toro_1d: 1..5)")
    parser.add_argument("--equal-mass", action="store_true", default=None,
                        help="equal-mass particles instead of equal spacing (sod_1d)")
    parser.add_argument("--t-end", type=float, help="end time (default: the case's)")
    parser.add_argument("--cfl", type=float,
                        help="Courant number in (0, 1] (default: the scheme's; sod_1d)")
    parser.add_argument("--k-h", type=float,
                        help="smoothing length factor h = k_h dx in [0.8, 3] (default: the library's; sod_1d)")
    parser.add_argument("--threads", type=_positive_int,
                        help="OpenMP threads (default: OMP_NUM_THREADS or all cores)")
    parser.add_argument("--out", type=pathlib.Path,
                        help=f"PNG file to write (default {DEFAULT_OUT}/CASE.png)")
    parser.add_argument("--quiet", action="store_true", help="no progress line")
    cli_commands.add_run_options(parser)


def _run_module(module, name, args):
    """Run a case module with the parsed options; print its report, write its plot."""
    accepted = inspect.signature(module.run).parameters
    kwargs = {}
    for option, keyword in _CASE_OPTIONS.items():
        value = getattr(args, option)
        if value is None:
            continue
        if keyword not in accepted:
            flag = "--" + option.replace("_", "-")
            print(f"pycsph run: case {name} has no option {flag}", file=sys.stderr)
            return 2
        kwargs[keyword] = value
    kwargs["progress"] = False if args.quiet else "auto"
    try:
        with cli_commands.run_session(args, name):
            result = module.run(**kwargs)
    except (PhysicsError, CheckpointError, ValueError, ImportError) as err:
        print(f"pycsph run: {name} failed: {err}", file=sys.stderr)
        return 1
    print("\n".join(result.lines()))
    out = args.out if args.out is not None else DEFAULT_OUT / f"{result.tag}.png"
    try:
        print(f"wrote {result.plot(out)}")
    except ImportError as err:
        print(f"pycsph run: no plot: {err}", file=sys.stderr)
        return 1
    return 0


def _cmd_run(args):
    try:
        module = cases.load(args.case)
    except (ValueError, FileNotFoundError) as err:
        print(f"pycsph run: {err}", file=sys.stderr)
        return 2
    return _run_module(module, args.case, args)


def _cmd_info(args):
    info = build_info()
    print(f"pycsph {__version__} (libcsph {info['version']})")
    print(f"build: OpenMP {'yes' if info['openmp'] == '1' else 'no'}, "
          f"MPI {'yes' if info['mpi'] == '1' else 'no'}, precision {info['precision']}")
    print(f"dispatch: {info.get('dispatch', 'none (one instruction set)')}")
    print(f"compiler flags: {info['flags']}")
    print("materials:")
    for name in materials.__all__:
        cls = getattr(materials, name)
        if cls is not materials.Material:
            summary = " ".join(inspect.getdoc(cls).split("\n\n")[0].split())
            print(f"  {name:14s} {summary}")
    print("schemes (pycsph run --scheme NAME; k_h: the library's per-dimension default):")
    for key, settings in cases.SCHEMES.items():
        print(f"  {key:14s} " + ", ".join(f"{k}={v}" for k, v in settings.items()))
    try:
        names = cases.case_names()
    except FileNotFoundError as err:
        print(f"cases: none ({err})")
        return 0
    print("cases (pycsph run NAME):")
    for key in names:
        print(f"  {key:20s} {cases.describe(key)}")
    return 0


def _parser():
    parser = argparse.ArgumentParser(prog="pycsph", description="Contact SPH (CSPH) for "
                                     "compressible flow: run verification cases, show the build.")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    run = commands.add_parser("run", help="run a verification case, print its errors, plot it",
                              description="Run a case of the cases/ directory, print its error "
                              "norms and run time, and write a PNG plot.")
    run.add_argument("case", nargs="?", default=DEFAULT_CASE,
                     help=f"case name (default {DEFAULT_CASE}; `pycsph info` lists them)")
    _add_run_options(run)
    run.set_defaults(func=_cmd_run)
    info = commands.add_parser("info", help="version, build options, materials, schemes, cases")
    info.set_defaults(func=_cmd_info)
    cli_commands.register(commands)
    return parser


def main(argv=None):
    """Entry point of the ``pycsph`` command; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    return args.func(args)


def script_main(module, argv=None):
    """Entry point of a case script run as ``python run.py [options]`` (the options of
    ``pycsph run``); returns the exit status."""
    name = pathlib.Path(module.__file__).parent.name
    parser = argparse.ArgumentParser(prog=f"python {name}/run.py",
                                     description=(module.__doc__ or "").strip().splitlines()[0])
    _add_run_options(parser)
    return _run_module(module, name, parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
