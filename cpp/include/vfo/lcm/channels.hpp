#pragma once
/// @file
/// Checks of LCM channel names before a program subscribes or publishes. lcm_subscribe() compiles
/// "^name$" with GLib's g_regex_new (lcm/lcm.c) and returns NULL on an invalid pattern; a
/// subscription that matches a channel the program publishes on would feed it its own messages.

#include <string>
#include <utility>
#include <vector>

namespace vfo {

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
