#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>

#include <string>

namespace rc_fdem::app
{
  /**
   * The effects the scene switched on, one per line with its main constants: elastic
   * triangles per material, viscous damping, gravity, fracture per material (with rate
   * effect and aggregate interlock), contact and friction, bars. Printed at the start
   * of a run so that a user sees what is being computed.
   */
  std::string
  effects_report(const Scene &scene, const Model &model);
} // namespace rc_fdem::app
