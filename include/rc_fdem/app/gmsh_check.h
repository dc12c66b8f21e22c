#pragma once

#include <string>

namespace rc_fdem::app
{
  /**
   * Reads a Gmsh .msh file as deal.II's reader will, but checks it first and says
   * what is wrong and where: the format (ASCII MSH 2.x; 4.x and binary are refused
   * with the command that converts them), every node with three finite coordinates,
   * the counts the sections announce, element types, and elements naming nodes that
   * exist. Throws InputError(scene_file, entry, "cannot read mesh '<file>': line N:
   * ..."). Returns the number of triangles in the file (for the triangle cap).
   */
  unsigned long
  check_gmsh_file(const std::string &mesh_file, const std::string &scene_file,
                  const std::string &entry);
} // namespace rc_fdem::app
