#pragma once
/// @file
/// Wheel–ground and support–ground friction parameters, and the presets for the grounds of the
/// paper's experiments (Michałek et al. 2009, Sec. 4.3: A teflon-like, B porous veneered,
/// C smooth varnished) plus an "adhesive" ground on which the plant reproduces the nominal
/// kinematics (1).
///
/// Friction law (used by Mtv3Plant): regularised Coulomb / creep law. For a contact with slip
/// velocity s = (contact-point velocity − rim velocity) in the robot frame, the scaled slip is
/// s̃ = (s_x / creep_longitudinal, s_y / creep_lateral) and the force is
///   F = −μ N tanh(|s̃|) s̃ / |s̃|,
/// i.e. linear creep (slope μN / v_creep) for small slip, saturating at the Coulomb limit μN,
/// with one friction circle shared by both directions. Sources: the tanh regularisation of
/// Coulomb friction, Andersson, Söderberg and Björklund, "Friction models for sliding dry,
/// boundary and fluid lubricated contacts", Tribology International 40 (2007) 580–587; the
/// combined-slip friction circle with a linear small-slip range as in Pacejka, "Tyre and
/// Vehicle Dynamics" (2002), which the paper cites. The passive support uses the same law with
/// one creep speed (support_creep) and μ = support_mu.
///
/// Non-uniform grounds: with mu_variation > 0 both μ and support_mu are scaled, at each
/// contact's position in the global frame, by the same random friction field
/// μ(x, y)/μ0 = max(1 + mu_variation · f(x, y), 0.1) of friction_field.hpp (f smooth, zero
/// mean, unit RMS, patches of size patch_size, realisation chosen by field_seed).

#include <cstdint>
#include <array>
#include <string>
#include <vector>

namespace vfo {

/// Friction parameters of one ground. All fields are validated by Mtv3Plant (constructor and
/// set_ground), not here.
struct GroundParams {
  std::string name = "custom";          // preset name, for messages and logs
  double mu = 0.5;                      // [-] wheel–ground Coulomb coefficient (saturation μN)
  double creep_longitudinal = 0.05;     // [m/s] wheel longitudinal slip speed at which the force reaches tanh(1)=76 % of μN
  double creep_lateral = 0.1;           // [m/s] same, lateral direction (tyre side slip is softer than longitudinal)
  double support_mu = 0.3;              // [-] Coulomb coefficient of the passive support (skid/caster) sliding on the ground
  double support_creep = 0.01;          // [m/s] regularisation speed of the support friction (≈ Coulomb above a few cm/s)
  double mu_variation = 0.0;            // [-] relative RMS of μ and support_mu over the ground, in [0, 1]; 0 = uniform
  double patch_size = 0.2;              // [m] size of the friction patches (2× the Gaussian correlation length of the field)
  std::uint64_t field_seed = 1;         // [-] seed of the friction field's realisation
  bool field_grid = true;               // the plant samples the field from its interpolation grid (false: the exact mode sums at every step; for checking the grid)
};

/// Returns the preset "A", "B", "C" or "adhesive"; the values and the open-loop skid they
/// produce are listed in ground.cpp.
/// @throws std::invalid_argument for any other name.
GroundParams ground_preset(const std::string& name);

/// The checks of the plant and the friction field on a ground.
/// @throws std::invalid_argument naming the field and value.
void validate(const GroundParams& g);

/// The grounds of the paper's experiment (section 4), presets of ground_preset().
inline constexpr std::array<const char*, 3> kPaperGrounds{"A", "B", "C"};

/// The preset names in order ("A", "B", "C", "adhesive"): the one list every shell reads.
std::vector<std::string> ground_preset_names();

}  // namespace vfo
