#pragma once

#include <rc_fdem/rebar/bonded_bar_pass.h>
#include <rc_fdem/rebar/rebar_pass.h>
#include <rc_fdem/time/nodal_state.h>

#include <deal.II/base/data_out_base.h>

#include <string>
#include <utility>
#include <vector>

namespace rc_fdem::output
{
  /**
   * bars.pvd + bars-NNNNN.vtu: the reinforcement at the current positions as line
   * cells. Every bar element is a line between its two end points (the bars draw as
   * polylines); every bar joint is a line from its side-A to its side-B point (length
   * zero until the crack opens). Cell fields: kind (0 element, 1 joint), stress
   * (axial, Pa), strain, plastic_strain, slip (pull-out from one crack face, m; joints),
   * dowel_force (N; joints), state (elements: 0 elastic, 1 yielded, 2 ruptured; joints:
   * 0 bonded, 1 open, 2 open and yielded, 3 broken), bar (index of the bar line).
   * Bars with their own nodes (rebar::BondedBarPass) are their segments (kind 2, state
   * as an element's, slip the mean bond slip of its two nodes).
   * No date in the files, so reruns are byte-identical.
   */
  class BarVtuWriter
  {
  public:
    explicit BarVtuWriter(std::string directory);

    void
    write(double time, const rebar::RebarPass *bars, const rebar::BondedBarPass *bonded,
          const NodalState &state);

    const std::vector<std::pair<double, std::string>> &
    records() const
    {
      return times_and_files;
    }
    /** Continues a series after a restart: the files of `records` are there already. */
    void
    restore_records(std::vector<std::pair<double, std::string>> records)
    {
      times_and_files = std::move(records);
    }

  private:
    void
    add_embedded(const rebar::RebarPass &bars, const NodalState &state,
                 std::vector<dealii::DataOutBase::Patch<1, 2>> &patches);
    void
    add_bonded(const rebar::BondedBarPass &bars, std::vector<dealii::DataOutBase::Patch<1, 2>> &patches);

    std::string                                 directory;
    std::vector<std::pair<double, std::string>> times_and_files;
  };
} // namespace rc_fdem::output
