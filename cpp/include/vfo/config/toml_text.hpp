#pragma once
/// @file
/// Values as TOML text, for the configuration writer and the Python override path.

#include <string>

namespace vfo {

/// A string as a TOML basic string (quoted, escaped).
std::string toml_quote(const std::string& s);
/// A double as a TOML float in the shortest form that reads back to the same bits (inf, nan too).
std::string toml_float(double x);

}  // namespace vfo
