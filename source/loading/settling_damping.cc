#include <rc_fdem/checkpoint/checkpoint_file.h>
#include <rc_fdem/loading/settling_damping.h>

namespace rc_fdem::loading
{
  double
  kinetic_energy(const NodalState &state, const bool free_directions_only)
  {
    // summed in the vector lanes: a fixed order, the same on any number of threads (the
    // rest criterion asks for it at every step while the midspan is slow)
    const unsigned int  n    = state.n_nodes();
    const double *const mass = state.mass.data(), *const vx = state.vx.data(), *const vy = state.vy.data();
    double              energy = 0.0;
    if (!free_directions_only)
      {
#pragma omp simd reduction(+ : energy)
        for (unsigned int i = 0; i < n; ++i)
          energy += 0.5 * mass[i] * (vx[i] * vx[i] + vy[i] * vy[i]);
        return energy;
      }
    const double *const free_x = state.inverse_mass_x.data(), *const free_y = state.inverse_mass_y.data();
#pragma omp simd reduction(+ : energy)
    for (unsigned int i = 0; i < n; ++i)
      energy += 0.5 * mass[i] * ((free_x[i] > 0.0 ? vx[i] * vx[i] : 0.0) + (free_y[i] > 0.0 ? vy[i] * vy[i] : 0.0));
    return energy;
  }

  void
  SettlingDamping::switch_on_viscous(const double a)
  {
    alpha = a, kinetic = false;
  }

  void
  SettlingDamping::switch_on_kinetic()
  {
    alpha = 0.0, kinetic = true, last_kinetic_energy = 0.0;
  }

  void
  SettlingDamping::switch_off()
  {
    alpha = 0.0, kinetic = false;
  }

  bool
  SettlingDamping::reset_at_kinetic_peak(NodalState &state, const double dt)
  {
    if (!kinetic)
      return false;
    // the kinetic energy of v(n + 1/2) on the free directions (inverse mass 0: fixed,
    // prescribed or lifted away), summed in node order
    const unsigned int n         = state.n_nodes();
    const double       energy    = kinetic_energy(state, true);
    const bool past_peak = energy < last_kinetic_energy;
    last_kinetic_energy  = past_peak ? 0.0 : energy;
    if (!past_peak)
      return false;
    // at rest where v(n + 1/2) is taken, half a drift back: x(n + 1) - v dt / 2. Left at
    // x(n + 1), a reset can pump energy into a mode near its turning point (the leapfrog's
    // invariant ends as the potential at x(n + 1)); from the midpoint it always falls,
    // by (1 - (omega dt / 2)^2) of the mode's kinetic energy.
    const double half_dt = 0.5 * dt;
    for (unsigned int i = 0; i < n; ++i)
      {
        if (state.inverse_mass_x[i] > 0.0)
          state.x[i] -= half_dt * state.vx[i], state.vx[i] = 0.0;
        if (state.inverse_mass_y[i] > 0.0)
          state.y[i] -= half_dt * state.vy[i], state.vy[i] = 0.0;
      }
    removed += energy;
    return true;
  }

  void
  SettlingDamping::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("alpha", alpha);
    out.write("kinetic", static_cast<unsigned int>(kinetic));
    out.write("last_kinetic_energy", last_kinetic_energy);
    out.write("removed", removed);
  }

  void
  SettlingDamping::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    alpha   = in.read_value<double>("alpha");
    kinetic             = in.read_value<unsigned int>("kinetic") != 0;
    last_kinetic_energy = in.read_value<double>("last_kinetic_energy");
    removed             = in.read_value<double>("removed");
  }
} // namespace rc_fdem::loading
