"""The ``vfo`` console program: a thin layer over :mod:`vfo_py.experiment`, :mod:`vfo_py.plots`,
:mod:`vfo_py.report`, :mod:`vfo_py.replay`, :mod:`vfo_py.view`, :mod:`vfo_py.station_command` and
:mod:`vfo_py.spy`. No logic lives here. Bad input (a missing file, a bad key) is one line on stderr and exit status 2."""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from pathlib import Path
from typing import Sequence

from vfo_py import _core, atomic
from vfo_py.progress import ProgressBar


def _paper(args: argparse.Namespace) -> int:
    from vfo_py import experiment, plots, report

    grounds = list(experiment.PAPER_GROUNDS) if args.all_grounds else [args.ground]
    out = Path(args.out)
    started = time.perf_counter()
    config = experiment.resolve_config(args.config)  # a bad config: one line before any progress bar
    bar = ProgressBar(total=len(grounds) * 3, label="simulating")
    runs = experiment.paper_runs_all_grounds(grounds=grounds, config=config, seed=args.seed, progress=bar.update)
    bar.close()
    out.mkdir(parents=True, exist_ok=True)  # after the runs: a bad config leaves no empty directory
    entries: dict[str, dict] = {}
    bar = ProgressBar(total=len(grounds), label="plotting")
    for ground, traces in runs.items():
        ground_dir = out / ground if len(grounds) > 1 else out
        ground_dir.mkdir(parents=True, exist_ok=True)
        table1 = traces["table1"]
        table1.to_npz(ground_dir / "trace.npz")
        table1.to_csv(ground_dir / "trace.csv")
        atomic.write_text(ground_dir / "summary.txt", table1.summary() + "\n")
        figures = plots.write_figures(table1, ground_dir, ground=ground)
        path_figure = plots.write_path_figure(
            traces["fixed_on"], traces["fixed_off"], ground_dir / "fig_paths.png", ground=ground
        )
        entries[ground] = {
            "trace": table1,
            "trace_on": traces["fixed_on"],
            "trace_off": traces["fixed_off"],
            "figures": figures,
            "path_figure": path_figure,
        }
        bar.update(len(entries), len(grounds), ground)
    bar.close()
    from vfo_py.demo import kinematic_check  # demo imports this module

    check = {state: kinematic_check(compensate=state == "ON") for state in ("OFF", "ON")}
    report_path = report.write_report(results_dir=out, grounds=entries, kinematic_check=check)
    if args.rerun:
        _write_rerun({g: e["trace"] for g, e in entries.items()}, args.rerun)
    for ground, entry in entries.items():
        print(entry["trace"].summary())
        print()
    print(f"report: {report_path}  ({time.perf_counter() - started:.1f} s)")
    return 0


def _write_rerun(traces: dict, path: str) -> None:
    """The traces into one Rerun recording (entity prefix: the key, e.g. the ground)."""
    from vfo_py import view

    rec = view.new_recording(name="vfo", save=path)
    for prefix, trace in traces.items():
        view.log_trace(trace, rec, prefix=prefix if len(traces) > 1 else "")
    view.close_recording(rec)
    print(f"rerun recording: {path}")


def _existing(path: str, what: str) -> str:
    if not Path(path).is_file():
        raise FileNotFoundError(f"no {what} at {path}")
    return path


def _run(args: argparse.Namespace) -> int:
    from vfo_py import config, experiment, plots

    _existing(args.config, "config file")
    cfg = config.load(args.config)
    config.apply_overrides_text(cfg, "".join(_set_line(item) for item in args.set or []))
    trace = experiment.run(config=cfg, seed=args.seed)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    trace.to_npz(out / "trace.npz")
    trace.to_csv(out / "trace.csv")
    atomic.write_text(out / "summary.txt", trace.summary() + "\n")
    if not args.no_plots:
        plots.write_figures(trace, out, ground=str(trace.meta.get("ground", "")))
    if args.rerun:
        _write_rerun({"": trace}, args.rerun)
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
        if args.markdown:
            sys.stdout.write(config.keys_markdown())
            return 0
        for k in config.keys():
            where = f"  ({k.applies_to})" if k.applies_to else ""
            unit = "" if k.unit == "-" else f" [{k.unit}]"
            print(f"{k.key:<40} {k.type:<20} {k.default:<22}{unit} {k.meaning}{where}")
        return 0
    cfg = config.load(args.config) if args.config else config.paper()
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
    from vfo_py import tune

    recording = tune.load_recording(path=args.recording, config=args.config)
    kind = args.kind or ""
    command = (f"vfo tune {args.recording}" + (f" --config {args.config}" if args.config else "")
               + (f" --kind {kind}" if kind else "") + f" --seeds {' '.join(map(str, args.seeds))}"
               + (" --quick" if args.quick else ""))
    result = tune.tune(recording=recording, out=args.out, kind=args.kind, seeds=args.seeds, workers=args.workers,
                       quick=args.quick, command=command, scheduler=args.scheduler, dask_local=args.dask_local)
    print(result.fragment, end="")
    print(f"written {', '.join(str(p) for p in result.files.values())}")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from vfo_py import compare

    return compare.run_args(args)


def build_parser() -> argparse.ArgumentParser:
    from vfo_py import __version__
    from vfo_py.replay import DEFAULT_CHANNELS
    from vfo_py.station_command import DEFAULT_URL, add_cmd_arguments, add_schedule_arguments
    from vfo_py.view import add_arguments as add_view_arguments

    parser = argparse.ArgumentParser(prog="vfo", description="VFO tracking with skid-slip compensation (Michałek et al., AMCS 2009)")
    parser.add_argument("--version", action="version", version=f"vfo {__version__}", help="print the version and exit")
    sub = parser.add_subparsers(dest="command", required=True)

    paper = sub.add_parser("paper", help="reproduce the paper's section 4 on grounds A, B, C")
    which = paper.add_mutually_exclusive_group()
    presets = list(_core.ground_preset_names())
    which.add_argument("--ground", default="A", choices=presets, help=f"ground preset ({', '.join(presets)})")
    which.add_argument("--all-grounds", action="store_true", help="run A, B and C and write one report")
    paper.add_argument("--config", default=None, help="TOML file (default: the paper's values)")
    paper.add_argument("--seed", type=int, default=None, help="vision noise seed")
    paper.add_argument("--out", default="results", help="output directory")
    paper.add_argument("--rerun", default=None, metavar="FILE.rrd", help="also write the Table 1 trace of each ground as a Rerun recording")
    paper.set_defaults(func=_paper)

    run = sub.add_parser("run", help="run one experiment described by a TOML file")
    run.add_argument("config", help="TOML file (see configs/README.md)")
    run.add_argument("--seed", type=int, default=None, help="vision noise seed (default: [experiment] seed)")
    run.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a key (repeatable)")
    run.add_argument("--out", default="results/run", help="output directory (trace.npz, trace.csv, summary, figures)")
    run.add_argument("--no-plots", action="store_true", help="do not draw the figures")
    run.add_argument("--rerun", default=None, metavar="FILE.rrd", help="also write the trace as a Rerun recording")
    run.set_defaults(func=_run)

    cfg = sub.add_parser("config", help="list every configuration key, or print a whole configuration")
    cfg.add_argument("action", choices=("keys", "dump"), help="keys: the key table; dump: a config as TOML")
    cfg.add_argument("config", nargs="?", default=None, help="dump: TOML file (default: the paper's values)")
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
    tune.add_argument("--kind", choices=("paper", "observer"), default=None, help="estimator (default: the recording's)")
    tune.add_argument("--config", default=None, help="LCM log: the TOML the run used (default: built-in)")
    tune.add_argument("--out", default="results/tune", help="output directory")
    from vfo_py.sweep import add_backend_arguments

    add_backend_arguments(tune)  # --workers, and --scheduler / --dask-local as for vfo sweep
    tune.add_argument("--seeds", type=int, nargs="+", default=[1, 2], help="vision-noise seeds (default 1 2)")
    tune.add_argument("--quick", action="store_true", help="short runs, small grid")
    tune.set_defaults(func=_tune)

    from vfo_py.compare import add_arguments as add_compare_arguments

    compare = sub.add_parser("compare", help="the VFO law beside baseline trackers, compensation ON vs OFF")
    add_compare_arguments(compare)
    compare.set_defaults(func=_compare)

    view = sub.add_parser("view", help="live view of a vfo-station in Rerun (or --save FILE.rrd, headless)")
    add_view_arguments(view, DEFAULT_URL, DEFAULT_CHANNELS)
    view.set_defaults(func=_view)

    cmd = sub.add_parser("cmd", help="send an operator command (start, stop, comp-on, comp-off) to vfo-station")
    add_cmd_arguments(cmd)
    cmd.set_defaults(func=_cmd)

    schedule = sub.add_parser("schedule", help="drive a --wait-start vfo-station through a config's Table 1 schedule in frame time")
    add_schedule_arguments(schedule)
    schedule.set_defaults(func=_schedule)

    from vfo_py.spy import add_arguments as add_spy_arguments

    spy = sub.add_parser("spy", help="lcm-spy with the vfo message types (needs java and a display)")
    add_spy_arguments(spy)
    spy.set_defaults(func=_spy)

    from vfo_py import vision

    vision.add_parsers(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        if argv and argv[0] in _DELEGATED:
            module = importlib.import_module(f"vfo_py.{_DELEGATED[argv[0]]}")
            return int(module.main(argv[1:]))
        args = build_parser().parse_args(argv)
        return int(args.func(args))
    except (ValueError, OSError, ImportError) as err:
        print(f"vfo: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
