#include <rc_fdem/checkpoint/model_state.h>

namespace rc_fdem::checkpoint
{
  void
  save_nodal_state(CheckpointWriter &file, const std::string &prefix, const NodalState &state)
  {
    Scope out(file, prefix);
    out.write("x", state.x), out.write("y", state.y);
    out.write("vx", state.vx), out.write("vy", state.vy);
    out.write("fx", state.fx), out.write("fy", state.fy);
  }

  void
  load_nodal_state(const CheckpointReader &file, const std::string &prefix, NodalState &state)
  {
    const Scope        in(file, prefix);
    const unsigned int n = state.n_nodes();
    in.read_sized("x", state.x, n), in.read_sized("y", state.y, n);
    in.read_sized("vx", state.vx, n), in.read_sized("vy", state.vy, n);
    in.read_sized("fx", state.fx, n), in.read_sized("fy", state.fy, n);
  }

  void
  save_joint_groups(CheckpointWriter &file, const std::string &prefix,
                    const std::vector<joints::ConcreteJointGroup> &groups)
  {
    file.write(prefix + "/count", static_cast<unsigned int>(groups.size()));
    for (unsigned int g = 0; g < groups.size(); ++g)
      {
        const auto &group = groups[g];
        const auto &J     = group.joints;
        Scope       out(file, prefix + "/" + std::to_string(g));
        out.write("material", group.material_name);
        out.write("node_a0", J.node_a0), out.write("node_a1", J.node_a1);
        out.write("node_b0", J.node_b0), out.write("node_b1", J.node_b1);
        out.write("slot_a0", J.slot_a0), out.write("slot_a1", J.slot_a1);
        out.write("slot_b0", J.slot_b0), out.write("slot_b1", J.slot_b1);
        out.write("area", J.area), out.write("element_size", J.element_size);
        out.write("mesh_joint", group.mesh_joint);
        const auto &P = group.points;
        out.write("points/damage", P.damage), out.write("points/strength_factor", P.strength_factor);
        out.write("points/normal_envelope_opening", P.normal_envelope_opening);
        out.write("points/normal_residual_fraction", P.normal_residual_fraction);
        out.write("points/shear_secant_fraction", P.shear_secant_fraction);
        out.write("points/tension_share", P.tension_share);
        out.write("points/opening", P.opening), out.write("points/sliding", P.sliding);
        out.write("points/normal_traction", P.normal_traction);
        out.write("points/shear_traction", P.shear_traction);
        out.write("points/in_face_a_frame", P.in_face_a_frame);
        out.write("broken", group.broken);
        out.write("work", group.work);
      }
  }

  void
  load_joint_groups(const CheckpointReader &file, const std::string &prefix,
                    std::vector<joints::ConcreteJointGroup> &groups)
  {
    if (file.read_value<unsigned int>(prefix + "/count") != groups.size())
      throw CheckpointError("it holds another number of fracturing materials than this scene");
    for (unsigned int g = 0; g < groups.size(); ++g)
      {
        auto       &group = groups[g];
        auto       &J     = group.joints;
        const Scope in(file, prefix + "/" + std::to_string(g));
        if (file.read_string(prefix + "/" + std::to_string(g) + "/material") != group.material_name)
          throw CheckpointError("its fracture group " + std::to_string(g) + " is not of material '" +
                                group.material_name + "'");
        // a group only loses joints: the live ones of the checkpoint are a subset
        in.read("mesh_joint", group.mesh_joint);
        const std::size_t n = group.mesh_joint.size();
        if (n > J.n_joints)
          throw CheckpointError("its fracture group '" + group.material_name +
                                "' has more joints than this mesh's");
        in.read_sized("node_a0", J.node_a0, n), in.read_sized("node_a1", J.node_a1, n);
        in.read_sized("node_b0", J.node_b0, n), in.read_sized("node_b1", J.node_b1, n);
        in.read_sized("slot_a0", J.slot_a0, n), in.read_sized("slot_a1", J.slot_a1, n);
        in.read_sized("slot_b0", J.slot_b0, n), in.read_sized("slot_b1", J.slot_b1, n);
        in.read_sized("area", J.area, n), in.read_sized("element_size", J.element_size, n);
        auto &P = group.points;
        in.read_sized("points/damage", P.damage, 2 * n);
        in.read_sized("points/strength_factor", P.strength_factor, 2 * n);
        in.read_sized("points/normal_envelope_opening", P.normal_envelope_opening, 2 * n);
        in.read_sized("points/normal_residual_fraction", P.normal_residual_fraction, 2 * n);
        in.read_sized("points/shear_secant_fraction", P.shear_secant_fraction, 2 * n);
        in.read_sized("points/tension_share", P.tension_share, 2 * n);
        in.read_sized("points/opening", P.opening, 2 * n), in.read_sized("points/sliding", P.sliding, 2 * n);
        in.read_sized("points/normal_traction", P.normal_traction, 2 * n);
        in.read_sized("points/shear_traction", P.shear_traction, 2 * n);
        in.read_sized("points/in_face_a_frame", P.in_face_a_frame, 2 * n);
        in.read("broken", group.broken);
        in.get("work", group.work);
        J.n_joints = n;
      }
  }
} // namespace rc_fdem::checkpoint
