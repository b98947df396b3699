#pragma once
/// @file
/// Spatial non-uniformity of a test ground's friction: patches, seams and dust on the paper's
/// veneer, varnish and teflon sheets (Michałek et al. 2009, Sec. 4.3). The local friction
/// coefficient of a contact at the global position p = (x, y) is
///   μ(p) = μ0 · max(1 + a f(p), kMinFactor),
/// where f is a smooth, zero-mean, unit-RMS random field and a = GroundParams::mu_variation.
///
/// f is a sum of kModes cosine modes (spectral representation of a homogeneous random field,
/// Shinozuka and Deodatis, "Simulation of multi-dimensional Gaussian stochastic fields by
/// spectral representation", Appl. Mech. Rev. 49 (1996) 29–53; the same construction as the
/// "random Fourier features" of Rahimi and Recht, NIPS 2007):
///   f(p) = sqrt(2 / N) Σ_i cos(k_i · p + φ_i),   i = 1..N,
/// with a Gaussian covariance ρ(r) = exp(−r² / (2ℓ²)), ℓ = patch_size / 2. Its spectral density
/// is a 2D Gaussian of standard deviation 1/ℓ in each wavenumber component, so |k_i| follows a
/// Rayleigh law (mean 2.5 / patch_size, i.e. wavelengths ≈ 2.5 patch_size, a high or low patch
/// being about half of that). The radii are placed at the N mid-quantiles of that Rayleigh law
/// (stratified, so every seed has the same radial spectrum and the same correlation length);
/// the directions and the phases are drawn uniformly from a SplitMix64 stream seeded with
/// GroundParams::field_seed (portable: no std:: distributions, whose output is
/// implementation-defined).
///
/// Properties of every realisation (not only of the ensemble): the spatial mean of f over a
/// large area is 0 and its spatial mean square is exactly 1 (the wave vectors are distinct with
/// probability one, so the cross terms average out); the spatial correlation at lag r is
/// (1/N) Σ J0(|k_i| r) ≈ ρ(r): ≈ 0.88 at patch_size/4, ≈ e^-2 = 0.14 at patch_size, ≈ 0 at
/// 3·patch_size (test_friction_field.cpp).
///
/// The floor kMinFactor keeps μ > 0 for any amplitude: μ never drops below 10 % of μ0 (with
/// a = 0.25 that is a 3.6σ dip, hit on a few 1e-4 of the area).
///
/// The plant samples the field through sampled_factors(): bicubic Hermite interpolation on a
/// square grid of step h = patch_size / kGridPerPatch, built from f and its exact derivatives
/// f_x, f_y, f_xy at the nodes (C¹ across cells). A cell's polynomial is computed the first time
/// a contact enters it (the robot re-drives the same ground, so after the first pass a sample
/// costs ≈ 15 multiply-adds instead of kModes cosines) and depends on the cell's index only,
/// so a run is the same bit for bit whatever the order of the visits and whether the grid was
/// warm; that is why one grid per ground can serve every plant of the process (the runs of a
/// sweep, copies, threads). Error: of order (h⁴/384) Σ(k_x⁴ + k_y⁴) sqrt(2/N); the largest mode has |k| h ≈ 0.35 at
/// h = patch_size/16, and the measured error is at most 2.1e-5 of the unit field, ≤ 6e-6 in
/// μ/μ0 on A–C (test_friction_field.cpp). For scale: μ is held over an RK4 step (≤ 1 mm of
/// travel), over which μ/μ0 moves by ≈ 6e-3 on C (RMS gradient a·2√2/patch_size): the
/// interpolation error is three orders below the model's own sampling of μ.

#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace vfo {

class FrictionField {
 public:
  static constexpr int kModes = 24;             ///< number of cosine modes N
  static constexpr double kMinFactor = 0.1;     ///< floor of μ(p)/μ0 [-]

  /// Uniform ground: factor() ≡ 1.
  FrictionField() = default;

  /// @param mu_variation relative RMS amplitude a of the friction (0 = uniform) [-]
  /// @param patch_size   size of the friction patches, 2ℓ of the covariance above [m]
  /// @param seed         seed of the mode directions and phases
  /// @throws std::invalid_argument (naming GroundParams.mu_variation or GroundParams.patch_size)
  ///         unless 0 ≤ mu_variation ≤ 1 and patch_size > 0, both finite.
  enum class GridSharing {
    kShared,   ///< the process's grid for this patch size and seed (see Grid below)
    kPrivate,  ///< a grid of this field and its copies only
    kNone,     ///< no grid: sampled_factors() is factors(), the exact sums
  };
  FrictionField(double mu_variation, double patch_size, std::uint64_t seed,
                GridSharing sharing = GridSharing::kShared);

  /// The unit field f(x, y) [-] (global frame, x, y [m]); 0 everywhere on a uniform ground.
  double shape(double x, double y) const noexcept;

  /// μ(x, y)/μ0 = max(1 + a f(x, y), kMinFactor); exactly 1.0 when mu_variation is 0.
  double factor(double x, double y) const noexcept;

  /// factor() at the three points (x[i], y[i]) into out[i], bit for bit, in one pass (the three
  /// sums over modes interleave instead of waiting on each other).
  void factors(const double (&x)[3], const double (&y)[3], double (&out)[3]) const noexcept;

  /// factors() at the three points from the interpolation grid (see the file comment), filling
  /// the grid cells it needs on first use. Outside the grid (|x|, |y| beyond grid_half_width(),
  /// or not finite) the exact factors(). Allocates nothing (the grid is reserved at
  /// construction, its pages are mapped as the robot reaches them) and throws nothing.
  void sampled_factors(const double (&x)[3], const double (&y)[3], double (&out)[3]) noexcept;
  /// sampled_factors() at one point.
  double sampled_factor(double x, double y) noexcept;

  double mu_variation() const noexcept { return amplitude_; }
  bool uniform() const noexcept { return amplitude_ == 0.0; }
  /// Step h of the interpolation grid [m] (0 on a uniform ground).
  double grid_step() const noexcept { return grid_ ? grid_->step : 0.0; }
  /// The grid covers the square [−w, w]² around the origin, w = this [m].
  double grid_half_width() const noexcept { return grid_ ? grid_->half * grid_->step : 0.0; }
  /// Cells of this field's grid filled so far, by any field sharing it (see Grid below): the
  /// work done in sampled_factors() beyond interpolation.
  std::int64_t grid_cells_filled() const noexcept { return grid_ ? grid_->filled.load() : 0; }

  static constexpr int kGridPerPatch = 16;  ///< grid steps per patch_size
  static constexpr int kGridMaxHalf = 512;  ///< at most 2·512 cells per side (≈ 135 MB of address space, mapped on use)

 private:
  // The bicubic polynomial of one grid cell: f = Σ_ab c[a][b] u^a v^b, (u, v) ∈ [0, 1]² the
  // position in the cell in steps. Two cache lines; the fill mark is in them (see fill_cell).
  struct alignas(64) Cell {
    double c[4][4];
  };
  // Anonymous private mapping of `bytes` zero bytes: the kernel maps a page the first time it is
  // touched, so a large grid costs only the pages the robot reaches (calloc may memset it).
  struct Mapping {
    Mapping() = default;
    explicit Mapping(std::size_t bytes);
    Mapping(const Mapping&) = delete;
    Mapping& operator=(const Mapping&) = delete;
    Mapping(Mapping&& other) noexcept : data(other.data), bytes(other.bytes) { other.data = nullptr; other.bytes = 0; }
    Mapping& operator=(Mapping&& other) noexcept;
    ~Mapping();
    void* data = nullptr;
    std::size_t bytes = 0;
  };
  // The lazily filled grid, one per (patch_size, seed) in the process: every field of that
  // patch size and seed (every plant on that ground, their copies, the runs of a sweep one after
  // the other) shares it, so a cell is filled once per process. A cell's polynomial depends on its
  // index only, so sharing changes no value. Fills are serialised by a spin lock and published
  // by a release store of the cell's mark (c[0][0]); samples read the mark with acquire.
  struct Grid {
    Grid(double grid_step, int half_cells);
    Grid(const Grid&) = delete;
    Grid& operator=(const Grid&) = delete;

    double step = 0.0;       // h [m]
    double inv_step = 0.0;   // 1/h [1/m]
    int half = 0;            // cells −half..half−1 per side
    int side = 0;            // 2 half cells per side
    std::atomic<std::int64_t> filled{0};
    std::atomic_flag lock = ATOMIC_FLAG_INIT;
    Mapping memory;          // side² cells; an all-zero c[0][0] marks a cell not yet filled
    Cell* cells = nullptr;   // into memory; nullptr: no grid (the mapping failed)
  };
  // The process's grid for (patch_size, seed); the last few stay alive between plants.
  static std::shared_ptr<Grid> shared_grid(double patch_size, std::uint64_t seed);
  static std::shared_ptr<Grid> make_grid(double patch_size);

  // f, f_x h, f_y h, f_xy h² at the grid node (i, j) (node i at x = (i − half) h), from the modes.
  void node_values(int i, int j, double (&out)[4]) const noexcept;
  void fill_cell(std::size_t k, int i, int j) noexcept;  // cell k, lower-left node (i, j)
  static bool is_empty(const Cell& cell) noexcept {
    double mark;
    __atomic_load(&cell.c[0][0], &mark, __ATOMIC_ACQUIRE);  // pairs with fill_cell's release store
    return mark == 0.0 && !std::signbit(mark);              // +0: never filled (a filled +0 is stored as −0)
  }

  // Mode wave vectors and phases, stored as separate arrays so that the per-mode cosines are
  // independent lanes the compiler can vectorise.
  std::array<double, kModes> kx_{};     // [rad/m]
  std::array<double, kModes> ky_{};     // [rad/m]
  std::array<double, kModes> phase_{};  // [rad]
  double amplitude_ = 0.0;  // a [-]
  std::shared_ptr<Grid> grid_;  // null on a uniform ground
};

}  // namespace vfo
