"""vfo_py.vision and the vfo vision / vfo calibrate subcommands: the C++ vision system from Python."""

from __future__ import annotations

import csv
import math

import pytest

from vfo_py import cli, config
from vfo_py import vision as vis

V = vis


def test_vision_params_are_generated_from_the_field_list_and_checked():
    p = V.VisionParams()
    assert p.marker == "led3"
    assert "leds" in V.Led3Params._fields and "side_tolerance" in V.Led3Params._fields
    assert "family" in V.AprilTagParams._fields
    assert V.MARKER_KINDS == ("led3", "apriltag")
    with pytest.raises(ValueError, match="marker"):
        V.VisionParams(marker="led4")
    with pytest.raises(ValueError, match="asymmetric"):
        V.Led3Params(leds=[(0.1, 0.0), (-0.05, 0.05), (-0.05, -0.05)])
    with pytest.raises(TypeError, match="unexpected keyword"):
        V.VisionParams(markers="led3")


def test_vision_table_round_trips_through_the_toml_file():
    c = config.loads('[vision]\nmarker = "apriltag"\nid = 12\nsize = 0.14\ntvec = [0.0, 0.1, 2.4]\n')
    assert c.vision.marker == "apriltag"
    assert c.vision.apriltag.id == 12
    assert c.vision.apriltag.size == 0.14
    assert list(c.vision.tvec) == [0.0, 0.1, 2.4]
    again = config.loads(config.dumps(c))
    assert repr(again.vision) == repr(c.vision)
    with pytest.raises(ValueError, match="vision.threshold"):
        config.loads("[vision]\nthreshold = 300.0\n")


@pytest.mark.parametrize("marker", ["led3", "apriltag"])
def test_render_then_detect_recovers_the_pose(marker):
    p = V.VisionParams(marker=marker)
    image, flags = V.render_frame(p, theta=0.7, x=0.31, y=-0.22, omega=3.1, v=0.93, index=3)
    assert image.shape == (480, 640) and image.dtype.name == "uint8"
    assert not flags["dropped"]
    d = V.detect(image, p)
    assert d.valid, d
    assert math.hypot(d.x - 0.31, d.y + 0.22) < 0.001
    assert abs(d.theta - 0.7) < 0.01
    with pytest.raises(ValueError, match="2-D"):
        V.detect(image[None], p)


def test_cli_render_and_detect_write_the_csv(tmp_path):
    frames = []
    for i, (x, y) in enumerate([(0.0, 0.0), (0.5, 0.3), (-0.7, -0.5)]):
        out = tmp_path / f"frame_{i}.png"
        assert cli.main(["vision", "render", "--theta", "1.0", "--x", str(x), "--y", str(y), "--out", str(out)]) == 0
        frames.append(out)
    blank = tmp_path / "blank.png"
    V.write_gray_image(str(blank), V.render_frame(V.VisionParams(), theta=0, x=0, y=0)[0] * 0)
    out_csv = tmp_path / "poses.csv"
    assert cli.main(["vision", "detect", *map(str, frames), str(blank), "--out", str(out_csv)]) == 0
    with out_csv.open() as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == list(vis.CSV_COLUMNS)
    assert [r["valid"] for r in rows] == ["1", "1", "1", "0"]
    assert abs(float(rows[1]["x"]) - 0.5) < 0.001 and abs(float(rows[1]["y"]) - 0.3) < 0.001
    assert 0.0 <= float(rows[0]["quality"]) < 0.001  # the fit's residual RMS [m]


def test_cli_calibrate_intrinsics_and_floor(tmp_path, capsys):
    k = V.CameraIntrinsics()
    k.fx, k.fy, k.cx, k.cy = 652.0, 650.0, 318.0, 242.0
    k.distortion = [-0.1, 0.02, 0.0, 0.0, 0.0]
    images = []
    for i in range(10):
        rvec = [0.3 * math.sin(1.3 * i), 0.3 * math.cos(0.9 * i), 0.2 * math.sin(2.1 * i)]
        tvec = [-0.12 + 0.08 * math.sin(0.7 * i), -0.075 + 0.06 * math.cos(1.1 * i), 0.5 + 0.1 * (i % 4)]
        path = tmp_path / f"board_{i}.png"
        V.write_gray_image(str(path), V.render_checkerboard(k, rvec, tvec, seed=i + 1))
        images.append(str(path))
    yaml = tmp_path / "camera.yaml"
    assert cli.main(["calibrate", "intrinsics", *images, "--out", str(yaml)]) == 0
    found = V.read_camera_info(str(yaml))
    assert abs(found.fx / k.fx - 1) < 0.005 and abs(found.fy / k.fy - 1) < 0.005
    assert abs(found.cx - k.cx) < 1.0 and abs(found.cy - k.cy) < 1.0
    # The floor pose from four points seen by the default overhead camera.
    p = V.VisionParams()
    V.write_gray_image(str(tmp_path / "unused.png"), V.render_frame(p, theta=0, x=0, y=0)[0])
    (tmp_path / "overhead.yaml").write_text(V.camera_info_yaml(V.intrinsics_of(p)))
    f = 640.0 / 2.5
    pts = [(-0.9, -0.7), (0.9, -0.7), (0.9, 0.7), (-0.9, 0.7)]
    args = ["calibrate", "floor", "--intrinsics", str(tmp_path / "overhead.yaml")]
    for x, y in pts:
        args += ["--point", str(x), str(y), str(319.5 + f * x), str(239.5 - f * y)]
    capsys.readouterr()
    assert cli.main(args) == 0
    text = capsys.readouterr().out
    tvec = config.loads("[vision]\n" + text.split("\n", 1)[1]).vision.tvec
    assert max(abs(a - b) for a, b in zip(tvec, [0.0, 0.0, 2.5])) < 1e-6
    assert cli.main(["calibrate", "floor", "--intrinsics", str(yaml), "--point", "0", "0", "1", "1"]) == 2


def test_cli_render_into_a_folder_names_the_frame_and_refuses_a_non_image_suffix(tmp_path, capsys):
    folder = tmp_path / "frames"
    assert cli.main(["vision", "render", "--index", "7", "--out", str(folder)]) == 0
    assert (folder / "frame_000007.png").is_file()
    assert cli.main(["vision", "render", "--out", str(tmp_path / "frame.jpgx")]) == 2
    err = capsys.readouterr().err
    assert "an image file" in err and "Traceback" not in err
    assert not (tmp_path / "frame.jpgx").exists()
