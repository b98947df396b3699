// The one TOML reader, the override path, the writer and the key table
// (vfo/config/experiment_config.hpp), all walking config_fields.hpp.

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "vfo/config/experiment_config.hpp"

namespace vfo {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_experiment_config(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentConfig, EmptyTextGivesThePapersDefaults) {
  const ExperimentConfig c = parse_experiment_config("");
  EXPECT_EQ(c.experiment.loop.vfo.k1, 2.0);
  EXPECT_EQ(c.experiment.loop.paper.delta_omega, 0.45);
  EXPECT_EQ(c.trajectory.type, "circle");
  EXPECT_EQ(c.experiment.ground.name, "A");
  EXPECT_EQ(c.experiment.schedule.start, "moving");
  EXPECT_EQ(to_toml(c), to_toml(default_experiment_config()));
}

TEST(ExperimentConfig, BadKeysAndValuesAreNamed) {
  EXPECT_EQ(error_of("[controller]\nk3 = 1.0\n"), "config key 'controller.k3': unknown key");
  EXPECT_EQ(error_of("[controler]\nk1 = 1.0\n"), "config key 'controler': unknown key");
  EXPECT_EQ(error_of("[controller]\nk1 = 'x'\n"), "config key 'controller.k1': expected a number");
  EXPECT_EQ(error_of("[filter.speed]\nsigma_y = 1.0\n"), "config key 'filter.speed': unknown key");
  EXPECT_EQ(error_of("filter = 1\n"), "config key 'filter': expected a table");
  EXPECT_EQ(error_of("[trajectory]\ntype = 'line'\nradius = 0.3\n"),
            "config key 'trajectory.radius': not a key of the selected kind: it belongs to type = circle");
  EXPECT_NE(error_of("[trajectory]\ntype = 'spiral'\n").find("trajectory.type"), std::string::npos);
  EXPECT_NE(error_of("[ground]\npreset = 'Z'\n").find("ground.preset"), std::string::npos);
  EXPECT_NE(error_of("[experiment]\nstart = 'flying'\n").find("start"), std::string::npos);
  EXPECT_NE(error_of("[controller]\nk1 = -2.0\n").find("VfoParams.k1"), std::string::npos);
  EXPECT_NE(error_of("[controller\nk1 = 2").find("TOML parse error at line 1"), std::string::npos);
}

TEST(ExperimentConfig, OverridesSwitchTheTrajectoryTypeAndKeepTheRest) {
  ExperimentConfig c = default_experiment_config();
  apply_overrides(c, "controller.k1 = 2.5\ntrajectory.type = \"lemniscate\"\ntrajectory.size = 0.5\n");
  EXPECT_EQ(c.trajectory.type, "lemniscate");
  EXPECT_EQ(c.trajectory.lemniscate.size, 0.5);
  EXPECT_EQ(c.experiment.loop.vfo.k1, 2.5);
  EXPECT_EQ(c.experiment.loop.vfo.kp, 1.0);
  EXPECT_EQ(make_trajectory(c.trajectory)->describe().find("emniscate") != std::string::npos, true);
}

TEST(ExperimentConfig, AFailedOverrideLeavesTheConfigUnchanged) {
  ExperimentConfig c = default_experiment_config();
  const std::string before = to_toml(c);
  EXPECT_THROW(apply_overrides(c, "estimator.delta_x = 0.1\ncontroller.k1 = -1.0\n"),
               std::invalid_argument);
  EXPECT_THROW(apply_overrides(c, "estimator.delta_x = 0.1\ncontroller.nope = 1.0\n"),
               std::invalid_argument);
  EXPECT_EQ(to_toml(c), before);
}

TEST(ExperimentConfig, GroundPresetOverrideResetsTheGroundFirst) {
  ExperimentConfig c = default_experiment_config();
  apply_overrides(c, "ground.mu = 0.3\n");
  EXPECT_EQ(c.experiment.ground.name, "A+overrides");
  apply_overrides(c, "ground.creep_lateral = 0.2\nground.preset = \"C\"\n");  // order in the text is irrelevant
  EXPECT_EQ(c.experiment.ground.name, "C+overrides");
  EXPECT_EQ(c.experiment.ground.mu, ground_preset("C").mu);
  EXPECT_EQ(c.experiment.ground.creep_lateral, 0.2);
  apply_overrides(c, "ground.preset = \"B\"\n");
  EXPECT_EQ(to_toml(c), [] {
    ExperimentConfig b = default_experiment_config();
    b.experiment.ground = ground_preset("B");
    return to_toml(b);
  }());
}

TEST(ExperimentConfig, WriterRoundTripsEveryFieldExactly) {
  ExperimentConfig c = default_experiment_config();
  apply_overrides(c, R"(
experiment.seed = 9
experiment.compensation_on = [[1.0, 2.5], [3.0, 4.0]]
experiment.initial_offset = [0.1, -0.02, 0.030000000000000002]
experiment.start = "rest"
trajectory.type = "sinusoid"
trajectory.amplitude = 0.1234567890123
controller.kp = 0.3333333333333333
loop.use_filtered_pose = true
filter.theta.sigma_y = 1e-7
wheels.omega_max = 61.0
ground.preset = "C"
ground.field_seed = 12345678901
sensor.latency_frames = 2
lcm.vision_channel = "CAM \"1\""
)");
  const std::string text = to_toml(c);
  const ExperimentConfig again = parse_experiment_config(text);
  EXPECT_EQ(to_toml(again), text);
  EXPECT_EQ(again.experiment.loop.vfo.kp, 1.0 / 3.0);
  EXPECT_EQ(again.experiment.schedule.initial_offset[2], 0.030000000000000002);
  EXPECT_EQ(again.experiment.ground.field_seed, 12345678901u);
  EXPECT_EQ(again.experiment.sensor.seed, 9u);
  EXPECT_EQ(again.lcm.vision_channel, "CAM \"1\"");
  EXPECT_EQ(again.experiment.ground.name, "C+overrides");
  ASSERT_EQ(again.experiment.schedule.compensation_on.size(), 2u);
  EXPECT_EQ(again.experiment.schedule.compensation_on[0].second, 2.5);
}

TEST(ExperimentConfig, KeyTableHasEveryKeyOnceWithItsMeaning) {
  const std::vector<ConfigKey> keys = config_keys();
  std::set<std::string> seen;
  for (const ConfigKey& k : keys) {
    EXPECT_TRUE(seen.insert(k.key + "|" + k.applies_to).second) << k.key;
    EXPECT_FALSE(k.meaning.empty()) << k.key;
    EXPECT_FALSE(k.default_value.empty()) << k.key;
  }
  // 7 + 5 + 7 + 5 trajectory keys, one per type and field.
  int trajectory = 0;
  for (const ConfigKey& k : keys) trajectory += k.applies_to.rfind("type = ", 0) == 0;
  EXPECT_EQ(trajectory, 24);
  EXPECT_TRUE(seen.count("lcm.watchdog_timeout|"));
  EXPECT_TRUE(seen.count("experiment.start|"));
  const std::string md = config_keys_markdown();
  for (const ConfigKey& k : keys) EXPECT_NE(md.find("`" + k.key + "`"), std::string::npos) << k.key;
}

// Every numeric key has a plausibility range with its reason, every default and
// every ground preset lies inside it, and a value outside names the key, the value and the range.
TEST(ExperimentConfig, EveryNumericKeyHasARangeThatItsDefaultsAndPresetsSatisfy) {
  int ranged = 0;
  for (const ConfigKey& k : config_keys()) {
    const bool numeric = k.type == "float" || k.type == "integer" || k.type == "array of 3 floats" ||
                         k.type == "array of [start, end]";
    const bool seed = k.key == "experiment.seed" || k.key == "ground.field_seed";
    EXPECT_EQ(!k.range.empty(), numeric && !seed) << k.key;
    EXPECT_EQ(k.range.empty(), k.range_why.empty()) << k.key;
    ranged += !k.range.empty();
  }
  EXPECT_GE(ranged, 100);
  for (const std::string& ground : ground_preset_names()) {
    EXPECT_NO_THROW(parse_experiment_config("[ground]\npreset = \"" + ground + "\"\n")) << ground;
  }
  for (const char* type : {"circle", "line", "sinusoid", "lemniscate"}) {
    EXPECT_NO_THROW(parse_experiment_config(std::string("[trajectory]\ntype = \"") + type + "\"\n")) << type;
  }
  EXPECT_NO_THROW(validate(paper_experiment_config()));
  EXPECT_EQ(error_of("[controller]\nk1 = 1e308\n"),
            "config key 'controller.k1': 1e+308 is outside the plausible range (0.0, 1000.0] 1/s (k1 > 0 (19); "
            "a heading gain above 1000 1/s is beyond any camera rate)");
  // The bounds themselves: closed ends are accepted, open ends rejected.
  EXPECT_EQ(error_of("[controller]\nk1 = 1000.0\n"), "");
  EXPECT_NE(error_of("[controller]\nkind = \"ramsete\"\nzeta = 1.0\n").find("zeta"), std::string::npos);
  EXPECT_EQ(error_of("[lcm]\nwatchdog_timeout = 0.02\n"), "");
  EXPECT_NE(error_of("[lcm]\nwatchdog_timeout = 0.019\n").find("lcm.watchdog_timeout"), std::string::npos);
  EXPECT_NE(error_of("[station]\nresync_frames = 1001\n").find("resync_frames"), std::string::npos);
  EXPECT_NE(error_of("[experiment]\ncompensation_on = [[0.0, 1e7]]\n").find("experiment.compensation_on[0][1]"),
            std::string::npos);
  // A configuration built in code is checked by validate() too.
  ExperimentConfig c = paper_experiment_config();
  c.experiment.sensor.rate = 1e9;
  try {
    validate(c);
    ADD_FAILURE() << "rate = 1e9 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensor.rate': 1e+09 is outside the plausible range [1.0, 10000.0]"),
              std::string::npos) << e.what();
  }
  // The markdown table has the range column.
  EXPECT_NE(config_keys_markdown().find("| `controller.k1` | float | `2.0` | 1/s | `(0.0, 1000.0]` |"),
            std::string::npos);
}

TEST(ExperimentConfig, GroundPresetsAreOneTable) {
  const std::vector<std::string> names = ground_preset_names();
  EXPECT_EQ(names, (std::vector<std::string>{"A", "B", "C", "adhesive"}));
  for (const std::string& n : names) EXPECT_EQ(ground_preset(n).name, n);
  EXPECT_EQ(ground_preset("C").mu, 0.49);
  EXPECT_EQ(ground_preset("adhesive").mu_variation, 0.0);
  EXPECT_THROW(ground_preset("D"), std::invalid_argument);
}

// A text nested far deeper than any configuration (dotted keys, headers, arrays, inline tables)
// is rejected by name before toml++ builds (and recursively frees) the nesting (found by fuzzing).
TEST(ExperimentConfig, RejectsDeepNestingBeforeParsing) {
  std::string dotted, header = "[", array = "x = ", inline_table = "x = ";
  for (int i = 0; i < 10000; ++i) {
    dotted += "a.";
    header += i == 0 ? "t" : ".t";
    array += "[";
    inline_table += "{a=";
  }
  dotted += "a = 1\n";
  header += "]\nv = 1\n";
  array += std::string(10000, ']') + "\n";
  inline_table += "1" + std::string(10000, '}') + "\n";
  for (const std::string& text : {dotted, header, array, inline_table}) {
    try {
      parse_experiment_config(text);
      ADD_FAILURE() << "accepted a text nested 10000 deep";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("kMaxTomlNesting"), std::string::npos) << e.what();
    }
  }
  // Ordinary nesting still parses: a comment with brackets, a dotted key, a header.
  EXPECT_NO_THROW(parse_experiment_config("trajectory.type = \"circle\" # [[[\n"
                                          "[controller]\nk1 = 2.5\n"));
}

}  // namespace
}  // namespace vfo

namespace vfo {
namespace {

TEST(ExperimentConfig, AKeyOfAnotherKindNamesTheKindsItBelongsTo) {
  try {
    parse_experiment_config("[trajectory]\nsize = 0.5\n");
    FAIL() << "a lemniscate key on a circle was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("config key 'trajectory.size': not a key of the selected kind: it "
                                          "belongs to type = lemniscate"),
              std::string::npos)
        << e.what();
  }
  try {
    parse_experiment_config("[controller]\nzeta = 0.5\n");
    FAIL() << "a RAMSETE gain on the VFO law was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("belongs to kind = ramsete"), std::string::npos) << e.what();
  }
  try {
    parse_experiment_config("[controller]\nk9 = 0.5\n");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'controller.k9': unknown key"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vfo
