#include <rc_fdem/checkpoint/checkpoint_file.h>
#include <rc_fdem/loading/settling_damping.h>

#include <limits>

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

  FreeMomentum
  free_momentum(const NodalState &state)
  {
    const unsigned int  n    = state.n_nodes();
    const double *const mass = state.mass.data(), *const vx = state.vx.data(), *const vy = state.vy.data();
    const double *const free_x = state.inverse_mass_x.data(), *const free_y = state.inverse_mass_y.data();
    double              px = 0.0, py = 0.0, mx = 0.0, my = 0.0;
#pragma omp simd reduction(+ : px, py, mx, my)
    for (unsigned int i = 0; i < n; ++i)
      {
        const double in_x = free_x[i] > 0.0 ? mass[i] : 0.0, in_y = free_y[i] > 0.0 ? mass[i] : 0.0;
        px += in_x * vx[i], mx += in_x;
        py += in_y * vy[i], my += in_y;
      }
    return {px, py, mx, my};
  }

  void
  SettlingDamping::switch_on_viscous(const double a, const unsigned int rebounds, const double descent_speed)
  {
    switch_on(false, a, rebounds, descent_speed);
  }

  void
  SettlingDamping::switch_on_kinetic(const unsigned int rebounds, const double descent_speed)
  {
    switch_on(true, 0.0, rebounds, descent_speed);
  }

  void
  SettlingDamping::switch_on(const bool kinetic_form, const double a, const unsigned int rebounds,
                             const double descent_speed)
  {
    kinetic = kinetic_form, waiting_alpha = a, alpha = 0.0;
    waiting    = rebounds > 0 ? Waiting::for_rise : Waiting::no;
    tops_left  = rebounds;
    fall_speed = descent_speed, rise_speed = 0.0;
    if (rebounds == 0)
      start_acting();
  }

  void
  SettlingDamping::start_acting()
  {
    waiting = Waiting::no, alpha = waiting_alpha, last_peak_value = 0.0, must_rise = false;
  }

  void
  SettlingDamping::switch_off()
  {
    alpha = waiting_alpha = 0.0, kinetic = false, waiting = Waiting::no, tops_left = 0;
  }

  bool
  SettlingDamping::after_step(NodalState &state, const double dt, const double slow_velocity)
  {
    if (waiting != Waiting::no)
      {
        if (waiting == Waiting::for_rise && slow_velocity > rise_speed)
          waiting = Waiting::for_descent;
        else if (waiting == Waiting::for_fall && slow_velocity < -fall_speed)
          waiting = Waiting::for_rise, rise_speed = fall_speed; // the trough: as wide a margin
        else if (waiting == Waiting::for_descent && slow_velocity <= 0.0) // a top
          {
            if (--tops_left > 0)
              waiting = Waiting::for_fall; // the next rebound to come
            else
              {
                // the top of the last rebound, as the window sees it: the beam may still be
                // slowing into it, so the kinetic form's first peak must follow a rise
                start_acting();
                last_peak_value = std::numeric_limits<double>::infinity(), must_rise = true;
              }
          }
        return false;
      }
    if (!kinetic)
      return false;
    const double value = free_momentum(state).centre_of_mass_energy();
    must_rise          = must_rise && value <= last_peak_value;
    const bool past_peak = !must_rise && value < last_peak_value;
    last_peak_value      = past_peak ? 0.0 : value;
    if (!past_peak)
      return false;
    // at rest where v(n + 1/2) is taken, half a drift back: x(n + 1) - v dt / 2. Left at
    // x(n + 1), a reset can pump energy into a mode near its turning point (the leapfrog's
    // invariant ends as the potential at x(n + 1)); from the midpoint it always falls,
    // by (1 - (omega dt / 2)^2) of the mode's kinetic energy.
    removed += kinetic_energy(state, true);
    const unsigned int n       = state.n_nodes();
    const double       half_dt = 0.5 * dt;
    for (unsigned int i = 0; i < n; ++i)
      {
        if (state.inverse_mass_x[i] > 0.0)
          state.x[i] -= half_dt * state.vx[i], state.vx[i] = 0.0;
        if (state.inverse_mass_y[i] > 0.0)
          state.y[i] -= half_dt * state.vy[i], state.vy[i] = 0.0;
      }
    return true;
  }

  void
  SettlingDamping::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("alpha", alpha);
    out.write("waiting_alpha", waiting_alpha);
    out.write("kinetic", static_cast<unsigned int>(kinetic));
    out.write("waiting", static_cast<unsigned int>(waiting));
    out.write("tops_left", tops_left);
    out.write("fall_speed", fall_speed);
    out.write("rise_speed", rise_speed);
    out.write("last_peak_value", last_peak_value);
    out.write("must_rise", static_cast<unsigned int>(must_rise));
    out.write("removed", removed);
  }

  void
  SettlingDamping::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    alpha           = in.read_value<double>("alpha");
    waiting_alpha   = in.read_value<double>("waiting_alpha");
    kinetic         = in.read_value<unsigned int>("kinetic") != 0;
    const auto wait = in.read_value<unsigned int>("waiting");
    if (wait > static_cast<unsigned int>(Waiting::for_fall))
      throw checkpoint::CheckpointError("its settling state is damaged (waiting " + std::to_string(wait) + ")");
    waiting         = static_cast<Waiting>(wait);
    tops_left       = in.read_value<unsigned int>("tops_left");
    fall_speed      = in.read_value<double>("fall_speed");
    rise_speed      = in.read_value<double>("rise_speed");
    if ((waiting == Waiting::no) != (tops_left == 0))
      throw checkpoint::CheckpointError("its settling state is damaged (waiting " + std::to_string(wait) +
                                        " with " + std::to_string(tops_left) + " rebounds to come)");
    last_peak_value = in.read_value<double>("last_peak_value");
    must_rise       = in.read_value<unsigned int>("must_rise") != 0;
    removed         = in.read_value<double>("removed");
  }
} // namespace rc_fdem::loading
