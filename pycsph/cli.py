"""Command line: ``pycsph run [CASE]``, ``pycsph info``, ``pycsph plot RUN``,
``pycsph inspect PATH``.

``pycsph run`` runs a verification case of the ``cases/`` directory (default
``sod_1d``), prints its error norms and run time, and writes a PNG plot; with
``--out-dir`` it also writes snapshots and checkpoints there (and the plot),
and ``--restart`` continues from a checkpoint with the case and case options
stored in it (the output commands and options are
:mod:`pycsph.io.cli_commands`). Each case script also runs stand-alone with
the options of ``pycsph run``: ``python cases/NAME/run.py --n 200``.
"""

import argparse
import inspect
import os
import pathlib
import signal
import sys

from . import __version__, _core, build_info, cases, materials
from .errors import PhysicsError
from .io import cli_commands
from .io.checkpoint import CheckpointError, Checkpoints
from .io.snapshots import Snapshots
from .io.cli_commands import positive_int, positive_time

__all__ = ["main", "script_main"]

DEFAULT_CASE = "sod_1d"
DEFAULT_OUT = pathlib.Path("csph-out")
# key of Simulation.metadata holding the case options of a `pycsph run`, for --restart
OPTIONS_KEY = "case_options"

# option -> keyword of the case's run(); a case takes only the options its run() accepts
_CASE_OPTIONS = ("scheme", "n", "t_end", "threads", "test", "equal_mass", "cfl", "k_h", "limiter",
                 "artificial_stress", "interfaces", "wall", "dim", "jitter", "seed", "full", "flow", "ratio", "control")
# options that change where and how fast a run goes, not what it computes (not stored)
_MACHINE_OPTIONS = ("threads",)


def _add_run_options(parser):
    parser.add_argument("--scheme", choices=list(cases.SCHEMES),
                        help="numerical scheme (default: the case's; `pycsph info` lists them)")
    parser.add_argument("--n", type=positive_int,
                        help="resolution: particle spacings across the case's unit length")
    parser.add_argument("--t-end", type=positive_time, help="end time (default: the case's)")
    parser.add_argument("--threads", type=positive_int,
                        help="OpenMP threads (default: OMP_NUM_THREADS or all cores)")
    parser.add_argument("--out", type=pathlib.Path,
                        help=f"PNG file to write (default OUT_DIR/CASE.png, else "
                             f"{DEFAULT_OUT}/CASE.png)")
    parser.add_argument("--quiet", action="store_true", help="no progress line")
    group = parser.add_argument_group("options of some cases")
    group.add_argument("--test", type=int, help="test number (toro_1d: 1..5)")
    group.add_argument("--equal-mass", action="store_true", default=None,
                       help="equal-mass particles instead of equal spacing (sod_1d)")
    group.add_argument("--cfl", type=float,
                       help="Courant number in (0, 1] (default: the scheme's; sod_1d)")
    group.add_argument("--k-h", type=float, help="smoothing length factor h = k_h dx in "
                       "[0.8, 3] (default: the library's; sod_1d)")
    group.add_argument("--limiter", choices=list(_core.LIMITERS),
                       help="MUSCL limiter (default: the materials', minmod with strength; "
                            "copper_impact_1d, elastic_wave, rings_2d)")
    group.add_argument("--artificial-stress", type=float, metavar="EPS",
                       help="artificial stress factor in [0, 5] (default 0; rings_2d)")
    group.add_argument("--interfaces", choices=list(_core.INTERFACES),
                       help="interfaces between bodies (default open; bar_rebound_1d)")
    group.add_argument("--wall", choices=["rigid", "symmetry", "anvil"],
                       help="one bar against a wall of this kind, or an anvil of prescribed "
                            "particles, instead of two bars (bar_rebound_1d)")
    group.add_argument("--dim", type=int, choices=[1, 2, 3],
                       help="dimensions (piston_1d: 1 or 2, default 1; sedov_2d: 2 or 3, default 2)")
    group.add_argument("--jitter", type=float, metavar="FRACTION",
                       help="random particle offsets, a fraction of dx in [0, 0.5) (default 0; "
                            "sod_cylindrical_3d)")
    group.add_argument("--seed", type=int,
                       help="seed of the jitter (default 1; sod_cylindrical_3d)")
    group.add_argument("--full", action="store_true", default=None,
                       help="the whole square instead of a quarter (sod_cylindrical_3d)")
    group.add_argument("--flow", choices=["couette", "poiseuille"], help="the channel flow (couette_2d)")
    group.add_argument("--ratio", type=float, metavar="R",
                       help="the estimated numerical viscosity over the physical one, which sets the "
                            "sound speed (couette_2d, poiseuille_pipe_rz; default 0.1)")
    group.add_argument("--control", choices=["off", "on"],
                       help="the scheme's numerical viscosity control, METHOD 6.3 (couette_2d, poiseuille_pipe_rz; default off)")
    cli_commands.add_run_options(parser)


def _flag(option):
    return "--" + option.replace("_", "-")


def _command(name, options):
    """The `pycsph run` command line of a case and its options (in the order of --help)."""
    words = ["pycsph run", name]
    for key, value in sorted(options.items(), key=lambda item: _CASE_OPTIONS.index(item[0])):
        if value is True:
            words.append(_flag(key))
        elif value is not None and value is not False:
            words += [_flag(key), str(value)]
    return " ".join(words)


def _stored(args):
    """The metadata of the --restart checkpoint, with the case and case options it was
    written with ({} without --restart)."""
    if getattr(args, "restart", None) is None:
        return {}
    from .io.reader import load
    return load(args.restart).metadata


def _run_module(module, name, args, stored):
    """Run a case module with the parsed options and those ``stored`` in a --restart
    checkpoint (:func:`_stored`); print its report, write its plot."""
    if stored.get("case", name) != name:
        print(f"pycsph run: checkpoint {args.restart} is of case {stored['case']}, not {name}",
              file=sys.stderr)
        return 2
    accepted = inspect.signature(module.run).parameters
    kwargs = dict(stored.get(OPTIONS_KEY, {}))
    for option in _CASE_OPTIONS:
        value = getattr(args, option)
        if value is None:
            continue
        if option not in accepted:
            print(f"pycsph run: case {name} has no option {_flag(option)}", file=sys.stderr)
            return 2
        kwargs[option] = value
    kept = {k: v for k, v in kwargs.items() if k not in _MACHINE_OPTIONS}
    options = {"output": []}
    try:
        with cli_commands.run_session(args, name, {OPTIONS_KEY: kept}) as options:
            result = module.run(progress=False if args.quiet else "auto", **kwargs)
    except KeyboardInterrupt as err:  # Ctrl-C or SIGTERM: the run wrote its final outputs
        return _interrupted(name, err, options["output"])
    except (PhysicsError, CheckpointError, ValueError, ImportError) as err:
        hint = f" (the checkpoint was written by: {_command(name, stored[OPTIONS_KEY])})" \
            if OPTIONS_KEY in stored else ""
        print(f"pycsph run: {name} failed: {err}{hint}", file=sys.stderr)
        return 1
    print("\n".join(result.lines()))
    out = args.out if args.out is not None else _plot_folder(args, options["output"]) / f"{result.tag}.png"
    try:
        print(f"wrote {result.plot(out)}")
    except ImportError as err:  # an optional extra: the results above stand
        print(f"pycsph run: no plot written: {err}", file=sys.stderr)
    return 0


def _plot_folder(args, outputs):
    """Where the case's PNG goes: --out-dir; with --restart and no --out-dir, the directory of the
    snapshots the continuation writes (the interrupted run's, which holds its PNG); else ./csph-out."""
    if args.out_dir is not None:
        return args.out_dir
    folders = [s.directory for s in outputs if isinstance(s, Snapshots)]
    return folders[0] if folders else DEFAULT_OUT


def _interrupted(name, err, outputs):
    """Report a run stopped by Ctrl-C or SIGTERM; the exit status is 128 + the signal."""
    signum = getattr(err, "signal", signal.SIGINT)
    latest = [s.latest() for s in outputs if isinstance(s, Checkpoints)]
    hint = f"; continue with: pycsph run --restart {latest[0]}" if latest and latest[0] else ""
    print(f"pycsph run: {name} interrupted by {signal.Signals(signum).name}{hint}",
          file=sys.stderr)
    return 128 + signum


def _cmd_run(args):
    try:
        stored = _stored(args)
        name = args.case or stored.get("case", DEFAULT_CASE)
        module = cases.load(name)
    except (CheckpointError, ValueError, FileNotFoundError, ImportError) as err:
        print(f"pycsph run: {err}", file=sys.stderr)
        return 2
    return _run_module(module, name, args, stored)


def _cmd_info(args):
    info = build_info()
    print(f"pycsph {__version__} (libcsph {info['version']})")
    print(f"build: OpenMP {'yes' if info['openmp'] == '1' else 'no'}, "
          f"MPI {'found, not used' if info['mpi'] == '1' else 'no'}, "
          f"precision {info['precision']}")
    print(f"dispatch: {info.get('dispatch', 'none (one instruction set)')}; this CPU runs "
          f"{' '.join(_core.isa_clones())} (the widest by default; CSPH_ISA=<clone> forces one)")
    print("compiled pair-loop variants: " + ", ".join(
        f"{name} {_core.pair_variants(g)}"
        for g, name in ((1, "1D"), (2, "2D"), (3, "3D"), (_core.GEOMETRY_RZ, "r-z"))) +
          " (other term combinations run the generic loop; the run log says which)")
    print(f"compiler flags: {info['flags']}")
    print("materials:")
    for name in materials.__all__:
        cls = getattr(materials, name)
        if cls is not materials.Material:
            summary = " ".join(inspect.getdoc(cls).split("\n\n")[0].split())
            print(f"  {name:14s} {summary}")
    print("schemes (pycsph run --scheme NAME; k_h: the library's per-dimension default; "
          "limiter: the materials' unless given):")
    for key, settings in cases.SCHEMES.items():
        print(f"  {key:14s} " + ", ".join(f"{k}={v}" for k, v in settings.items()))
    try:
        names = cases.case_names()
    except FileNotFoundError as err:
        print(f"cases: none ({err})")
        return 0
    print("cases (pycsph run NAME; its default scheme and n):")
    for key in names:
        default = cases.defaults(key)
        print(f"  {key:20s} {default.get('scheme')}, n {default.get('n')}: {cases.describe(key)}")
    return 0


def _parser():
    """The parser of ``pycsph`` and its subcommand parsers by name."""
    parser = argparse.ArgumentParser(prog="pycsph", description="Contact SPH (CSPH) for "
                                     "compressible flow: run verification cases, show the build.")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    run = commands.add_parser("run", help="run a verification case, print its errors, plot it",
                              description="Run a case of the cases/ directory, print its error "
                              "norms and run time, and write a PNG plot.")
    run.add_argument("case", nargs="?",
                     help=f"case name (default {DEFAULT_CASE}, or with --restart the "
                          "checkpoint's; `pycsph info` lists them)")
    _add_run_options(run)
    run.set_defaults(func=_cmd_run)
    info = commands.add_parser("info", help="version, build options, materials, schemes, cases")
    info.set_defaults(func=_cmd_info)
    cli_commands.register(commands)
    return parser, commands.choices


def _parse(parser, argv, subparsers=None):
    """Parsed arguments; an unknown option is reported with the usage of its subcommand."""
    args, rest = parser.parse_known_args(argv)
    if rest:
        owner = (subparsers or {}).get(getattr(args, "command", None), parser)
        owner.error(f"unrecognized arguments: {' '.join(rest)}")
    return args


def _finish(command, args):
    """Run a command; a closed output pipe (``pycsph info | head``) ends it quietly."""
    try:
        code = command(args)
        sys.stdout.flush()
    except BrokenPipeError:
        # nothing more can be written: point stdout at devnull so the exit flush is silent
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    return code


def main(argv=None):
    """Entry point of the ``pycsph`` command; returns the exit status."""
    parser, subparsers = _parser()
    args = _parse(parser, argv, subparsers)
    if args.command is None:
        parser.print_help()
        return 2
    return _finish(args.func, args)


def script_main(module, argv=None, commands=None):
    """Entry point of a case script run as ``python run.py [options]`` (the options of
    ``pycsph run``); ``commands`` maps further flags to functions of the script
    (``{"table": table}``: ``--table`` calls ``table()``; ``cfl_scan``: ``--cfl-scan``), each
    called with the run options given that it names as parameters (``--table --scheme csph``
    calls ``table(scheme="csph")``). Returns the exit status."""
    name = pathlib.Path(module.__file__).parent.name
    parser = argparse.ArgumentParser(prog=f"python {name}/run.py",
                                     description=(module.__doc__ or "").strip().splitlines()[0])
    _add_run_options(parser)
    for flag, function in (commands or {}).items():
        parser.add_argument(_flag(flag), action="store_true",
                            help=(inspect.getdoc(function) or "").splitlines()[0])
    args = _parse(parser, argv)
    for flag, function in (commands or {}).items():
        if getattr(args, flag):
            accepted = inspect.signature(function).parameters
            given = {k: getattr(args, k) for k in _CASE_OPTIONS
                     if k in accepted and getattr(args, k) is not None}

            def command(_):  # the script's command prints its results; status 0
                function(**given)
                return 0
            return _finish(command, args)
    try:
        stored = _stored(args)
    except (CheckpointError, FileNotFoundError, ValueError, ImportError) as err:
        print(f"{parser.prog}: {err}", file=sys.stderr)
        return 2
    return _finish(lambda a: _run_module(module, name, a, stored), args)


if __name__ == "__main__":
    sys.exit(main())
