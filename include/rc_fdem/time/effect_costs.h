#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace rc_fdem
{
  /**
   * Wall time each effect of a run took: the triangles, each joint group, each force
   * pass, the threads' waiting, the energy ledger, output. Charged once per effect and
   * step (a clock read costs about 20 ns against a step of 100 us and more), never per
   * element; the timings are read, never fed back, so they cannot change the state.
   */
  class EffectCosts
  {
  public:
    using Clock = std::chrono::steady_clock;

    /** A new effect; returns its index for charge(). */
    unsigned int
    add(const std::string &name)
    {
      effect_names.push_back(name);
      effect_seconds.push_back(0.0);
      return effect_names.size() - 1;
    }

    void
    charge(const unsigned int effect, const double seconds)
    {
      effect_seconds[effect] += seconds;
    }

    /** Charges the time from `since` to now and returns now. */
    Clock::time_point
    charge_since(const unsigned int effect, const Clock::time_point since)
    {
      const auto now = Clock::now();
      effect_seconds[effect] += std::chrono::duration<double>(now - since).count();
      return now;
    }

    const std::vector<std::string> &
    names() const
    {
      return effect_names;
    }
    const std::vector<double> &
    seconds() const
    {
      return effect_seconds;
    }

    double
    total_seconds() const
    {
      double sum = 0.0;
      for (const double s : effect_seconds)
        sum += s;
      return sum;
    }

    /** The effects of `other` after these (a run's own costs after its solver's). */
    void
    append(const EffectCosts &other)
    {
      effect_names.insert(effect_names.end(), other.effect_names.begin(), other.effect_names.end());
      effect_seconds.insert(effect_seconds.end(), other.effect_seconds.begin(),
                            other.effect_seconds.end());
    }

    /** A table, one effect per line: seconds, share of `wall_time`, per step in us. */
    std::string
    table(double wall_time, unsigned long n_steps) const;

  private:
    std::vector<std::string> effect_names;
    std::vector<double>      effect_seconds;
  };
} // namespace rc_fdem
