#include "vfo/plant/friction_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <utility>

#include <sys/mman.h>

#include "../util/target_clones.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// SplitMix64 (Steele, Lea and Flood, OOPSLA 2014): a portable, well-mixed 64-bit stream.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform on [0, 1) from the top 53 bits.
double uniform01(std::uint64_t& state) {
  return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
}

}  // namespace

FrictionField::FrictionField(double mu_variation, double patch_size, std::uint64_t seed, GridSharing sharing) {
  require_in_range("GroundParams.mu_variation", mu_variation, 0.0, 1.0);
  require_positive("GroundParams.patch_size", patch_size);
  amplitude_ = mu_variation;
  // Covariance exp(−r²/(2ℓ²)) ↔ wave vectors ~ N(0, I/ℓ²); |k| is Rayleigh(1/ℓ) with quantile
  // function (1/ℓ) sqrt(−2 ln(1 − P)), taken at the mid-quantiles P = (i + ½)/N.
  const double inv_length = 2.0 / patch_size;  // 1/ℓ [rad/m]
  std::uint64_t state = seed;
  for (int i = 0; i < kModes; ++i) {
    const double quantile = (static_cast<double>(i) + 0.5) / kModes;
    const double radius = inv_length * std::sqrt(-2.0 * std::log(1.0 - quantile));
    const double direction = kTwoPi * uniform01(state);
    kx_[i] = radius * std::cos(direction);
    ky_[i] = radius * std::sin(direction);
    phase_[i] = kTwoPi * uniform01(state);
  }
  if (amplitude_ > 0.0) {
    if (sharing == GridSharing::kShared) grid_ = shared_grid(patch_size, seed);
    if (sharing == GridSharing::kPrivate) grid_ = make_grid(patch_size);
  }
}

FrictionField::Mapping::Mapping(std::size_t size) {
  void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p != MAP_FAILED) {
    data = p;
    bytes = size;
  }
}

FrictionField::Mapping& FrictionField::Mapping::operator=(Mapping&& other) noexcept {
  if (this != &other) {
    if (data != nullptr) ::munmap(data, bytes);
    data = other.data;
    bytes = other.bytes;
    other.data = nullptr;
    other.bytes = 0;
  }
  return *this;
}

FrictionField::Mapping::~Mapping() {
  if (data != nullptr) ::munmap(data, bytes);
}

FrictionField::Grid::Grid(double grid_step, int half_cells)
    : step(grid_step), inv_step(1.0 / grid_step), half(half_cells), side(2 * half_cells) {
  const std::size_t count = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
  memory = Mapping(count * sizeof(Cell));
  cells = static_cast<Cell*>(memory.data);  // null if there is no address space: exact sums
}

std::shared_ptr<FrictionField::Grid> FrictionField::make_grid(double patch_size) {
  const double step = patch_size / kGridPerPatch;
  // Cells up to ±4 m from the origin where the patches are large enough, never more than
  // kGridMaxHalf per side; beyond it (a larger or tiny-patch workspace) the exact sums.
  const int half = static_cast<int>(std::min(static_cast<double>(kGridMaxHalf), std::ceil(4.0 / step)));
  return std::make_shared<Grid>(step, half);
}

std::shared_ptr<FrictionField::Grid> FrictionField::shared_grid(double patch_size, std::uint64_t seed) {
  struct Registry {
    std::mutex mutex;
    std::map<std::pair<std::uint64_t, std::uint64_t>, std::weak_ptr<Grid>> grids;
    std::deque<std::shared_ptr<Grid>> recent;  // the last kKept grids handed out stay alive
  };
  constexpr std::size_t kKept = 4;
  // Never destroyed: a plant in another static object may outlive any static registry.
  static Registry* registry = new Registry;
  std::uint64_t patch_bits;
  std::memcpy(&patch_bits, &patch_size, sizeof patch_bits);
  const std::lock_guard<std::mutex> guard(registry->mutex);
  std::shared_ptr<Grid>& keep = registry->recent.emplace_back();
  std::weak_ptr<Grid>& slot = registry->grids[{patch_bits, seed}];
  keep = slot.lock();
  if (!keep) {
    keep = make_grid(patch_size);
    slot = keep;
  }
  std::shared_ptr<Grid> grid = keep;
  if (registry->recent.size() > kKept) registry->recent.pop_front();
  return grid;
}

namespace {

// cos(a) to ~1e-9 from + and × only: a is reduced to r ∈ [−π, π], then cos r = 1 − 2 sin²(r/2)
// with sin by its Taylor series to degree 15 on [−π/2, π/2] (remainder < 1e-9). The field is
// evaluated at three contacts in every RK4 step, and this inlined, branch-free form lets the
// compiler vectorise the sum over modes, where std::cos made it cost most of the run time.
inline double field_cos(double a) noexcept {
  constexpr double kInvTwoPi = 0.15915494309189533577;
  constexpr double kTwoPi = 6.28318530717958647693;
  // Round to the nearest integer by adding and removing 1.5·2⁵² (exact for |a| < 2⁵⁰ rad under
  // IEEE round-to-nearest): unlike std::floor it is plain arithmetic, so it vectorises.
  constexpr double kRoundMagic = 6755399441055744.0;
  const double turns = (a * kInvTwoPi + kRoundMagic) - kRoundMagic;
  const double r = a - kTwoPi * turns;
  const double h = 0.5 * r;
  const double h2 = h * h;
  const double sin_h =
      h * (1.0 + h2 * (-1.0 / 6 + h2 * (1.0 / 120 + h2 * (-1.0 / 5040 + h2 * (1.0 / 362880 +
      h2 * (-1.0 / 39916800 + h2 * (1.0 / 6227020800 + h2 * (-1.0 / 1307674368000))))))));
  return 1.0 - 2.0 * sin_h * sin_h;
}

}  // namespace

VFO_AVX_CLONES
double FrictionField::shape(double x, double y) const noexcept {
  if (amplitude_ == 0.0) return 0.0;
  std::array<double, kModes> terms;
  for (int i = 0; i < kModes; ++i) terms[i] = field_cos(kx_[i] * x + ky_[i] * y + phase_[i]);
  double sum = 0.0;
  for (double term : terms) sum += term;
  return std::sqrt(2.0 / kModes) * sum;
}

VFO_AVX_CLONES
void FrictionField::factors(const double (&x)[3], const double (&y)[3], double (&out)[3]) const noexcept {
  if (amplitude_ == 0.0) {
    out[0] = out[1] = out[2] = 1.0;
    return;
  }
  std::array<double, kModes> terms[3];
  for (int p = 0; p < 3; ++p) {
    for (int i = 0; i < kModes; ++i) terms[p][i] = field_cos(kx_[i] * x[p] + ky_[i] * y[p] + phase_[i]);
  }
  double sum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < kModes; ++i) {  // each sum in the order of shape()
    for (int p = 0; p < 3; ++p) sum[p] += terms[p][i];
  }
  for (int p = 0; p < 3; ++p) out[p] = std::max(1.0 + amplitude_ * (std::sqrt(2.0 / kModes) * sum[p]), kMinFactor);
}


// (sin a = cos(a − π/2) through the same polynomial as shape().)
void FrictionField::node_values(int i, int j, double (&out)[4]) const noexcept {
  constexpr double kHalfPi = 1.5707963267948966;
  const double x = (i - grid_->half) * grid_->step;
  const double y = (j - grid_->half) * grid_->step;
  std::array<double, kModes> cosines, sines;
  for (int m = 0; m < kModes; ++m) {
    const double a = kx_[m] * x + ky_[m] * y + phase_[m];
    cosines[m] = field_cos(a);
    sines[m] = field_cos(a - kHalfPi);
  }
  double f = 0.0, fx = 0.0, fy = 0.0, fxy = 0.0;
  for (int m = 0; m < kModes; ++m) {
    f += cosines[m];
    fx -= kx_[m] * sines[m];
    fy -= ky_[m] * sines[m];
    fxy -= kx_[m] * ky_[m] * cosines[m];
  }
  const double norm = std::sqrt(2.0 / kModes);
  const double h = grid_->step;
  out[0] = norm * f;
  out[1] = norm * fx * h;
  out[2] = norm * fy * h;
  out[3] = norm * fxy * h * h;
}

namespace {

// out = a b, or a bᵀ when b_transposed; each sum in index order.
void multiply4(const double (&a)[4][4], const double (&b)[4][4], bool b_transposed, double (&out)[4][4]) noexcept {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      double sum = 0.0;
      for (int m = 0; m < 4; ++m) sum += a[r][m] * (b_transposed ? b[c][m] : b[m][c]);
      out[r][c] = sum;
    }
  }
}

}  // namespace

// The bicubic Hermite polynomial of the cell from its four corner nodes: C = A G Aᵀ with the
// 1-D Hermite matrix A (monomial coefficients of [p0, p1, p0', p1']) and G the corners' values
// and step-scaled derivatives (rows u: p0, p1, p0', p1'; columns v likewise). Out of line: it
// runs once per cell.
__attribute__((noinline)) void FrictionField::fill_cell(std::size_t k, int i, int j) noexcept {
  double n[2][2][4];  // [u node][v node][f, f_u, f_v, f_uv]
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) node_values(i + a, j + b, n[a][b]);
  }
  double g[4][4];
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      g[a][b] = n[a][b][0];
      g[a][b + 2] = n[a][b][2];
      g[a + 2][b] = n[a][b][1];
      g[a + 2][b + 2] = n[a][b][3];
    }
  }
  static constexpr double kA[4][4] = {{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}};
  double ag[4][4], coefficients[4][4];
  multiply4(kA, g, false, ag);
  multiply4(ag, kA, true, coefficients);
  // The fill mark: a filled cell never has c[0][0] with all bits zero (mmap's zero pages); an
  // exact +0 becomes −0, which leaves every sample's value and bits unchanged (−0 + x = x; an
  // all-zero sum gives 1 + a·(±0) = 1).
  std::uint64_t bits;
  std::memcpy(&bits, &coefficients[0][0], sizeof bits);
  if (bits == 0) coefficients[0][0] = -0.0;
  Grid& grid = *grid_;
  while (grid.lock.test_and_set(std::memory_order_acquire)) {
  }  // another plant is filling a cell (≈ 1 µs)
  Cell& cell = grid.cells[k];
  if (is_empty(cell)) {
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        if (r != 0 || c != 0) cell.c[r][c] = coefficients[r][c];
      }
    }
    __atomic_store(&cell.c[0][0], &coefficients[0][0], __ATOMIC_RELEASE);  // publishes the cell
    grid.filled.fetch_add(1, std::memory_order_relaxed);
  }
  grid.lock.clear(std::memory_order_release);
}

VFO_AVX_CLONES
void FrictionField::sampled_factors(const double (&x)[3], const double (&y)[3], double (&out)[3]) noexcept {
  if (amplitude_ == 0.0) {
    out[0] = out[1] = out[2] = 1.0;
    return;
  }
  double gx[3], gy[3];
  if (!grid_ || grid_->cells == nullptr) {  // no address space for the grid: the exact sums
    factors(x, y, out);
    return;
  }
  const Grid& grid = *grid_;
  bool inside = true;
  for (int p = 0; p < 3; ++p) {
    gx[p] = x[p] * grid.inv_step + grid.half;
    gy[p] = y[p] * grid.inv_step + grid.half;
    inside = inside && gx[p] >= 0.0 && gy[p] >= 0.0 && gx[p] < grid.side && gy[p] < grid.side;
  }
  if (!inside) {  // off the grid (or not finite, or no grid): the exact sums
    factors(x, y, out);
    return;
  }
  for (int p = 0; p < 3; ++p) {
    const int i = static_cast<int>(gx[p]);
    const int j = static_cast<int>(gy[p]);
    const double u = gx[p] - i;
    const double v = gy[p] - j;
    const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.side) + static_cast<std::size_t>(i);
    if (is_empty(grid.cells[k])) fill_cell(k, i, j);
    const Cell& cell = grid.cells[k];
    // q_b = Σ_a c[a][b] u^a (four lanes b), then f = Σ_b q_b v^b.
    double q[4];
    for (int b = 0; b < 4; ++b) q[b] = cell.c[0][b] + u * (cell.c[1][b] + u * (cell.c[2][b] + u * cell.c[3][b]));
    const double f = q[0] + v * (q[1] + v * (q[2] + v * q[3]));
    out[p] = std::max(1.0 + amplitude_ * f, kMinFactor);
  }
}

double FrictionField::sampled_factor(double x, double y) noexcept {
  const double xs[3] = {x, x, x}, ys[3] = {y, y, y};
  double out[3];
  sampled_factors(xs, ys, out);
  return out[0];
}

double FrictionField::factor(double x, double y) const noexcept {
  if (amplitude_ == 0.0) return 1.0;
  return std::max(1.0 + amplitude_ * shape(x, y), kMinFactor);
}

}  // namespace vfo
