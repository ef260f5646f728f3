// Closed-form solutions for validation (docs/REFERENCE_DERIVATIONS.md gives the derivations).
// Used by the tests, `torslip study`, the run summary and the output's /reference group; never by
// a solver.
// Notation: normal load P, Coulomb coefficient f, contact radius a, stick radius c,
// one-body rotation γ_i = Φ/G_i, relative twist of the pair β = Φ/G_pair.
#pragma once
#include <functional>
#include <vector>

namespace torslip::reference {

// Pair shear modulus G_pair = (1/G1 + 1/G2)^-1 (G2 = inf for a rigid counter-body).
double pair_shear_modulus(double G1, double G2);

// ---- Mindlin (no slip), Hertz contact radius a ----
double mindlin_twist(double M, double G, double a);  // γ = 3M/(16 G a³); G_pair gives the pair twist

// ---- Lubkin, Hertz pressure (p0 = 3P/(2πa²)) ----
double lubkin_max_moment(double f, double P, double a);  // 3π f P a / 16
// Moment that gives stick radius c: M = (8/3) f p0 ∫_c^a s² E(k_s) ds, k_s = sqrt(1 − s²/a²).
double lubkin_moment(double c, double f, double P, double a);
// Inverse of lubkin_moment: stick radius for |M| (0 ≤ |M| < M_max; c = 0 at M_max).
double lubkin_stick_radius(double M, double f, double P, double a);
// Twist for moment M (odd in M): γ = 3 f P [K(k) − E(k)] / (4π G a²), k = sqrt(1 − c²/a²).
// |M| ≥ M_max (gross slip) gives ±inf with the sign of M.
double lubkin_twist(double M, double f, double P, double a, double G);
// The same twist from the stick radius: 0 at c = a, +inf at c = 0.
double lubkin_twist_at_stick_radius(double c, double f, double P, double a, double G);
// Circumferential traction at radius r for stick radius c (Pa): f p(r) in the slip annulus,
// (2 f p0 r/π) ∫_c^a E(k_s) ds / (s sqrt(s² − r²)) in the stick disc.
double lubkin_traction(double r, double c, double f, double P, double a);
// Inverse of the twist: the stick radius for the twist |γ| (a at 0, → 0 as |γ| → ∞).
double lubkin_stick_radius_at_twist(double gamma, double f, double P, double a, double G);
// Moment for twist γ on first loading (odd in γ, → ±M_max as |γ| → ∞).
double lubkin_moment_at_twist(double gamma, double f, double P, double a, double G);
// Dissipation per cycle between ±M(c), from the stick radius c at the amplitude:
// W = 4 M γ − 8 ∫_c^a γ(s) |dM/ds| ds, the cycle_dissipation without inverting M; +inf at c = 0.
double lubkin_cycle_dissipation(double c, double f, double P, double a, double G);

// ---- Uniform pressure p = P/(πa²) on a circle ----
double uniform_max_moment(double f, double P, double a);        // 2 f P a / 3
double uniform_moment(double c, double f, double P, double a);  // (4fpa/3)[a² arccos(c/a) + c sqrt(a²−c²)]
double uniform_stick_radius(double M, double f, double P, double a);
// (f p/(2G)) arccosh(a/c), odd in M; ±inf at |M| ≥ M_max.
double uniform_twist(double M, double f, double P, double a, double G);
double uniform_twist_at_stick_radius(double c, double f, double P, double a, double G);
// f p in the slip annulus, (2 f p/π) arctan(r sqrt(a² − c²)/(a sqrt(c² − r²))) in the stick disc.
double uniform_traction(double r, double c, double f, double P, double a);
double uniform_stick_radius_at_twist(double gamma, double f, double P, double a,
                                     double G);  // a/cosh(2Gγ/(fp))
double uniform_moment_at_twist(double gamma, double f, double P, double a, double G);
double uniform_cycle_dissipation(double c, double f, double P, double a, double G);

// ---- Cattaneo–Mindlin: tangential force Q on a Hertz contact at constant P ----
// S = (2 − ν1)/G1 + (2 − ν2)/G2, the tangential compliance sum (0 for a rigid body's term).
double tangential_compliance(double G1, double nu1, double G2, double nu2);
// Relative displacement on first loading (odd in Q): (3 f P S/(16 a)) [1 − (1 − |Q|/(fP))^(2/3)];
// ±inf at |Q| > f P.
double cattaneo_displacement(double Q, double f, double P, double a, double S);
// Stick radius c = a (1 − |Q|/(fP))^(1/3) (0 at |Q| ≥ f P).
double cattaneo_stick_radius(double Q, double f, double P, double a);

// ---- Goodman's approximation: a sphere pressed on a flat with friction, dissimilar bodies ----
// Under monotonic normal loading the stick radius is a fixed fraction of the contact radius. With
// the pressure held Hertzian (the tractions' normal displacements neglected: Goodman's
// approximation, the goodman coupling) the fraction c/a solves |β|/f = (c/a) K'(c/a) / artanh(c/a),
// K' the complete elliptic integral of the first kind of modulus sqrt(1 − c²/a²): 1 at β = 0,
// → 4 exp(−|β|/f) as |β|/f → ∞. It is not Spence's (1975) solution, whose pressure the tractions
// change (for β = 0.5, f = 0.2986 he gives c/a = 0.5, this form 0.62).
double goodman_beta_over_friction(double c_over_a);     // |β|/f for a stick ratio in (0, 1]
double goodman_stick_ratio(double beta_over_friction);  // c/a for |β|/f ≥ 0
// The names these had before (the form was called Spence's), kept as aliases.
inline double spence_beta_over_friction(double c_over_a) { return goodman_beta_over_friction(c_over_a); }
inline double spence_stick_ratio(double beta_over_friction) {
  return goodman_stick_ratio(beta_over_friction);
}

// ---- Masing's rule with Jäger's memory (any odd virgin curve γ_v(M)) ----
// Twist along a branch that started at the reversal (M_r, γ_r): γ_r ± 2 γ_v(|M − M_r|/2).
double masing_branch(const std::function<double(double)>& virgin, double M_r, double gamma_r, double M);
// Dissipation per cycle between ±M*: W = 4 M* γ* − 8 ∫_0^{M*} γ_v dM (γ* = γ_v(M*)).
double cycle_dissipation(const std::function<double(double)>& virgin, double M_star);

// Follows a sequence of moments with Masing's rule and the memory rule (a branch that reaches an
// earlier turning point rejoins the branch interrupted there) from the unloaded state.
class MasingMemory {
 public:
  explicit MasingMemory(std::function<double(double)> virgin);
  double twist(double M);  // advances to M, returns the twist
  // The turning points still remembered, oldest first: with the current M they give the
  // superposition M_1, then each half-span (M_{i+1} − M_i)/2 with the factor 2 (Jäger).
  std::vector<double> turning_points() const;

 private:
  std::function<double(double)> virgin_;
  struct Turn {
    double M, gamma;
  };
  std::vector<Turn> turns_;  // reversal points still remembered, oldest first
  double M_ = 0.0, gamma_ = 0.0;
  int direction_ = 0;
};

}  // namespace torslip::reference
