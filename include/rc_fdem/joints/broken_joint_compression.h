#pragma once

// The compression of a joint broken at both points: the penalty on the faces' overlap
// along the whole edge, not at its two Gauss points (doc/theory/concrete_joint.md 11).
//
// The opening is linear along the edge, e(t) = e0 + (e1 - e0) t for t in [0, 1] from
// the first end to the second, and the energy is the penalty's exact integral over
// the closed part:
//   E = area (k / 2) I(e0, e1),   I = integral over [0, 1] of min(e(t), 0)^2 dt.
// Where both ends are closed, I = (e0^2 + e0 e1 + e1^2) / 3, which is what the two
// Gauss points give. Where only one end is closed, the Gauss points can both lie in
// the open part while the closed end is deep in the other face: a fragment hinged
// about one Gauss point turned into its neighbour with nothing to stop it (the 600 kg
// SS1a blow-up, doc/verification_stability.md 3). The exact integral sees it.

namespace rc_fdem::joints
{
  struct BrokenJointCompression
  {
    double energy;     // J
    double force[2];   // dE / de0, dE / de1 (N; negative in compression)
  };

  /** e0, e1: the openings at the two ends (m); stiffness_area = area x p_n / h (N/m). */
  inline BrokenJointCompression
  broken_joint_compression(const double e0, const double e1, const double stiffness_area) noexcept
  {
    const double half_ka = 0.5 * stiffness_area;
    if (e0 >= 0.0 && e1 >= 0.0)
      return {0.0, {0.0, 0.0}};
    if (e0 <= 0.0 && e1 <= 0.0)
      return {half_ka * (e0 * e0 + e0 * e1 + e1 * e1) / 3.0,
              {half_ka * (2.0 * e0 + e1) / 3.0, half_ka * (e0 + 2.0 * e1) / 3.0}};
    // one end closed (c < 0), the other open (o > 0): closed over the fraction -c / (o - c)
    const bool   first_closed = e0 < 0.0;
    const double c = first_closed ? e0 : e1, o = first_closed ? e1 : e0;
    const double span = o - c, inv_span2 = 1.0 / (span * span);
    const double energy       = -half_ka * c * c * c / (3.0 * span);
    const double force_closed = -half_ka * c * c * (3.0 * o - 2.0 * c) * inv_span2 / 3.0;
    const double force_open   = half_ka * c * c * c * inv_span2 / 3.0;
    return first_closed ? BrokenJointCompression{energy, {force_closed, force_open}} :
                          BrokenJointCompression{energy, {force_open, force_closed}};
  }
} // namespace rc_fdem::joints
