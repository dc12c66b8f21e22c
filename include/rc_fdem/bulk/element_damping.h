#pragma once

namespace rc_fdem::bulk
{
  /**
   * The highest free mode of one constant-strain triangle with its lumped mass (every
   * triangle owns its three nodes), and what a viscosity eta does to it. The viscous
   * Cauchy stress eta D is not proportional to the elastic stress (it has no lambda
   * term), so the damping ratio is the mode's Rayleigh quotient
   *   zeta = phi^T C phi / (2 omega m phi^T phi),
   * phi the mode, C the triangle's viscosity matrix, m the node mass: exact for that
   * mode, first order for the modes near it (doc/theory/time_integration.md).
   */
  struct TriangleHighestMode
  {
    double omega               = 0.0; // rad/s
    double ratio_per_viscosity = 0.0; // damping ratio of the mode per unit eta, 1 / (Pa s)
  };

  /**
   * grad: the reference gradients of the three shape functions (1/m), lambda, mu: the
   * Lame constants of the 2D model (Pa), volume: area x thickness (m^3), node_mass: the
   * mass of each of its nodes (kg).
   */
  TriangleHighestMode
  triangle_highest_mode(const double (&grad)[3][2], double lambda, double mu, double volume,
                        double node_mass);

  /** The viscosity that damps the triangle's highest mode at `ratio` of critical, Pa s. */
  inline double
  viscosity_for_damping_ratio(const TriangleHighestMode &mode, const double ratio)
  {
    return ratio / mode.ratio_per_viscosity;
  }
} // namespace rc_fdem::bulk
