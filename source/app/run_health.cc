#include <rc_fdem/app/run_health.h>
#include <rc_fdem/app/run_summary.h>
#include <rc_fdem/output/run_log.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace rc_fdem::app
{
  using output::seconds_text;

  RunHealth::RunHealth(const Scene &scene, const Model &model)
    : residual_bound(scene.time.energy_residual_bound)
  {
    double fastest_wave = 0.0;
    for (const auto &mat : scene.materials)
      fastest_wave = std::max(fastest_wave, std::sqrt(mat.young_modulus / mat.density));
    const double initial_speed = find_state_extremes(model.triangles, model.state).largest_speed;
    bound = 10.0 * (initial_speed + fastest_wave);
  }

  RunHealth::RunHealth(const Scene &scene, const double speed_bound)
    : residual_bound(scene.time.energy_residual_bound)
    , bound(speed_bound)
  {}

  void
  RunHealth::check(const energy::EnergyLedger &ledger, const ExplicitSolver &solver) const
  {
    if (!std::isfinite(ledger.residual()))
      throw RunError("the solution is no longer finite at t = " + seconds_text(ledger.time) +
                     solver.failure_site());
    if (ledger.relative_residual() > residual_bound)
      {
        std::ostringstream msg;
        msg << "the energy residual " << ledger.relative_residual()
            << " of the largest energy exceeds 'Time/Energy residual bound' = " << residual_bound
            << " at t = " << seconds_text(ledger.time) << solver.failure_site();
        throw RunError(msg.str());
      }
    const StateExtremes extremes = solver.state_extremes();
    if (extremes.n_inverted > 0 || !(extremes.largest_speed <= bound))
      {
        std::ostringstream msg;
        msg << "at t = " << seconds_text(ledger.time) << " "
            << (extremes.n_inverted > 0 ?
                  std::to_string(extremes.n_inverted) + " triangle(s) inverted" :
                  "a node moves faster than the physical bound " + std::to_string(bound) +
                    " m/s (10 x (fastest initial speed + fastest wave speed))")
            << solver.failure_site();
        throw RunError(msg.str());
      }
  }
} // namespace rc_fdem::app
