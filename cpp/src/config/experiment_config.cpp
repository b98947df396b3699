#include "vfo/config/experiment_config.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <toml++/toml.h>

#include "vfo/config/config_fields.hpp"
#include "vfo/config/range_check.hpp"
#include "vfo/control/vfo_controller.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

using config_fields::Range;
using config_fields::RangeChecker;
using config_fields::check_range;
using config_fields::range_text;

[[noreturn]] void bad_key(const std::string& key, const std::string& what) {
  throw std::invalid_argument("config key '" + key + "': " + what);
}

std::string join_choices(const std::vector<std::string>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  }
  return out;
}

// ------------------------------------------------------------------------------ TOML values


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
bool is_number(const toml::node& n) { return n.is_floating_point() || n.is_integer(); }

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

// The base preset of a ground name ("C+overrides" -> "C"); "" for a ground built by hand.
std::string preset_base(const std::string& name) {
  const std::string base = name.substr(0, name.find('+'));
  for (const std::string& p : ground_preset_names()) {
    if (p == base) return base;
  }
  return "";
}

// ------------------------------------------------------------------------------ the visitors

// Reads the keys present in a parsed TOML document into the fields, leaving absent ones as they
// are, and records which keys exist in the format so that finish() can name any other key.
class Reader {
 public:
  explicit Reader(const toml::table& root) : root_(root) {}

  void table(const char* path, const char*) {
    path_ = path;
    current_ = &root_;
    std::string prefix;
    for (std::string_view rest = path; !rest.empty();) {
      const auto dot = rest.find('.');
      const std::string part(rest.substr(0, dot));
      rest = dot == std::string_view::npos ? std::string_view{} : rest.substr(dot + 1);
      prefix += (prefix.empty() ? "" : ".") + part;
      known_tables_.insert(prefix);
      if (current_ == nullptr) continue;
      const toml::node* n = current_->get(part);
      if (n != nullptr && !n->is_table()) bad_key(prefix, "expected a table");
      current_ = n != nullptr ? n->as_table() : nullptr;
    }
  }

  // The ranges are checked by validate() once the whole text is read, after the components' own
  // checks (whose messages name the struct field).
  template <typename T>
  void operator()(const char* key, T& field, const char*, const char*,
                  const Range& = config_fields::kNoRange) {
    if (const toml::node* n = find(key)) read_value(*n, field, path_ + "." + key);
  }

  template <std::size_t N>
  void kind(const char* key, std::string& field, const std::array<const char*, N>& choices,
            const char*) {
    const toml::node* n = find(key);
    if (n == nullptr) return;
    std::string value;
    read_value(*n, value, path_ + "." + key);
    for (const char* c : choices) {
      if (value == c) {
        field = value;
        return;
      }
    }
    bad_key(path_ + "." + key, "unknown value '" + value + "' (expected " +
                                   join_choices({choices.begin(), choices.end()}) + ")");
  }

  bool variant(const std::string& current, const char* kind) const { return current == kind; }

  void preset(const char* key, GroundParams& ground, const char*) {
    ground_base_ = preset_base(ground.name);
    const toml::node* n = find(key);
    if (n == nullptr) return;
    std::string name;
    read_value(*n, name, path_ + "." + key);
    try {
      ground = ground_preset(name);
    } catch (const std::invalid_argument& e) {
      bad_key(path_ + "." + key, e.what());
    }
    ground_base_ = name;
  }

  bool was_set(const std::string& key) const { return set_.count(key) != 0; }
  const std::string& ground_base() const { return ground_base_; }

  /// @throws std::invalid_argument naming the first key of the document that no field has.
  void finish() const { check_known(root_, ""); }

 private:
  const toml::node* find(const char* key) {
    const std::string full = path_ + "." + key;
    known_keys_.insert(full);
    const toml::node* n = current_ != nullptr ? current_->get(key) : nullptr;
    if (n != nullptr) set_.insert(full);
    return n;
  }

  void check_known(const toml::table& t, const std::string& prefix) const {
    for (auto&& [k, node] : t) {
      const std::string path = (prefix.empty() ? "" : prefix + ".") + std::string(k.str());
      if (known_tables_.count(path) && node.is_table()) {
        check_known(*node.as_table(), path);
      } else if (!known_keys_.count(path)) {
        bad_key(path, "unknown key");
      }
    }
  }

  const toml::table& root_;
  const toml::table* current_ = nullptr;
  std::string path_;
  std::string ground_base_;
  std::set<std::string> known_tables_, known_keys_, set_;
};

// Writes the configuration as TOML with a comment per key.
class Writer {
 public:
  void table(const char* path, const char* meaning) {
    os_ << "\n# " << meaning << "\n[" << path << "]\n";
  }
  template <typename T>
  void operator()(const char* key, const T& field, const char* unit, const char* meaning,
                  const Range& = config_fields::kNoRange) {
    line(key, format_value(field), unit, meaning);
  }
  template <std::size_t N>
  void kind(const char* key, const std::string& field, const std::array<const char*, N>&,
            const char* meaning) {
    line(key, toml_quote(field), "-", meaning);
  }
  bool variant(const std::string& current, const char* kind) const { return current == kind; }
  void preset(const char* key, const GroundParams& ground, const char* meaning) {
    // A ground built by hand is written as preset A with every field given explicitly.
    const std::string base = preset_base(ground.name);
    line(key, toml_quote(base.empty() ? "A" : base), "-", meaning);
  }
  std::string str() const { return os_.str(); }

 private:
  void line(const char* key, const std::string& value, const char* unit, const char* meaning) {
    std::string assignment = std::string(key) + " = " + value;
    if (assignment.size() < 34) assignment.resize(34, ' ');
    os_ << assignment << "  # ";
    if (std::string(unit) != "-") os_ << "[" << unit << "] ";
    os_ << meaning << "\n";
  }
  std::ostringstream os_;
};

// Lists every key with its default; walks every trajectory type.
class Lister {
 public:
  void table(const char* path, const char*) {
    path_ = path;
    applies_to_.clear();
  }
  template <typename T>
  void operator()(const char* key, const T& field, const char* unit, const char* meaning,
                  const Range& range = config_fields::kNoRange) {
    keys.push_back({path_ + "." + key, type_name(field), format_value(field), unit, meaning, applies_to_,
                    range.bounded() ? range_text(range) : "", range.bounded() ? range.why : ""});
  }
  template <std::size_t N>
  void kind(const char* key, const std::string& field, const std::array<const char*, N>&,
            const char* meaning) {
    keys.push_back({path_ + "." + key, "string", toml_quote(field), "-", meaning, "", "", ""});
    selector_ = key;
  }
  bool variant(const std::string&, const char* kind) {
    applies_to_ = selector_ + " = " + kind;
    return true;
  }
  void preset(const char* key, const GroundParams& ground, const char* meaning) {
    keys.push_back({path_ + "." + key, "string", toml_quote(ground.name), "-", meaning, "", "", ""});
    applies_to_ = "default: the preset's value";
  }
  std::vector<ConfigKey> keys;

 private:
  std::string path_;
  std::string applies_to_;
  std::string selector_;
};

// The values of a ground's configurable fields, in key order (for comparisons).
struct GroundValues {
  std::vector<std::string> values;
  template <typename T>
  void operator()(const char*, const T& field, const char*, const char*,
                  const Range& = config_fields::kNoRange) {
    values.push_back(format_value(field));
  }
};

std::vector<std::string> ground_values(GroundParams g) {
  GroundValues collector;
  config_fields::visit(collector, g);
  return collector.values;
}

// The deepest table/array nesting a configuration may have. Ours is 2 deep; toml++ builds
// nested tables from dotted keys and headers without a limit and frees them recursively, so a
// text nested thousands deep (a fuzzer's, issue 12) would overflow the stack: rejected first.
constexpr int kMaxTomlNesting = 64;

// An upper bound on the nesting depth of a TOML text without parsing it: open brackets/braces
// of values plus the dots of the keys in scope (table header and dotted keys at each level),
// outside strings and comments. Stops counting as soon as the bound exceeds `limit`.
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

}  // namespace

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

ExperimentConfig default_experiment_config() { return ExperimentConfig{}; }

ExperimentConfig paper_experiment_config() {
  ExperimentConfig c;
  c.experiment.loop.estimator_kind = "paper";
  c.experiment.loop.predict_half_step = false;
  return c;
}

void apply_overrides(ExperimentConfig& config, const std::string& toml_text) {
  const toml::table root = parse_toml(toml_text);
  ExperimentConfig c = config;
  WheelParams& wheels = c.experiment.loop.wheels;
  const Mtv3Params& robot = c.experiment.robot;
  const bool follow_radius = wheels.wheel_radius == robot.wheel_radius;
  const bool follow_track = wheels.track_width == robot.track_width;
  // The loop's vision latency follows the camera's ([sensor] latency_frames / rate) likewise.
  const auto sensor_latency = [](const VisionSensorParams& s) { return s.latency_frames / s.rate; };
  const bool follow_latency = c.experiment.loop.vision_latency == sensor_latency(c.experiment.sensor);

  Reader reader(root);
  config_fields::visit_config(reader, c);
  reader.finish();

  // The controller's wheel model is the robot's unless [wheels] says otherwise.
  if (follow_radius && !reader.was_set("wheels.wheel_radius")) wheels.wheel_radius = robot.wheel_radius;
  if (follow_track && !reader.was_set("wheels.track_width")) wheels.track_width = robot.track_width;
  if (follow_latency && !reader.was_set("loop.vision_latency")) {
    c.experiment.loop.vision_latency = sensor_latency(c.experiment.sensor);
  }
  // Named after the preset unless a field really differs from it.
  GroundParams& ground = c.experiment.ground;
  if (!reader.ground_base().empty()) {
    const bool same = ground_values(ground) == ground_values(ground_preset(reader.ground_base()));
    ground.name = same ? reader.ground_base() : reader.ground_base() + "+overrides";
  }
  c.experiment.sensor.seed = c.seed;
  validate(c);
  config = std::move(c);
}

ExperimentConfig parse_experiment_config(const std::string& toml_text) {
  ExperimentConfig config = default_experiment_config();
  apply_overrides(config, toml_text);
  return config;
}

std::string to_toml(const ExperimentConfig& config) {
  Writer writer;
  ExperimentConfig c = config;  // the walk takes mutable fields; the writer only reads them
  config_fields::visit_config(writer, c);
  return "# vfo experiment configuration: every key, with its unit and meaning (configs/README.md)\n" +
         writer.str();
}

std::vector<ConfigKey> config_keys() {
  Lister lister;
  ExperimentConfig c = default_experiment_config();
  config_fields::visit_config(lister, c);
  return lister.keys;
}

std::string config_keys_markdown() {
  const auto escape = [](const std::string& text) {
    std::string out;
    for (const char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
  };
  std::ostringstream os;
  os << "# Configuration keys\n\n"
        "<!-- Generated by `vfo config keys --markdown` from cpp/src/config/config_fields.hpp; "
        "do not edit. -->\n\n"
        "One TOML file describes a whole experiment or station run (`configs/paper.toml` holds the "
        "paper's values). Every key is optional and defaults to the value below; an unknown key "
        "or a value of the wrong type is rejected with an error naming the key, and a value out "
        "of range by the component that uses it. `vfo run --set KEY=VALUE` and "
        "`vfo_py.experiment.run(overrides={KEY: VALUE})` take the same keys. The `[trajectory]` "
        "keys depend on `type`; the `[ground]` defaults are those of the preset (A below).\n\n"
        "Every numeric key but the seeds also has a plausibility range (for an array: each "
        "element), wide enough for every preset and sensible robot, narrow enough to catch a typo "
        "or a unit mistake that the component's own check (> 0, finite) would let through "
        "(`k1 = 1e308`, `rate = 1e9`, `watchdog_timeout = 1e9`); a value outside it is rejected "
        "with an error naming the key, the value and the range.\n\n"
        "| key | type | default | unit | range | meaning | why this range |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const ConfigKey& k : config_keys()) {
    std::string meaning = k.meaning;
    if (!k.applies_to.empty()) meaning += " (" + k.applies_to + ")";
    os << "| `" << k.key << "` | " << k.type << " | `" << k.default_value << "` | " << escape(k.unit)
       << " | " << (k.range.empty() ? "" : "`" + k.range + "`") << " | " << escape(meaning) << " | "
       << escape(k.range_why) << " |\n";
  }
  return os.str();
}

ExperimentConfig load_experiment_config_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read config file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return parse_experiment_config(text.str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

void validate(const StationGuardParams& p) { check_plausible(p, "StationGuardParams"); }


void validate(const ExperimentConfig& config) {
  const ExperimentParams& p = config.experiment;
  make_trajectory(config.trajectory);
  TrackingLoop(make_trajectory(config.trajectory), p.loop);
  Mtv3Plant(p.robot, p.ground);
  VisionSensor{p.sensor};
  require_positive("LcmConfig.watchdog_timeout", config.lcm.watchdog_timeout);
  validate(config.station);
  vision::validate(config.vision);
  validate_schedule(p.schedule);
  RangeChecker checker;
  ExperimentConfig c = config;  // the walk takes mutable fields; the checker only reads them
  config_fields::visit_config(checker, c);
}

}  // namespace vfo
