#include <rc_fdem/app/build_contact.h>
#include <rc_fdem/app/build_reinforcement.h>
#include <rc_fdem/app/force_pass_effects.h>
#include <rc_fdem/joints/aggregate_interlock_pass.h>

namespace rc_fdem::app
{
  namespace
  {
    // contact (paper 2.2): wherever two bodies, or a fracturing body's fragments, can touch
    class ContactBuilder final : public ForcePassBuilder
    {
    public:
      explicit ContactBuilder(contact::ContactSetup setup, std::vector<double> stiffness)
        : setup(std::move(setup))
        , stiffness(std::move(stiffness))
      {}

      void
      add_stiffness(ForcePassStiffness &s) override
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

    std::unique_ptr<ForcePassBuilder>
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
    class InterlockBuilder final : public ForcePassBuilder
    {
    public:
      std::unique_ptr<ForcePass>
      build(Model &model) override
      {
        return std::make_unique<joints::AggregateInterlockPass>(model.mesh.n_triangles);
      }
    };

    std::unique_ptr<ForcePassBuilder>
    plan_interlock_effect(const Scene &scene, const Model &, unsigned int)
    {
      for (const auto &f : scene.fracture)
        if (f.enabled && f.aggregate_interlock)
          return std::make_unique<InterlockBuilder>();
      return nullptr;
    }

    // the bars, embedded in the triangles when planned (their stiffness needs them)
    class BarBuilder final : public ForcePassBuilder
    {
    public:
      BarBuilder(std::unique_ptr<rebar::RebarPass> pass, std::vector<RankOneStiffness> terms)
        : pass(std::move(pass))
        , terms(std::move(terms))
      {}

      void
      add_stiffness(ForcePassStiffness &s) override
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

    std::unique_ptr<ForcePassBuilder>
    plan_bar_effect(const Scene &scene, const Model &model, unsigned int)
    {
      std::vector<RankOneStiffness> terms;
      auto                          pass = build_reinforcement(scene, model, terms);
      if (!pass)
        return nullptr;
      return std::make_unique<BarBuilder>(std::move(pass), std::move(terms));
    }
  } // namespace

  const std::vector<ForcePassEffect> &
  force_pass_effects()
  {
    static const std::vector<ForcePassEffect> table = {
      {"contact", &plan_contact_effect, &declare_contact_entries, &check_contact_entries},
      {"aggregate interlock", &plan_interlock_effect},
      {"bars", &plan_bar_effect},
    };
    return table;
  }
} // namespace rc_fdem::app
