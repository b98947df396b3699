#!/usr/bin/env python3
"""The skid memory ([learning]) on floors, robots and paths we do not have: the Table 1
run of the recommended configuration with learning off and on, per case, as a markdown table.

Steady-state RMS ON = RMS ‖e*‖ over the ON frames 2 s after each switch (vfo_py.learning_report);
ratio_on_off = RMS ON / RMS OFF over the whole Table 1 intervals. "no worse" compares both figures
with learning to without (a difference below 0.5 % counts as equal); a case where the robot leaves the
path with and without learning (steady-state RMS > metrics.LOST_RMS) is "lost either way", not compared.

    python tools/learning_study.py [--seeds 1 2] [--set learning.settle=0] [--case uniform]

The robot rows change the plant and the controller's model alike (robot.* is the default of
wheels.*): a robot of another mass / wheel / track the station is configured for.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from vfo_py import experiment, learning_report, metrics

# (name, ground preset, overrides): every row runs with learning off and on.
CASES: list[tuple[str, str, dict[str, Any]]] = [
    ("A", "A", {}),
    ("B", "B", {}),
    ("C", "C", {}),
    ("C patch 0.06 m", "C", {"ground.patch_size": 0.06}),
    ("C patch 0.13 m (its own)", "C", {"ground.patch_size": 0.13}),
    ("C patch 0.25 m", "C", {"ground.patch_size": 0.25}),
    ("C field seed 1", "C", {"ground.field_seed": 1}),
    ("C field seed 2", "C", {"ground.field_seed": 2}),
    ("C field seed 3", "C", {"ground.field_seed": 3}),
    ("C uniform (mu_variation 0)", "C", {"ground.mu_variation": 0.0}),
    ("B uniform (mu_variation 0)", "B", {"ground.mu_variation": 0.0}),
    ("B patch 0.06 m", "B", {"ground.patch_size": 0.06}),
    ("C mass −20 %", "C", {"robot.mass": 0.35 * 0.8}),
    ("C mass +20 %", "C", {"robot.mass": 0.35 * 1.2}),
    ("C wheel radius −20 %", "C", {"robot.wheel_radius": 0.02 * 0.8}),
    ("C wheel radius +20 %", "C", {"robot.wheel_radius": 0.02 * 1.2}),
    ("C track width −20 %", "C", {"robot.track_width": 0.066 * 0.8}),
    ("C track width +20 %", "C", {"robot.track_width": 0.066 * 1.2}),
    ("B lemniscate", "B", {"trajectory.type": "lemniscate"}),
    ("C lemniscate", "C", {"trajectory.type": "lemniscate"}),
    ("B backward circle", "B", {"trajectory.backward": True}),
    ("C backward circle", "C", {"trajectory.backward": True}),
]


def _parse_set(items: list[str]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        if not sep:
            raise SystemExit(f"learning_study: --set wants KEY=VALUE, got {item!r}")
        value: Any = text
        for cast in (int, float):
            try:
                value = cast(text)
                break
            except ValueError:
                pass
        if text in ("true", "false"):
            value = text == "true"
        out[key] = value
    return out


def figures(ground: str, overrides: dict[str, Any], learning: bool, seed: int) -> dict[str, float]:
    trace = experiment.run(config=learning_report._base_config(), ground=ground, seed=seed,
                           overrides={**overrides, "learning.enabled": learning})
    return learning_report._figures(trace)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1], help="vision seeds (default: 1)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a config key for every run, e.g. learning.settle=0")
    parser.add_argument("--case", action="append", default=[], metavar="TEXT",
                        help="only the cases whose name contains TEXT (repeatable; default: all)")
    args = parser.parse_args(argv)
    common = _parse_set(args.set)
    cases = [c for c in CASES if not args.case or any(text in c[0] for text in args.case)]
    if not cases:
        print(f"learning_study: no case matches {args.case}; the cases: " + ", ".join(c[0] for c in CASES),
              file=sys.stderr)
        return 2
    print("| case | seed | steady RMS ON off → on [mm] | ratio_on_off off → on | learning no worse |")
    print("|---|---|---|---|---|")
    worse = lost = 0
    for name, ground, overrides in cases:
        for seed in args.seeds:
            ov = {**overrides, **common}
            off = figures(ground, ov, False, seed)
            on = figures(ground, ov, True, seed)
            ok = (on["steady_on"] <= 1.005 * off["steady_on"]) and (on["ratio_on_off"] <= 1.005 * off["ratio_on_off"])
            # A robot off the path with and without learning (metrics.LOST_RMS) is not compared: the
            # ratio of two lost runs is chaotic (README, the estimator study).
            both_lost = min(off["steady_on"], on["steady_on"]) > metrics.LOST_RMS
            verdict = "lost either way" if both_lost else "yes" if ok else "**no**"
            worse += verdict == "**no**"
            lost += both_lost
            print(f"| {name} | {seed} | {1e3 * off['steady_on']:.2f} → {1e3 * on['steady_on']:.2f} | "
                  f"{off['ratio_on_off']:.3f} → {on['ratio_on_off']:.3f} | {verdict} |", flush=True)
    tail = f" ({lost} lost either way)" if lost else ""
    print(f"\n{worse} row(s) where learning is worse than off{tail}" if worse
          else f"\nlearning no worse in every row{tail}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
