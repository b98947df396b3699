#pragma once
/// @file
/// A spatial skid memory (`[learning]`): the skid-slip the estimator attributes to each place of
/// the floor, learned online along a repeated path and used ahead of time.
///
/// Why a map over the floor and not the reference phase (repetitive control): the skid on a
/// patchy floor is caused by the place (the friction under the wheels) and by the direction of
/// travel, not by the time along the reference; a map indexed by (x, y, θ) serves any path that
/// revisits a place (a circle, a lemniscate's crossing, a path driven backwards), is off where the
/// robot has never been, and stays valid when the reference's timing changes. It is a kernel
/// regression on a grid (Nadaraya–Watson with a trilinear kernel, θ periodic): each sample is
/// splatted on the 8 corners of its cell with weights w_i (Σ w_i = 1) times the distance travelled
/// since the last frame in cells (|Δp| / cell_size), so a corner's weight W counts passes over it
/// (≈ 0.25–0.5 per pass, whatever the speed; a robot standing still teaches nothing); W is capped at
/// `memory_passes` (forgetting: beyond it the corner is an exponential average over that many).
///
/// Use (iterative learning control with a phase lead): the observer's estimate ŝ(t) follows the
/// true skid with a lag; the memory M(p) holds what it estimated at place p on earlier laps.
/// With ŝ(t) ≈ M(q(t)) + r (r: what the memory misses, slowly varying) and the true skid over the
/// coming interval ≈ what the observer will estimate `lead` later, the law is fed
///     s_ff = ŝ(t) + c · sat(M(q̂(t + h + lead)) − M(q(t))),
/// q̂ the pose predicted along the reference. On a uniform floor the difference is zero: the
/// memory cannot change what the observer alone does. c ∈ [0, max_share] is the confidence of
/// the two look-ups (weight over `confident_passes`, faded by the spread of the
/// samples over `disagreement`), 0 off the grid; sat limits the correction to max_correction.
///
/// Map file (`map_file`, text, one record per line, '#' starts a comment line):
///   vfo-skid-memory 1
///   grid <centre_x [m]> <centre_y [m]> <cell_size [m]> <cells per side> <heading_bins>
///   <ix> <iy> <ih> <W [passes]> <S_vx> <S_vy> <S_ω> <Q_vx> <Q_vy> <Q_ω> <K_vx> <K_vy> <K_ω>
/// one line per cell with W > 0: S = Σ w·s (s = [v_sx^l, v_sy^l] [m/s] in the robot frame, ω_s
/// [rad/s]: the estimator's error), Q = Σ w·s², K = Σ w·k (k: the skid itself, same units); corner (ix, iy) lies at centre + (i − (cells − 1)/2)·cell_size, heading bin
/// ih at θ = ih·2π/heading_bins. Doubles are written with 17 significant digits (exact round trip).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vfo {

struct LearningParams {
  bool enabled = false;  ///< learn and use the skid memory (off: the loop is the observer alone)
  double cell_size = 0.05;  ///< grid spacing over the floor [m]
  double extent = 6.0;      ///< side of the square mapped region, centred on the reference's [m]
  int heading_bins = 8;     ///< heading bins over 2π (the skid depends on the direction of travel)
  /// How much further along the reference than the law's instant the memory is read [s].
  double lead = 0.0;
  /// Window over which the skid the robot really had is measured after the fact (the displacement
  /// over it minus the commanded one, attributed to its centre) [s].
  double smoothing_window = 0.05;
  double memory_passes = 2.0;     ///< cap on a corner's weight W: the forgetting horizon [passes]
  double confident_passes = 0.5;  ///< weight W of full confidence [passes]
  /// Spread of the samples at a place (RMS of the lateral skid) at which the confidence halves [m/s].
  double disagreement = 0.03;
  /// Largest confidence c ∈ [0, 1] given to the memory [-]: a learning gain below 1 keeps the
  /// lap-to-lap loop through the skid's response to the compensation (wheel lag, grip) stable.
  double max_share = 0.5;
  double max_correction = 0.5;     ///< largest |ΔM| per axis of the velocity skid [m/s]
  double max_yaw_correction = 1.0; ///< largest |ΔM| of the yaw skid [rad/s]
  /// Map read at construction (empty: start empty); its grid replaces the one above.
  std::string map_file;
};

/// @throws std::invalid_argument naming the field if a value is out of range.
void validate(const LearningParams& params);

/// The memory's answer at one pose.
struct SkidMemorySample {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();  ///< [v_sx^l, v_sy^l, ω_s] [m/s, m/s, rad/s]
  Eigen::Vector3d skid = Eigen::Vector3d::Zero();   ///< the second channel (the skid itself), same units
  double confidence = 0.0;                          ///< in [0, max_share]
};

class SkidMemory {
 public:
  /// The grid centred on (centre_x, centre_y), or the map file's grid and content.
  /// @throws std::invalid_argument on a bad parameter or an unreadable / malformed map file.
  SkidMemory(const LearningParams& params, double centre_x, double centre_y);

  /// Adds the value `local` ([v_sx^l, v_sy^l, ω_s]: the estimator's error) and the second channel
  /// `skid` (the skid itself, whose change along the path the loop feeds as v̇_s) observed at pose
  /// [θ, x, y] after travelling `distance` [m] since the last sample.
  /// Off the grid or with a non-finite input: ignored. Never allocates or throws.
  void update(const Eigen::Vector3d& pose, const Eigen::Vector3d& local, const Eigen::Vector3d& skid,
              double distance) noexcept;
  /// The memory at pose [θ, x, y]; confidence 0 off the grid or where nothing was learned.
  SkidMemorySample query(const Eigen::Vector3d& pose) const noexcept;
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
  /// Weight W of corner (ix, iy, ih) [passes] (for plots and tests).
  double weight(int ix, int iy, int ih) const { return cell(ix, iy, ih).w; }
  /// Mean skid stored at corner (ix, iy, ih) (zero where W = 0).
  Eigen::Vector3d mean(int ix, int iy, int ih) const;
  const LearningParams& params() const { return params_; }

 private:
  struct Cell {
    double w = 0.0;
    double s[3] = {0.0, 0.0, 0.0};
    double q[3] = {0.0, 0.0, 0.0};
    double k[3] = {0.0, 0.0, 0.0};
  };
  struct Corners {
    int index[8];
    double weight[8];
  };
  void resize_grid(double cx, double cy, double cell, int n, int nh);
  // The 8 corners of the cell holding pose and their trilinear weights; false off the grid.
  bool corners(const Eigen::Vector3d& pose, Corners& c) const noexcept;
  const Cell& cell(int ix, int iy, int ih) const { return cells_[(static_cast<std::size_t>(ih) * n_ + iy) * n_ + ix]; }

  LearningParams params_;
  double cx_ = 0.0, cy_ = 0.0;  // grid centre [m]
  double cell_ = 0.05;          // [m]
  int n_ = 0;                   // corners per side
  int nh_ = 1;                  // heading bins
  std::vector<Cell> cells_;
};

}  // namespace vfo
