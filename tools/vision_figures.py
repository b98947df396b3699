"""Report figures of the vision system: a synthetic frame with the detected pose drawn, and an
accuracy map over the 2 × 1.5 m field (bias and spread of the led3 pose per place).

    PYTHONPATH=python python tools/vision_figures.py --out docs/vision
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from vfo_py import vision as V  # noqa: E402


def to_pixel(x: float, y: float, h: float, k) -> tuple[float, float]:
    """Floor-frame point at height h → pixel of the default camera (straight down from 2.5 m, no distortion)."""
    s = k.fx / (2.5 - h)
    return k.cx + s * x, k.cy - s * y


def frame_figure(out: Path) -> None:
    p = V.VisionParams()
    k = V.intrinsics_of(p)
    synthetic = V.SyntheticCameraParams(reflection_probability=1.0, distractor_probability=1.0, seed=4)
    theta, x, y = 0.8, 0.25, -0.15
    image, flags = V.render_frame(p, theta=theta, x=x, y=y, omega=3.1, v=0.93, index=2, synthetic=synthetic)
    d = V.detect(image, p)
    fig, ax = plt.subplots(figsize=(8, 6))
    ax.imshow(image, cmap="gray", vmin=0, vmax=255)
    h = p.led3.height
    for lx, ly in p.led3.leds:
        X = d.x + math.cos(d.theta) * lx - math.sin(d.theta) * ly
        Y = d.y + math.sin(d.theta) * lx + math.cos(d.theta) * ly
        u, v = to_pixel(X, Y, h, k)
        ax.add_patch(plt.Circle((u, v), 6, fill=False, color="lime", lw=1.2))
    u0, v0 = to_pixel(d.x, d.y, h, k)
    u1, v1 = to_pixel(d.x + 0.12 * math.cos(d.theta), d.y + 0.12 * math.sin(d.theta), h, k)
    ax.annotate("", xy=(u1, v1), xytext=(u0, v0), arrowprops={"arrowstyle": "->", "color": "lime"})
    ax.set_title(f"led3: valid={d.valid}, error {1e3 * math.hypot(d.x - x, d.y - y):.2f} mm, "
                 f"{1e3 * (d.theta - theta):.2f} mrad ({', '.join(f for f, on in flags.items() if on)})")
    ax.set_axis_off()
    fig.tight_layout()
    fig.savefig(out / "vision_frame.png", dpi=110)
    plt.close(fig)


def accuracy_map(out: Path, frames: int = 6) -> None:
    p = V.VisionParams()
    detector = V.MarkerDetector(p)
    xs = np.linspace(-0.95, 0.95, 9)
    ys = np.linspace(-0.7, 0.7, 7)
    bias = np.zeros((len(ys), len(xs)))
    spread = np.zeros_like(bias)
    index = 0
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            errs = []
            for _ in range(frames):
                image, _ = V.render_frame(p, theta=0.5, x=float(x), y=float(y), index=index)
                index += 1
                d = detector.detect(image)
                errs.append((d.x - x, d.y - y) if d.valid else (np.nan, np.nan))
            e = np.array(errs)
            bias[j, i] = 1e3 * np.hypot(*np.nanmean(e, axis=0))
            spread[j, i] = 1e3 * np.nanstd(e)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, data, title in ((axes[0], bias, "|bias| [mm]"), (axes[1], spread, "σ per axis [mm]")):
        im = ax.imshow(data, origin="lower", extent=(-1.0, 1.0, -0.75, 0.75), vmin=0, vmax=0.5, cmap="viridis")
        ax.set_title(f"led3 {title} (target ≤ 0.5)")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        fig.colorbar(im, ax=ax)
    fig.tight_layout()
    fig.savefig(out / "vision_accuracy_map.png", dpi=110)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default="docs/vision")
    ap.add_argument("--frames", type=int, default=6, help="frames per place of the accuracy map")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    frame_figure(out)
    accuracy_map(out, args.frames)
    print(f"wrote {out / 'vision_frame.png'} and {out / 'vision_accuracy_map.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
