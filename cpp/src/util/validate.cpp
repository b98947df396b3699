#include "vfo/util/validate.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vfo {
namespace {

[[noreturn]] void fail(const std::string& name, const char* what, double value) {
  std::ostringstream os;
  os.precision(17);
  os << name << " must be " << what << ", got " << value;
  throw std::invalid_argument(os.str());
}

}  // namespace

void require_finite(const std::string& name, double value) {
  if (!std::isfinite(value)) fail(name, "finite", value);
}

void require_positive(const std::string& name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) fail(name, "finite and > 0", value);
}

void require_non_negative(const std::string& name, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) fail(name, "finite and >= 0", value);
}

void require_in_range(const std::string& name, double value, double lower, double upper) {
  if (!(value >= lower && value <= upper)) {
    std::ostringstream what;
    what << "in [" << lower << ", " << upper << "]";
    fail(name, what.str().c_str(), value);
  }
}

}  // namespace vfo
