#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>

namespace rc_fdem::app
{
  /**
   * The viscous damping effect's data: each triangle's viscosity, from its material's
   * `Viscous damping`, or from its `Element damping ratio` (that fraction of critical
   * damping in the triangle's own highest mode, with the node masses the triangle has);
   * sets Model::damping, which selects the damped triangle kernel. Called before
   * dt_critical, whose viscous term reads the viscosities.
   */
  void
  set_triangle_viscosities(const Scene &scene, Model &model);
} // namespace rc_fdem::app
