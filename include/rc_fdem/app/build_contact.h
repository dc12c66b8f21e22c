#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/contact/contact_pass.h>

#include <optional>
#include <vector>

namespace rc_fdem::app
{
  /**
   * The contact of a scene, if it can have any (two or more bodies, or a fracturing
   * body, and 'Contact/Contact' on), with the penalty and buffer derived where the
   * scene leaves them at 0. Adds to `extra_stiffness` (per node, N/m; sized on first
   * use) its bound on the contact stiffness, for dt_critical.
   */
  std::optional<contact::ContactSetup>
  plan_contact(const Scene &scene, const Model &model, std::vector<double> &extra_stiffness,
               unsigned int n_threads);
} // namespace rc_fdem::app
