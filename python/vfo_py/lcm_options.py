"""The LCM options of every ``vfo`` command that talks to, or reads the traffic of, a vfo-station
(``vfo view``, ``vfo cmd``, ``vfo schedule``, ``vfo replay``, ``vfo spy``): one default URL, one
table of channel names and one way to declare ``--url``, ``--key-file`` and ``--<role>-channel``,
with the names of the C++ programs (``cpp/apps/lcm_cli.hpp``). Defaults come from the C++
``vfo::LcmConfig``."""

from __future__ import annotations

import argparse
from typing import Any, Mapping, Sequence

from vfo_py import _core

__all__ = ["DEFAULT_URL", "DEFAULT_CHANNELS", "add_lcm_arguments", "channels_from"]

#: The URL of the C++ defaults (``vfo::LcmConfig``): multicast with ttl=0, never leaves the host.
DEFAULT_URL: str = _core.LcmConfig().url

#: Channel names by role (``vision``, ``command``, ``status``, ``station_command``, ``wheel_state``):
#: the ``<role>_channel`` fields of the C++ defaults, ``vfo::LcmConfig``.
DEFAULT_CHANNELS: dict[str, str] = {
    name[: -len("_channel")]: getattr(_core.LcmConfig(), name)
    for name in _core.LcmConfig._fields
    if name.endswith("_channel")
}

_ROLE_TEXT = {"vision": "vision frames", "command": "wheel commands", "status": "station status",
              "station_command": "operator commands", "wheel_state": "wheel states"}


def add_lcm_arguments(parser: argparse.ArgumentParser, *, channels: Sequence[str] = (), from_config: bool = False,
                      url: bool = True, key_file: str | None = "authenticated LCM: only messages sealed with this key",
                      aliases: Mapping[str, str] | None = None) -> None:
    """Declares ``--url`` (unless ``url`` is False: a command that reads a log), ``--key-file``
    (unless ``key_file`` is None; its value is the help text) and ``--<role>-channel`` for each
    role of ``channels`` (dest ``ch_<role>``; read them back with :func:`channels_from`).

    Args:
        from_config: the defaults are None, meaning "the config's ``[lcm]`` value" (for commands
            that read a config); otherwise :data:`DEFAULT_URL` and :data:`DEFAULT_CHANNELS`.
        aliases: an older option name → role, accepted and hidden from ``--help``
            (``{"--channel": "station_command"}``).
    Raises:
        ValueError: a role not in :data:`DEFAULT_CHANNELS`.
    """
    unknown = [r for r in [*channels, *(aliases or {}).values()] if r not in DEFAULT_CHANNELS]
    if unknown:
        raise ValueError(f"unknown LCM channel role(s) {unknown} (expected some of {list(DEFAULT_CHANNELS)})")

    def default_text(key: str, builtin: str) -> str:
        return f"default: the config's [lcm] {key}, else {builtin}" if from_config else f"default {builtin}"

    if url:
        parser.add_argument("--url", default=None if from_config else DEFAULT_URL, metavar="URL",
                            help=f"LCM URL ({default_text('url', DEFAULT_URL)})")
    for role in channels:
        default = DEFAULT_CHANNELS[role]
        parser.add_argument(f"--{role.replace('_', '-')}-channel", dest=f"ch_{role}", metavar="CHANNEL",
                            default=None if from_config else default,
                            help=f"channel of the {_ROLE_TEXT[role]} ({default_text(role + '_channel', default)})")
    for option, role in (aliases or {}).items():
        parser.add_argument(option, dest=f"ch_{role}", default=argparse.SUPPRESS, help=argparse.SUPPRESS)
    if key_file is not None:
        parser.add_argument("--key-file", default=None, metavar="FILE", help=key_file)


def channels_from(args: argparse.Namespace, roles: Sequence[str]) -> dict[str, Any]:
    """The ``--<role>-channel`` values of parsed options: role → channel (None: the config's)."""
    return {role: getattr(args, f"ch_{role}") for role in roles}
