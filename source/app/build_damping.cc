#include <rc_fdem/app/build_damping.h>
#include <rc_fdem/bulk/element_damping.h>
#include <rc_fdem/bulk/shape_gradients.h>

namespace rc_fdem::app
{
  void
  set_triangle_viscosities(const Scene &scene, Model &model)
  {
    auto &t = model.triangles;
    for (unsigned int e = 0; e < t.n_triangles; ++e)
      {
        const auto &m = scene.materials[scene.bodies[model.mesh.triangle_body[e]].material];
        if (!m.damped())
          continue;
        model.damping  = true;
        t.viscosity[e] = m.viscous_damping;
        if (!(m.element_damping_ratio > 0.0))
          continue;
        double grad[3][2];
        bulk::shape_gradients(t, e, grad);
        // each of the triangle's own nodes has a third of its mass (a drop-weight's
        // density is the one its given mass makes)
        const auto mode = bulk::triangle_highest_mode(grad, t.lambda[e], t.mu[e], t.volume[e],
                                                      model.state.mass[model.mesh.node(e, 0)]);
        t.viscosity[e]  = bulk::viscosity_for_damping_ratio(mode, m.element_damping_ratio);
      }
  }
} // namespace rc_fdem::app
