#include <rc_fdem/time/effect_costs.h>

#include <algorithm>
#include <cstdio>

namespace rc_fdem
{
  std::string
  EffectCosts::table(const double wall_time, const unsigned long n_steps) const
  {
    std::size_t width = 6;
    for (const auto &name : effect_names)
      width = std::max(width, name.size());
    char        line[512];
    std::string out;
    std::snprintf(line, sizeof line, "  %-*s %10s %7s %12s\n", int(width), "effect", "wall s",
                  "share", "us per step");
    out += line;
    const double steps = std::max(1.0, double(n_steps));
    for (std::size_t i = 0; i < effect_names.size(); ++i)
      {
        std::snprintf(line, sizeof line, "  %-*s %10.3f %6.1f%% %12.2f\n", int(width),
                      effect_names[i].c_str(), effect_seconds[i],
                      wall_time > 0.0 ? 100.0 * effect_seconds[i] / wall_time : 0.0,
                      1e6 * effect_seconds[i] / steps);
        out += line;
      }
    std::snprintf(line, sizeof line, "  %-*s %10.3f %6.1f%% %12.2f", int(width), "sum", total_seconds(),
                  wall_time > 0.0 ? 100.0 * total_seconds() / wall_time : 0.0,
                  1e6 * total_seconds() / steps);
    out += line;
    return out;
  }
} // namespace rc_fdem
