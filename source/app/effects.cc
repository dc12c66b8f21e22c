#include <rc_fdem/app/build_bonded_bars.h>
#include <rc_fdem/app/build_contact.h>
#include <rc_fdem/app/build_damping.h>
#include <rc_fdem/app/build_fracture.h>
#include <rc_fdem/app/build_reinforcement.h>
#include <rc_fdem/app/effects.h>
#include <rc_fdem/base/text_format.h>
#include <rc_fdem/joints/aggregate_interlock_pass.h>

#include <algorithm>

namespace rc_fdem::app
{
  namespace
  {
    // An effect the solver runs inside its own passes (a kernel variant that the model's
    // data select, or the fracture groups beside the joint blocks): it sets its part of
    // the model before dt_critical (prepare), after it (build), or both, and adds no pass.
    class ModelPartBuilder final : public EffectBuilder
    {
    public:
      using Part = void (*)(const Scene &, Model &);

      ModelPartBuilder(const Scene &scene, const Part before_bound, const Part after_bound)
        : scene(scene)
        , before_bound(before_bound)
        , after_bound(after_bound)
      {}

      void
      prepare(Model &model) override
      {
        if (before_bound)
          before_bound(scene, model);
      }

      std::unique_ptr<ForcePass>
      build(Model &model) override
      {
        if (after_bound)
          after_bound(scene, model);
        return nullptr;
      }

    private:
      const Scene &scene;
      Part         before_bound, after_bound;
    };

    // viscous damping of the triangles (paper eq. 1's damping term): a variant of the
    // solver's triangle kernel, which the viscosities select
    std::unique_ptr<EffectBuilder>
    plan_damping_effect(const Scene &scene, const Model &, unsigned int)
    {
      for (const auto &m : scene.materials)
        if (m.damped())
          return std::make_unique<ModelPartBuilder>(scene, &set_triangle_viscosities, nullptr);
      return nullptr;
    }

    std::string
    describe_damping(const Scene &scene, const Model &model)
    {
      std::string out;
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
      return out;
    }

    // gravity on every free node: a variant of the solver's triangle kernel
    void
    set_gravity(const Scene &scene, Model &model)
    {
      model.gravity = true, model.gravity_x = scene.gravity_x, model.gravity_y = scene.gravity_y;
    }

    std::unique_ptr<EffectBuilder>
    plan_gravity_effect(const Scene &scene, const Model &, unsigned int)
    {
      if (!scene.gravity)
        return nullptr;
      return std::make_unique<ModelPartBuilder>(scene, &set_gravity, nullptr);
    }

    std::string
    describe_gravity(const Scene &scene, const Model &)
    {
      return scene.gravity ? format("    gravity: (%g, %g) m/s^2\n", scene.gravity_x, scene.gravity_y) : "";
    }

    // fracture of the joints (paper 2.3): one concrete group per fracturing material,
    // which the solver runs beside the elastic joint blocks; built after dt_critical,
    // which takes every joint's initial penalty stiffness
    std::unique_ptr<EffectBuilder>
    plan_fracture_effect(const Scene &scene, const Model &, unsigned int)
    {
      for (const auto &f : scene.fracture)
        if (f.enabled)
          return std::make_unique<ModelPartBuilder>(scene, nullptr, &build_fracture_groups);
      return nullptr;
    }

    std::string
    describe_fracture(const Scene &scene, const Model &)
    {
      std::string out;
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
          out += '\n';
        }
      return out;
    }

    // contact (paper 2.2): wherever two bodies, or a fracturing body's fragments, can touch
    class ContactBuilder final : public EffectBuilder
    {
    public:
      explicit ContactBuilder(contact::ContactSetup setup, std::vector<double> stiffness)
        : setup(std::move(setup))
        , stiffness(std::move(stiffness))
      {}

      void
      add_stiffness(EffectStiffness &s) override
      {
        if (s.per_node.empty())
          s.per_node.assign(stiffness.size(), 0.0);
        for (std::size_t i = 0; i < stiffness.size(); ++i)
          s.per_node[i] += stiffness[i];
      }

      std::unique_ptr<ForcePass>
      build(Model &model) override
      {
        auto pass     = std::make_unique<contact::ContactPass>(std::move(setup));
        model.contact = pass.get(); // the forces between bodies (impact sequence, report)
        return pass;
      }

    private:
      contact::ContactSetup setup;
      std::vector<double>   stiffness; // N/m per node
    };

    // the 'Contact' subsection, bound to Scene::contact
    void
    declare_contact_entries(dealii::ParameterHandler &prm, Scene &scene)
    {
      prm.enter_subsection("Contact");
      scene.contact.declare_parameters(prm);
      prm.leave_subsection();
    }

    void
    check_contact_entries(Scene &scene)
    {
      scene.contact.check_parameters(scene.file, "Contact");
    }

    std::string
    describe_contact(const Scene &scene, const Model &model)
    {
      if (!model.contact)
        return "";
      return format("    contact: normal penalty %s, friction coefficient %g%s\n",
                    scene.contact.normal_penalty > 0.0 ?
                      format("%.4g Pa", scene.contact.normal_penalty).c_str() :
                      "from the smaller Young's modulus of each pair",
                    scene.contact.friction_coefficient,
                    scene.contact.friction_coefficient > 0.0 ? " (Coulomb friction)" : " (no friction)");
    }

    std::unique_ptr<EffectBuilder>
    plan_contact_effect(const Scene &scene, const Model &model, const unsigned int n_threads)
    {
      std::vector<double> stiffness;
      auto                setup = plan_contact(scene, model, stiffness, n_threads);
      if (!setup)
        return nullptr;
      return std::make_unique<ContactBuilder>(std::move(*setup), std::move(stiffness));
    }

    // aggregate interlock on the broken joints of every material that asks for it; its
    // springs are the joints' own tangential penalties, which dt_critical already takes
    class InterlockBuilder final : public EffectBuilder
    {
    public:
      std::unique_ptr<ForcePass>
      build(Model &model) override
      {
        return std::make_unique<joints::AggregateInterlockPass>(model.mesh.n_triangles);
      }
    };

    std::unique_ptr<EffectBuilder>
    plan_interlock_effect(const Scene &scene, const Model &, unsigned int)
    {
      for (const auto &f : scene.fracture)
        if (f.enabled && f.aggregate_interlock)
          return std::make_unique<InterlockBuilder>();
      return nullptr;
    }

    std::string
    describe_interlock(const Scene &scene, const Model &)
    {
      std::string out;
      for (unsigned int i = 0; i < scene.materials.size(); ++i)
        if (const auto &f = scene.fracture[i]; f.enabled && f.aggregate_interlock)
          out += format("    aggregate interlock: %s, across its broken joints (aggregate %g m, f'c %.4g Pa)\n",
                        scene.materials[i].name.c_str(), f.aggregate_size, f.compressive_strength);
      return out;
    }

    // the bars, embedded in the triangles when planned (their stiffness needs them)
    class BarBuilder final : public EffectBuilder
    {
    public:
      BarBuilder(std::unique_ptr<rebar::RebarPass> pass, std::vector<RankOneStiffness> terms)
        : pass(std::move(pass))
        , terms(std::move(terms))
      {}

      void
      add_stiffness(EffectStiffness &s) override
      {
        s.rank_one.insert(s.rank_one.end(), terms.begin(), terms.end());
      }

      std::unique_ptr<ForcePass>
      build(Model &model) override
      {
        model.rebar = pass.get(); // the bars' output (bars.pvd, per-impact yield counts)
        return std::move(pass);
      }

    private:
      std::unique_ptr<rebar::RebarPass> pass;
      std::vector<RankOneStiffness>     terms;
    };

    std::unique_ptr<EffectBuilder>
    plan_bar_effect(const Scene &scene, const Model &model, unsigned int)
    {
      std::vector<RankOneStiffness> terms;
      auto                          pass = build_reinforcement(scene, model, terms);
      if (!pass)
        return nullptr;
      return std::make_unique<BarBuilder>(std::move(pass), std::move(terms));
    }
    // bars with their own nodes and bond-slip ('Bond model = bond-slip'): their nodes
    // are stable on their own at a step the builder checks against the run's bound
    class BondedBarBuilder final : public EffectBuilder
    {
    public:
      explicit BondedBarBuilder(std::unique_ptr<rebar::BondedBarPass> pass)
        : pass(std::move(pass))
      {}

      void
      add_stiffness(EffectStiffness &s) override
      {
        if (s.per_node.empty())
          s.per_node.assign(n_nodes, 0.0);
        pass->add_concrete_stiffness(s.per_node);
      }

      std::unique_ptr<ForcePass>
      build(Model &model) override
      {
        // the bar nodes' own bound, where it is below the concrete's
        if (const double own = pass->critical_time_step(); own < model.critical.dt_critical)
          {
            model.critical.dt_critical    = own;
            model.critical.dt_row_sum     = std::min(model.critical.dt_row_sum, own);
            model.critical.limit          = CriticalTimeStep::Limit::bar;
            model.critical.limiting_node  = pass->nodes.host_node[0][0];
            model.critical.damping_factor = 1.0;
          }
        model.bonded_bars = pass.get(); // their output and per-impact yield counts
        return std::move(pass);
      }

      unsigned int n_nodes = 0;

    private:
      std::unique_ptr<rebar::BondedBarPass> pass;
    };

    std::unique_ptr<EffectBuilder>
    plan_bonded_bar_effect(const Scene &scene, const Model &model, unsigned int)
    {
      auto pass = build_bonded_bars(scene, model);
      if (!pass)
        return nullptr;
      auto builder     = std::make_unique<BondedBarBuilder>(std::move(pass));
      builder->n_nodes = model.mesh.n_nodes();
      return builder;
    }

    // the steels the lines of one bond model use, for its report line
    std::string
    steels_of(const Scene &scene, const BarLineInput::BondModel model)
    {
      std::string out = "; steels";
      for (unsigned int i = 0; i < scene.reinforcement.steels.size(); ++i)
        {
          const auto &lines = scene.reinforcement.bars;
          if (std::none_of(lines.begin(), lines.end(),
                           [&](const BarLineInput &b) { return b.bond_model == model && b.steel == i; }))
            continue;
          const auto &s = scene.reinforcement.steels[i];
          out += format(" %s (E %.4g Pa, f_y %.4g Pa, f_u %.4g Pa)", s.name.c_str(), s.law.elastic_modulus,
                        s.law.yield_stress, s.law.ultimate_stress);
        }
      return out;
    }

    // the lines of one bond model, "name (...), name (...)"; empty if there is none
    std::string
    lines_of(const Scene &scene, const BarLineInput::BondModel model, std::string (*describe)(const Scene &, const BarLineInput &))
    {
      std::string  out;
      unsigned int n = 0;
      for (const auto &b : scene.reinforcement.bars)
        if (b.bond_model == model)
          out += (n++ == 0 ? " " : ", ") + describe(scene, b);
      return n == 0 ? "" : format("%u line(s) of", n) + out;
    }

    std::string
    describe_embedded_line(const Scene &scene, const BarLineInput &b)
    {
      return format("%s (%u x %g mm, %s%s, crack spacing %s, %s)", b.name.c_str(), b.count, b.diameter * 1e3,
                    scene.reinforcement.steels[b.steel].name.c_str(),
                    b.copies > 1 ? format(", %u copies", b.copies).c_str() : "",
                    b.crack_spacing > 0.0 ? format("%g m", b.crack_spacing).c_str() :
                                            "h / 2 per joint, the paper's: mesh-dependent",
                    b.pull_out == BarLineInput::PullOutZone::tapered ?
                      "open crossings pull out as one crack, weighted down to 0 at l_cr" :
                    b.pull_out == BarLineInput::PullOutZone::crack_spacing ?
                      "open crossings within l_cr / 2 pull out as one crack" :
                      "every open crossing pulls out as a crack");
    }

    std::string
    describe_bonded_line(const Scene &scene, const BarLineInput &b)
    {
      return format("%s (%u x %g mm, %s%s, nodes %g m apart, bond strength %s, slip at it %g m)", b.name.c_str(),
                    b.count, b.diameter * 1e3, scene.reinforcement.steels[b.steel].name.c_str(),
                    b.copies > 1 ? format(", %u copies", b.copies).c_str() : "", b.node_spacing,
                    b.bond_strength > 0.0 ? format("%g Pa", b.bond_strength).c_str() : "2.5 sqrt(f_c)",
                    b.bond_peak_slip);
    }

    std::string
    describe_bars(const Scene &scene, const Model &)
    {
      const std::string lines = lines_of(scene, BarLineInput::BondModel::crack_slip, &describe_embedded_line);
      return lines.empty() ? "" : "    bars: " + lines + steels_of(scene, BarLineInput::BondModel::crack_slip) + '\n';
    }

    std::string
    describe_bonded_bars(const Scene &scene, const Model &)
    {
      const std::string lines = lines_of(scene, BarLineInput::BondModel::bond_slip, &describe_bonded_line);
      return lines.empty() ? "" :
                             "    bonded bars (own nodes, bond-slip): " + lines +
                               steels_of(scene, BarLineInput::BondModel::bond_slip) + '\n';
    }
  } // namespace

  const std::vector<Effect> &
  effects()
  {
    static const std::vector<Effect> table = {
      {"viscous damping", &plan_damping_effect, &describe_damping},
      {"gravity", &plan_gravity_effect, &describe_gravity},
      {"fracture", &plan_fracture_effect, &describe_fracture},
      {"contact", &plan_contact_effect, &describe_contact, &declare_contact_entries, &check_contact_entries},
      {"aggregate interlock", &plan_interlock_effect, &describe_interlock},
      {"bars", &plan_bar_effect, &describe_bars},
      {"bonded bars", &plan_bonded_bar_effect, &describe_bonded_bars},
    };
    return table;
  }
} // namespace rc_fdem::app
