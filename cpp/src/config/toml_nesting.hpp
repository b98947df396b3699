#pragma once
// The pre-lexer that bounds a TOML text's nesting before toml++ parses it, and the parse itself.

#include <string>

#include <toml++/toml.h>

namespace vfo::toml_io {

/// The deepest table/array nesting a configuration may have. Ours is 2 deep; toml++ builds
/// nested tables from dotted keys and headers without a limit and frees them recursively, so a
/// text nested thousands deep would overflow the stack: it is rejected before parsing.
constexpr int kMaxTomlNesting = 64;

/// An upper bound on the nesting depth of a TOML text without parsing it: open brackets/braces
/// of values plus the dots of the keys in scope (table header and dotted keys at each level),
/// outside strings and comments. Stops counting as soon as the bound exceeds `limit`.
int toml_nesting_bound(const std::string& text, int limit);

/// Parses a configuration text. @throws std::invalid_argument on nesting beyond kMaxTomlNesting
/// or a syntax error (with its line).
toml::table parse_toml(const std::string& text);

}  // namespace vfo::toml_io
