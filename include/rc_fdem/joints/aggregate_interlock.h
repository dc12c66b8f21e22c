#pragma once

// Aggregate interlock across a broken concrete joint (doc/theory/concrete_joint.md,
// "Aggregate interlock"): not in the paper. Once a joint has broken, the rough faces
// of a real crack still carry shear by aggregate particles that bridge the opening.
// The limit is the crack-shear stress of the Modified Compression Field Theory
// (Vecchio and Collins, ACI J. 83 (1986) 219) at zero normal stress,
//
//     tau_max(w) = 0.18 sqrt(f_c) / (0.31 + 24 w / (a + 16))     (MPa, mm),
//
// tapered by (1 - w / a) so that it reaches zero, with no jump, where the opening
// passes the largest aggregate a. Below the limit the faces stick on a tangential
// spring; past it they slide and dissipate (a return mapping, like friction).
// Compression across the crack is left to contact, whose Coulomb friction adds to
// this term.

#include <cmath>
#include <stdexcept>

namespace rc_fdem::joints
{
  struct AggregateInterlockParameters
  {
    double strength_at_closure = 0.0; // 0.18 sqrt(f_c) / 0.31, Pa
    double opening_scale       = 0.0; // (a + 16 mm) / 24, m: the MCFT term is 0.31 + w / scale
    double aggregate_size      = 0.0; // a, m: no interlock at openings of a or more
  };

  /** From f_c [Pa] and the largest aggregate a [m]; throws std::invalid_argument naming the bad one. */
  inline AggregateInterlockParameters
  make_aggregate_interlock_parameters(const double compressive_strength, const double aggregate_size)
  {
    if (!(compressive_strength > 0.0) || !std::isfinite(compressive_strength))
      throw std::invalid_argument("the compressive strength must be positive for aggregate interlock");
    if (!(aggregate_size > 0.0) || !std::isfinite(aggregate_size))
      throw std::invalid_argument("the aggregate size must be positive for aggregate interlock");
    AggregateInterlockParameters p;
    // the MCFT formula is in MPa and mm: sqrt(f_c / 1 MPa) MPa
    p.strength_at_closure = 0.18 * std::sqrt(compressive_strength * 1e-6) / 0.31 * 1e6;
    p.opening_scale       = (aggregate_size + 0.016) / 24.0;
    p.aggregate_size      = aggregate_size;
    return p;
  }

  /** Largest shear stress the crack carries at opening w [m] (closed: w = 0), Pa. */
  inline double
  interlock_strength(const AggregateInterlockParameters &p, const double opening)
  {
    const double w = std::max(opening, 0.0);
    if (!(w < p.aggregate_size))
      return 0.0;
    return p.strength_at_closure * 0.31 / (0.31 + w / p.opening_scale) * (1.0 - w / p.aggregate_size);
  }

  /**
   * One integration point of an interlocking crack: the spring's plastic part, and the
   * gap vector d = b - a and traction tau t of the last pass, for the work by the trapezoid
   * of the traction over the gap increment. (Over the sliding increment it would miss the
   * term tau d . dt of a turning frame, which at openings of millimetres is not small.)
   */
  struct InterlockPoint
  {
    double plastic_sliding = 0.0;        // m: the sliding at which the spring is unstressed
    double gap_x = 0.0, gap_y = 0.0;     // m, at the last pass
    double shear = 0.0;                  // Pa, at the last pass
    double traction_x = 0.0, traction_y = 0.0; // Pa: shear t, at the last pass
  };

  /**
   * Shear stress at sliding s and opening w for a point with spring stiffness k
   * [Pa/m]: tau = k (s - s_p), capped at tau_max(w) by moving s_p (return mapping).
   * Updates point.plastic_sliding only.
   */
  inline double
  interlock_shear(const AggregateInterlockParameters &p, const double stiffness, const double opening,
                  const double sliding, InterlockPoint &point)
  {
    const double trial = stiffness * (sliding - point.plastic_sliding);
    const double cap   = interlock_strength(p, opening);
    if (std::abs(trial) <= cap)
      return trial;
    const double tau = trial < 0.0 ? -cap : cap;
    point.plastic_sliding = sliding - tau / stiffness;
    return tau;
  }
} // namespace rc_fdem::joints
