"""The ``vfo`` console program: a thin argparse layer over :mod:`vfo_py.paper`,
:mod:`vfo_py.experiment`, :mod:`vfo_py.plots`, :mod:`vfo_py.config`, :mod:`vfo_py.tune`,
:mod:`vfo_py.compare`, :mod:`vfo_py.replay`, :mod:`vfo_py.sweep`, :mod:`vfo_py.view`,
:mod:`vfo_py.station_command` and :mod:`vfo_py.spy`. No logic lives here. Bad input (a missing
file, a bad key) is one line on stderr and exit status 2, on a line of its own (after an open
progress bar); Ctrl-C, SIGTERM and SIGHUP one line and 128 + the signal's number
(:mod:`vfo_py.signals`); a closed standard output (``vfo config keys | head``) ends quietly with
128 + SIGPIPE, as a Unix tool killed by it."""

from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
from pathlib import Path
from typing import Sequence

from vfo_py.kinds import ESTIMATOR_KINDS, GROUND_PRESETS, PAPER_GROUNDS


def _paper(args: argparse.Namespace) -> int:
    from vfo_py import outputs, paper

    grounds = list(PAPER_GROUNDS) if args.all_grounds else [args.ground]
    out = outputs.output_of(args, replaces=None)  # each <out>/<ground> is checked by reproduce
    result = paper.reproduce(grounds=grounds, config=args.config, seed=args.seed, out=out, rerun=args.rerun)
    if result.rerun is not None:
        print(f"rerun recording: {result.rerun}")
    print(result.summary())
    return 0


def _existing(path: str, what: str) -> str:
    if not Path(path).is_file():
        raise FileNotFoundError(f"no {what} at {path}")
    return path


def _run(args: argparse.Namespace) -> int:
    from vfo_py import config, experiment, outputs
    from vfo_py.trace import PRODUCT_PATTERNS

    cfg = config.load(_existing(args.config, "config file")) if args.config else config.recommended()
    out = outputs.output_of(args, replaces=PRODUCT_PATTERNS)  # before the run, not after it
    config.apply_overrides_text(cfg, "".join(_set_line(item) for item in args.set or []))
    outputs.check_save_file(cfg, force=args.force)
    trace = experiment.run(config=cfg, seed=args.seed)
    trace.write_products(out, figures=not args.no_plots)
    if args.rerun:
        from vfo_py import view

        print(f"rerun recording: {view.write_trace(trace, args.rerun)}")
    print(trace.summary())
    print(f"written to {out}")
    return 0


def _plot(args: argparse.Namespace) -> int:
    from vfo_py import plots
    from vfo_py.trace import Trace

    trace = Trace.from_npz(_existing(args.trace, "trace file"))
    out = Path(args.out) if args.out else Path(args.trace).parent
    written = plots.write_figures(trace, out, ground=str(trace.meta.get("ground", "")))
    for path in written.values():
        print(path)
    return 0


def _config(args: argparse.Namespace) -> int:
    from vfo_py import config

    if args.action == "keys":
        if args.set or args.config:
            raise ValueError("vfo config keys lists every key with its built-in default and takes no --set or "
                             "config file; a config with overrides: vfo config dump [CONFIG] --set KEY=VALUE")
        if args.markdown:
            sys.stdout.write(config.keys_markdown())
            return 0
        sys.stdout.write(config.keys_text())
        return 0
    cfg = config.load(args.config) if args.config else getattr(config, args.preset)()
    config.apply_overrides_text(cfg, "".join(_set_line(item) for item in args.set or []))
    sys.stdout.write(config.dumps(cfg))
    return 0


def _set_line(item: str) -> str:
    """``KEY=VALUE`` as a TOML line; VALUE is TOML (``2.5``, ``true``, ``[1, 2]``, ``"x"``) or a
    bare word taken as a string (``trajectory.type=lemniscate``)."""
    key, sep, value = item.partition("=")
    key, value = key.strip(), value.strip()
    if not sep or not key:
        raise ValueError(f"--set expects KEY=VALUE, got '{item}'")
    looks_like_toml = value[:1] in set("[\"'+-.0123456789") or value in ("true", "false", "inf", "nan")
    if not looks_like_toml:
        value = '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return f"{key} = {value}\n"


def _view(args: argparse.Namespace) -> int:
    from vfo_py import view

    return view.run_args(args)


def _spy(args: argparse.Namespace) -> int:
    from vfo_py import spy

    return spy.run_args(args)


def _cmd(args: argparse.Namespace) -> int:
    from vfo_py import station_command

    return station_command.run_cmd(args)


def _schedule(args: argparse.Namespace) -> int:
    from vfo_py import station_command

    _existing(args.config, "config file")
    return station_command.run_schedule_args(args)


#: Sub-commands whose own module parses their options (``vfo sweep --help``, options in any
#: order): ``vfo NAME ARGS...`` is ``vfo_py.<module>.main(ARGS)``.
_DELEGATED = {"replay": "replay", "sweep": "sweep"}


def _tune(args: argparse.Namespace) -> int:
    from vfo_py import outputs, tune

    out = outputs.output_of(args, replaces=None)  # tune checks its folder before the search
    recording = tune.load_recording(path=args.recording, config=args.config, key_file=args.key_file)
    kind = args.kind or ""
    command = (f"vfo tune {args.recording}" + (f" --config {args.config}" if args.config else "")
               + (f" --kind {kind}" if kind else "") + f" --seeds {' '.join(map(str, args.seeds))}"
               + (" --quick" if args.quick else ""))
    result = tune.tune(recording=recording, out=out, kind=args.kind, seeds=args.seeds, workers=args.workers,
                       quick=args.quick, command=command, scheduler=args.scheduler, dask_local=args.dask_local)
    print(result.fragment, end="")
    print(f"written {', '.join(str(p) for p in result.files.values())}")
    return 0


def _keygen(args: argparse.Namespace) -> int:
    from vfo_py import lcm_auth

    path = lcm_auth.write_key(args.key_file, size=args.bytes)
    print(f"wrote a {args.bytes}-byte key to {path} (mode 0600): give it as --key-file or [lcm] key_file "
          "to every program of the run")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from vfo_py import compare

    return compare.run_args(args)


def build_parser() -> argparse.ArgumentParser:
    from vfo_py import __version__, outputs
    from vfo_py.parallel import add_backend_arguments
    from vfo_py.station_command import add_cmd_arguments, add_schedule_arguments
    from vfo_py.view import add_arguments as add_view_arguments

    from vfo_py.cli_parser import ArgumentParser

    parser = ArgumentParser(prog="vfo", description="VFO tracking with skid-slip compensation (Michałek et al., AMCS 2009)")
    parser.add_argument("--version", action="version", version=f"vfo {__version__}", help="print the version and exit")
    sub = parser.add_subparsers(dest="command", required=True)

    paper_grounds = ", ".join(PAPER_GROUNDS)
    paper = sub.add_parser("paper", help=f"reproduce the paper's section 4 on grounds {paper_grounds}",
                           description="Reproduces section 4 of Michałek et al. (AMCS 2009) on the simulated MTv3: "
                           "per ground the Table 1 experiment (compensator switched OFF/ON) and runs with it fixed ON "
                           "and OFF, with the paper's configuration (configs/paper.toml) unless --config is given; "
                           "writes <out>/<ground>/ per ground and <out>/report.md with the ON/OFF error ratios.")
    which = paper.add_mutually_exclusive_group()
    which.add_argument("--ground", default=PAPER_GROUNDS[0], choices=GROUND_PRESETS,
                       help=f"ground preset ({', '.join(GROUND_PRESETS)})")
    which.add_argument("--all-grounds", action="store_true", help=f"run {paper_grounds} and write one report")
    paper.add_argument("--config", default=None, help="TOML file (default: the paper's, configs/paper.toml)")
    paper.add_argument("--seed", type=int, default=None, help="vision noise seed")
    outputs.add_arguments(paper, stem="paper")
    paper.add_argument("--rerun", default=None, metavar="FILE.rrd", help="also write the Table 1 trace of each ground as a Rerun recording")
    paper.set_defaults(func=_paper)

    run = sub.add_parser("run", help="run one experiment (the recommended configuration or a TOML file)",
                         description="Runs one simulated experiment (the tracking loop on the simulated MTv3): the "
                         "recommended configuration (configs/recommended.toml) when no CONFIG is given, else the TOML "
                         "file (configs/paper.toml: the paper's; keys: vfo config keys, configs/README.md), with --set "
                         "overrides; writes the trace (npz, csv), its summary and the figures. With learning on "
                         "and [learning] save_file set, the skid map is written there too (an existing file only "
                         "when it is the run's map_file, or with --force).")
    run.add_argument("config", nargs="?", default=None,
                     help="TOML file (see configs/README.md; default: the recommended configuration)")
    run.add_argument("--seed", type=int, default=None, help="vision noise seed (default: [experiment] seed)")
    run.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a key (repeatable)")
    outputs.add_arguments(run, stem="run", what="output directory (trace.npz, trace.csv, summary, figures)")
    run.add_argument("--no-plots", action="store_true", help="do not draw the figures")
    run.add_argument("--rerun", default=None, metavar="FILE.rrd", help="also write the trace as a Rerun recording")
    run.set_defaults(func=_run)

    cfg = sub.add_parser("config", help="list every configuration key, or print a whole configuration")
    cfg.add_argument("action", choices=("keys", "dump"), help="keys: the key table; dump: a config as TOML")
    cfg.add_argument("config", nargs="?", default=None, help="dump: TOML file (default: the --preset)")
    cfg.add_argument("--preset", choices=("recommended", "paper"), default="recommended",
                     help="dump without a file: the recommended configuration (default, configs/recommended.toml) "
                          "or the paper's (configs/paper.toml)")
    cfg.add_argument("--markdown", action="store_true", help="keys: as Markdown (configs/README.md)")
    cfg.add_argument("--set", action="append", metavar="KEY=VALUE", help="dump: override a key (repeatable)")
    cfg.set_defaults(func=_config)

    plot = sub.add_parser("plot", help="draw the figures of a saved trace.npz")
    plot.add_argument("trace", help="trace.npz written by vfo run / vfo paper")
    plot.add_argument("--out", default=None, help="output directory (default: beside the trace)")
    plot.set_defaults(func=_plot)

    # Listed here for `vfo --help`; main() hands their arguments to the module's own parser.
    sub.add_parser("replay", help="re-run the tracking loop on an LCM log (vfo replay --help)", add_help=False)
    sub.add_parser("sweep", help="many experiments (seeds x grounds x grid) in parallel (vfo sweep --help)", add_help=False)

    tune = sub.add_parser("tune", help="filter noises from a recorded run, estimator parameters by simulation")
    tune.add_argument("recording", help="trace.npz of vfo run / vfo paper, or an lcm-logger log")
    tune.add_argument("--kind", choices=ESTIMATOR_KINDS, default=None, help="estimator (default: the recording's)")
    tune.add_argument("--config", default=None,
                      help="LCM log: the TOML the run used (default: the config the station published in the log; "
                           "one that differs from it is refused, naming the keys)")
    tune.add_argument("--key-file", default=None, metavar="FILE", help="LCM log of an authenticated run: its key")
    outputs.add_arguments(tune, stem="tune")
    add_backend_arguments(tune)  # --workers, and --scheduler / --dask-local as for vfo sweep
    tune.add_argument("--seeds", type=int, nargs="+", default=[1, 2], help="vision-noise seeds (default 1 2)")
    tune.add_argument("--quick", action="store_true", help="short runs, small grid")
    tune.set_defaults(func=_tune)

    from vfo_py.compare import add_arguments as add_compare_arguments

    compare = sub.add_parser("compare", help="the VFO law beside baseline trackers, compensation ON vs OFF")
    add_compare_arguments(compare)
    compare.set_defaults(func=_compare)

    view = sub.add_parser("view", help="live view of a vfo-station in Rerun (or --save FILE.rrd, headless)")
    add_view_arguments(view)
    view.set_defaults(func=_view)

    cmd = sub.add_parser("cmd", help="send an operator command (start, stop, comp-on, comp-off) to vfo-station")
    add_cmd_arguments(cmd)
    cmd.set_defaults(func=_cmd)

    schedule = sub.add_parser("schedule", help="drive a --wait-start vfo-station through a config's Table 1 schedule in frame time")
    add_schedule_arguments(schedule)
    schedule.set_defaults(func=_schedule)

    keygen = sub.add_parser("keygen", help="write a new key for authenticated LCM (mode 0600)")
    keygen.add_argument("key_file", metavar="FILE", help="the new key file (never overwritten)")
    keygen.add_argument("--bytes", type=int, default=32, metavar="N", help="key size in bytes (32 to 4096, default 32)")
    keygen.set_defaults(func=_keygen)

    from vfo_py.spy import add_arguments as add_spy_arguments

    spy = sub.add_parser("spy", help="lcm-spy with the vfo message types (needs java and a display)")
    add_spy_arguments(spy)
    spy.set_defaults(func=_spy)

    from vfo_py import vision

    vision.add_parsers(sub)
    return parser


def _stdout_closed() -> int:
    """The reader of stdout has gone: no more output, no message, 128 + SIGPIPE. stdout is
    pointed at /dev/null so that the interpreter's final flush does not fail again."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):  # no real file descriptor (a caller's StringIO)
        pass
    return 128 + signal.SIGPIPE


def main(argv: Sequence[str] | None = None) -> int:
    from vfo_py import progress, signals

    program = argv is None  # the vfo program, not a caller in Python: nothing runs after main
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        with signals.raised_as_interrupts(then_ignore=program):
            try:
                if argv and argv[0] in _DELEGATED:
                    module = importlib.import_module(f"vfo_py.{_DELEGATED[argv[0]]}")
                    status = int(module.main(argv[1:]))
                else:
                    args = build_parser().parse_args(argv)
                    status = int(args.func(args))
                sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's exit
                return status
            except BrokenPipeError:
                return _stdout_closed()
            except (ValueError, OSError, ImportError) as err:
                progress.end_line()
                print(f"vfo: error: {err}", file=sys.stderr)
                return 2
    except KeyboardInterrupt as err:  # Ctrl-C, SIGTERM, SIGHUP: the temporaries are already removed
        stop = err if isinstance(err, signals.Interrupted) else signals.Interrupted(signal.SIGINT)
        progress.end_line()
        print(f"vfo: {stop}, nothing more written", file=sys.stderr)
        return stop.exit_status


if __name__ == "__main__":
    sys.exit(main())
