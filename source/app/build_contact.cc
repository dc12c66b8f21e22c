#include <rc_fdem/app/build_contact.h>
#include <rc_fdem/contact/contact_pass.h>

#include <algorithm>
#include <cmath>

namespace rc_fdem::app
{
  namespace
  {
    struct TriangleShape
    {
      double longest_edge, shortest_edge; // m
      double slenderness;                 // longest edge over smallest height, L^2 / (2 A)
    };

    TriangleShape
    triangle_shape(const mesh::DiscreteMesh &mesh, const unsigned int e)
    {
      double x[3], y[3];
      for (unsigned int a = 0; a < 3; ++a)
        x[a] = mesh.reference_x[mesh.node(e, a)], y[a] = mesh.reference_y[mesh.node(e, a)];
      TriangleShape shape{0.0, INFINITY, 0.0};
      for (unsigned int k = 0; k < 3; ++k)
        {
          const double l = std::hypot(x[(k + 1) % 3] - x[k], y[(k + 1) % 3] - y[k]);
          shape.longest_edge  = std::max(shape.longest_edge, l);
          shape.shortest_edge = std::min(shape.shortest_edge, l);
        }
      const double twice_area = std::abs((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
      shape.slenderness = shape.longest_edge * shape.longest_edge / twice_area;
      return shape;
    }
  } // namespace

  std::optional<contact::ContactSetup>
  plan_contact(const Scene &scene, const Model &model, std::vector<double> &extra_stiffness,
               const unsigned int n_threads)
  {
    const unsigned int n_bodies = scene.bodies.size();
    std::vector<bool>  fractures(n_bodies), fixed(n_bodies);
    bool               any_fracture = false;
    for (unsigned int b = 0; b < n_bodies; ++b)
      {
        fractures[b] = scene.fracture[scene.bodies[b].material].enabled;
        fixed[b]     = scene.bodies[b].fixed();
        any_fracture = any_fracture || fractures[b];
      }
    if (!scene.contact.enabled || (n_bodies < 2 && !any_fracture))
      return std::nullopt;

    const auto        &mesh = model.mesh;
    const unsigned int n    = mesh.n_triangles;
    // triangles that may ever touch: on a free edge now, or anywhere in a fracturing body
    std::vector<bool> may_touch(n, false);
    for (const auto &f : mesh.free_edges)
      may_touch[f.triangle] = true;
    for (unsigned int e = 0; e < n; ++e)
      if (fractures[mesh.triangle_body[e]])
        may_touch[e] = true;

    contact::ContactSetup setup;
    setup.n_triangles       = n;
    setup.triangle_body     = mesh.triangle_body;
    setup.node_vertex       = mesh.node_vertex;
    setup.longest_edge.assign(n, 0.0);
    setup.joints            = mesh.joints;
    setup.free_edges        = mesh.free_edges;
    for (const auto &b : scene.bodies)
      setup.body_names.push_back(b.name);
    setup.body_fixed     = fixed;
    setup.body_fractures = fractures;
    // the softer of the two materials sets the penalty unless the scene gives one
    std::vector<double> body_penalty(n_bodies);
    for (unsigned int b = 0; b < n_bodies; ++b)
      body_penalty[b] = scene.contact.normal_penalty > 0.0 ?
                          scene.contact.normal_penalty :
                          scene.materials[scene.bodies[b].material].young_modulus;
    setup.normal_penalty.resize(n_bodies * n_bodies);
    for (unsigned int a = 0; a < n_bodies; ++a)
      for (unsigned int b = 0; b < n_bodies; ++b)
        setup.normal_penalty[a * n_bodies + b] = std::min(body_penalty[a], body_penalty[b]);
    setup.thickness                = scene.thickness;
    setup.tangential_penalty_ratio = scene.contact.tangential_penalty_ratio;
    setup.friction_coefficient = scene.contact.friction_coefficient;
    setup.n_threads            = n_threads;

    std::vector<double> slender(n, 0.0);
    double              largest_slenderness = 0.0, shortest_edge = INFINITY;
    for (unsigned int e = 0; e < n; ++e)
      if (may_touch[e])
        {
          const TriangleShape shape = triangle_shape(mesh, e);
          setup.longest_edge[e]     = shape.longest_edge;
          slender[e]                = shape.slenderness;
          largest_slenderness       = std::max(largest_slenderness, slender[e]);
          shortest_edge             = std::min(shortest_edge, shape.shortest_edge);
        }
    if (largest_slenderness == 0.0)
      return std::nullopt; // nothing can touch
    setup.buffer = scene.contact.buffer > 0.0 ? scene.contact.buffer : 0.25 * shortest_edge;

    // A flat contact of length L has the stiffness 3 p_n t L (1/H_1 + 1/H_2)
    // <= 3 p_n t (L_1/H_1 + L_2/H_2): a bound on the row sum at each node of the pair,
    // with p_n at most the penalty of the node's own body.
    if (extra_stiffness.empty())
      extra_stiffness.assign(mesh.n_nodes(), 0.0);
    for (unsigned int e = 0; e < n; ++e)
      if (may_touch[e])
        for (unsigned int a = 0; a < 3; ++a)
          extra_stiffness[mesh.node(e, a)] +=
            3.0 * body_penalty[mesh.triangle_body[e]] * scene.thickness * (slender[e] + largest_slenderness);

    return setup;
  }
} // namespace rc_fdem::app
