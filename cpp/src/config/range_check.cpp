#include "vfo/config/range_check.hpp"

#include <stdexcept>

#include "vfo/config/experiment_config.hpp"

namespace vfo::config_fields {
namespace {

[[noreturn]] void out_of_range(const std::string& value, const Range& r, const std::string& key,
                               const char* unit, bool struct_field) {
  std::string what = value + " is outside the plausible range " + range_text(r);
  if (std::string(unit) != "-") what += std::string(" ") + unit;
  what += std::string(" (") + r.why + ")";
  if (struct_field) throw std::invalid_argument(key + ": " + what);
  throw std::invalid_argument("config key '" + key + "': " + what);
}

}  // namespace

std::string range_text(const Range& r) {
  return (r.min_open ? "(" : "[") + toml_float(r.min) + ", " + toml_float(r.max) + (r.max_open ? ")" : "]");
}

void check_range(double x, const Range& r, const std::string& key, const char* unit, bool struct_field) {
  if (!r.contains(x)) out_of_range(toml_float(x), r, key, unit, struct_field);
}
void check_range(int x, const Range& r, const std::string& key, const char* unit, bool struct_field) {
  if (!r.contains(x)) out_of_range(std::to_string(x), r, key, unit, struct_field);
}
void check_range(const Eigen::Vector3d& x, const Range& r, const std::string& key, const char* unit,
                 bool struct_field) {
  for (Eigen::Index i = 0; i < 3; ++i) {
    check_range(x[i], r, key + "[" + std::to_string(i) + "]", unit, struct_field);
  }
}
void check_range(const std::vector<std::pair<double, double>>& x, const Range& r, const std::string& key,
                 const char* unit, bool struct_field) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    check_range(x[i].first, r, key + "[" + std::to_string(i) + "][0]", unit, struct_field);
    check_range(x[i].second, r, key + "[" + std::to_string(i) + "][1]", unit, struct_field);
  }
}
void range_on_non_number(const std::string& key) {
  throw std::invalid_argument("config key '" + key + "': a range on a field that is not a number (config_fields.hpp)");
}

}  // namespace vfo::config_fields
