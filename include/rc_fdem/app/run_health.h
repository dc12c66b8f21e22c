#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/energy/energy_ledger.h>
#include <rc_fdem/time/explicit_solver.h>

namespace rc_fdem::app
{
  /**
   * The checks that stop an unsound run, made on history steps (they only read the
   * state, so the state does not depend on the history interval): a non-finite
   * energy, an energy residual past `Time/Energy residual bound`, an inverted
   * triangle, a node faster than the physical bound. Each throws RunError naming the
   * time and the failure site.
   */
  class RunHealth
  {
  public:
    /**
     * The speed bound from the initial state: no node of a sound run moves faster
     * than 10 x (fastest initial speed + fastest wave speed of the materials).
     */
    RunHealth(const Scene &scene, const Model &model);
    /** The same with the bound a checkpoint kept (it is of the run's initial state). */
    RunHealth(const Scene &scene, double speed_bound);

    void
    check(const energy::EnergyLedger &ledger, const ExplicitSolver &solver) const;

    double
    speed_bound() const
    {
      return bound;
    }

  private:
    double residual_bound;
    double bound; // m/s
  };
} // namespace rc_fdem::app
