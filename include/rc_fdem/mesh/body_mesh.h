#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <string>
#include <vector>

namespace rc_fdem::mesh
{
  /** Where the triangles of one body come from. */
  struct BodyMeshSource
  {
    enum class Kind
    {
      rectangle,
      gmsh
    };
    Kind                kind = Kind::rectangle;
    dealii::Point<2>    lower_left;             // m
    dealii::Point<2>    upper_right{1.0, 1.0};  // m
    double              element_size = 0.1;     // m
    std::string         file;                   // .msh file, resolved against the scene's folder
    dealii::Tensor<1,2> offset;                 // m, shift applied to a read mesh
    std::string         upper_right_text;       // the entry as written (it has no default)

    /**
     * Declares the entries of the current subsection, each bound to its member of this
     * object (which must outlive the parsing); the initializers above are the defaults.
     */
    void
    declare_parameters(dealii::ParameterHandler &prm);

    /**
     * Checks the values read, reads the upper right corner and resolves a relative mesh
     * file against `scene_dir`; `section` names the source in errors.
     */
    void
    check_parameters(const std::string &scene_file,
                     const std::string &scene_dir,
                     const std::string &section);
  };

  /** Triangles of all bodies, in one list, with the body of each. */
  struct TriangleSoup
  {
    std::vector<dealii::Point<2>>   vertices;
    std::vector<dealii::CellData<2>> cells; // material_id = body index
  };

  /**
   * Appends the triangles of one body, generated or read through deal.II
   * (GridGenerator, GridIn). Throws InputError naming `scene_file` and `section`
   * when the mesh cannot be made or read, or has a degenerate triangle.
   */
  void
  append_body_mesh(const BodyMeshSource &source,
                   unsigned int          body_index,
                   const std::string    &scene_file,
                   const std::string    &section,
                   TriangleSoup         &soup);

  /** Builds the deal.II triangulation of all bodies (material id = body index). */
  void
  create_triangulation(const TriangleSoup &soup, dealii::Triangulation<2> &triangulation);
} // namespace rc_fdem::mesh
