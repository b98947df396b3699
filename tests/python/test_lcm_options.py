"""vfo_py.lcm_options: every LCM command (view, cmd, schedule, replay, spy) declares its LCM options
through add_lcm_arguments, with the C++ programs' names (--url, --key-file, --<role>-channel) and
the defaults of vfo::LcmConfig; the old --channel of vfo cmd / vfo schedule still works."""

from __future__ import annotations

import argparse

import pytest

from vfo_py import _core, cli, lcm_options, replay


def _sub(name: str) -> argparse.ArgumentParser:
    parser = cli.build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return action.choices[name]


def _options(parser: argparse.ArgumentParser) -> set[str]:
    return {o for a in parser._actions if a.help != argparse.SUPPRESS for o in a.option_strings}


def test_defaults_are_the_cpp_lcm_config() -> None:
    c = _core.LcmConfig()
    assert lcm_options.DEFAULT_URL == c.url
    assert lcm_options.DEFAULT_CHANNELS == {"vision": c.vision_channel, "command": c.command_channel,
                                            "status": c.status_channel, "station_command": c.station_command_channel,
                                            "wheel_state": c.wheel_state_channel}
    assert replay.DEFAULT_CHANNELS is lcm_options.DEFAULT_CHANNELS


@pytest.mark.parametrize("command, expected", [
    ("view", {"--url", "--key-file", "--status-channel", "--command-channel", "--vision-channel"}),
    ("cmd", {"--url", "--key-file", "--station-command-channel"}),
    ("schedule", {"--url", "--key-file", "--station-command-channel", "--status-channel"}),
    ("spy", {"--url"}),
])
def test_each_command_has_the_same_option_names(command: str, expected: set[str]) -> None:
    options = _options(_sub(command))
    assert expected <= options
    assert not {o for o in options if o.endswith("-channel")} - expected  # no other spelling
    assert "--channel" not in options  # the old name is hidden


def test_replay_reads_every_channel_of_a_log_and_has_no_url(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        replay.main(["--help"])
    text = capsys.readouterr().out
    assert "--key-file" in text and "--url" not in text
    for role in lcm_options.DEFAULT_CHANNELS:
        assert f"--{role.replace('_', '-')}-channel" in text


def test_the_old_channel_option_is_an_alias() -> None:
    parser = cli.build_parser()
    for args in (["cmd", "stop", "--channel", "OPS"], ["cmd", "stop", "--station-command-channel", "OPS"]):
        assert parser.parse_args(args).ch_station_command == "OPS"
    assert parser.parse_args(["cmd", "stop"]).ch_station_command == lcm_options.DEFAULT_CHANNELS["station_command"]
    parsed = parser.parse_args(["schedule", "x.toml", "--channel", "OPS"])
    assert parsed.ch_station_command == "OPS" and parsed.ch_status is None and parsed.url is None  # None: the config's


def test_an_unknown_role_is_refused() -> None:
    with pytest.raises(ValueError, match="odometry"):
        lcm_options.add_lcm_arguments(argparse.ArgumentParser(), channels=("odometry",))
