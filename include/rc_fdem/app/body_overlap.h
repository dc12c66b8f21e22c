#pragma once

#include <rc_fdem/app/scene.h>
#include <rc_fdem/mesh/body_mesh.h>

namespace rc_fdem::app
{
  /**
   * Bodies may touch but not overlap: two overlapping bodies start with a contact
   * penetration whose penalty energy comes from nowhere (the run then fails at t = 0
   * on its energy residual, without saying why). Throws InputError naming both bodies,
   * where they overlap and by how much. Triangles are compared through a grid, so the
   * cost is about linear in the triangle count.
   */
  void
  check_body_overlaps(const Scene &scene, const mesh::TriangleSoup &soup);
} // namespace rc_fdem::app
