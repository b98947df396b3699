#pragma once
/// @file
/// A spatial skid memory (`[learning]`): iterative learning control (ILC) of the skid-slip
/// compensation over the floor,
///   u_{k+1}(p) = Q(p) [u_k(p) + γ L e_k(p)]
/// (Bristow, Tharayil & Alleyne, "A survey of iterative learning control", IEEE Control Systems
/// Magazine 26(3), 2006), u the correction added to the observer's skid estimate at place p. Along a
/// repeated path it learns, per place, the skid the compensation missed there and feeds it ahead of
/// time. Why each part (the measurements behind them: docs/skid_memory.md):
///  - ILC of the error, not a map of the skid: the skid of model (2), q̇ − G(q)u, holds the plant's
///    answer to the command, so feeding it back is a feedback on u, with no useful fixed point where
///    the grip saturates;
///  - L, the inverse of the loop's first-order error model ė = −kp e + (fed skid − true skid), kp the
///    VFO law's position gain: the miss −(ė + kp e) comes from the measured pose error e = reference −
///    pose alone, whatever the estimator, and needs no plant model; γ = learning_gain (< 1 by design,
///    not by a bound) and the blend of a pass into the place's weight make a pass correct a part of
///    the miss, so the lap-to-lap map is a contraction;
///  - Q, a spatial low-pass (the miss averaged over q_length of path, then spread on the grid's
///    trilinear kernel), and a real leak (forgetting, and the weight cap memory_passes): without
///    them ILC learns the error the loop cannot follow, and the noise along directions the error
///    cannot see is a random walk — the map drifts;
///  - what a pass teaches joins the map from the next pass on (pass_gap): u_{k+1} is built from
///    u_k, the frames of one pass do not compound the same miss;
///  - no learning where the wheels slide (a skid angle beyond sliding_angle measured after the fact,
///    or a wheel at its speed limit) or at a place whose Q window holds a slide ahead of it: a
///    larger correction there only demands grip the ground does not have;
///  - ILC's identical initial condition: nothing is learned for `settle` after the compensator is
///    switched on (or the loop starts): the loop's own transient does not repeat;
///  - distrust: a place whose miss runs against what it stored loses the weight of its earlier
///    passes and relearns (a map of another floor, or shifted).
/// Only while compensating: the memory learns the error its own correction left.
/// The map is indexed by place and direction of travel, not by the reference's phase: the skid
/// belongs to the floor, so any path that returns to a place uses it and an unseen place has
/// confidence 0 (off the learned region the loop is the observer alone).
///
/// Storage: a kernel regression on a grid (Nadaraya–Watson, trilinear kernel over (x, y, θ), θ
/// periodic): each sample (a target value at a pose) is splatted on the 8 corners of its cell with
/// weights w_i (Σ w_i = 1) times the distance travelled since the last sample in cells, so a
/// corner's weight W counts passes over it (≈ 0.25–0.5 per pass, whatever the speed; standing
/// still teaches nothing); W is capped at `memory_passes` (an exponential average over that many).
/// The value at a pose is Σ a_i S_i / Σ a_i W_i over its corners, its confidence
/// max_share · min(1, Σ a_i W_i / confident_passes).
///
/// Map file (`map_file`, text, one record per line, '#' starts a comment line):
///   vfo-skid-memory 2
///   grid <centre_x [m]> <centre_y [m]> <cell_size [m]> <cells per side> <heading_bins>
///   <ix> <iy> <ih> <W [passes]> <S_vx> <S_vy>
/// one line per corner with W > 0: S = Σ w·m (m = [v_sx^l, v_sy^l] [m/s], robot frame: the
/// correction added to the estimated skid); corner (ix, iy) lies at centre + (i − (cells − 1)/2)·
/// cell_size, heading bin ih at θ = ih·2π/heading_bins. Doubles are written with 17 significant
/// digits: a loaded map continues bit for bit.
///
/// Who writes it (`save_file`; save() itself writes in place, the shells go through
/// save_map_atomically() in skid_map_file.hpp: a checked temporary renamed over the file):
/// vfo-station at the end of each run that tracked — a STOP, a completed run, a signal, and a
/// FAULT too, since what was learned up to the fault is as valid as any pass (the memory learns
/// only from accepted frames, and a place that later proves wrong is distrusted and relearned);
/// START after a STOP keeps the memory (TrackingLoop::reset), so a second run in the same process
/// continues it. vfo run writes it at its end; vfo replay writes the replayed map into its --out
/// (skid_map.txt), never to save_file.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vfo {

struct LearningParams {
  bool enabled = false;  ///< learn and use the skid memory (off: the loop is the observer alone)
  double cell_size = 0.05;  ///< grid spacing over the floor [m]
  double extent = 6.0;      ///< side of the square mapped region, centred on the reference's [m]
  int heading_bins = 8;     ///< heading bins over 2π (the skid depends on the direction of travel)
  /// ILC phase lead: the memory is read this much further along the reference than the instant
  /// the law's command acts [s] (≈ the loop's response time to a change of the fed skid). The shift
  /// is the reference's second-order expansion at that instant (no second sample per step; within
  /// 0.2 mm of the sampled shift for 0.05 s on the paper's circle).
  double lead = 0.0;
  /// ILC learning gain γ: the share of the skid the compensation missed that a pass adds to the
  /// place's target [-] (the place's value moves about γ·(pass weight)/(W + pass weight) per pass).
  double learning_gain = 0.7;
  /// ILC Q-filter: length of path over which the missed skid is averaged before it is learned [m]
  /// (a low-pass at ≈ 2 m⁻¹: well above a patch, what the loop can follow at ≈ 1 m/s).
  double q_length = 0.5;
  /// Leak of the learned correction towards zero at each update of a place, ∈ [0, 1) [-]: ILC's
  /// Q < 1, what bounds the learning noise the loop's error cannot see (see above).
  double forgetting = 0.2;
  /// Window over which the skid the robot really had is measured after the fact (displacement
  /// minus commanded) to tell where the wheels slide [s].
  double smoothing_window = 0.05;
  /// Skid angle atan(|v_s^l| / |u2|) measured after the fact beyond which a place learns nothing
  /// (learning fades out between this angle and 1.5 times it) [rad].
  double sliding_angle = 0.3;
  /// Weight ∈ [0, 1] a frame still learns with where the wheels slide or whose Q window holds a
  /// slide ahead [-] (0: nothing learned there). With a phase lead (`lead` ≈ 0.05 s) a small weight
  /// (0.05) learns to move the robot ahead of a low-grip patch (docs/skid_memory.md).
  double slide_weight = 0.0;
  /// Path travelled away from a place after which the next visit is a new pass [m].
  double pass_gap = 0.3;
  /// Time after the compensator is switched on (or the loop starts) before a Q window may begin
  /// [s]: ILC's identical-initial-condition assumption — the loop's own transient (the VFO
  /// heading's ≈ 1/k1 = 0.5 s with the default law) does not repeat, so it is not learned.
  double settle = 0.5;
  /// Distrust of a place whose observed miss opposes what it learned. With o = −(miss · stored) /
  /// |stored|² (1: the miss −(ė + kp e) undoes all the place stored — its correction makes the
  /// error worse: a map of another floor, or a shifted one), each frame learned there cuts the
  /// earlier passes' weight by exp(−distrust · min(o, 2) · path / cell_size) where o > 0: its
  /// confidence fades and the next pass relearns it from what was fed [-] (0: off).
  double distrust = 500.0;
  double memory_passes = 2.0;     ///< cap on a corner's weight W: the forgetting horizon [passes]
  double confident_passes = 1.25;  ///< weight W of full confidence [passes]
  double max_share = 1.0;         ///< largest confidence c ∈ [0, 1] given to the memory [-]
  double max_correction = 0.3;    ///< largest |correction| per axis [m/s]
  /// Map read at construction (empty: start empty); its grid replaces the one above.
  std::string map_file;
  /// Map written by the shells at the end of each run (empty: not saved; see "Who writes it").
  std::string save_file;
};

/// @throws std::invalid_argument naming the field if a value is out of range.
void validate(const LearningParams& params);

/// The memory's answer at one pose.
struct SkidMemorySample {
  Eigen::Vector2d value = Eigen::Vector2d::Zero();  ///< [v_sx^l, v_sy^l] [m/s]
  double confidence = 0.0;                          ///< in [0, max_share]
  /// With a motion given to query(): d value/dt [m/s²] and d confidence/dt [1/s] along it.
  Eigen::Vector2d value_rate = Eigen::Vector2d::Zero();
  double confidence_rate = 0.0;
};

class SkidMemory {
 public:
  /// A pose located on the grid: the 8 corners of its cell and their trilinear weights (Σ = 1),
  /// and its position in the cell (for the derivative along a motion). One located pose serves
  /// every read and write at that pose (the learning step's settle() and discount_update()).
  struct Place {
    int index[8];
    double weight[8];
    double ax, ay, ah;  // position in the cell along x, y and heading ∈ [0, 1)
  };

  /// The grid centred on (centre_x, centre_y), or the map file's grid and content.
  /// @throws std::invalid_argument on a bad parameter or an unreadable / malformed map file.
  SkidMemory(const LearningParams& params, double centre_x, double centre_y);

  /// Locates pose [θ, x, y]; false off the grid or for a non-finite pose. Never allocates or throws.
  bool locate(const Eigen::Vector3d& pose, Place& place) const noexcept;

  /// Adds the target value `value` ([v_sx^l, v_sy^l]) at pose [θ, x, y] after travelling
  /// `distance` [m] since the last sample, `odometer` [m] the path length travelled so far (the
  /// memory's clock), with weight `weight` ∈ (0, 1]. What one pass teaches a corner is held apart
  /// and joins the corner's value when the robot comes back after more than `pass_gap` of path.
  /// Off the grid or with a non-finite input: ignored. Never allocates or throws.
  void update(const Eigen::Vector3d& pose, const Eigen::Vector2d& value, double distance, double odometer,
              double weight = 1.0) noexcept;
  void update(const Place& place, const Eigen::Vector2d& value, double distance, double odometer,
              double weight = 1.0) noexcept;
  /// The memory at pose [θ, x, y] at `odometer` [m] (the current pass's learning left out);
  /// confidence 0 off the grid or where nothing was learned.
  SkidMemorySample query(const Eigen::Vector3d& pose, double odometer) const noexcept;
  /// The same at a located place; with `motion` = [θ̇, ẋ, ẏ] (rad/s, m/s) also the rates of its
  /// value and confidence along that motion (the exact derivative of the trilinear kernel
  /// regression inside the cell).
  SkidMemorySample query(const Place& place, double odometer, const Eigen::Vector3d* motion = nullptr) const noexcept;
  /// Scales the earlier passes' weight and sum (W and S, so its value stays and its confidence and
  /// its share against the pass under way drop) at the corners of pose by 1 − (1 − factor)·w_k,
  /// w_k the corner's trilinear weight; factor ∈ [0, 1]. Never allocates or throws.
  void discount(const Eigen::Vector3d& pose, double factor) noexcept;
  void discount(const Place& place, double factor) noexcept;
  /// The learning step, two walks over a place's corners: settle() joins each corner's earlier
  /// passes (those query() adds on the fly) to its value for good and returns query()'s answer
  /// there; discount_update() then scales the earlier passes by 1 − (1 − factor)·w_k as discount()
  /// does (factor 1: none) and adds `value` as update() does, in one walk. After settle() at the same
  /// odometer the discount takes every earlier pass, the one just over included (discount() alone
  /// takes only those commit_all() ended). Never allocate or throw.
  SkidMemorySample settle(const Place& place, double odometer) noexcept;
  void discount_update(const Place& place, double factor, const Eigen::Vector2d& value, double distance,
                       double odometer, double weight) noexcept;
  /// Ends every pass: what they taught joins the values (done by save and by a loop's reset).
  /// O(1): the passes under way are marked as earlier ones and join on their next use.
  void commit_all() noexcept;
  /// Forgets everything.
  void clear() noexcept;

  /// Writes the map file format above. @throws std::runtime_error if the file cannot be written.
  void save(const std::string& path) const;
  /// Reads a map file into this memory (its grid replaces the current one).
  /// @throws std::invalid_argument if the file is unreadable or malformed (the line is named).
  void load(const std::string& path);

  double centre_x() const { return cx_; }
  double centre_y() const { return cy_; }
  double cell_size() const { return cell_; }
  int cells() const { return n_; }
  int heading_bins() const { return nh_; }
  /// Weight W of corner (ix, iy, ih) [passes], the pass under way included (for plots and tests).
  double weight(int ix, int iy, int ih) const;
  /// Value S/W stored at corner (ix, iy, ih), the pass under way included (zero where W = 0).
  Eigen::Vector2d mean(int ix, int iy, int ih) const;
  const LearningParams& params() const { return params_; }

 private:
  struct Cell {
    double w = 0.0;             // weight of the earlier passes [passes]
    double s[2] = {0.0, 0.0};   // their weighted sum of targets
    double wp = 0.0;            // the same for the pass under way
    double sp[2] = {0.0, 0.0};
    double mark = 0.0;          // odometer of the last update [m]
    unsigned epoch = 0;         // commit_all() count at the last update
  };
  void commit(Cell& cell) const noexcept;
  // True if the cell holds a pass under way that is an earlier one at `odometer`.
  bool earlier_pass(const Cell& cell, double odometer) const noexcept {
    return cell.wp > 0.0 && (cell.epoch != epoch_ || !(odometer - cell.mark <= params_.pass_gap));
  }
  void set_grid(double cx, double cy, double cell, int n, int nh) noexcept;  // and the constants below
  void resize_grid(double cx, double cy, double cell, int n, int nh);
  const Cell& cell(int ix, int iy, int ih) const { return cells_[(static_cast<std::size_t>(ih) * n_ + iy) * n_ + ix]; }

  LearningParams params_;
  double cx_ = 0.0, cy_ = 0.0;  // grid centre [m]
  double cell_ = 0.05;          // [m]
  double inv_cell_ = 20.0;      // 1 / cell_ [1/m]
  double bins_per_radian_ = 0.0, inv_bins_ = 1.0, inv_confident_ = 1.0;  // nh_ / 2π, 1 / nh_, 1 / confident_passes
  int n_ = 0;                   // corners per side
  int nh_ = 1;                  // heading bins
  unsigned epoch_ = 0;          // commit_all() count
  std::vector<Cell> cells_;
};

}  // namespace vfo
