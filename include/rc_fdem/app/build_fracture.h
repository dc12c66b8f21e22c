#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>

namespace rc_fdem::app
{
  /**
   * The fracture effect's state: moves the joints of fracturing materials out of the
   * elastic set into one concrete group per material (its law, rate effect and
   * interlock constants), keeping the order. Called after dt_critical, which takes every
   * joint's initial penalty stiffness. A scene without fracture leaves the elastic set
   * exactly as it was built. Throws InputError naming the material's entry a law
   * constant came from.
   */
  void
  build_fracture_groups(const Scene &scene, Model &model);
} // namespace rc_fdem::app
