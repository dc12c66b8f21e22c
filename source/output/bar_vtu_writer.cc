#include <rc_fdem/output/bar_vtu_writer.h>
#include <rc_fdem/output/vtu_writer.h>

#include <deal.II/base/data_out_base.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace rc_fdem::output
{
  namespace
  {
    enum Field
    {
      kind,
      stress,
      strain,
      plastic_strain,
      slip,
      dowel_force,
      state_field,
      bar_field,
      n_fields
    };
  } // namespace

  BarVtuWriter::BarVtuWriter(std::string directory)
    : directory(std::move(directory))
  {}

  void
  BarVtuWriter::write(const double time, const rebar::RebarPass *embedded, const rebar::BondedBarPass *bonded,
                      const NodalState &s)
  {
    std::vector<dealii::DataOutBase::Patch<1, 2>> patches;
    if (embedded)
      add_embedded(*embedded, s, patches);
    if (bonded)
      add_bonded(*bonded, patches);
    const std::vector<std::string> names = {"kind", "stress", "strain", "plastic_strain",
                                            "slip", "dowel_force", "state", "bar"};
    write_line_series(patches, names, time, directory, "bars", times_and_files);
  }

  void
  BarVtuWriter::add_bonded(const rebar::BondedBarPass &bars, std::vector<dealii::DataOutBase::Patch<1, 2>> &patches)
  {
    const auto &N = bars.nodes;
    const auto &S = bars.segments;
    for (unsigned int k = 0; k < S.n; ++k)
      {
        const unsigned int a = S.node0[k], b = S.node1[k];
        auto patch = line_patch(N.x[a], N.y[a], N.x[b], N.y[b], patches.size(), n_fields);
        const auto &steel = S.steel[k];
        const auto &law   = bars.steel_laws[S.steel_law[k]];
        set_line_field(patch, kind, 2.0);
        set_line_field(patch, stress, law.stress(steel));
        set_line_field(patch, strain, steel.strain);
        set_line_field(patch, plastic_strain, steel.plastic_strain);
        set_line_field(patch, slip, 0.5 * (N.bond[a].slip + N.bond[b].slip));
        set_line_field(patch, dowel_force, 0.0);
        set_line_field(patch, state_field, steel.ruptured ? 2.0 : steel.plastic_strain != 0.0 ? 1.0 : 0.0);
        set_line_field(patch, bar_field, S.bar[k]);
        patches.push_back(std::move(patch));
      }
  }

  void
  BarVtuWriter::add_embedded(const rebar::RebarPass &bars, const NodalState &s,
                             std::vector<dealii::DataOutBase::Patch<1, 2>> &patches)
  {
    const auto &E = bars.elements;
    for (unsigned int e = 0; e < E.n; ++e)
      {
        double bx = 0.0, by = 0.0, ex = 0.0, ey = 0.0;
        for (unsigned int a = 0; a < 3; ++a)
          {
            const unsigned int i = E.node[a][e];
            bx += E.weight_begin[a][e] * s.x[i], by += E.weight_begin[a][e] * s.y[i];
            const double w_end = E.weight_begin[a][e] + E.weight_change[a][e];
            ex += w_end * s.x[i], ey += w_end * s.y[i];
          }
        auto patch = line_patch(bx, by, ex, ey, patches.size(), n_fields);
        set_line_field(patch, kind, 0.0);
        set_line_field(patch, stress, E.stress[e]);
        set_line_field(patch, strain, E.steel[e].strain);
        set_line_field(patch, plastic_strain, E.steel[e].plastic_strain);
        set_line_field(patch, slip, 0.0);
        set_line_field(patch, dowel_force, 0.0);
        set_line_field(patch, state_field, bars.element_state(e));
        set_line_field(patch, bar_field, E.bar[e]);
        patches.push_back(std::move(patch));
      }
    const auto &J = bars.bar_joints;
    for (unsigned int j = 0; j < J.n; ++j)
      {
        double ax = 0.0, ay = 0.0, bx = 0.0, by = 0.0;
        for (unsigned int a = 0; a < 3; ++a)
          {
            ax += J.weight_a[a][j] * s.x[J.node_a[a][j]], ay += J.weight_a[a][j] * s.y[J.node_a[a][j]];
            bx += J.weight_b[a][j] * s.x[J.node_b[a][j]], by += J.weight_b[a][j] * s.y[J.node_b[a][j]];
          }
        auto patch = line_patch(ax, ay, bx, by, patches.size(), n_fields);
        const bool   bonded  = J.status[j] == rebar::BarJointStatus::bonded;
        const bool   yielded = J.steel[j].plastic_strain != 0.0;
        const double state   = bonded ? 0.0 : J.status[j] == rebar::BarJointStatus::broken ? 3.0 : yielded ? 2.0 : 1.0;
        set_line_field(patch, kind, 1.0);
        set_line_field(patch, stress, bars.joint_axial_force(j) / J.area[j]);
        set_line_field(patch, strain, bars.joint_strain(j));
        set_line_field(patch, plastic_strain, J.steel[j].plastic_strain);
        set_line_field(patch, slip, J.slip[j]);
        set_line_field(patch, dowel_force, J.dowel_force[j]);
        set_line_field(patch, state_field, state);
        set_line_field(patch, bar_field, J.bar[j]);
        patches.push_back(std::move(patch));
      }
  }
} // namespace rc_fdem::output
