#include <rc_fdem/bulk/triangle_kernel.h>
#include <rc_fdem/joints/joint_kernel.h>
#include <rc_fdem/output/vtu_writer.h>

#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_component_interpretation.h>
#include <deal.II/numerics/data_out.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace rc_fdem::output
{
  void
  write_pvd(const std::string &file, const std::vector<std::pair<double, std::string>> &records)
  {
    // deal.II's write_pvd_record stamps the date into the file; this index is the
    // same XML without it, so reruns are byte-identical.
    std::ofstream out(file);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" ByteOrder=\"LittleEndian\">\n"
        << "  <Collection>\n";
    char time[32];
    for (const auto &[t, name] : records)
      {
        std::snprintf(time, sizeof time, "%.9e", t);
        out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << name
            << "\"/>\n";
      }
    out << "  </Collection>\n</VTKFile>\n";
  }

  dealii::DataOutBase::Patch<1, 2>
  line_patch(const double x0, const double y0, const double x1, const double y1,
             const unsigned int index, const unsigned int n_fields)
  {
    dealii::DataOutBase::Patch<1, 2> patch;
    patch.vertices[0]    = dealii::Point<2>(x0, y0);
    patch.vertices[1]    = dealii::Point<2>(x1, y1);
    patch.patch_index    = index;
    patch.n_subdivisions = 1;
    patch.reference_cell = dealii::ReferenceCells::Line;
    patch.data.reinit(n_fields, 2);
    return patch;
  }

  void
  write_line_series(const std::vector<dealii::DataOutBase::Patch<1, 2>> &patches,
                    const std::vector<std::string> &field_names, const double time,
                    const std::string &directory, const std::string &stem,
                    std::vector<std::pair<double, std::string>> &records)
  {
    dealii::DataOutBase::VtkFlags flags;
    flags.time                = time;
    flags.print_date_and_time = false;
    flags.compression_level   = dealii::DataOutBase::VtkFlags::best_speed;
    std::ostringstream name;
    name << stem << '-' << std::setw(5) << std::setfill('0') << records.size() << ".vtu";
    std::ofstream out(directory + "/" + name.str());
    dealii::DataOutBase::write_vtu(patches, field_names, {}, flags, out);
    records.emplace_back(time, name.str());
    write_pvd(directory + "/" + stem + ".pvd", records);
  }

  VtuWriter::VtuWriter(const mesh::TriangleSoup &soup, const mesh::DiscreteMesh &mesh,
                       std::vector<unsigned int> material_of_body, std::string directory)
    : mesh(mesh)
    , material_of_body(std::move(material_of_body))
    , directory(std::move(directory))
  {
    mesh::create_triangulation(soup, triangulation);
    fe      = std::make_unique<dealii::FESystem<2>>(dealii::FE_SimplexDGP<2>(1), 2);
    mapping = std::make_unique<dealii::MappingFE<2>>(dealii::FE_SimplexP<2>(1));
    dof_handler.reinit(triangulation);
    dof_handler.distribute_dofs(*fe);

    // deal.II keeps the cells in the order given; match each cell's vertices to the
    // triangle's corners (deal.II may start a cell at another corner).
    dof_of_node_x.resize(mesh.n_nodes());
    dof_of_node_y.resize(mesh.n_nodes());
    triangle_of_cell.resize(triangulation.n_active_cells());
    std::vector<dealii::types::global_dof_index> dofs(fe->n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        const unsigned int e = cell->active_cell_index();
        triangle_of_cell[e]  = e;
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
          {
            const auto [component, vertex] = fe->system_to_component_index(i);
            const unsigned int soup_vertex = cell->vertex_index(vertex);
            for (unsigned int a = 0; a < 3; ++a)
              if (mesh.node_vertex[mesh.node(e, a)] == soup_vertex)
                (component == 0 ? dof_of_node_x : dof_of_node_y)[mesh.node(e, a)] = dofs[i];
          }
      }
  }

  void
  VtuWriter::write(const double time, const bulk::TriangleSet &triangles,
                   const std::vector<const joints::JointSet *> &joint_sets, const NodalState &state,
                   const std::vector<std::pair<std::string, std::vector<double>>> &extra_fields)
  {
    dealii::Vector<double> displacement(dof_handler.n_dofs()), velocity(dof_handler.n_dofs());
    for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
      {
        displacement[dof_of_node_x[i]] = state.x[i] - mesh.reference_x[i];
        displacement[dof_of_node_y[i]] = state.y[i] - mesh.reference_y[i];
        velocity[dof_of_node_x[i]]     = state.vx[i];
        velocity[dof_of_node_y[i]]     = state.vy[i];
      }
    std::vector<double> sxx, syy, sxy;
    bulk::cauchy_stress(triangles, state, sxx, syy, sxy);
    const unsigned int     n_cells = triangulation.n_active_cells();
    dealii::Vector<double> stress_xx(n_cells), stress_yy(n_cells), stress_xy(n_cells);
    dealii::Vector<double> body(n_cells), material(n_cells), opening(n_cells);
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        const unsigned int e = triangle_of_cell[c];
        stress_xx[c] = sxx[e], stress_yy[c] = syy[e], stress_xy[c] = sxy[e];
        body[c]     = mesh.triangle_body[e];
        material[c] = material_of_body[mesh.triangle_body[e]];
      }
    const unsigned int n_triangles = mesh.n_triangles;
    for (const joints::JointSet *set : joint_sets)
      for (unsigned int j = 0; j < set->n_joints; ++j)
        {
          const auto   frame = joints::joint_frame(*set, j, state.x.data(), state.y.data());
          const double open  = std::max(frame.at_point(0).normal, frame.at_point(1).normal);
          // slot index = (2 k + end) n_triangles + triangle
          const unsigned int ta = set->slot_a0[j] % n_triangles, tb = set->slot_b0[j] % n_triangles;
          opening[ta] = std::max(opening[ta], open);
          opening[tb] = std::max(opening[tb], open);
        }

    dealii::DataOut<2> data_out;
    data_out.attach_dof_handler(dof_handler);
    const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>
      vector_field(2, dealii::DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(displacement, std::vector<std::string>(2, "displacement"),
                             dealii::DataOut<2>::type_dof_data, vector_field);
    data_out.add_data_vector(velocity, std::vector<std::string>(2, "velocity"),
                             dealii::DataOut<2>::type_dof_data, vector_field);
    data_out.add_data_vector(stress_xx, "stress_xx", dealii::DataOut<2>::type_cell_data);
    data_out.add_data_vector(stress_yy, "stress_yy", dealii::DataOut<2>::type_cell_data);
    data_out.add_data_vector(stress_xy, "stress_xy", dealii::DataOut<2>::type_cell_data);
    data_out.add_data_vector(body, "body", dealii::DataOut<2>::type_cell_data);
    data_out.add_data_vector(material, "material", dealii::DataOut<2>::type_cell_data);
    data_out.add_data_vector(opening, "max_joint_opening", dealii::DataOut<2>::type_cell_data);
    // DataOut keeps references: the vectors must live until the patches are written
    std::vector<dealii::Vector<double>> extra(extra_fields.size(), dealii::Vector<double>(n_cells));
    for (unsigned int f = 0; f < extra_fields.size(); ++f)
      {
        for (unsigned int c = 0; c < n_cells; ++c)
          extra[f][c] = extra_fields[f].second[triangle_of_cell[c]];
        data_out.add_data_vector(extra[f], extra_fields[f].first, dealii::DataOut<2>::type_cell_data);
      }
    data_out.build_patches(*mapping);

    dealii::DataOutBase::VtkFlags flags;
    flags.time                = time;
    flags.print_date_and_time = false; // the same scene gives byte-identical files
    flags.compression_level = dealii::DataOutBase::VtkFlags::best_speed;
    data_out.set_flags(flags);

    std::ostringstream name;
    name << "triangles-" << std::setw(5) << std::setfill('0') << times_and_files.size() << ".vtu";
    std::ofstream out(directory + "/" + name.str());
    data_out.write_vtu(out);
    times_and_files.emplace_back(time, name.str());
    write_pvd(directory + "/triangles.pvd", times_and_files);
  }
} // namespace rc_fdem::output
