// The spatial skid memory (skid_memory.hpp) on its own: kernel regression, passes held apart,
// confidence, forgetting, the map file, bad input.

#include <gtest/gtest.h>

#include <algorithm>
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
  EXPECT_EQ(m.query(Eigen::Vector3d(0.0, 0.1, 0.1), 0.0).confidence, 0.0);
}

TEST(SkidMemory, ReturnsWhatWasLearnedAtThatPlaceOnlyAfterThePass) {
  SkidMemory m(on(), 0.0, 0.0);
  const Eigen::Vector3d pose(0.3, 0.1, -0.2);
  double odometer = 0.0;
  for (int k = 0; k < 50; ++k) m.update(pose, Eigen::Vector2d(0.01, -0.05), 0.01, odometer += 0.01);
  // The pass under way is not used before the robot has gone pass_gap away.
  EXPECT_EQ(m.query(pose, odometer).confidence, 0.0);
  const SkidMemorySample here = m.query(pose, odometer + 1.01 * on().pass_gap);
  EXPECT_NEAR(here.value[0], 0.01, 1e-12);
  EXPECT_NEAR(here.value[1], -0.05, 1e-12);
  // 50 × 0.01 m / 0.05 m = 10 passes, capped at memory_passes 2 ≥ confident_passes: full
  // confidence, which is the memory's largest share.
  EXPECT_DOUBLE_EQ(here.confidence, on().max_share);
  const double later = odometer + 1.0;
  // Two cells away, or heading the other way: nothing learned there.
  EXPECT_EQ(m.query(Eigen::Vector3d(0.3, 0.2, -0.2), later).confidence, 0.0);
  EXPECT_EQ(m.query(Eigen::Vector3d(0.3 + 3.14159, 0.1, -0.2), later).confidence, 0.0);
  // Off the grid (extent 1 m about the centre).
  EXPECT_EQ(m.query(Eigen::Vector3d(0.3, 0.6, 0.0), later).confidence, 0.0);
}

// The heading wraps into its bins for any heading a loop can have (many turns either way, every
// bin count), always to the same place as the heading within [0, 2π); one beyond 1e9 rad is not
// located (its wrap would lose the bins) rather than read out of the grid.
TEST(SkidMemory, LocatesEveryHeadingInItsBinAndRefusesAnAbsurdOne) {
  for (int bins : {1, 3, 8, 64}) {
    LearningParams p = on();
    p.heading_bins = bins;
    const SkidMemory m(p, 0.0, 0.0);
    for (double turns : {-1e6, -3.0, -1.0, 0.0, 1.0, 7.0, 1e6}) {
      for (double theta : {0.0, 1e-13, -1e-13, 0.4, 3.1, 6.283185307179586 - 1e-12}) {
        SkidMemory::Place a, b;
        ASSERT_TRUE(m.locate(Eigen::Vector3d(theta, 0.1, 0.1), a));
        ASSERT_TRUE(m.locate(Eigen::Vector3d(theta + 6.283185307179586 * turns, 0.1, 0.1), b));
        for (int k = 0; k < 8; ++k) {
          ASSERT_GE(b.index[k], 0);
          ASSERT_LT(b.index[k], m.cells() * m.cells() * bins);
        }
        // The same corners up to the rounding of a large multiple of 2π.
        double wa = 0.0, wb = 0.0;
        for (int k = 0; k < 8; ++k) {
          wa += a.weight[k] * a.index[k];
          wb += b.weight[k] * b.index[k];
        }
        EXPECT_NEAR(wa, wb, 1e-3 * m.cells() * m.cells() * bins) << bins << " bins, " << turns << " turns";
      }
    }
    SkidMemory::Place c;
    EXPECT_FALSE(m.locate(Eigen::Vector3d(2e9, 0.1, 0.1), c));
    EXPECT_FALSE(m.locate(Eigen::Vector3d(-2e9, 0.1, 0.1), c));
  }
}

TEST(SkidMemory, InterpolatesTrilinearlyBetweenCorners) {
  SkidMemory m(on(), 0.0, 0.0);
  // Two corners' worth: learn at one corner exactly (weight 1 there), then at the next.
  const double c = on().cell_size;
  m.update(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector2d(0.0, 0.1), 0.05, 0.0);
  m.update(Eigen::Vector3d(0.0, c, 0.0), Eigen::Vector2d(0.0, 0.3), 0.05, 1.0);
  // Halfway: the Nadaraya–Watson mean of the two, weight 0.5 each.
  const SkidMemorySample mid = m.query(Eigen::Vector3d(0.0, 0.5 * c, 0.0), 10.0);
  EXPECT_NEAR(mid.value[1], 0.2, 1e-12);
  EXPECT_NEAR(mid.confidence, std::min(1.0, 1.0 / on().confident_passes) * on().max_share, 1e-12);
}

TEST(SkidMemory, ForgetsOldLaps) {
  SkidMemory m(on(), 0.0, 0.0);
  const Eigen::Vector3d pose(0.0, 0.0, 0.0);
  double odometer = 0.0;
  for (int lap = 0; lap < 20; ++lap) {
    m.update(pose, Eigen::Vector2d(0.0, lap < 10 ? 0.1 : -0.1), 0.05, odometer);
    odometer += 1.0;
  }
  // Each lap adds weight 1 to a capped weight of 2: after 10 laps of the new value (2/3)^10 ≈ 1.7 %
  // of the old is left: −0.1 + 0.2·(2/3)^10.
  EXPECT_NEAR(m.query(pose, odometer).value[1], -0.1 + 0.2 * std::pow(2.0 / 3.0, 10), 1e-12);
}

TEST(SkidMemory, MapFileRoundTripsExactly) {
  SkidMemory m(on(), 0.25, -0.5);
  for (int k = 0; k < 40; ++k) {
    m.update(Eigen::Vector3d(0.1 * k, 0.25 + 0.01 * k, -0.5), Eigen::Vector2d(0.01 * k, -0.02), 0.013, 0.013 * k,
             0.3 + 0.01 * k);
  }
  const std::string path = ::testing::TempDir() + "skid_memory_round_trip.txt";
  m.save(path);
  LearningParams p = on();
  p.map_file = path;
  const SkidMemory loaded(p, 0.0, 0.0);  // the file's grid wins over the centre given
  EXPECT_EQ(loaded.centre_x(), 0.25);
  EXPECT_EQ(loaded.centre_y(), -0.5);
  m.commit_all();
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector3d q(0.1 * k + 0.03, 0.25 + 0.01 * k, -0.49);
    EXPECT_EQ(loaded.query(q, 0.0).value, m.query(q, 0.0).value);
    EXPECT_EQ(loaded.query(q, 0.0).confidence, m.query(q, 0.0).confidence);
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
  p.forgetting = 1.0;
  EXPECT_THROW(SkidMemory(p, 0.0, 0.0), std::invalid_argument);
  p = on();
  p.map_file = ::testing::TempDir() + "no_such_skid_map.txt";
  EXPECT_THROW(SkidMemory(p, 0.0, 0.0), std::invalid_argument);
  const std::string path = ::testing::TempDir() + "skid_memory_bad.txt";
  for (const char* text : {"vfo-skid-memory 2\ngrid 0 0 0.05 21 8\n99 0 0 1 0 0\n",   // off the grid
                           "vfo-skid-memory 1\ngrid 0 0 0.05 21 8\n",                  // old version
                           "vfo-skid-memory 2\ngrid 0 0 0.05 21 8\n1 1 1 -1 0 0\n"}) {  // negative weight
    std::ofstream(path) << text;
    p.map_file = path;
    EXPECT_THROW(SkidMemory(p, 0.0, 0.0), std::invalid_argument) << text;
  }
  std::remove(path.c_str());
}

TEST(SkidMemory, NonFiniteInputIsIgnored) {
  SkidMemory m(on(), 0.0, 0.0);
  const double nan = std::nan("");
  m.update(Eigen::Vector3d(0.0, nan, 0.0), Eigen::Vector2d::Zero(), 0.01, 0.0);
  m.update(Eigen::Vector3d::Zero(), Eigen::Vector2d(nan, 0.0), 0.01, 0.0);
  m.update(Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), 0.01, nan);
  EXPECT_EQ(m.query(Eigen::Vector3d::Zero(), 10.0).confidence, 0.0);
  EXPECT_EQ(m.query(Eigen::Vector3d(0.0, nan, 0.0), 10.0).confidence, 0.0);
}

TEST(SkidMemory, DiscountFadesTheConfidenceNotTheValue) {
  SkidMemory m(on(), 0.0, 0.0);
  const Eigen::Vector3d corner(0.0, 0.0, 0.0);  // a grid corner: its trilinear weight is 1
  m.update(corner, Eigen::Vector2d(0.02, -0.04), 0.05, 0.0);  // one pass: W = 1
  m.commit_all();
  const SkidMemorySample before = m.query(corner, 10.0);
  m.discount(corner, 0.25);
  const SkidMemorySample after = m.query(corner, 10.0);
  EXPECT_NEAR(after.value[0], 0.02, 1e-12);
  EXPECT_NEAR(after.value[1], -0.04, 1e-12);
  EXPECT_NEAR(after.confidence, 0.25 * before.confidence, 1e-12);
  // Halfway between corners each loses half of (1 - factor).
  m.discount(Eigen::Vector3d(0.0, 0.5 * on().cell_size, 0.0), 0.0);
  EXPECT_NEAR(m.query(corner, 10.0).confidence, 0.125 * before.confidence, 1e-12);
}

// The rate along a motion is the derivative of the query: a central difference of queries a
// microsecond apart along the motion, inside one cell, agrees to 1e-6 of the scale.
TEST(SkidMemory, RateAlongAMotionIsTheDerivativeOfTheQuery) {
  LearningParams p = on();
  p.confident_passes = 2.0;  // below it, the confidence grows with the weight: its rate is not 0
  SkidMemory m(p, 0.0, 0.0);
  double odometer = 0.0;
  for (int k = 0; k < 40; ++k) {  // a few places with different values and weights
    const double x = -0.2 + 0.011 * k, y = 0.05 * std::sin(0.3 * k), th = 0.15 * k;
    m.update(Eigen::Vector3d(th, x, y), Eigen::Vector2d(0.02 * std::cos(0.5 * k), -0.03 + 0.001 * k), 0.004 + 0.0005 * k,
             odometer += 0.01, 0.3 + 0.015 * k);
  }
  m.commit_all();
  const Eigen::Vector3d motion(2.5, 0.7, -0.4);  // [rad/s, m/s, m/s]
  int checked = 0;
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector3d pose(0.1 + 0.13 * k, -0.19 + 0.0123 * k, 0.043 * std::sin(0.7 * k) + 0.002);
    SkidMemory::Place place;
    ASSERT_TRUE(m.locate(pose, place));
    const double h = 1e-6;
    SkidMemory::Place before, after;
    ASSERT_TRUE(m.locate(pose - h * motion, before));
    ASSERT_TRUE(m.locate(pose + h * motion, after));
    // Only where both neighbours are in the same cell (the kernel is smooth only inside one).
    bool same = true;
    for (int i = 0; i < 8; ++i) same = same && before.index[i] == place.index[i] && after.index[i] == place.index[i];
    const SkidMemorySample q = m.query(place, odometer, &motion);
    if (!same || !(q.confidence > 0.0)) continue;
    const SkidMemorySample q0 = m.query(before, odometer), q1 = m.query(after, odometer);
    const Eigen::Vector2d rate = (q1.value - q0.value) / (2.0 * h);
    EXPECT_NEAR(q.value_rate[0], rate[0], 1e-6 * (1.0 + rate.norm())) << k;
    EXPECT_NEAR(q.value_rate[1], rate[1], 1e-6 * (1.0 + rate.norm())) << k;
    EXPECT_NEAR(q.confidence_rate, (q1.confidence - q0.confidence) / (2.0 * h), 1e-6) << k;
    ++checked;
  }
  EXPECT_GE(checked, 10);
  // Without a motion, no rate.
  SkidMemory::Place place;
  ASSERT_TRUE(m.locate(Eigen::Vector3d(0.3, -0.1, 0.01), place));
  EXPECT_EQ(m.query(place, odometer).value_rate, Eigen::Vector2d::Zero());
}

// commit_all() (a loop's reset) ends every pass at once: what they taught is used at once, as if
// the robot had gone pass_gap away, and a map saved after it loads to the same answers.
TEST(SkidMemory, CommitAllEndsEveryPassAtOnce) {
  SkidMemory m(on(), 0.0, 0.0);
  const Eigen::Vector3d pose(0.3, 0.1, -0.2);
  double odometer = 0.0;
  for (int k = 0; k < 5; ++k) m.update(pose, Eigen::Vector2d(0.01, -0.05), 0.01, odometer += 0.01);
  EXPECT_EQ(m.query(pose, odometer).confidence, 0.0);
  const SkidMemorySample later = m.query(pose, odometer + 1.01 * on().pass_gap);
  m.commit_all();
  const SkidMemorySample now = m.query(pose, odometer);
  EXPECT_EQ(now.confidence, later.confidence);
  EXPECT_EQ(now.value, later.value);
  // A new pass after it is held apart again.
  m.update(pose, Eigen::Vector2d(0.05, 0.05), 0.01, odometer += 0.01);
  EXPECT_EQ(m.query(pose, odometer).value, now.value);
}

// The learning step's pair against the calls it replaces, at a place inside a cell (trilinear
// weights below 1) with a real sample and a discount together:
//  - a corner with a pass under way: settle() leaves it out and alone, discount_update() scales only
//    the earlier passes — bit for bit query(), discount(), update();
//  - a corner whose earlier pass is over but not joined: settle() joins it, and the discount takes
//    it too — bit for bit query(), then commit_all() (which makes discount() take it), discount(),
//    update(); discount_update() without settle() first joins it the same way.
TEST(SkidMemory, SettleAndDiscountUpdateAreQueryDiscountAndUpdate) {
  const Eigen::Vector3d pose(0.3, 0.113, -0.187);  // not on a corner
  const Eigen::Vector2d sample(-0.02, 0.07);
  const auto same = [](const SkidMemory& x, const SkidMemory& y, const SkidMemory::Place& at, double odometer) {
    for (double later : {odometer, odometer + 1.01 * on().pass_gap}) {
      const SkidMemorySample p = x.query(at, later), q = y.query(at, later);
      EXPECT_EQ(p.value, q.value) << later;
      EXPECT_EQ(p.confidence, q.confidence) << later;
    }
  };
  for (bool under_way : {true, false}) {
    SCOPED_TRACE(under_way ? "a pass under way" : "an earlier pass not joined");
    SkidMemory a(on(), 0.0, 0.0), b(on(), 0.0, 0.0), c(on(), 0.0, 0.0);
    double odometer = 0.0;
    for (SkidMemory* m : {&a, &b, &c}) {
      double odo = 0.0;
      for (int k = 0; k < 20; ++k) m->update(pose, Eigen::Vector2d(0.01, -0.05), 0.01, odo += 0.01);
      m->commit_all();
      for (int k = 0; k < 20; ++k) m->update(pose, Eigen::Vector2d(0.03, 0.02), 0.01, odo += 0.01);
      if (!under_way) odo += 1.01 * on().pass_gap;  // that pass is over, not joined yet
      odometer = odo;
    }
    SkidMemory::Place place;
    ASSERT_TRUE(a.locate(pose, place));
    ASSERT_LT(*std::max_element(place.weight, place.weight + 8), 0.9);
    const SkidMemorySample asked = a.query(place, odometer);
    const SkidMemorySample settled = b.settle(place, odometer);
    EXPECT_EQ(settled.value, asked.value);
    EXPECT_EQ(settled.confidence, asked.confidence);
    ASSERT_GT(asked.confidence, 0.0);
    // The pass under way is not part of the answer: the earlier one alone (0.01, -0.05).
    if (under_way) {
      EXPECT_NEAR(asked.value[0], 0.01, 1e-12);
    }
    if (!under_way) a.commit_all();
    a.discount(place, 0.3);
    a.update(place, sample, 0.004, odometer, 0.6);
    b.discount_update(place, 0.3, sample, 0.004, odometer, 0.6);
    c.discount_update(place, 0.3, sample, 0.004, odometer, 0.6);  // no settle() first
    same(a, b, place, odometer);
    same(c, b, place, odometer);
    // And the discount did act (factor 1 would not): the new sample weighs more against the
    // discounted passes, the value is nearer to it than without the discount.
    SkidMemory d(on(), 0.0, 0.0);
    double odo = 0.0;
    for (int k = 0; k < 20; ++k) d.update(pose, Eigen::Vector2d(0.01, -0.05), 0.01, odo += 0.01);
    d.commit_all();
    for (int k = 0; k < 20; ++k) d.update(pose, Eigen::Vector2d(0.03, 0.02), 0.01, odo += 0.01);
    if (!under_way) odo += 1.01 * on().pass_gap;
    d.settle(place, odo);
    d.discount_update(place, 1.0, sample, 0.004, odo, 0.6);
    const double later = odometer + 1.01 * on().pass_gap;
    EXPECT_GT(b.query(place, later).value[1], d.query(place, later).value[1] + 1e-4);
  }
}

// A discount by 0.5 at a grid corner (trilinear weight 1) after settle() halves the weight of both
// earlier passes, the one just over included; the value they hold, their mean, stays.
TEST(SkidMemory, DiscountAfterSettleTakesThePassJustOver) {
  LearningParams proportional = on();
  proportional.confident_passes = 2.0;  // the cap: up to it, the confidence is proportional to W
  SkidMemory c(proportional, 0.0, 0.0);
  const Eigen::Vector3d corner(0.0, 0.0, 0.0);
  double odo = 0.0;
  for (int k = 0; k < 5; ++k) c.update(corner, Eigen::Vector2d(0.01, -0.05), 0.01, odo += 0.01);
  c.commit_all();
  for (int k = 0; k < 5; ++k) c.update(corner, Eigen::Vector2d(0.03, 0.02), 0.01, odo += 0.01);
  odo += 1.01 * proportional.pass_gap;
  SkidMemory::Place at;
  ASSERT_TRUE(c.locate(corner, at));
  const SkidMemorySample full = c.settle(at, odo);
  c.discount_update(at, 0.5, Eigen::Vector2d(1.0, 1.0), 0.0, odo, 1.0);  // distance 0: nothing added
  const SkidMemorySample half = c.query(at, odo);
  EXPECT_NEAR(half.value[0], 0.02, 1e-12);  // the two passes' mean: both were discounted alike
  EXPECT_NEAR(half.value[1], -0.015, 1e-12);
  EXPECT_NEAR(full.value[0], 0.02, 1e-12);
  EXPECT_NEAR(half.confidence, 0.5 * full.confidence, 1e-12);
}

}  // namespace
}  // namespace vfo
