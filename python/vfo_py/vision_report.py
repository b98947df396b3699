"""The vision system's part of the report (``make demo``; ``tools/vision_figures.py``): a synthetic
frame of each marker kind with its detection drawn, and the accuracy of the pose over the field.

The camera is the configuration's default (640×480, 2.5 m straight above the 2 × 1.5 m field,
``[vision]``); the markers are the defaults of ``[vision.led3]`` and ``[vision.apriltag]`` (a 0.16 m
tag36h11). The accuracy map places the robot, still, on a grid over the field (two headings per
place, a few noise realisations each) and compares the detected pose with the true one: per place
the |bias| of the position (norm of the mean error) and its spread (σ per axis), and over all
frames the heading's σ — the figures the vision targets name (σ ≤ 0.5 mm, ≤ 0.003 rad, |bias| ≤
0.5 mm anywhere).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from vfo_py import vision as V

MARKERS = ("led3", "apriltag")
#: The accuracy targets of the vision system [m, m, rad].
TARGET_BIAS, TARGET_SIGMA, TARGET_THETA = 0.0005, 0.0005, 0.003
HEADINGS = (0.5, -2.2)


def params(marker: str) -> Any:
    """The default ``[vision]`` with marker kind `marker` (the tag: 0.16 m, its default id)."""
    p = V.VisionParams()
    p.marker = marker
    if marker == "apriltag":
        tag = p.apriltag
        tag.size = 0.16
        p.apriltag = tag
    return p


def grid(nx: int = 5, ny: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """Places of the accuracy map: nx × ny over the field, 5 cm inside its edges [m]."""
    return np.linspace(-0.95, 0.95, nx), np.linspace(-0.7, 0.7, ny)


def frames(marker: str, *, nx: int = 5, ny: int = 4, repeats: int = 2, seed: int = 3):
    """The accuracy map's frames, in order: (place index j, i, truth (θ, x, y), image)."""
    p = params(marker)
    camera = V.SyntheticCamera(p, V.SyntheticCameraParams(seed=seed, exposure_samples=1))  # still: no blur
    xs, ys = grid(nx, ny)
    index = 0
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            for theta in HEADINGS:
                for _ in range(repeats):
                    image, _ = camera.render(theta=theta, x=float(x), y=float(y), index=index)
                    index += 1
                    yield j, i, (theta, float(x), float(y)), image


def accuracy(marker: str, *, nx: int = 5, ny: int = 4, repeats: int = 2, seed: int = 3) -> dict[str, Any]:
    """Per place |bias| and σ [m] (arrays ny × nx), and over all frames: the worst |bias|, the
    position σ per axis, the heading σ and bias [rad], valid frames / frames."""
    detector = V.MarkerDetector(params(marker))
    errors: dict[tuple[int, int], list[tuple[float, float, float]]] = {}
    valid = total = 0
    for j, i, (theta, x, y), image in frames(marker, nx=nx, ny=ny, repeats=repeats, seed=seed):
        d = detector.detect(image)
        total += 1
        if d.valid:
            valid += 1
            errors.setdefault((j, i), []).append(
                (d.x - x, d.y - y, math.atan2(math.sin(d.theta - theta), math.cos(d.theta - theta))))
    bias = np.full((ny, nx), np.nan)
    spread = np.full((ny, nx), np.nan)
    for (j, i), e in errors.items():
        a = np.array(e)
        bias[j, i] = float(np.hypot(*a[:, :2].mean(axis=0)))
        spread[j, i] = float(a[:, :2].std(axis=0).max())
    every = np.array([e for v in errors.values() for e in v]) if errors else np.zeros((0, 3))
    return {"marker": marker, "bias": bias, "spread": spread, "valid": valid, "frames": total,
            "worst_bias": float(np.nanmax(bias)) if errors else math.nan,
            "sigma_x": float(every[:, 0].std()) if errors else math.nan,
            "sigma_y": float(every[:, 1].std()) if errors else math.nan,
            "sigma_theta": float(every[:, 2].std()) if errors else math.nan,
            "bias_theta": float(every[:, 2].mean()) if errors else math.nan}


def _to_pixel(x: float, y: float, h: float, k: Any) -> tuple[float, float]:
    """A floor-frame point at height h → pixel of the default camera (straight down from 2.5 m, no distortion)."""
    s = k.fx / (2.5 - h)
    return k.cx + s * x, k.cy - s * y


def frame_figure(path: Path) -> dict[str, Any]:
    """One moving frame per marker kind (the paper's 0.93 m/s, with a reflection and, for led3, a
    fourth blob) with the detected pose drawn: the LEDs / the tag's outline where the detection puts
    them and the heading. Returns per marker the detection's error [m, rad] and validity."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    shown = {}
    for ax, marker in zip(axes, MARKERS):
        p = params(marker)
        k = V.intrinsics_of(p)
        synthetic = V.SyntheticCameraParams(reflection_probability=1.0, distractor_probability=float(marker == "led3"),
                                            seed=4)
        theta, x, y = 0.8, 0.25, -0.15
        image, flags = V.render_frame(p, theta=theta, x=x, y=y, omega=3.1, v=0.93, index=2, synthetic=synthetic)
        d = V.detect(image, p)
        ax.imshow(image, cmap="gray", vmin=0, vmax=255)
        c, s = math.cos(d.theta), math.sin(d.theta)

        def world(px: float, py: float) -> tuple[float, float]:
            return d.x + c * px - s * py, d.y + s * px + c * py

        if marker == "led3":
            h = p.led3.height
            for lx, ly in p.led3.leds:
                ax.add_patch(plt.Circle(_to_pixel(*world(lx, ly), h, k), 6, fill=False, color="lime", lw=1.2))
        else:
            t = p.apriltag
            h, half = t.height, 0.5 * t.size
            ct, st = math.cos(t.offset_yaw), math.sin(t.offset_yaw)
            corners = [world(t.offset_x + ct * a - st * b, t.offset_y + st * a + ct * b)
                       for a, b in ((-half, -half), (half, -half), (half, half), (-half, half), (-half, -half))]
            uv = np.array([_to_pixel(*q, h, k) for q in corners])
            ax.plot(uv[:, 0], uv[:, 1], color="lime", lw=1.2)
        u0, v0 = _to_pixel(d.x, d.y, h, k)
        u1, v1 = _to_pixel(*world(0.12, 0.0), h, k)
        ax.annotate("", xy=(u1, v1), xytext=(u0, v0), arrowprops={"arrowstyle": "->", "color": "lime"})
        # The marker enlarged (~3×) in the top-left corner, with the same drawing.
        inset = ax.inset_axes([0.0, 0.55, 0.45, 0.45])
        inset.imshow(image, cmap="gray", vmin=0, vmax=255, interpolation="nearest")
        for artist in list(ax.lines):
            inset.plot(*artist.get_data(), color="lime", lw=1.2)
        for patch in list(ax.patches):
            inset.add_patch(plt.Circle(patch.center, patch.radius, fill=False, color="lime", lw=1.2))
        inset.annotate("", xy=(u1, v1), xytext=(u0, v0), arrowprops={"arrowstyle": "->", "color": "lime"})
        inset.set_xlim(u0 - 48, u0 + 48)
        inset.set_ylim(v0 + 36, v0 - 36)
        inset.set_xticks([])
        inset.set_yticks([])
        error = math.hypot(d.x - x, d.y - y)
        shown[marker] = {"valid": bool(d.valid), "position_error": error, "theta_error": d.theta - theta}
        ax.set_title(f"{marker}: valid={bool(d.valid)}, error {1e3 * error:.2f} mm, {1e3 * (d.theta - theta):.2f} mrad\n"
                     f"({', '.join(f for f, on in flags.items() if on) or 'clean'}; moving at 0.93 m/s)", fontsize=10)
        ax.set_axis_off()
    fig.tight_layout()
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return shown


def map_figure(maps: list[dict[str, Any]], path: Path) -> None:
    """|bias| and σ per place over the field, one row per marker kind (colour scale 0 – the target)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(maps), 2, figsize=(11, 3.6 * len(maps)), squeeze=False)
    for row, m in zip(axes, maps):
        for ax, key, title in ((row[0], "bias", "position |bias|"), (row[1], "spread", "position σ (worse axis)")):
            im = ax.imshow(1e3 * m[key], origin="lower", extent=(-1.0, 1.0, -0.75, 0.75), vmin=0.0,
                           vmax=1e3 * TARGET_BIAS, cmap="viridis")
            ax.set_title(f"{m['marker']}: {title} [mm] (target ≤ {1e3 * TARGET_BIAS:.1f})", fontsize=10)
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            fig.colorbar(im, ax=ax)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def section(results: Path, *, nx: int = 5, ny: int = 4, repeats: int = 2) -> tuple[str, dict[str, Any]]:
    """Writes ``vision_frame.png`` and ``vision_accuracy_map.png`` into `results`; returns the
    report's markdown section and its figures ({"maps": [...], "frame": {...}})."""
    results.mkdir(parents=True, exist_ok=True)
    shown = frame_figure(results / "vision_frame.png")
    maps = [accuracy(m, nx=nx, ny=ny, repeats=repeats) for m in MARKERS]
    map_figure(maps, results / "vision_accuracy_map.png")
    lines = ["## The vision system: pose from rendered camera frames", "",
             f"The synthetic 640×480 camera 2.5 m above the field renders the robot's marker; the detector "
             f"(`vfo vision detect`, vfo-vision) returns the pose from the image alone. Accuracy over the "
             f"field: the robot still at {nx} × {ny} places, headings {', '.join(f'{h:g}' for h in HEADINGS)} rad, "
             f"{repeats} noise realisations each; |bias| = norm of the mean position error at a place, "
             f"σ over all valid frames (targets: |bias| ≤ {1e3 * TARGET_BIAS:.1f} mm anywhere, σ ≤ "
             f"{1e3 * TARGET_SIGMA:.1f} mm, heading σ ≤ {TARGET_THETA:g} rad).", "",
             "| marker | valid frames | worst ‖bias‖ [mm] | σ x [mm] | σ y [mm] | heading σ [rad] | heading bias [rad] |",
             "|---|---|---|---|---|---|---|"]
    for m in maps:
        lines.append(f"| {m['marker']} | {m['valid']}/{m['frames']} | {1e3 * m['worst_bias']:.3f} | "
                     f"{1e3 * m['sigma_x']:.3f} | {1e3 * m['sigma_y']:.3f} | {m['sigma_theta']:.5f} | "
                     f"{m['bias_theta']:.5f} |")
    lines += ["", "![A rendered frame per marker kind with the detected pose drawn](vision_frame.png)", "",
              "Frame above: " + "; ".join(f"{k} {'valid' if v['valid'] else 'invalid'}, position error "
                                          f"{1e3 * v['position_error']:.2f} mm" for k, v in shown.items()) + ".", "",
              "![|bias| and σ of the position per place over the field](vision_accuracy_map.png)", ""]
    return "\n".join(lines), {"maps": maps, "frame": shown}
