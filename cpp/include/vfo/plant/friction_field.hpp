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

#include <array>
#include <cstdint>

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
  FrictionField(double mu_variation, double patch_size, std::uint64_t seed);

  /// The unit field f(x, y) [-] (global frame, x, y [m]); 0 everywhere on a uniform ground.
  double shape(double x, double y) const noexcept;

  /// μ(x, y)/μ0 = max(1 + a f(x, y), kMinFactor); exactly 1.0 when mu_variation is 0.
  double factor(double x, double y) const noexcept;

  /// factor() at the three points (x[i], y[i]) into out[i], bit for bit, in one pass (the three
  /// sums over modes interleave instead of waiting on each other).
  void factors(const double (&x)[3], const double (&y)[3], double (&out)[3]) const noexcept;

  double mu_variation() const noexcept { return amplitude_; }
  bool uniform() const noexcept { return amplitude_ == 0.0; }

 private:
  // Mode wave vectors and phases, stored as separate arrays so that the per-mode cosines are
  // independent lanes the compiler can vectorise.
  std::array<double, kModes> kx_{};     // [rad/m]
  std::array<double, kModes> ky_{};     // [rad/m]
  std::array<double, kModes> phase_{};  // [rad]
  double amplitude_ = 0.0;  // a [-]
};

}  // namespace vfo
