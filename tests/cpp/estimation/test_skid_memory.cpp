// The spatial skid memory (skid_memory.hpp) on its own: kernel regression, confidence,
// forgetting, the map file, bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "vfo/estimation/skid_memory.hpp"

namespace vfo {
namespace {

LearningParams on() {
  LearningParams p;
  p.enabled = true;
  p.extent = 1.0;
  return p;
}

TEST(SkidMemory, EmptyMemoryHasNoConfidence) {
  const SkidMemory m(on(), 0.0, 0.0);
  EXPECT_EQ(m.query(Eigen::Vector3d(0.0, 0.1, 0.1)).confidence, 0.0);
}

TEST(SkidMemory, ReturnsWhatWasLearnedAtThatPlaceOnly) {
  SkidMemory m(on(), 0.0, 0.0);
  const Eigen::Vector3d pose(0.3, 0.1, -0.2);
  for (int k = 0; k < 50; ++k) m.update(pose, Eigen::Vector3d(0.01, -0.05, 0.2), Eigen::Vector3d::Zero(), 0.01);
  const SkidMemorySample here = m.query(pose);
  EXPECT_NEAR(here.value[1], -0.05, 1e-12);
  EXPECT_NEAR(here.value[2], 0.2, 1e-12);
  // 50 × 0.01 m / 0.05 m = 10 passes, capped at memory_passes 2 ≥ confident_passes: full
  // confidence, which is the memory's largest share.
  EXPECT_DOUBLE_EQ(here.confidence, on().max_share);
  // Two cells away, or heading the other way: nothing learned there.
  EXPECT_EQ(m.query(Eigen::Vector3d(0.3, 0.2, -0.2)).confidence, 0.0);
  EXPECT_EQ(m.query(Eigen::Vector3d(0.3 + 3.14159, 0.1, -0.2)).confidence, 0.0);
  // Off the grid (extent 1 m about the centre).
  EXPECT_EQ(m.query(Eigen::Vector3d(0.3, 0.6, 0.0)).confidence, 0.0);
}

TEST(SkidMemory, DisagreeingSamplesLowerTheConfidence) {
  SkidMemory m(on(), 0.0, 0.0);
  const Eigen::Vector3d pose(0.0, 0.0, 0.0);
  for (int k = 0; k < 50; ++k) {
    // spread 0.03 m/s = disagreement: the confidence halves.
    m.update(pose, Eigen::Vector3d(0.0, k % 2 ? 0.03 : -0.03, 0.0), Eigen::Vector3d::Zero(), 0.01);
  }
  EXPECT_NEAR(m.query(pose).confidence, 0.5 * on().max_share, 0.02);
}

TEST(SkidMemory, ForgetsOldLaps) {
  SkidMemory m(on(), 0.0, 0.0);
  const Eigen::Vector3d pose(0.0, 0.0, 0.0);
  for (int k = 0; k < 100; ++k) m.update(pose, Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d::Zero(), 0.01);
  for (int k = 0; k < 100; ++k) m.update(pose, Eigen::Vector3d(0.0, -0.1, 0.0), Eigen::Vector3d::Zero(), 0.01);
  // The weight is capped at 2 passes; 20 passes of the new value leave (2/(2+0.2))^100 ≈ 7e-5 of the old.
  EXPECT_NEAR(m.query(pose).value[1], -0.1, 1e-3);
}

TEST(SkidMemory, MapFileRoundTripsExactly) {
  SkidMemory m(on(), 0.25, -0.5);
  for (int k = 0; k < 40; ++k) {
    m.update(Eigen::Vector3d(0.1 * k, 0.25 + 0.01 * k, -0.5), Eigen::Vector3d(0.01 * k, -0.02, 0.1),
             Eigen::Vector3d(0.0, 0.1, 0.0), 0.013);
  }
  const std::string path = ::testing::TempDir() + "skid_memory_round_trip.txt";
  m.save(path);
  LearningParams p = on();
  p.map_file = path;
  const SkidMemory loaded(p, 0.0, 0.0);  // the file's grid wins over the centre given
  EXPECT_EQ(loaded.centre_x(), 0.25);
  EXPECT_EQ(loaded.centre_y(), -0.5);
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector3d q(0.1 * k + 0.03, 0.25 + 0.01 * k, -0.49);
    EXPECT_EQ(loaded.query(q).value, m.query(q).value);
    EXPECT_EQ(loaded.query(q).confidence, m.query(q).confidence);
  }
  std::remove(path.c_str());
}

TEST(SkidMemory, RejectsBadParametersAndMalformedMaps) {
  LearningParams p = on();
  p.cell_size = 0.0;
  EXPECT_THROW(SkidMemory(p, 0.0, 0.0), std::invalid_argument);
  p = on();
  p.max_share = 1.5;
  EXPECT_THROW(SkidMemory(p, 0.0, 0.0), std::invalid_argument);
  p = on();
  p.map_file = ::testing::TempDir() + "no_such_skid_map.txt";
  EXPECT_THROW(SkidMemory(p, 0.0, 0.0), std::invalid_argument);
  const std::string path = ::testing::TempDir() + "skid_memory_bad.txt";
  {
    std::ofstream(path) << "vfo-skid-memory 1\ngrid 0 0 0.05 21 8\n99 0 0 1 0 0 0 0 0 0 0 0 0\n";
  }
  p.map_file = path;
  EXPECT_THROW(SkidMemory(p, 0.0, 0.0), std::invalid_argument);
  std::remove(path.c_str());
}

TEST(SkidMemory, NonFiniteInputIsIgnored) {
  SkidMemory m(on(), 0.0, 0.0);
  const double nan = std::nan("");
  m.update(Eigen::Vector3d(0.0, nan, 0.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.01);
  m.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(nan, 0.0, 0.0), Eigen::Vector3d::Zero(), 0.01);
  EXPECT_EQ(m.query(Eigen::Vector3d::Zero()).confidence, 0.0);
  EXPECT_EQ(m.query(Eigen::Vector3d(0.0, nan, 0.0)).confidence, 0.0);
}

}  // namespace
}  // namespace vfo
