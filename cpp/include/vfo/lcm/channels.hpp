#pragma once
/// @file
/// Checks of LCM channel names before a program subscribes or publishes. lcm_subscribe() compiles
/// "^name$" with GLib's g_regex_new (lcm/lcm.c) and returns NULL on an invalid pattern; a
/// subscription that matches a channel the program publishes on would feed it its own messages.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vfo {

/// The vision channel's frame period, the paper's 64 Hz camera, in whole microseconds: a binary
/// fraction of a second, so that the station's t = (utime − base) / 1e6 is k T bit for bit.
inline constexpr std::int64_t kFramePeriodUs = 15625;  ///< [us]
inline constexpr double kFramePeriod = static_cast<double>(kFramePeriodUs) / 1e6;  ///< [s]

/// A channel and the option that names it ("vision_channel").
using NamedChannel = std::pair<std::string, std::string>;

/// @throws std::invalid_argument naming the option: an empty name or one longer than LCM's 63
///         characters, a subscription that is not a valid regular expression (as LCM compiles
///         it), or a published channel matched by a subscription (the program would hear itself).
void validate_channels(const std::vector<NamedChannel>& subscribed,
                       const std::vector<NamedChannel>& published);

/// @throws std::invalid_argument unless a file can be created or overwritten at `path`: an
///         existing directory, a missing or read-only parent directory (checked before the run,
///         not after it).
void require_writable_file(const std::string& option, const std::string& path);

}  // namespace vfo
