#include "toml_values.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "vfo/config/toml_text.hpp"

namespace vfo {

std::string toml_float(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string out(buf, r.ptr);
  if (out.find_first_of(".eni") == std::string::npos) out += ".0";
  return out;
}

std::string toml_quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(c));
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace toml_io {
namespace {

bool is_number(const toml::node& n) { return n.is_floating_point() || n.is_integer(); }

}  // namespace

void bad_key(const std::string& key, const std::string& what) {
  throw std::invalid_argument("config key '" + key + "': " + what);
}

std::string format_value(double x) { return toml_float(x); }
std::string format_value(int x) { return std::to_string(x); }
std::string format_value(std::uint64_t x) { return std::to_string(x); }
std::string format_value(bool x) { return x ? "true" : "false"; }
std::string format_value(const std::string& x) { return toml_quote(x); }
std::string format_value(const Eigen::Vector3d& x) {
  return "[" + toml_float(x[0]) + ", " + toml_float(x[1]) + ", " + toml_float(x[2]) + "]";
}
std::string format_value(const std::vector<std::pair<double, double>>& x) {
  std::string out = "[";
  for (std::size_t i = 0; i < x.size(); ++i) {
    out += (i ? ", [" : "[") + toml_float(x[i].first) + ", " + toml_float(x[i].second) + "]";
  }
  return out + "]";
}

const char* type_name(double) { return "float"; }
const char* type_name(int) { return "integer"; }
const char* type_name(std::uint64_t) { return "integer"; }
const char* type_name(bool) { return "boolean"; }
const char* type_name(const std::string&) { return "string"; }
const char* type_name(const Eigen::Vector3d&) { return "array of 3 floats"; }
const char* type_name(const std::vector<std::pair<double, double>>&) {
  return "array of [start, end]";
}

void read_value(const toml::node& n, double& out, const std::string& key) {
  if (!(n.is_floating_point() || n.is_integer())) bad_key(key, "expected a number");
  out = *n.value<double>();
}
void read_value(const toml::node& n, int& out, const std::string& key) {
  if (!n.is_integer()) bad_key(key, "expected an integer");
  const std::int64_t v = *n.value<std::int64_t>();
  if (v < -1000000000 || v > 1000000000) bad_key(key, "integer out of range");
  out = static_cast<int>(v);
}
void read_value(const toml::node& n, std::uint64_t& out, const std::string& key) {
  if (!n.is_integer() || *n.value<std::int64_t>() < 0) bad_key(key, "expected a non-negative integer");
  out = static_cast<std::uint64_t>(*n.value<std::int64_t>());
}
void read_value(const toml::node& n, bool& out, const std::string& key) {
  if (!n.is_boolean()) bad_key(key, "expected true or false");
  out = *n.value<bool>();
}
void read_value(const toml::node& n, std::string& out, const std::string& key) {
  if (!n.is_string()) bad_key(key, "expected a string");
  out = *n.value<std::string>();
}

void read_value(const toml::node& n, Eigen::Vector3d& out, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) bad_key(key, "expected an array of 3 numbers");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!is_number((*a)[i])) bad_key(key, "expected an array of 3 numbers");
    v[static_cast<Eigen::Index>(i)] = *(*a)[i].value<double>();
  }
  out = v;
}
void read_value(const toml::node& n, std::vector<std::pair<double, double>>& out,
                const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a) bad_key(key, "expected an array of [start, end] pairs");
  std::vector<std::pair<double, double>> v;
  for (const toml::node& item : *a) {
    const toml::array* pair = item.as_array();
    if (!pair || pair->size() != 2 || !is_number((*pair)[0]) || !is_number((*pair)[1])) {
      bad_key(key, "expected an array of [start, end] pairs");
    }
    v.emplace_back(*(*pair)[0].value<double>(), *(*pair)[1].value<double>());
  }
  out = std::move(v);
}

}  // namespace toml_io
}  // namespace vfo
