#pragma once

#include <algorithm>
#include <cmath>
#include <string>

namespace rc_fdem::energy
{
  /**
   * The energy balance of a run at one instant, J:
   *   initial + external work + weight handling
   *     = kinetic + strain + bond + viscous + fracture + other stored + other dissipated
   *       + settling + residual.
   * External work is done by moving constraints and by gravity; the other terms are
   * those of the force passes (contact, bars, interlock), each broken down in history.csv. The residual is what
   * the time integration did not conserve; it is judged against the largest energy
   * the run has seen. Weight handling and settling are those of impact sequences
   * (app::ImpactSequence; zero, and adding nothing, in other scenes): the work done by
   * lifting rebounded drop-weights away and placing new ones, and the work removed by
   * the settling stages' damping.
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
    double weight_handling = 0.0; // impact sequences: work of lifting away and placing drop-weights
    double settling        = 0.0; // impact sequences: removed by the settling damping
    double initial       = 0.0; // kinetic + stored energy at t = 0
    double scale         = 0.0; // largest energy magnitude seen so far

    double
    residual() const
    {
      return initial + external_work + weight_handling -
             (kinetic + strain + bond + viscous + fracture + other_stored + other_dissipated + settling);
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
      scale = std::max({scale, std::abs(initial),
                        kinetic + strain + bond + viscous + fracture + other_stored + other_dissipated + settling,
                        std::abs(external_work), std::abs(weight_handling)});
    }
  };

  /**
   * One force pass's share of EnergyLedger::other_stored and other_dissipated, under its
   * effect name (summary.json "energy" lists them; history.csv has each pass's own columns).
   */
  struct PassEnergy
  {
    std::string effect;
    double      stored = 0.0, dissipated = 0.0; // J
  };
} // namespace rc_fdem::energy
