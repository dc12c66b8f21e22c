#pragma once

#include <cmath>
#include <vector>

namespace rc_fdem::joints
{
  /**
   * Fixed data of the joints, structure-of-arrays. Side A is edge k_a of triangle
   * e_a, running counter-clockwise from node a0 to node a1; side B is the matching
   * edge of the neighbour, whose nodes b0 and b1 start on top of a0 and a1. The
   * four slots are where the joint writes the forces on a0, a1, b0, b1.
   */
  struct JointSet
  {
    unsigned int              n_joints = 0;
    std::vector<unsigned int> node_a0, node_a1, node_b0, node_b1;
    std::vector<unsigned int> slot_a0, slot_a1, slot_b0, slot_b1;
    std::vector<double>       area;         // reference edge length x thickness, m^2
    std::vector<double>       element_size; // h across the joint, m (see doc/theory)

    /** Appends joint j of `from` (splitting a set into groups keeps each joint whole). */
    void
    push_back(const JointSet &from, const unsigned int j)
    {
      node_a0.push_back(from.node_a0[j]), node_a1.push_back(from.node_a1[j]);
      node_b0.push_back(from.node_b0[j]), node_b1.push_back(from.node_b1[j]);
      slot_a0.push_back(from.slot_a0[j]), slot_a1.push_back(from.slot_a1[j]);
      slot_b0.push_back(from.slot_b0[j]), slot_b1.push_back(from.slot_b1[j]);
      area.push_back(from.area[j]), element_size.push_back(from.element_size[j]);
      ++n_joints;
    }
  };

  /** Relative motion of the two faces at one integration point, m. */
  struct Separation
  {
    double normal;  // opening, positive when the faces move apart
    double sliding; // along the edge from a0 to a1
  };

  /**
   * Current geometry of a joint: unit tangent (tx, ty) of the mid-line of the two
   * faces, from a0 to a1 (the normal out of side A is (ty, -tx)), and the gaps
   * d0 = b0 - a0, d1 = b1 - a1, and the length of the line the tangent is taken from.
   * From the current mid-line, so the separations are objective under rigid rotation.
   * One definition for every joint pass.
   */
  struct JointGeometry
  {
    double tx, ty, d0x, d0y, d1x, d1y, length;
  };

  inline JointGeometry
  joint_geometry(const double *x, const double *y, const unsigned int a0, const unsigned int a1,
                 const unsigned int b0, const unsigned int b1)
  {
    const double mx         = 0.5 * (x[a1] + x[b1] - x[a0] - x[b0]);
    const double my         = 0.5 * (y[a1] + y[b1] - y[a0] - y[b0]);
    const double length     = std::sqrt(mx * mx + my * my);
    const double inv_length = 1.0 / length;
    return {mx * inv_length, my * inv_length, x[b0] - x[a0], y[b0] - y[a0],
            x[b1] - x[a1], y[b1] - y[a1], length};
  }

  /**
   * The same separations in face A's frame (t along a1 - a0): for joints whose faces
   * may have turned far apart, where the mid-line vanishes (concrete_joint_pass.h).
   */
  inline JointGeometry
  face_a_geometry(const double *x, const double *y, const unsigned int a0, const unsigned int a1,
                  const unsigned int b0, const unsigned int b1)
  {
    const double ax         = x[a1] - x[a0], ay = y[a1] - y[a0];
    const double length     = std::sqrt(ax * ax + ay * ay);
    const double inv_length = 1.0 / length;
    return {ax * inv_length, ay * inv_length, x[b0] - x[a0], y[b0] - y[a0],
            x[b1] - x[a1], y[b1] - y[a1], length};
  }

  /** The two Gauss points on the edge, as the weight of the first end node. */
  inline constexpr double gauss_weight_first_end[2] = {0.78867513459481288225,
                                                       0.21132486540518711775};
} // namespace rc_fdem::joints
