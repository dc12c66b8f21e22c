#pragma once

#include <algorithm>
#include <cmath>

namespace rc_fdem::energy
{
  /**
   * The energy balance of a run at one instant, J:
   *   initial + external work = kinetic + strain + bond + viscous + fracture
   *                             + other stored + other dissipated + residual.
   * External work is done by moving constraints and by gravity; the other terms are
   * those of the force passes (contact, bars, interlock), each broken down in history.csv. The residual is what
   * the time integration did not conserve; it is judged against the largest energy
   * the run has seen.
   */
  struct EnergyLedger
  {
    double time          = 0.0;
    double kinetic       = 0.0;
    double strain        = 0.0; // triangles
    double bond          = 0.0; // joints, recoverable
    double viscous       = 0.0; // dissipated by the viscous term
    double fracture      = 0.0; // dissipated by softening joints (work on them - recoverable)
    double other_stored     = 0.0; // force passes: penalty energy of contacts, bars, interlock springs
    double other_dissipated = 0.0; // force passes: friction, plastic work, interlock slip
    double external_work = 0.0;
    double initial       = 0.0; // kinetic + stored energy at t = 0
    double scale         = 0.0; // largest energy magnitude seen so far

    double
    residual() const
    {
      return initial + external_work - (kinetic + strain + bond + viscous + fracture + other_stored + other_dissipated);
    }

    double
    relative_residual() const
    {
      return scale > 0.0 ? std::abs(residual()) / scale : 0.0;
    }

    /** Updates the scale with the current terms. */
    void
    update_scale()
    {
      scale = std::max({scale, std::abs(initial), kinetic + strain + bond + viscous + fracture + other_stored + other_dissipated,
                        std::abs(external_work)});
    }
  };
} // namespace rc_fdem::energy
