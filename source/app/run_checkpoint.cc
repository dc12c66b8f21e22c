#include <rc_fdem/app/run_checkpoint.h>
#include <rc_fdem/app/version.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/checkpoint/model_state.h>

#include <cstdio>
#include <filesystem>
#include <fcntl.h>
#include <sstream>
#include <unistd.h>

namespace rc_fdem::app
{
  namespace
  {
    namespace fs = std::filesystem;
    using checkpoint::CheckpointError;
    using checkpoint::CheckpointReader;
    using checkpoint::CheckpointWriter;

    constexpr const char *format_name = "rc_fdem checkpoint";

    // FNV-1a, 64 bits: a stable hash of bytes (the same on every run and build).
    struct Hash
    {
      std::uint64_t value = 14695981039346656037ULL;
      void
      add(const void *data, const std::size_t n)
      {
        const auto *bytes = static_cast<const unsigned char *>(data);
        for (std::size_t i = 0; i < n; ++i)
          value = (value ^ bytes[i]) * 1099511628211ULL;
      }
      void
      add(const std::string &text)
      {
        add(text.data(), text.size());
        add("\n", 1);
      }
    };

    void
    write_records(CheckpointWriter &file, const std::string &name, const LoopState::Records &records)
    {
      std::vector<double> times;
      std::string         names;
      for (const auto &[t, n] : records)
        times.push_back(t), names += n + '\n';
      file.write(name + "/times", times);
      file.write(name + "/files", names);
    }

    LoopState::Records
    read_records(const CheckpointReader &file, const std::string &name)
    {
      std::vector<double> times;
      file.read(name + "/times", times);
      std::istringstream  names(file.read_string(name + "/files"));
      LoopState::Records  records;
      for (std::string n; std::getline(names, n);)
        {
          if (records.size() == times.size() || n.empty() || n.find('/') != std::string::npos)
            throw CheckpointError("dataset '" + name + "/files' does not list one file per time");
          records.emplace_back(times[records.size()], n);
        }
      if (records.size() != times.size())
        throw CheckpointError("dataset '" + name + "/files' does not list one file per time");
      return records;
    }

    std::vector<unsigned long>
    mesh_counts(const Model &model)
    {
      return {model.mesh.n_nodes(), model.mesh.n_triangles, model.mesh.joints.size()};
    }
  } // namespace

  std::uint64_t
  scene_hash(const Scene &scene)
  {
    Hash hash;
    for (const auto &[name, value] : scene.entries)
      if (name.rfind("Output/", 0) != 0 && name != "Time/End time")
        hash.add(name + " = " + value);
    return hash.value;
  }

  std::uint64_t
  scene_hash_without_impacts(const Scene &scene)
  {
    Hash hash;
    for (const auto &[name, value] : scene.entries)
      if (name.rfind("Output/", 0) != 0 && name != "Time/End time" && name.rfind("Impact ", 0) != 0)
        hash.add(name + " = " + value);
    return hash.value;
  }

  std::string
  impact_checkpoint_file_name(const unsigned int impact)
  {
    return "checkpoint-impact-" + std::to_string(impact) + ".h5";
  }

  std::uint64_t
  mesh_hash(const Model &model)
  {
    Hash       hash;
    const auto counts = mesh_counts(model);
    hash.add(counts.data(), counts.size() * sizeof(unsigned long));
    hash.add(model.mesh.reference_x.data(), model.mesh.reference_x.size() * sizeof(double));
    hash.add(model.mesh.reference_y.data(), model.mesh.reference_y.size() * sizeof(double));
    return hash.value;
  }

  std::uintmax_t
  write_checkpoint(const std::string &folder, const std::string &file_name, const Scene &scene,
                   const Model &model, const ExplicitSolver &solver, const LoopState &loop,
                   const std::vector<NamedState> &extra)
  {
    const std::string file      = folder + "/" + file_name;
    const std::string temporary = file + ".tmp";
    {
      CheckpointWriter out(temporary);
      out.write("header/format_name", std::string(format_name));
      out.write("header/format_version", checkpoint_format_version);
      out.write("header/program_version", version_string());
      out.write("header/scene_name", scene.name);
      out.write("header/scene_hash", scene_hash(scene));
      out.write("header/scene_hash_without_impacts", scene_hash_without_impacts(scene));
      out.write("header/impacts", static_cast<unsigned int>(scene.impacts.stages.size()));
      out.write("header/mesh_hash", mesh_hash(model));
      out.write("header/mesh_counts", mesh_counts(model));
      out.write("header/time", solver.time());
      out.write("header/steps", solver.n_steps());

      checkpoint::save_nodal_state(out, "nodes", model.state);
      checkpoint::save_joint_groups(out, "fracture_groups", model.fracture_groups);
      solver.save(out, "solver");
      out.write("passes/count", static_cast<unsigned int>(model.force_passes.size()));
      for (unsigned int p = 0; p < model.force_passes.size(); ++p)
        model.force_passes[p]->save(out, "passes/" + std::to_string(p));
      for (const auto &[name, part] : extra)
        part->save(out, "extra/" + name);

      out.write("loop/history_bytes", loop.history_bytes);
      write_records(out, "loop/triangle_vtu", loop.triangle_vtu);
      write_records(out, "loop/joint_vtu", loop.joint_vtu);
      write_records(out, "loop/bar_vtu", loop.bar_vtu);
      out.write("loop/residuals", std::vector<double>{loop.max_relative_residual,
                                                      loop.final_relative_residual, loop.speed_bound});
      out.write("loop/ledger", loop.ledger);
      out.close();
    }
    // on disk before the rename, so that a crash leaves the old file or the new one whole
    if (const int fd = ::open(temporary.c_str(), O_RDONLY); fd >= 0)
      ::fsync(fd), ::close(fd);
    fs::rename(temporary, file);
    return fs::file_size(file);
  }

  Checkpoint::Checkpoint(const std::string &file, const Scene &scene, const Model &model)
    : path(file)
  {
    try
      {
        reader = std::make_unique<CheckpointReader>(file);
        if (!reader->has("header/format_name") ||
            reader->read_string("header/format_name") != format_name)
          throw CheckpointError("an HDF5 file, but not an rc_fdem checkpoint");
        if (const auto v = reader->read_value<unsigned int>("header/format_version");
            v != checkpoint_format_version)
          throw CheckpointError("checkpoint format version " + std::to_string(v) +
                                "; this program reads version " +
                                std::to_string(checkpoint_format_version));
        program_version = reader->read_string("header/program_version");
        const std::string name = reader->read_string("header/scene_name");
        if (reader->read_value<std::uint64_t>("header/scene_hash") != scene_hash(scene))
          {
            // the same model with other impacts: a sequence continues only with its own stages
            if (reader->has("header/scene_hash_without_impacts") &&
                reader->read_value<std::uint64_t>("header/scene_hash_without_impacts") ==
                  scene_hash_without_impacts(scene))
              {
                const auto stored = reader->read_value<unsigned int>("header/impacts");
                const auto here   = static_cast<unsigned int>(scene.impacts.stages.size());
                const auto what   = [](const unsigned int n) {
                  return n == 0 ? std::string("no impact sequence") :
                                  std::to_string(n) + " impact" + (n == 1 ? "" : "s");
                };
                throw CheckpointError("a checkpoint of another impact sequence: scene '" + name + "' ran " +
                                      what(stored) + ", '" + scene.file + "' has " + what(here) +
                                      (stored == here ? " with other 'Impact <k>' entries" : "") +
                                      " (a restart continues the checkpoint's own impacts)");
              }
            throw CheckpointError("a checkpoint of another scene: scene '" + name + "' with parameters " +
                                  "other than those of '" + scene.file + "' (only Output/ entries and " +
                                  "Time/End time may change for a restart)");
          }
        std::vector<unsigned long> counts;
        reader->read("header/mesh_counts", counts);
        if (reader->read_value<std::uint64_t>("header/mesh_hash") != mesh_hash(model))
          {
            std::ostringstream problem;
            problem << "a checkpoint of another mesh (" << (counts.size() == 3 ? counts[0] : 0)
                    << " nodes, " << (counts.size() == 3 ? counts[1] : 0) << " triangles, "
                    << (counts.size() == 3 ? counts[2] : 0) << " joints; this scene's mesh has "
                    << model.mesh.n_nodes() << ", " << model.mesh.n_triangles << ", "
                    << model.mesh.joints.size() << ", or other coordinates)";
            throw CheckpointError(problem.str());
          }
        checkpoint_time  = reader->read_value<double>("header/time");
        checkpoint_steps = reader->read_value<unsigned long>("header/steps");
        records.history_bytes = reader->read_value<unsigned long>("loop/history_bytes");
        records.triangle_vtu  = read_records(*reader, "loop/triangle_vtu");
        records.joint_vtu     = read_records(*reader, "loop/joint_vtu");
        records.bar_vtu       = read_records(*reader, "loop/bar_vtu");
      }
    catch (const CheckpointError &e)
      {
        throw InputError(file, "", e.what());
      }
  }

  Checkpoint::~Checkpoint() = default;

  std::string
  Checkpoint::folder() const
  {
    const std::string parent = fs::path(path).parent_path().string();
    return parent.empty() ? "." : parent;
  }

  void
  Checkpoint::set_folder(const std::string &new_folder)
  {
    path = new_folder + "/" + fs::path(path).filename().string();
  }

  std::vector<std::string>
  Checkpoint::earlier_outputs() const
  {
    std::vector<std::string> files{"history.csv"};
    for (const auto *series : {&records.triangle_vtu, &records.joint_vtu, &records.bar_vtu})
      for (const auto &[t, name] : *series)
        files.push_back(name);
    return files;
  }

  void
  Checkpoint::load_extra(const std::vector<NamedState> &extra) const
  {
    try
      {
        for (const auto &[name, part] : extra)
          part->load(*reader, "extra/" + name);
      }
    catch (const CheckpointError &e)
      {
        throw InputError(path, "", e.what());
      }
  }

  void
  Checkpoint::load(Model &model, ExplicitSolver &solver, LoopState &loop,
                   const std::vector<NamedState> &extra) const
  {
    try
      {
        checkpoint::load_nodal_state(*reader, "nodes", model.state);
        checkpoint::load_joint_groups(*reader, "fracture_groups", model.fracture_groups);
        solver.load(*reader, "solver");
        if (reader->read_value<unsigned int>("passes/count") != model.force_passes.size())
          throw CheckpointError("it holds another set of effects (contact, bars, interlock)");
        for (unsigned int p = 0; p < model.force_passes.size(); ++p)
          model.force_passes[p]->load(*reader, "passes/" + std::to_string(p));
        load_extra(extra);
        loop = records;
        std::vector<double> residuals;
        reader->read_sized("loop/residuals", residuals, 3);
        loop.max_relative_residual   = residuals[0];
        loop.final_relative_residual = residuals[1];
        loop.speed_bound             = residuals[2];
        loop.ledger = reader->read_value<energy::EnergyLedger>("loop/ledger");
      }
    catch (const CheckpointError &e)
      {
        throw InputError(path, "", e.what());
      }
  }
} // namespace rc_fdem::app
