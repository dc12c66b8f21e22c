#pragma once

#include <rc_fdem/joints/concrete_joint_group.h>
#include <rc_fdem/time/nodal_state.h>

#include <string>
#include <utility>
#include <vector>

namespace rc_fdem::output
{
  /**
   * joints.pvd + joints-NNNNN.vtu: the concrete joints as line cells, each drawn
   * between the midpoints of its two faces' ends at the current positions, broken
   * joints included (state 2), so that ParaView shows the crack pattern. Cell
   * fields: opening and sliding (mean of the two Gauss points, m), damage (largest of
   * the two points), mode (0 intact, 1 tension, 2 shear, 3 mixed), state (0 intact,
   * 1 softening, 2 broken), break_time (s, -1 if not broken), group (material index
   * among the fracturing materials). Written with deal.II's DataOutBase::write_vtu
   * from hand-built line patches; no date, so reruns are byte-identical.
   */
  class JointVtuWriter
  {
  public:
    explicit JointVtuWriter(std::string directory);

    void
    write(double time, const std::vector<joints::ConcreteJointGroup> &groups,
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
    std::string                                 directory;
    std::vector<std::pair<double, std::string>> times_and_files;
  };
} // namespace rc_fdem::output
