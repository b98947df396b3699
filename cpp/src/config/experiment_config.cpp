#include "vfo/config/experiment_config.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "config_fields.hpp"
#include "vfo/control/vfo_controller.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

[[noreturn]] void bad_key(const std::string& key, const std::string& what) {
  throw std::invalid_argument("config key '" + key + "': " + what);
}

// Reads the keys of one TOML table into struct fields and remembers which keys it consumed,
// so that whatever is left over is reported as unknown.
class Section {
 public:
  Section(const toml::table* table, std::string name) : table_(table), name_(std::move(name)) {}

  std::string key_path(const std::string& key) const {
    return name_.empty() ? key : name_ + "." + key;
  }
  const toml::node* find(const char* key) {
    if (!table_) return nullptr;
    seen_.insert(key);
    return table_->get(key);
  }

  void operator()(const char* key, double& out) {
    if (const toml::node* n = find(key)) {
      if (auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer())) {
        out = *v;
      } else {
        bad_key(key_path(key), "expected a number");
      }
    }
  }
  void operator()(const char* key, int& out) {
    if (const toml::node* n = find(key)) {
      if (!n->is_integer()) bad_key(key_path(key), "expected an integer");
      const std::int64_t v = *n->value<std::int64_t>();
      if (v < -1000000000 || v > 1000000000) bad_key(key_path(key), "integer out of range");
      out = static_cast<int>(v);
    }
  }
  void operator()(const char* key, std::uint64_t& out) {
    if (const toml::node* n = find(key)) {
      if (!n->is_integer() || *n->value<std::int64_t>() < 0) {
        bad_key(key_path(key), "expected a non-negative integer");
      }
      out = static_cast<std::uint64_t>(*n->value<std::int64_t>());
    }
  }
  void operator()(const char* key, bool& out) {
    if (const toml::node* n = find(key)) {
      if (!n->is_boolean()) bad_key(key_path(key), "expected true or false");
      out = *n->value<bool>();
    }
  }
  void operator()(const char* key, std::string& out) {
    if (const toml::node* n = find(key)) {
      if (!n->is_string()) bad_key(key_path(key), "expected a string");
      out = *n->value<std::string>();
    }
  }
  void operator()(const char* key, Eigen::Vector3d& out) {
    if (const toml::node* n = find(key)) {
      const toml::array* a = n->as_array();
      if (!a || a->size() != 3) bad_key(key_path(key), "expected an array of 3 numbers");
      for (std::size_t i = 0; i < 3; ++i) {
        auto v = (*a)[i].value<double>();
        if (!v) bad_key(key_path(key), "expected an array of 3 numbers");
        out[static_cast<Eigen::Index>(i)] = *v;
      }
    }
  }
  void operator()(const char* key, std::vector<std::pair<double, double>>& out) {
    if (const toml::node* n = find(key)) {
      const toml::array* a = n->as_array();
      if (!a) bad_key(key_path(key), "expected an array of [start, end] pairs");
      out.clear();
      for (const toml::node& item : *a) {
        const toml::array* pair = item.as_array();
        if (!pair || pair->size() != 2 || !(*pair)[0].value<double>() ||
            !(*pair)[1].value<double>()) {
          bad_key(key_path(key), "expected an array of [start, end] pairs");
        }
        out.emplace_back(*(*pair)[0].value<double>(), *(*pair)[1].value<double>());
      }
    }
  }

  /// The sub-table `key` (nullptr if absent). @throws if it is present but not a table.
  const toml::table* table(const char* key) {
    const toml::node* n = find(key);
    if (n && !n->is_table()) bad_key(key_path(key), "expected a table");
    return n ? n->as_table() : nullptr;
  }

  /// @throws std::invalid_argument naming the first key that no field consumed.
  void finish() const {
    if (!table_) return;
    for (auto&& [key, node] : *table_) {
      (void)node;
      if (!seen_.count(std::string(key.str()))) bad_key(key_path(std::string(key.str())), "unknown key");
    }
  }

 private:
  const toml::table* table_;
  std::string name_;
  std::set<std::string> seen_;
};

template <typename T>
void read_section(Section& parent, const char* key, const std::string& path, T& params) {
  Section section(parent.table(key), path);
  config_fields::visit(section, params);
  section.finish();
}

void read_trajectory(Section& root, TrajectoryConfig& out) {
  Section section(root.table("trajectory"), "trajectory");
  section("type", out.type);
  if (out.type == "circle") {
    config_fields::visit(section, out.circle);
  } else if (out.type == "line") {
    config_fields::visit(section, out.line);
  } else if (out.type == "sinusoid") {
    config_fields::visit(section, out.sinusoid);
  } else if (out.type == "lemniscate") {
    config_fields::visit(section, out.lemniscate);
  } else {
    bad_key("trajectory.type", "unknown trajectory '" + out.type +
                                   "' (expected circle, line, sinusoid or lemniscate)");
  }
  section.finish();
}

// The values of a struct's configurable fields, in key order (for comparisons).
struct ValueCollector {
  std::vector<double> values;
  template <typename T>
  void operator()(const char*, const T& field) {
    values.push_back(static_cast<double>(field));
  }
};

std::vector<double> field_values(GroundParams params) {
  ValueCollector collector;
  config_fields::visit(collector, params);
  return collector.values;
}

void read_ground(Section& root, GroundParams& out) {
  Section section(root.table("ground"), "ground");
  std::string preset = out.name;
  section("preset", preset);
  try {
    out = ground_preset(preset);
  } catch (const std::invalid_argument& e) {
    bad_key("ground.preset", e.what());
  }
  config_fields::visit(section, out);
  // Named after the preset unless a field really differs from it.
  if (field_values(out) != field_values(ground_preset(preset))) out.name = preset + "+overrides";
  section.finish();
}

}  // namespace

ExperimentConfig default_experiment_config() { return ExperimentConfig{}; }

ExperimentConfig parse_experiment_config(const std::string& toml_text) {
  toml::table root_table;
  try {
    root_table = toml::parse(toml_text);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "TOML parse error at line " << e.source().begin.line << ": " << e.description();
    throw std::invalid_argument(os.str());
  }
  ExperimentConfig config = default_experiment_config();
  Section root(&root_table, "");
  {
    Section experiment(root.table("experiment"), "experiment");
    experiment("seed", config.seed);
    config_fields::visit(experiment, config.experiment.schedule);
    experiment.finish();
  }
  read_trajectory(root, config.trajectory);
  read_section(root, "controller", "controller", config.experiment.loop.controller);
  {
    Section loop(root.table("loop"), "loop");
    config_fields::visit_loop(loop, config.experiment.loop);
    loop.finish();
  }
  read_section(root, "estimator", "estimator", config.experiment.loop.estimator);
  {
    Section filter(root.table("filter"), "filter");
    read_section(filter, "theta", "filter.theta", config.experiment.loop.filter.theta);
    read_section(filter, "position", "filter.position", config.experiment.loop.filter.position);
    filter.finish();
  }
  read_section(root, "robot", "robot", config.experiment.robot);
  {
    // The controller's wheel model is the robot's unless [wheels] says otherwise.
    WheelParams& wheels = config.experiment.loop.wheels;
    wheels.wheel_radius = config.experiment.robot.wheel_radius;
    wheels.track_width = config.experiment.robot.track_width;
    read_section(root, "wheels", "wheels", wheels);
  }
  read_ground(root, config.experiment.ground);
  read_section(root, "sensor", "sensor", config.experiment.sensor);
  read_section(root, "lcm", "lcm", config.lcm);
  root.finish();
  config.experiment.sensor.seed = config.seed;
  validate(config);
  return config;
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

std::shared_ptr<const Trajectory> make_trajectory(const TrajectoryConfig& config) {
  if (config.type == "circle") return std::make_shared<CircleTrajectory>(config.circle);
  if (config.type == "line") return std::make_shared<LineTrajectory>(config.line);
  if (config.type == "sinusoid") return std::make_shared<SinusoidTrajectory>(config.sinusoid);
  if (config.type == "lemniscate") return std::make_shared<LemniscateTrajectory>(config.lemniscate);
  throw std::invalid_argument("TrajectoryConfig.type must be circle, line, sinusoid or lemniscate, got '" +
                              config.type + "'");
}

void validate(const ExperimentConfig& config) {
  const ExperimentParams& p = config.experiment;
  make_trajectory(config.trajectory);
  TrackingLoop(make_trajectory(config.trajectory), p.loop);
  Mtv3Plant(p.robot, p.ground);
  VisionSensor{p.sensor};
  require_positive("LcmConfig.watchdog_timeout", config.lcm.watchdog_timeout);
  validate_schedule(p.schedule);
}

}  // namespace vfo
