#include <rc_fdem/app/effects.h>
#include <rc_fdem/app/effects_report.h>
#include <rc_fdem/base/text_format.h>

#include <string>

namespace rc_fdem::app
{
  namespace
  {
    const char *
    role_name(const BodyRole role)
    {
      switch (role)
        {
          case BodyRole::drop_weight:
            return "drop-weight";
          case BodyRole::impact_plate:
            return "impact plate";
          case BodyRole::support:
            return "support, ";
          case BodyRole::hold_down:
            return "hold-down, ";
          default:
            return "deformable";
        }
    }
  } // namespace

  std::string
  effects_report(const Scene &scene, const Model &model)
  {
    std::string out = "  effects switched on:\n";
    out += format("    elastic triangles, %s, thickness %g m:\n",
                  scene.plane == material::PlaneModel::plane_strain ? "plane strain" : "plane stress",
                  scene.thickness);
    for (const auto &b : scene.bodies)
      {
        const auto &m = scene.materials[b.material];
        // supports and hold-downs: how they are held
        std::string role = role_name(b.role);
        if (b.supports())
          role += b.bearing == Bearing::fixed ? std::string("fixed") :
                                                format("%s bearing at (%g, %g)", b.bearing == Bearing::pin ? "pin" : "roller",
                                                       b.bearing_point[0], b.bearing_point[1]);
        out += format("      body %s: %s, material %s (E = %.4g Pa, nu = %g, density %g kg/m^3)%s\n",
                      b.name.c_str(), role.c_str(), m.name.c_str(), m.young_modulus,
                      m.poisson_ratio, m.density,
                      b.mass > 0.0 ? format(", mass %g kg", b.mass).c_str() : "");
      }
    // every other effect the scene asks for, in the table's order (effects.h)
    for (const Effect &effect : effects())
      out += effect.describe(scene, model);
    if (!scene.impacts.stages.empty())
      {
        out += format("    impact sequence: %zu impacts (doc/impact_sequences.md):", scene.impacts.stages.size());
        for (const auto &k : scene.impacts.stages)
          out += format(" %g kg at %g m/s%s", k.mass, k.speed, &k == &scene.impacts.stages.back() ? "" : ",");
        const ImpactStageInput &first = scene.impacts.stages[0];
        out += format("; each ends %s; %s\n",
                      first.ends_at_rest() ? "at rest or at its maximum duration" : "at its maximum duration",
                      first.settling_method == SettlingMethod::kinetic ?
                        "settling by kinetic damping (velocities zeroed at each kinetic-energy peak)" :
                        format("settling damping %g 1/s", first.settling_damping).c_str());
      }
    for (const auto &line : scene.implausible_values_allowed)
      out += "    allowed outside its plausible range ('Model/Allow implausible values'): " + line + "\n";
    if (!model.constraints.empty())
      out += format("    %zu constraint(s), %zu probe(s)\n", model.constraints.size(), model.probes.size());
    return out;
  }
} // namespace rc_fdem::app
