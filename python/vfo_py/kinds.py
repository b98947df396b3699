"""The names the core defines, in the core's order: the one place Python reads them from.

Every list of kinds or presets in ``vfo_py`` (the CLI's choices, ``vfo compare``'s trackers, the
estimator study's kinds, the paper's grounds) comes from here, and here from the compiled core
(the C++ tables the config reader checks against), never from string tuples in Python.
"""

from __future__ import annotations

from vfo_py import _core

__all__ = ["TRACKER_KINDS", "ESTIMATOR_KINDS", "TRAJECTORY_TYPES", "GROUND_PRESETS", "PAPER_GROUNDS"]

#: ``[controller] kind``: the paper's law first, then the baseline trackers.
TRACKER_KINDS: tuple[str, ...] = tuple(_core.TRACKER_KINDS)
#: ``[estimator] kind``: the paper's δ scheme (29)–(33) and the skid-slip observer.
ESTIMATOR_KINDS: tuple[str, ...] = tuple(_core.ESTIMATOR_KINDS)
#: ``[trajectory] type``.
TRAJECTORY_TYPES: tuple[str, ...] = tuple(_core.TRAJECTORY_TYPES)
#: ``[ground] preset`` names, in the preset table's order.
GROUND_PRESETS: tuple[str, ...] = tuple(_core.ground_preset_names())
#: The paper's grounds (section 4.3): A smooth teflon-like, B porous veneered, C smooth varnished.
PAPER_GROUNDS: tuple[str, ...] = tuple(_core.PAPER_GROUNDS)
