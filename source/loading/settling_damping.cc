#include <rc_fdem/checkpoint/checkpoint_file.h>
#include <rc_fdem/loading/settling_damping.h>

namespace rc_fdem::loading
{
  SettlingDamping::SettlingDamping(const unsigned int n_nodes)
    : last_fx(n_nodes, 0.0)
    , last_fy(n_nodes, 0.0)
  {}

  void
  SettlingDamping::set_coefficient(const double a)
  {
    alpha = a;
  }

  void
  SettlingDamping::add_forces(const NodalState &state, NodalLoads &loads, double, const double dt, bool)
  {
    const unsigned int n = state.n_nodes();
    if (pending)
      {
        // the last step's forces moved through v(n - 1/2) dt: the velocities now
        double work = 0.0;
        for (unsigned int i = 0; i < n; ++i)
          work += last_fx[i] * state.vx[i] + last_fy[i] * state.vy[i];
        removed -= dt * work;
        pending = false;
      }
    if (alpha <= 0.0)
      return;
    for (unsigned int i = 0; i < n; ++i)
      {
        // not on fixed or prescribed directions (inverse mass 0): a moving constraint's
        // reaction would book the force's work a second time
        last_fx[i] = state.inverse_mass_x[i] > 0.0 ? -alpha * state.mass[i] * state.vx[i] : 0.0;
        last_fy[i] = state.inverse_mass_y[i] > 0.0 ? -alpha * state.mass[i] * state.vy[i] : 0.0;
        loads.fx[i] += last_fx[i];
        loads.fy[i] += last_fy[i];
      }
    pending = true;
  }

  void
  SettlingDamping::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("alpha", alpha);
    out.write("pending", static_cast<unsigned int>(pending));
    out.write("last_fx", last_fx);
    out.write("last_fy", last_fy);
    out.write("removed", removed);
  }

  void
  SettlingDamping::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    alpha   = in.read_value<double>("alpha");
    pending = in.read_value<unsigned int>("pending") != 0;
    in.read_sized("last_fx", last_fx, last_fx.size());
    in.read_sized("last_fy", last_fy, last_fy.size());
    removed = in.read_value<double>("removed");
  }
} // namespace rc_fdem::loading
