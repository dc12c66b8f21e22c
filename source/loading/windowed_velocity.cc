#include <rc_fdem/checkpoint/checkpoint_file.h>
#include <rc_fdem/loading/windowed_velocity.h>

#include <algorithm>

namespace rc_fdem::loading
{
  WindowedVelocity::WindowedVelocity(const unsigned int steps, const double dt)
    : ring(std::max(steps, 1u), 0.0)
    , window(ring.size() * dt)
  {}

  void
  WindowedVelocity::restart(const double u)
  {
    std::fill(ring.begin(), ring.end(), u);
    newest = u, position = 0;
  }

  void
  WindowedVelocity::push(const double u)
  {
    // the value `steps` steps ago leaves; the one of the step before becomes the oldest but one
    ring[position] = newest;
    position       = position + 1 == ring.size() ? 0 : position + 1;
    newest         = u;
  }

  void
  WindowedVelocity::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("ring", ring);
    out.write("position", position);
    out.write("newest", newest);
  }

  void
  WindowedVelocity::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    const std::size_t       n = ring.size();
    in.read_sized("ring", ring, n);
    position = in.read_value<unsigned int>("position");
    if (position >= n)
      throw checkpoint::CheckpointError("its window of the probe's motion is damaged (position " +
                                        std::to_string(position) + " of " + std::to_string(n) + ")");
    newest = in.read_value<double>("newest");
  }
} // namespace rc_fdem::loading
