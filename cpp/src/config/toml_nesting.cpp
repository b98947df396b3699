#include "toml_nesting.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace vfo::toml_io {

int toml_nesting_bound(const std::string& text, int limit) {
  struct Level {
    char bracket;
    int dots_before;  // key dots in scope when the level opened
  };
  std::vector<Level> stack;
  int header_dots = 0;  // dots of the current [table] header
  int key_dots = 0;     // dots of the key being read at the current level
  bool in_key = true;   // reading a key (line start, after '{' or ',' in an inline table)
  bool in_header = false;
  int deepest = 0;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '#') {
      while (i + 1 < n && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const bool triple = i + 2 < n && text[i + 1] == c && text[i + 2] == c;
      i += triple ? 3 : 1;
      for (; i < n; ++i) {
        if (c == '"' && text[i] == '\\') {
          ++i;
        } else if (text[i] == c && (!triple || (i + 2 < n && text[i + 1] == c && text[i + 2] == c))) {
          if (triple) i += 2;
          break;
        } else if (!triple && text[i] == '\n') {
          break;  // unterminated: the parser reports it
        }
      }
      continue;
    }
    const int outer = stack.empty() ? header_dots : stack.back().dots_before;
    if (c == '\n' && stack.empty()) {
      in_key = true;
      in_header = false;
      key_dots = 0;
    } else if (in_key || in_header) {
      if (c == '.') {
        ++key_dots;
        if (in_header) ++header_dots;
      } else if (c == '=' && !in_header) {
        in_key = false;
      } else if (c == '[' && stack.empty() && !in_header) {
        in_header = true;
        in_key = false;
        header_dots = 0;
        key_dots = 0;
      } else if (c == '}' && !stack.empty()) {
        stack.pop_back();
        in_key = false;
      }
    } else if (c == '[' || c == '{') {
      stack.push_back({c, outer + key_dots});
      in_key = c == '{';
      key_dots = 0;
    } else if ((c == ']' || c == '}') && !stack.empty()) {
      stack.pop_back();
    } else if (c == ',' && !stack.empty() && stack.back().bracket == '{') {
      in_key = true;
      key_dots = 0;
    }
    const int depth = static_cast<int>(stack.size()) + outer + key_dots + 1;
    if (depth > deepest) deepest = depth;
    if (deepest > limit) return deepest;
  }
  return deepest;
}

toml::table parse_toml(const std::string& text) {
  if (toml_nesting_bound(text, kMaxTomlNesting) > kMaxTomlNesting) {
    throw std::invalid_argument("TOML nesting deeper than " + std::to_string(kMaxTomlNesting) +
                                " levels (kMaxTomlNesting): not a vfo configuration");
  }
  try {
    return toml::parse(text);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "TOML parse error at line " << e.source().begin.line << ": " << e.description();
    throw std::invalid_argument(os.str());
  }
}

}  // namespace vfo::toml_io
