// CommandHistory (command_history.hpp): the pieces of the applied command over an interval.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "vfo/loop/command_history.hpp"

namespace vfo {
namespace {

struct Piece {
  double from, to;
  Eigen::Vector2d u;
};

// The pieces by their definition: cut [a, b] at every start inside it, each piece's command the
// one at() gives at its start.
std::vector<Piece> by_definition(const CommandHistory& h, const std::vector<double>& starts, double a, double b) {
  std::vector<double> cuts{a};
  for (double s : starts) {
    if (s > a && s < b) cuts.push_back(s);
  }
  cuts.push_back(b);
  std::vector<Piece> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) out.push_back({cuts[i], cuts[i + 1], h.at(cuts[i])});
  return out;
}

TEST(CommandHistory, PiecesAreTheCommandsInForceOverTheInterval) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    CommandHistory h;
    std::vector<double> starts;
    double t = unit(rng);
    const int n = 1 + static_cast<int>(unit(rng) * 100);  // past the capacity: the oldest drop out
    for (int k = 0; k < n; ++k) {
      h.push(t, Eigen::Vector2d(unit(rng), unit(rng)));
      starts.push_back(t);
      t += unit(rng) < 0.1 ? 0.0 : 0.01 + 0.02 * unit(rng);  // sometimes the same start: replaced
    }
    // The starts the history still holds (a repeated start replaced the newest).
    std::vector<double> held;
    for (double s : starts) {
      if (held.empty() || s > held.back()) held.push_back(s);
    }
    if (held.size() > CommandHistory::kCapacity) held.erase(held.begin(), held.end() - CommandHistory::kCapacity);
    const double a = held.front() - 0.05 + (t - held.front() + 0.1) * unit(rng);
    const double b = a + 0.2 * unit(rng);
    std::vector<Piece> pieces;
    h.for_each_piece(a, b, [&](double from, double to, const Eigen::Vector2d& u) { pieces.push_back({from, to, u}); });
    const std::vector<Piece> expected = by_definition(h, held, a, b);
    ASSERT_EQ(pieces.size(), a < b ? expected.size() : 0u) << trial;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      EXPECT_EQ(pieces[i].from, expected[i].from);
      EXPECT_EQ(pieces[i].to, expected[i].to);
      EXPECT_EQ(pieces[i].u, expected[i].u);
    }
  }
  CommandHistory empty;
  int calls = 0;
  empty.for_each_piece(0.0, 1.0, [&](double, double, const Eigen::Vector2d& u) {
    ++calls;
    EXPECT_EQ(u, Eigen::Vector2d::Zero());
  });
  EXPECT_EQ(calls, 1);
  empty.for_each_piece(1.0, 1.0, [&](double, double, const Eigen::Vector2d&) { ++calls; });
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace vfo
