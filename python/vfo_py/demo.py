"""``make demo``: first the theory check on the kinematic plant (model (2), exact skid-slip),
then the paper's section 4 reproduced on grounds A, B, C into ``results/``, then the baseline
trackers beside the VFO law (``vfo compare``, one seed) appended to the report."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from vfo_py import _core, atomic
from vfo_py.cli import main as cli_main


def kinematic_check(*, compensate: bool, period: float = 1e-3, duration: float = 20.0) -> float:
    """Final ‖e*‖ [m] of the VFO law on the kinematic plant with the constant skid-slip
    v_s* = (0.05, −0.08) m/s, ω_s = 0.3 rad/s (exact knowledge when compensating)."""
    slip_vector = np.array([0.3, 0.05, -0.08])
    circle = _core.CircleTrajectory()
    controller = _core.VfoController()
    plant = _core.KinematicPlant(params=_core.KinematicPlantParams(step=period / 4), skid_slip=slip_vector)
    start = circle.sample(0.0)
    plant.reset(np.array([start.theta + 0.8, start.x + 0.1, start.y - 0.1]))
    slip = _core.SkidSlip(omega_s=0.3, v_s=slip_vector[1:]) if compensate else _core.SkidSlip()
    error = float("nan")
    for k in range(int(round(duration / period)) + 1):
        out = controller.compute(circle.sample(k * period), plant.pose, slip)
        error = float(np.hypot(out.e[1], out.e[2]))
        plant.set_input(out.u1, out.u2)
        plant.advance(period)
    return error


def estimator_section(results: Path, *, seeds: int = 10) -> str:
    """Runs the estimator study and appends it, with its figure, to ``results/report.md``."""
    from vfo_py import estimator_study
    from vfo_py.progress import ProgressBar

    bar = ProgressBar(total=1, label="estimator kinds")
    study = estimator_study.run_study(seeds=seeds, progress=bar.update)
    bar.close()
    figure = estimator_study.write_figure(study, results / "fig_estimators.png")
    text = estimator_study.markdown(study)
    report = results / "report.md"
    previous = report.read_text(encoding="utf-8") if report.exists() else ""
    atomic.write_text(report, previous + "\n" + text + f"\n![ON/OFF per ground and estimator kind]({figure.name})\n")
    return text


def main() -> int:
    print("Kinematic plant (2), paper's circle, exact skid-slip, controller at 1 kHz:")
    for compensate in (False, True):
        print(f"  compensation {'ON ' if compensate else 'OFF'}: final |e*| = {kinematic_check(compensate=compensate):.2e} m")
    print()
    rc = cli_main(["paper", "--all-grounds", "--out", "results"])
    if rc != 0:
        return rc
    print()
    print(estimator_section(Path("results")))
    return compare_baselines(out="results")


def compare_baselines(*, out: str = "results") -> int:
    """The short `vfo compare` (one seed, grounds A, B, C) into ``out``/compare, appended to
    ``out``/report.md."""
    from pathlib import Path

    from vfo_py import compare

    result = compare.quick(out=Path(out) / "compare")
    print(f"Baseline trackers compared in {result['seconds']:.1f} s: {Path(out) / 'compare' / 'summary.md'}")
    report = Path(out) / "report.md"
    if report.exists():
        atomic.write_text(report, report.read_text(encoding="utf-8") + "\n" + compare.report_section(result, Path(out)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
