#include <rc_fdem/joints/joint_kernel.h>
#include <rc_fdem/output/joint_vtu_writer.h>
#include <rc_fdem/output/vtu_writer.h>

#include <deal.II/base/data_out_base.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace rc_fdem::output
{
  namespace
  {
    enum Field
    {
      opening,
      sliding,
      damage,
      mode,
      state_field,
      break_time,
      group_field,
      n_fields
    };

    // a joint drawn between the midpoints of its faces' ends
    dealii::DataOutBase::Patch<1, 2>
    joint_patch(const NodalState &s, const unsigned int a0, const unsigned int a1,
                const unsigned int b0, const unsigned int b1, const unsigned int index)
    {
      return line_patch(0.5 * (s.x[a0] + s.x[b0]), 0.5 * (s.y[a0] + s.y[b0]), 0.5 * (s.x[a1] + s.x[b1]),
                        0.5 * (s.y[a1] + s.y[b1]), index, n_fields);
    }

    // Separations of a joint from the positions (as the joint pass computes them).
    std::pair<double, double>
    mean_separation(const NodalState &s, const unsigned int a0, const unsigned int a1,
                    const unsigned int b0, const unsigned int b1)
    {
      joints::JointSet one;
      one.n_joints = 1;
      one.node_a0 = {a0}, one.node_a1 = {a1}, one.node_b0 = {b0}, one.node_b1 = {b1};
      const auto frame = joints::joint_frame(one, 0, s.x.data(), s.y.data());
      const auto p0 = frame.at_point(0), p1 = frame.at_point(1);
      return {0.5 * (p0.normal + p1.normal), 0.5 * (p0.sliding + p1.sliding)};
    }
  } // namespace

  JointVtuWriter::JointVtuWriter(std::string directory)
    : directory(std::move(directory))
  {}

  void
  JointVtuWriter::write(const double time, const std::vector<joints::ConcreteJointGroup> &groups,
                        const NodalState &s)
  {
    std::vector<dealii::DataOutBase::Patch<1, 2>> patches;
    for (unsigned int g = 0; g < groups.size(); ++g)
      {
        const auto &group = groups[g];
        const auto &J     = group.joints;
        for (unsigned int j = 0; j < J.n_joints; ++j)
          {
            const unsigned int a0 = J.node_a0[j], a1 = J.node_a1[j], b0 = J.node_b0[j], b1 = J.node_b1[j];
            auto patch = joint_patch(s, a0, a1, b0, b1, patches.size());
            const auto [open, slide] = mean_separation(s, a0, a1, b0, b1);
            const joints::ConcreteJointState p0 = group.points.law(2 * j), p1 = group.points.law(2 * j + 1);
            const double d = std::max(p0.damage, p1.damage);
            set_line_field(patch, opening, open);
            set_line_field(patch, sliding, slide);
            set_line_field(patch, damage, d);
            set_line_field(patch, mode, static_cast<double>(joints::joint_damage_mode(p0, p1)));
            set_line_field(patch, state_field, d > 0.0 ? 1.0 : 0.0);
            set_line_field(patch, break_time, -1.0);
            set_line_field(patch, group_field, g);
            patches.push_back(std::move(patch));
          }
        for (const auto &b : group.broken)
          {
            auto patch = joint_patch(s, b.node_a0, b.node_a1, b.node_b0, b.node_b1, patches.size());
            const auto [open, slide] = mean_separation(s, b.node_a0, b.node_a1, b.node_b0, b.node_b1);
            set_line_field(patch, opening, open);
            set_line_field(patch, sliding, slide);
            set_line_field(patch, damage, 1.0);
            set_line_field(patch, mode, static_cast<double>(b.mode));
            set_line_field(patch, state_field, 2.0);
            set_line_field(patch, break_time, b.time);
            set_line_field(patch, group_field, g);
            patches.push_back(std::move(patch));
          }
      }
    const std::vector<std::string> names = {"opening", "sliding", "damage", "mode",
                                            "state", "break_time", "group"};
    write_line_series(patches, names, time, directory, "joints", times_and_files);
  }
} // namespace rc_fdem::output
