#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/rebar/bar_embedding.h>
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
  /**
   * One copy of a bar line cut by the mesh, checked: inside the concrete with its
   * cover, and in deformable bodies only (InputError naming the bar otherwise).
   */
  rebar::EmbeddedBar
  embed_bar_copy(const Scene &scene, const Model &model, const rebar::BarEmbedder &embedder,
                 const BarLineInput &bar, unsigned int copy);

  /**
   * The bar lines with 'Bond model = crack slip' (the paper's embedded bars); nullptr
   * if the scene has none.
   */
  std::unique_ptr<rebar::RebarPass>
  build_reinforcement(const Scene &scene, const Model &model, std::vector<RankOneStiffness> &stiffness_terms);
} // namespace rc_fdem::app
