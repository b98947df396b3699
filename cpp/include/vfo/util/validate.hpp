#pragma once
/// @file
/// Construction-time parameter checks that throw std::invalid_argument naming the parameter
/// and its value. Never called per step.

#include <string>

namespace vfo {

/// @throws std::invalid_argument unless value is finite.
void require_finite(const std::string& name, double value);
/// @throws std::invalid_argument unless value is finite and > 0.
void require_positive(const std::string& name, double value);
/// @throws std::invalid_argument unless value is finite and ≥ 0.
void require_non_negative(const std::string& name, double value);
/// @throws std::invalid_argument unless lower ≤ value ≤ upper.
void require_in_range(const std::string& name, double value, double lower, double upper);

}  // namespace vfo
