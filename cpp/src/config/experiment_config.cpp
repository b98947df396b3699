#include "vfo/config/experiment_config.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <toml++/toml.h>

#include "toml_nesting.hpp"
#include "toml_values.hpp"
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

using toml_io::bad_key;
using toml_io::format_value;
using toml_io::parse_toml;
using toml_io::read_value;
using toml_io::type_name;

std::string join_choices(const std::vector<std::string>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  }
  return out;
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

  // A key of another trajectory or tracker kind is named with the kinds it belongs to.
  [[noreturn]] static void unknown_key(const std::string& path) {
    std::vector<std::string> kinds;
    for (const ConfigKey& k : config_keys()) {
      if (k.key == path && !k.applies_to.empty()) kinds.push_back(k.applies_to);
    }
    if (kinds.empty()) bad_key(path, "unknown key");
    bad_key(path, "not a key of the selected kind: it belongs to " + join_choices(kinds));
  }

  void check_known(const toml::table& t, const std::string& prefix) const {
    for (auto&& [k, node] : t) {
      const std::string path = (prefix.empty() ? "" : prefix + ".") + std::string(k.str());
      if (known_tables_.count(path) && node.is_table()) {
        check_known(*node.as_table(), path);
      } else if (!known_keys_.count(path)) {
        unknown_key(path);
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

}  // namespace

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

std::string read_config_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read config file '" + path + "'");
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw std::invalid_argument("cannot read config file '" + path + "'");
  if (static_cast<std::size_t>(in.gcount()) > kMaxConfigBytes) {
    throw std::invalid_argument("config file '" + path + "' is larger than " + std::to_string(kMaxConfigBytes) +
                                " bytes (1 MiB): not a vfo configuration");
  }
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

ExperimentConfig load_experiment_config_file(const std::string& path) {
  const std::string text = read_config_text(path);
  try {
    return parse_experiment_config(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

void validate(const StationGuardParams& p) { check_plausible(p, "StationGuardParams"); }

void validate(const ExperimentConfig& config) {
  const ExperimentParams& p = config.experiment;
  make_trajectory(config.trajectory);
  TrackingLoop(make_trajectory(config.trajectory), p.loop);
  validate(p.robot);
  validate(p.ground);
  validate(p.sensor);
  require_positive("LcmConfig.watchdog_timeout", config.lcm.watchdog_timeout);
  vision::validate(config.vision);
  validate_schedule(p.schedule);
  RangeChecker checker;
  ExperimentConfig c = config;  // the walk takes mutable fields; the checker only reads them
  config_fields::visit_config(checker, c);
}

}  // namespace vfo
