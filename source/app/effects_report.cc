#include <rc_fdem/app/effects_report.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <string>

namespace rc_fdem::app
{
  namespace
  {
    std::string
    format(const char *pattern, ...) __attribute__((format(printf, 1, 2)));

    std::string
    format(const char *pattern, ...)
    {
      char    buffer[512];
      va_list args;
      va_start(args, pattern);
      std::vsnprintf(buffer, sizeof buffer, pattern, args);
      va_end(args);
      return buffer;
    }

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
    for (unsigned int i = 0; i < scene.materials.size(); ++i)
      {
        const auto &m = scene.materials[i];
        if (m.viscous_damping > 0.0)
          out += format("    viscous damping: %s %g Pa s\n", m.name.c_str(), m.viscous_damping);
        if (!(m.element_damping_ratio > 0.0))
          continue;
        // the viscosities the ratio gave this material's triangles
        double       lowest = 0.0, highest = 0.0, sum = 0.0;
        unsigned int count  = 0;
        for (unsigned int e = 0; e < model.triangles.n_triangles; ++e)
          {
            if (scene.bodies[model.mesh.triangle_body[e]].material != i)
              continue;
            const double eta = model.triangles.viscosity[e];
            lowest = count == 0 ? eta : std::min(lowest, eta);
            highest = std::max(highest, eta), sum += eta, ++count;
          }
        if (count > 0)
          out += format("    viscous damping: %s, %g of critical in each triangle's highest mode "
                        "(eta %.3g to %.3g Pa s, mean %.3g)\n",
                        m.name.c_str(), m.element_damping_ratio, lowest, highest, sum / count);
      }
    if (scene.gravity)
      out += format("    gravity: (%g, %g) m/s^2\n", scene.gravity_x, scene.gravity_y);
    for (unsigned int i = 0; i < scene.materials.size(); ++i)
      {
        const auto &f = scene.fracture[i];
        if (!f.enabled)
          continue;
        out += format("    fracture of %s: tensile strength %.4g Pa, cohesion %.4g Pa, friction %g, "
                      "G_I %g J/m^2, G_II %g J/m^2%s%s",
                      scene.materials[i].name.c_str(), f.tensile_strength, f.cohesion,
                      f.friction_coefficient, f.fracture_energy_mode_I, f.fracture_energy_mode_II,
                      f.shear_softening ? "" : ", no shear softening",
                      f.cyclic ? format(", cyclic (reload ratio %g)", f.reload_stiffness_ratio).c_str() : "");
        if (f.strain_rate_effect)
          out += format("; rate effect (f'c %.4g Pa, factor up to %g)", f.compressive_strength,
                        f.max_strength_factor);
        if (f.aggregate_interlock)
          out += format("; aggregate interlock (aggregate %g m)", f.aggregate_size);
        out += '\n';
      }
    if (model.contact)
      out += format("    contact: normal penalty %s, friction coefficient %g%s\n",
                    scene.contact.normal_penalty > 0.0 ?
                      format("%.4g Pa", scene.contact.normal_penalty).c_str() :
                      "from the smaller Young's modulus of each pair",
                    scene.contact.friction_coefficient,
                    scene.contact.friction_coefficient > 0.0 ? " (Coulomb friction)" : " (no friction)");
    if (!scene.reinforcement.empty())
      {
        out += format("    bars: %zu line(s) of", scene.reinforcement.bars.size());
        for (const auto &b : scene.reinforcement.bars)
          out += format(" %s (%u x %g mm, %s%s, crack spacing %s)%s", b.name.c_str(), b.count,
                        b.diameter * 1e3, scene.reinforcement.steels[b.steel].name.c_str(),
                        b.copies > 1 ? format(", %u copies", b.copies).c_str() : "",
                        b.crack_spacing > 0.0 ? format("%g m", b.crack_spacing).c_str() :
                                                "h / 2 per joint, the paper's: mesh-dependent",
                        &b == &scene.reinforcement.bars.back() ? "" : ",");
        out += "; steels";
        for (const auto &s : scene.reinforcement.steels)
          out += format(" %s (E %.4g Pa, f_y %.4g Pa, f_u %.4g Pa)", s.name.c_str(),
                        s.law.elastic_modulus, s.law.yield_stress, s.law.ultimate_stress);
        out += '\n';
      }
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
