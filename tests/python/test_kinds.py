"""vfo_py.kinds: the names of the kinds and presets come from the core, in its order, and each is
one the config reader accepts (so a Python choice list can neither miss a kind nor offer a wrong one)."""

from __future__ import annotations

import pytest

from vfo_py import _core, compare, config, estimator_study, kinds


def test_the_names_are_the_cores() -> None:
    assert kinds.TRACKER_KINDS == tuple(_core.TRACKER_KINDS)
    assert kinds.ESTIMATOR_KINDS == tuple(_core.ESTIMATOR_KINDS)
    assert kinds.TRAJECTORY_TYPES == tuple(_core.TRAJECTORY_TYPES)
    assert kinds.GROUND_PRESETS == tuple(_core.ground_preset_names())
    # The paper's grounds are the preset table's first three (the table also has "adhesive").
    assert kinds.PAPER_GROUNDS == ("A", "B", "C") == kinds.GROUND_PRESETS[:3]
    assert kinds.TRACKER_KINDS[0] == "vfo"  # the paper's law first, the baselines after it


@pytest.mark.parametrize("key, names", [
    ("controller.kind", kinds.TRACKER_KINDS),
    ("estimator.kind", kinds.ESTIMATOR_KINDS),
    ("trajectory.type", kinds.TRAJECTORY_TYPES),
    ("ground.preset", kinds.GROUND_PRESETS),
])
def test_every_name_is_accepted_by_the_config_reader(key: str, names: tuple[str, ...]) -> None:
    for name in names:
        cfg = config.defaults()
        config.set_value(cfg, key, name)
        assert config.flat_values(config.dumps(cfg))[key] == name
    with pytest.raises(ValueError, match=key.split(".")[1]):
        config.set_value(config.defaults(), key, "no_such_kind")


def test_the_comparisons_use_every_kind() -> None:
    assert compare.TRACKERS == kinds.TRACKER_KINDS
    assert estimator_study.KINDS == kinds.ESTIMATOR_KINDS and estimator_study.GROUNDS == kinds.PAPER_GROUNDS
