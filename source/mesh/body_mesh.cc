#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/mesh/body_mesh.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace rc_fdem::mesh
{
  namespace
  {
    dealii::Point<2>
    parse_point(const std::string &text)
    {
      const auto values = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(text, ','));
      return dealii::Point<2>(values[0], values[1]);
    }

    const dealii::Patterns::List point_pattern(dealii::Patterns::Double(), 2, 2, ",");

    // Twice the signed area of triangle (a, b, c).
    double
    twice_signed_area(const dealii::Point<2> &a, const dealii::Point<2> &b, const dealii::Point<2> &c)
    {
      return (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    }
  } // namespace

  void
  BodyMeshSource::declare_parameters(dealii::ParameterHandler &prm)
  {
    add_selection(prm, "Mesh", kind, {{"rectangle", Kind::rectangle}, {"gmsh", Kind::gmsh}},
                  "Where the triangles come from: a generated rectangle (each "
                  "square cell split into two triangles) or a Gmsh .msh file.");
    add_parameter(prm, "Lower left corner", lower_left, "Rectangle: lower left corner x, y [m].",
                  point_pattern);
    // no default: a forgotten corner must not make a 1 x 1 m body
    add_parameter(prm, "Upper right corner", upper_right_text,
                  "Rectangle: upper right corner x, y [m] (required).",
                  dealii::Patterns::Anything());
    add_parameter(prm, "Element size", element_size,
                  "Rectangle: target side of the square cells that are split into "
                  "two triangles [m]; the count per direction is rounded up.",
                  dealii::Patterns::Double(0.0));
    add_parameter(prm, "Mesh file", file,
                  "Gmsh: the .msh file (relative paths are taken from the scene "
                  "file's folder). Only its triangles are used.",
                  dealii::Patterns::Anything());
    add_parameter(prm, "Offset", offset,
                  "Gmsh: shift x, y applied to the mesh read from the file [m].", point_pattern);
  }

  void
  BodyMeshSource::check_parameters(const std::string &scene_file,
                                   const std::string &scene_dir,
                                   const std::string &section)
  {
    if (kind == Kind::rectangle)
      {
        if (upper_right_text.find_first_not_of(" \t") == std::string::npos)
          throw InputError(scene_file, section + "/Upper right corner",
                           "missing: a rectangle body needs its upper right corner 'x, y'");
        if (!point_pattern.match(upper_right_text))
          throw InputError(scene_file, section + "/Upper right corner",
                           "'" + upper_right_text + "' is not a point 'x, y'");
        upper_right = parse_point(upper_right_text);
        if (!(upper_right[0] > lower_left[0] && upper_right[1] > lower_left[1]))
          throw InputError(scene_file, section + "/Upper right corner",
                           "must lie above and to the right of the lower left corner");
        if (element_size <= 0.0)
          throw InputError(scene_file, section + "/Element size", "must be positive");
      }
    else
      {
        if (file.empty())
          throw InputError(scene_file, section + "/Mesh file",
                           "is empty but 'Mesh = gmsh' needs a .msh file");
        if (file.front() != '/' && !scene_dir.empty())
          file = scene_dir + "/" + file;
        if (!std::ifstream(file))
          throw InputError(scene_file, section + "/Mesh file",
                           "cannot open '" + file + "'");
      }
  }

  void
  append_body_mesh(const BodyMeshSource &source,
                   const unsigned int    body_index,
                   const std::string    &scene_file,
                   const std::string    &section,
                   TriangleSoup         &soup)
  {
    dealii::Triangulation<2> body;
    try
      {
        if (source.kind == BodyMeshSource::Kind::rectangle)
          {
            const auto size = source.upper_right - source.lower_left;
            const std::vector<unsigned int> repetitions = {
              static_cast<unsigned int>(std::ceil(size[0] / source.element_size - 1e-9)),
              static_cast<unsigned int>(std::ceil(size[1] / source.element_size - 1e-9))};
            dealii::GridGenerator::subdivided_hyper_rectangle_with_simplices(
              body, repetitions, source.lower_left, source.upper_right);
          }
        else
          {
            dealii::GridIn<2> grid_in;
            grid_in.attach_triangulation(body);
            std::ifstream in(source.file);
            grid_in.read_msh(in);
          }
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        std::string text = info.str();
        while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
          text.pop_back();
        throw InputError(scene_file, section + "/Mesh file",
                         "cannot read mesh '" + source.file + "': " + text);
      }
    catch (const std::exception &e)
      {
        throw InputError(scene_file, section + "/Mesh file",
                         "cannot read mesh '" + source.file + "': " + e.what());
      }

    const unsigned int first_vertex = soup.vertices.size();
    for (const auto &v : body.get_vertices())
      soup.vertices.push_back(v + source.offset);

    unsigned int n_triangles = 0;
    for (const auto &cell : body.active_cell_iterators())
      {
        if (cell->n_vertices() != 3)
          throw InputError(scene_file, section + "/Mesh file",
                           "mesh '" + source.file + "' has a cell that is not a triangle");
        dealii::CellData<2> data(3);
        for (unsigned int v = 0; v < 3; ++v)
          data.vertices[v] = first_vertex + cell->vertex_index(v);
        data.material_id = body_index;

        const auto  &p     = soup.vertices;
        const double area2 = twice_signed_area(p[data.vertices[0]], p[data.vertices[1]],
                                               p[data.vertices[2]]);
        const double longest = std::max({p[data.vertices[0]].distance(p[data.vertices[1]]),
                                         p[data.vertices[1]].distance(p[data.vertices[2]]),
                                         p[data.vertices[2]].distance(p[data.vertices[0]])});
        if (std::abs(area2) <= 1e-10 * longest * longest)
          {
            std::ostringstream where;
            where << (source.kind == BodyMeshSource::Kind::gmsh ? "mesh '" + source.file + "': " : std::string())
                  << "triangle " << n_triangles << " (vertices at (" << p[data.vertices[0]]
                  << "), (" << p[data.vertices[1]] << "), (" << p[data.vertices[2]]
                  << ")) is degenerate: its area is zero";
            throw InputError(scene_file,
                             section + (source.kind == BodyMeshSource::Kind::gmsh ? "/Mesh file" : "/Mesh"),
                             where.str());
          }
        // deal.II may number a triangle's vertices clockwise; the kernels want them
        // counter-clockwise, so swap two of them (the triangle itself is unchanged).
        if (area2 < 0.0)
          std::swap(data.vertices[1], data.vertices[2]);
        soup.cells.push_back(data);
        ++n_triangles;
      }
    if (n_triangles == 0)
      throw InputError(scene_file,
                       section + (source.kind == BodyMeshSource::Kind::gmsh ? "/Mesh file" : "/Mesh"),
                       "the mesh " + (source.file.empty() ? std::string() : "'" + source.file + "' ") +
                         "has no triangles");
  }

  void
  create_triangulation(const TriangleSoup &soup, dealii::Triangulation<2> &triangulation)
  {
    triangulation.create_triangulation(soup.vertices, soup.cells, dealii::SubCellData());
  }
} // namespace rc_fdem::mesh
