#pragma once
/// @file
/// The plausibility ranges of config_fields.hpp checked on values: of a file, of overrides, of a
/// parameter struct built in code (e.g. from Python) and of the station's guards.

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "vfo/config/config_fields.hpp"

namespace vfo::config_fields {

/// "[a, b]", "(a, b]", … with the bounds as TOML floats.
std::string range_text(const Range& r);

/// @throws std::invalid_argument when `x` (each element of an array) lies outside `r`. `key` is a
/// config key ("controller.k1": the message says "config key 'controller.k1': …") or, with
/// `struct_field`, a struct's field ("VfoParams.k1").
void check_range(double x, const Range& r, const std::string& key, const char* unit, bool struct_field);
void check_range(int x, const Range& r, const std::string& key, const char* unit, bool struct_field);
void check_range(const Eigen::Vector3d& x, const Range& r, const std::string& key, const char* unit,
                 bool struct_field);
void check_range(const std::vector<std::pair<double, double>>& x, const Range& r, const std::string& key,
                 const char* unit, bool struct_field);
/// A range on a field that is no number is a mistake in the field list. @throws std::invalid_argument
[[noreturn]] void range_on_non_number(const std::string& key);
template <typename T>
void check_range(const T&, const Range& r, const std::string& key, const char*, bool) {
  if (r.bounded()) range_on_non_number(key);
}

/// A visitor of visit_config() or visit(): checks every ranged field. With a struct name, the
/// fields are named "Struct.field"; without, by their config keys.
class RangeChecker {
 public:
  RangeChecker() = default;
  explicit RangeChecker(const char* struct_name) : path_(struct_name), struct_field_(true) {}
  void table(const char* path, const char*) { path_ = path; }
  template <typename T>
  void operator()(const char* key, const T& field, const char* unit, const char*, const Range& range = kNoRange) {
    if (range.bounded()) check_range(field, range, path_ + "." + key, unit, struct_field_);
  }
  template <std::size_t N>
  void kind(const char*, const std::string&, const std::array<const char*, N>&, const char*) {}
  bool variant(const std::string& current, const char* kind) const { return current == kind; }
  void preset(const char*, const GroundParams&, const char*) {}

 private:
  std::string path_;
  bool struct_field_ = false;
};

}  // namespace vfo::config_fields

namespace vfo {

/// Checks the numeric fields of one parameter struct of the field list against their ranges.
/// @throws std::invalid_argument "Struct.field: VALUE is outside the plausible range [a, b] …"
template <typename P>
void check_plausible(const P& params, const char* struct_name) {
  static_assert(config_fields::has_fields<P>::value, "check_plausible: P has no field list");
  config_fields::RangeChecker checker(struct_name);
  P copy = params;  // the walk takes mutable fields; the checker only reads them
  config_fields::visit(checker, copy);
}

}  // namespace vfo
