#pragma once
// TOML values of the configuration file: one field's value as TOML text, its type's name, and
// reading it from a parsed node (toml++). Private to the config library (toml++ is not public).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <toml++/toml.h>

namespace vfo::toml_io {

/// @throws std::invalid_argument "config key 'KEY': WHAT".
[[noreturn]] void bad_key(const std::string& key, const std::string& what);

std::string format_value(double x);
std::string format_value(int x);
std::string format_value(std::uint64_t x);
std::string format_value(bool x);
std::string format_value(const std::string& x);
std::string format_value(const Eigen::Vector3d& x);
std::string format_value(const std::vector<std::pair<double, double>>& x);

const char* type_name(double);
const char* type_name(int);
const char* type_name(std::uint64_t);
const char* type_name(bool);
const char* type_name(const std::string&);
const char* type_name(const Eigen::Vector3d&);
const char* type_name(const std::vector<std::pair<double, double>>&);

/// Reads `n` into `out`. @throws std::invalid_argument naming `key` for a value of the wrong type.
void read_value(const toml::node& n, double& out, const std::string& key);
void read_value(const toml::node& n, int& out, const std::string& key);
void read_value(const toml::node& n, std::uint64_t& out, const std::string& key);
void read_value(const toml::node& n, bool& out, const std::string& key);
void read_value(const toml::node& n, std::string& out, const std::string& key);
void read_value(const toml::node& n, Eigen::Vector3d& out, const std::string& key);
void read_value(const toml::node& n, std::vector<std::pair<double, double>>& out, const std::string& key);

}  // namespace vfo::toml_io
