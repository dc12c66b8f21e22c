#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/rebar/bonded_bar_pass.h>

#include <memory>

namespace rc_fdem::app
{
  /**
   * The bar lines with 'Bond model = bond-slip': each copy of a line a chain of nodes
   * 'Bar node spacing' apart (the ends on the line's end points), each node tied to the
   * concrete triangle it lies in, with its mass, bond area and foundation spring over
   * its share of the bar, and the segments and bending springs between them
   * (doc/theory/bonded_bars.md). nullptr if the scene has no such line. Throws
   * InputError naming the bar (a bar leaving the concrete, a bond law out of range).
   */
  std::unique_ptr<rebar::BondedBarPass>
  build_bonded_bars(const Scene &scene, const Model &model);
} // namespace rc_fdem::app
