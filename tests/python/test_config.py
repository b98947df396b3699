"""TOML configuration: the Python (tomllib) and C++ (toml++) readers agree and reject bad input."""

from __future__ import annotations

from pathlib import Path

import pytest

import vfo_py
from vfo_py import config

PAPER_TOML = Path(__file__).resolve().parents[2] / "configs" / "paper.toml"


def test_paper_toml_equals_builtin_defaults_in_both_readers():
    from_python = config.load(PAPER_TOML)
    from_cpp = vfo_py._core.load_experiment_config_file(str(PAPER_TOML))
    defaults = config.paper()
    assert repr(from_python) == repr(defaults)
    assert repr(from_cpp) == repr(defaults)
    assert from_python.experiment.loop.controller.k1 == 2.0
    assert from_python.experiment.loop.estimator.delta_omega == 0.45
    assert from_python.experiment.schedule.compensation_on == [(20.0, 40.0), (60.0, 80.0)]


def test_every_key_round_trips_through_dumps_in_both_readers():
    text = """
[experiment]
seed = 7
compensation_on = [[1.0, 2.5]]
initial_offset = [0.1, -0.02, 0.03]
[trajectory]
type = "lemniscate"
size = 0.8
backward = true
[controller]
k1 = 3.5
[loop]
use_filtered_pose = true
[estimator]
delta_y = 0.7
[filter.theta]
sigma_y = 0.01
[robot]
mass = 0.4
[wheels]
omega_max = 60
[ground]
preset = "C"
mu = 0.5
[sensor]
latency_frames = 2
drop_probability = 0.05
[lcm]
vision_channel = "CAM"
"""
    a = config.loads(text)
    b = vfo_py._core.parse_experiment_config(text)
    assert repr(a) == repr(b)
    assert a.experiment.sensor.seed == 7
    assert a.experiment.ground.name == "C+overrides"
    dumped = config.dumps(a)
    assert repr(config.loads(dumped)) == repr(a)
    assert repr(vfo_py._core.parse_experiment_config(dumped)) == repr(a)


@pytest.mark.parametrize(
    "text, key",
    [
        ("[controller]\nk3 = 1.0\n", "controller.k3"),
        ("[controler]\nk1 = 1.0\n", "controler"),
        ("[controller]\nk1 = 'fast'\n", "controller.k1"),
        ("[loop]\nuse_filtered_pose = 1\n", "loop.use_filtered_pose"),
        ("[trajectory]\ntype = 'spiral'\n", "trajectory.type"),
        ("[trajectory]\ntype = 'line'\nradius = 0.3\n", "trajectory.radius"),
        ("[ground]\npreset = 'Z'\n", "ground.preset"),
        ("[sensor]\nlatency_frames = 1.5\n", "sensor.latency_frames"),
        ("[experiment]\ncompensation_on = [1.0, 2.0]\n", "experiment.compensation_on"),
        ("[filter.speed]\nsigma_y = 0.1\n", "filter.speed"),
        ("experiment = 1\n", "experiment"),
        ("trajectory = 1\n", "trajectory"),
        ("ground = 1\n", "ground"),
        ("[ground]\npreset = 1\n", "ground.preset"),
        ("[sensor]\nlatency_frames = 3000000000\n", "sensor.latency_frames"),
        ("[ground]\nfield_seed = -1\n", "ground.field_seed"),
    ],
)
def test_bad_keys_are_named_by_both_readers(text, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        config.loads(text)
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        vfo_py._core.parse_experiment_config(text)


@pytest.mark.parametrize(
    "text, parameter",
    [
        ("[controller]\nk1 = -2.0\n", "k1"),
        ("[estimator]\ndelta_x = 1.4\n", "delta_x"),
        ("[robot]\nmass = 0.0\n", "mass"),
        ("[sensor]\nrate = -64.0\n", "rate"),
        ("[experiment]\nduration = 0.0\n", "duration"),
    ],
)
def test_bad_values_are_rejected_naming_the_parameter(text, parameter):
    with pytest.raises(ValueError, match=parameter):
        config.loads(text)
    with pytest.raises(ValueError, match=parameter):
        vfo_py._core.parse_experiment_config(text)


def test_syntax_error_is_a_value_error():
    with pytest.raises(ValueError, match="TOML"):
        config.loads("[controller\nk1 = 2")
    with pytest.raises(ValueError, match="TOML"):
        vfo_py._core.parse_experiment_config("[controller\nk1 = 2")


def test_hand_built_ground_round_trips():
    c = config.paper()
    ground = vfo_py.GroundParams(mu=0.7, creep_lateral=0.2)
    c.experiment.ground = ground
    again = config.loads(config.dumps(c))
    assert again.experiment.ground.mu == 0.7
    assert again.experiment.ground.creep_lateral == 0.2
    assert again.experiment.ground.mu_variation == ground.mu_variation


def test_set_value_overrides_by_key():
    c = config.paper()
    config.set_value(c, "controller.k1", 4.0)
    config.set_value(c, "ground.preset", "B")
    assert c.experiment.loop.controller.k1 == 4.0
    assert c.experiment.ground.name == "B"
    with pytest.raises(ValueError, match="controller.nope"):
        config.set_value(c, "controller.nope", 1.0)
