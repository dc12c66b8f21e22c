#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/rebar/rebar_pass.h>

#include <memory>
#include <vector>

namespace rc_fdem::app
{
  /**
   * Embeds the scene's bar lines in the mesh (model.mesh, model.triangles) and builds
   * their pass: bar elements, bar joints with their penalties, opening limits and
   * laws, probes. Returns nullptr for a scene without bars (no pass, no cost).
   * Otherwise appends the bars' stiffness terms for dt_critical to `stiffness_terms`.
   * Throws InputError naming the bar (e.g. a bar leaving the concrete).
   */
  std::unique_ptr<rebar::RebarPass>
  build_reinforcement(const Scene &scene, const Model &model, std::vector<RankOneStiffness> &stiffness_terms);
} // namespace rc_fdem::app
