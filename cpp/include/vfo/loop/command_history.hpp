#pragma once
/// @file
/// The wheel commands the loop has sent, indexed by the time (in the frames' exposure clock)
/// from which the robot applies each: what the skid-slip estimators pair with a frame when the
/// camera delivers frames late, and what the pose prediction over that latency integrates.

#include <array>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

namespace vfo {

class CommandHistory {
 public:
  static constexpr std::size_t kCapacity = 64;  ///< > VisionSensor::kMaxLatencyFrames + 2

  void clear() noexcept { size_ = 0; }
  /// The robot applies u = [u1, u2] from `start` [s] on (until the next entry). Starts must
  /// increase; an older or equal start replaces the newest entry. Never allocates.
  void push(double start, const Eigen::Vector2d& u) noexcept {
    if (size_ > 0 && !(start > newest().start)) {
      entries_[index(size_ - 1)] = {start, u};
      return;
    }
    if (size_ == kCapacity) {
      head_ = (head_ + 1) % kCapacity;
      --size_;
    }
    entries_[index(size_)] = {start, u};
    ++size_;
  }
  /// Start of the oldest command held (+∞ when empty): before it, at() no longer knows the command.
  double oldest_start() const noexcept {
    return size_ == 0 ? std::numeric_limits<double>::infinity() : entries_[index(0)].start;
  }
  /// The command applied at time t (zero before the first one).
  Eigen::Vector2d at(double t) const noexcept {
    for (std::size_t i = size_; i-- > 0;) {
      const Entry& e = entries_[index(i)];
      if (e.start <= t) return e.u;
    }
    return Eigen::Vector2d::Zero();
  }
  /// Calls f(from, to, u) for the constant pieces of the applied command over [a, b].
  /// (The starts increase, so the pieces are the entries from the one applied at a on: found from
  /// the newest back, then walked forward.)
  template <typename F> void for_each_piece(double a, double b, F&& f) const noexcept {
    if (!(a < b)) return;
    std::size_t i = size_;  // entries [0, i) start at or before a
    while (i > 0 && !(entries_[index(i - 1)].start <= a)) --i;
    Eigen::Vector2d u = i > 0 ? entries_[index(i - 1)].u : Eigen::Vector2d::Zero();
    double from = a;
    for (; i < size_ && entries_[index(i)].start < b; ++i) {
      const Entry& e = entries_[index(i)];
      f(from, e.start, u);
      from = e.start;
      u = e.u;
    }
    f(from, b, u);
  }

 private:
  struct Entry {
    double start = 0.0;  // [s]
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
  };
  std::size_t index(std::size_t i) const noexcept { return (head_ + i) % kCapacity; }
  const Entry& newest() const noexcept { return entries_[index(size_ - 1)]; }

  std::array<Entry, kCapacity> entries_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace vfo
