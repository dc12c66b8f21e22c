#include <rc_fdem/app/run_outputs.h>

namespace rc_fdem::app
{
  namespace
  {
    std::vector<unsigned int>
    material_of_each_body(const Scene &scene)
    {
      std::vector<unsigned int> material;
      for (const auto &b : scene.bodies)
        material.push_back(b.material);
      return material;
    }
  } // namespace

  output::JointCounts
  count_joints(const Model &model)
  {
    output::JointCounts c;
    for (const auto &g : model.fracture_groups)
      c.damaged += g.n_damaged(), c.broken += g.broken.size();
    return c;
  }

  RunOutputs::RunOutputs(const Scene &scene, const Model &model, const ImpactSequence *sequence,
                         const std::string &folder, const LoopState *restart)
    : model(model)
    , sequence(sequence)
    , with_fracture(!model.fracture_groups.empty())
    , triangles(model.soup, model.mesh, material_of_each_body(scene), folder)
    , probe_values(model.probes.size())
  {
    if (with_fracture)
      joints.emplace(folder);
    if (model.rebar || model.bonded_bars)
      bars.emplace(folder);
    if (restart)
      {
        history.emplace(folder + "/history.csv", restart->history_bytes, with_fracture);
        triangles.restore_records(restart->triangle_vtu);
        if (joints)
          joints->restore_records(restart->joint_vtu);
        if (bars)
          bars->restore_records(restart->bar_vtu);
        return;
      }
    std::vector<std::string> probe_names, pass_columns;
    for (const auto &p : model.probes)
      probe_names.push_back(p.name);
    for (const auto &p : model.force_passes)
      p->history_names(pass_columns);
    if (sequence)
      sequence->history_names(pass_columns);
    history.emplace(folder + "/history.csv", probe_names, with_fracture, pass_columns);
  }

  void
  RunOutputs::write_vtu(const double time)
  {
    std::vector<const joints::JointSet *> sets{&model.joints};
    for (const auto &g : model.fracture_groups)
      sets.push_back(&g.joints);
    std::vector<std::pair<std::string, std::vector<double>>> pass_fields;
    for (const auto &p : model.force_passes)
      p->cell_fields(pass_fields);
    triangles.write(time, model.triangles, sets, model.state, pass_fields);
    if (joints)
      joints->write(time, model.fracture_groups, model.state);
    if (bars)
      bars->write(time, model.rebar, model.bonded_bars, model.state);
  }

  void
  RunOutputs::sample_positions()
  {
    for (unsigned int p = 0; p < model.probes.size(); ++p)
      if (model.probes[p].quantity == output::Probe::Quantity::displacement)
        probe_values[p] = model.probes[p].value(model.mesh, model.state, model.constraints);
  }

  void
  RunOutputs::write_history(const unsigned long step, const energy::EnergyLedger &ledger)
  {
    for (unsigned int p = 0; p < model.probes.size(); ++p)
      if (model.probes[p].quantity != output::Probe::Quantity::displacement)
        probe_values[p] = model.probes[p].value(model.mesh, model.state, model.constraints);
    pass_values.clear();
    for (const auto &p : model.force_passes)
      p->history_values(pass_values);
    if (sequence)
      sequence->history_values(pass_values);
    history->write(step, ledger, probe_values, with_fracture ? count_joints(model) : output::JointCounts{},
                   pass_values);
  }

  void
  RunOutputs::records(LoopState &loop)
  {
    loop.history_bytes = history->bytes_written();
    loop.triangle_vtu  = triangles.records();
    loop.joint_vtu     = joints ? joints->records() : LoopState::Records{};
    loop.bar_vtu       = bars ? bars->records() : LoopState::Records{};
  }
} // namespace rc_fdem::app
