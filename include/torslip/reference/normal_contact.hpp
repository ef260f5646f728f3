// Closed forms of frictionless normal contact, for validation (Hertz 1882; Johnson, Contact
// Mechanics, ch. 3-5; Sneddon 1965; Ciavarella, Hills and Monno 1998; Westergaard 1939).
// E*: the pair's contact modulus, 1/E* = Σ (1 − ν_i²)/E_i.
#pragma once

namespace torslip::reference {

// Hertz, elliptical contact of the gap A x² + B y² (A <= B, 1/m) under load P: semi-axes a >= b
// (a along x), peak pressure 3P/(2πab), approach δ, from the complete elliptic integrals of the
// eccentricity e² = 1 − b²/a²: B/A = ((a²/b²)E − K)/(K − E), a³ = 3P(K − E)/(2π E* A e²),
// δ = p0 b K/E*. A = B gives the circle a = (3PR/(4E*))^(1/3), δ = a²/R with R = 1/(2A).
struct HertzEllipse {
  double a = 0.0, b = 0.0, p0 = 0.0, approach = 0.0;
};
HertzEllipse hertz_ellipse(double A, double B, double P, double E_star);

// Axisymmetric punch with a flat end of radius b and an edge rounded as (r − b)²/(2ρ), pressed to
// a contact radius c >= b (Sneddon's integrals δ = c ∫_0^c f'(r) dr/√(c² − r²) and
// P = 2E* ∫_0^c r² f'(r) dr/√(c² − r²) for this profile, the axisymmetric form of Ciavarella et
// al.'s rounded punch): with s = √(c² − b²), δ = (c/ρ)(s − b arccos(b/c)) and
// P = (2E*/ρ)[c² s − s³/3 − b((c²/2) arccos(b/c) + (b/2) s)]. b = 0 is Hertz's sphere of radius ρ.
struct RoundedPunch {
  double contact_radius = 0.0, approach = 0.0, P = 0.0;
};
RoundedPunch rounded_punch_at_radius(double c, double b, double rho, double E_star);
// Its pressure at radius r < c (Pa): p(r) = (E*/(πρ)) ∫_{max(r,b)}^c [2√(t² − b²) − b arccos(b/t)]
// dt/√(t² − r²), from Sneddon's p(r) = −(1/π) ∫_r^c G'(t) dt/√(t² − r²) with
// G(t) = E*(δ − t ∫_0^t f'(s) ds/√(t² − s²)); b = 0 is Hertz's (2E*/(πρ))√(c² − r²).
double rounded_punch_pressure(double r, double c, double b, double rho, double E_star);
// The same for a prescribed load P (c found by bisection).
RoundedPunch rounded_punch(double P, double b, double rho, double E_star);

// Westergaard's wavy surface, gap Δ(1 − cos(2πx/λ)) against a flat: full contact from the mean
// pressure p* = π E* Δ/λ on; below it, contact over |x| < a with sin²(πa/λ) = p̄/p*.
double westergaard_full_contact_pressure(double Delta, double lambda, double E_star);
double westergaard_contact_half_width(double mean_pressure, double Delta, double lambda, double E_star);

}  // namespace torslip::reference
