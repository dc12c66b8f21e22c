#pragma once

#include <rc_fdem/bulk/triangle_set.h>
#include <rc_fdem/joints/elastic_bond_law.h>
#include <rc_fdem/joints/joint_set.h>
#include <rc_fdem/mesh/discrete_mesh.h>
#include <rc_fdem/time/nodal_state.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rc_fdem::output
{
  /**
   * Writes the triangles as a VTU time series with a PVD index, through deal.II's
   * DataOut (binary, zlib-compressed). Nodal fields live on a discontinuous linear
   * element (FE_SimplexDGP), so every triangle is written with its own vertices and
   * an opened joint is a visible gap once ParaView warps the mesh by 'displacement'.
   * Cell fields: Cauchy stress, body and material index, and the largest joint
   * opening on the triangle's edges.
   */
  /** A ParaView collection (.pvd) listing the files of a series with their times. */
  void
  write_pvd(const std::string &file, const std::vector<std::pair<double, std::string>> &records);

  /** A line cell from (x0, y0) to (x1, y1) with room for n_fields point fields. */
  dealii::DataOutBase::Patch<1, 2>
  line_patch(double x0, double y0, double x1, double y1, unsigned int index, unsigned int n_fields);

  /** Sets field `field` of a line cell to `value` at both ends. */
  inline void
  set_line_field(dealii::DataOutBase::Patch<1, 2> &patch, const unsigned int field, const double value)
  {
    patch.data(field, 0) = patch.data(field, 1) = static_cast<float>(value);
  }

  /**
   * One snapshot of a series of line cells (joints, bars): writes
   * `<directory>/<stem>-NNNNN.vtu` (no date, so the same scene gives the same bytes),
   * appends it to `records` and rewrites `<directory>/<stem>.pvd`.
   */
  void
  write_line_series(const std::vector<dealii::DataOutBase::Patch<1, 2>> &patches,
                    const std::vector<std::string> &field_names, double time,
                    const std::string &directory, const std::string &stem,
                    std::vector<std::pair<double, std::string>> &records);

  class VtuWriter
  {
  public:
    /** `material_of_body[b]`: index of body b's material in the scene's list. */
    VtuWriter(const mesh::TriangleSoup &soup, const mesh::DiscreteMesh &mesh,
              std::vector<unsigned int> material_of_body, std::string directory);

    /**
     * `joint_sets`: every set of live joints (elastic and concrete), for max_joint_opening.
     * `extra_fields`: more cell fields (name, one value per triangle), e.g. contact state.
     */
    void
    write(double time, const bulk::TriangleSet &triangles,
          const std::vector<const joints::JointSet *> &joint_sets, const NodalState &state,
          const std::vector<std::pair<std::string, std::vector<double>>> &extra_fields = {});

    const std::vector<std::pair<double, std::string>> &
    records() const
    {
      return times_and_files;
    }
    /** Continues a series after a restart: the files of `records` are there already. */
    void
    restore_records(std::vector<std::pair<double, std::string>> records)
    {
      times_and_files = std::move(records);
    }

  private:
    const mesh::DiscreteMesh                  &mesh;
    std::vector<unsigned int>                  material_of_body;
    std::string                                directory;
    dealii::Triangulation<2>                   triangulation;
    std::unique_ptr<dealii::FESystem<2>>       fe;
    std::unique_ptr<dealii::MappingFE<2>>      mapping;
    dealii::DoFHandler<2>                      dof_handler;
    std::vector<unsigned int>                  dof_of_node_x, dof_of_node_y; // per our node
    std::vector<unsigned int>                  triangle_of_cell;
    std::vector<std::pair<double, std::string>> times_and_files;
  };
} // namespace rc_fdem::output
