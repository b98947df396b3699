"""vfo-robot-sim --camera synthetic → vfo-vision → vfo-station over real LCM (UDP multicast in a
private network namespace, lcm_netns.py): the rendered camera closes the loop with the station
unchanged. Needs root for ``unshare -n``: without it this test fails, it does not skip."""

from __future__ import annotations

import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
import lcm_netns  # noqa: E402

SCRIPT = Path(__file__).parent / "vision_netns.py"


def test_rendered_camera_closes_the_loop_over_lcm(tmp_path: Path) -> None:
    result = lcm_netns.run_scenario("vision", tmp_path, timeout=120.0, script=SCRIPT)
    assert result["sim_rc"] == 0, result["sim_err"]
    assert result["vision_rc"] == 0 and result["station_rc"] == 0
    truths, poses = result["truths"], result["poses"]
    assert len(truths) >= 380  # 6 s at 64 Hz; the listener may lose a datagram on a loaded machine
    matched = [k for k in poses if k in truths]
    assert len(matched) >= 0.98 * len(truths)
    for k in matched:
        ut, th, x, y = truths[k]
        up, thp, xp, yp, valid = poses[k]
        assert up == ut, "VISION_POSE carries the exposure's utime"
        assert valid == 1, f"frame {k}"
        assert math.hypot(xp - x, yp - y) < 0.002, f"frame {k}"
        assert abs(math.remainder(thp - th, 2 * math.pi)) < 0.02, f"frame {k}"
    # The station tracks on the camera's poses: the circle's error settles to millimetres.
    late = result["late_errors"]
    assert late and max(late) < 0.03
    assert result["vision_latency"]["frames"] >= len(matched)
