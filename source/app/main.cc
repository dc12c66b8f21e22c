// rc_fdem: the application. Reads a scene file and runs it; see --help.
#include <rc_fdem/app/scene.h>
#include <rc_fdem/app/scene_file_scan.h>
#include <rc_fdem/app/simulation.h>
#include <rc_fdem/app/version.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/checkpoint/stop_request.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/multithread_info.h>

#include <cstdlib>
#include <iostream>
#include <new>
#include <sstream>
#include <string>
#include <thread>

namespace
{
  const char *usage =
    "usage: rc_fdem [--threads N] [--progress S] SCENE.prm   run a scene\n"
    "       rc_fdem [--threads N] [--progress S] --restart CHECKPOINT SCENE.prm\n"
    "                                         continue a run from its checkpoint.h5\n"
    "       rc_fdem --validate SCENE.prm      check a scene, run nothing, write nothing\n"
    "       rc_fdem --print-parameters        every scene entry with its documentation\n"
    "       rc_fdem --version                 the version and git commit of this build\n"
    "       rc_fdem --help                    this text\n"
    "options: --threads N    threads to use (default: all cores)\n"
    "         --progress S   seconds of wall time between progress lines (default 5; 0: every 16 steps)\n"
    "SIGINT/SIGTERM stop a run gracefully: it writes a checkpoint, its summary and log\n"
    "exit status: 0 done, 1 input error, 2 usage error, 3 the run failed,\n"
    "             4 interrupted (SIGINT/SIGTERM; continue with --restart)\n";

  // deal.II's message on one line, without its stack trace and source location.
}

int
main(int argc, char **argv)
{
  using namespace rc_fdem;
  std::string  scene_file;
  bool         validate_only = false;
  unsigned int n_threads     = std::max(1u, std::thread::hardware_concurrency());
  double       progress_interval = 5.0; // s of wall time
  std::string  restart_file;
  unsigned long stop_after_steps = 0; // hidden test hook: a graceful stop as by SIGTERM
  for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "--help" || arg == "-h")
        {
          std::cout << usage;
          return 0;
        }
      if (arg == "--print-parameters")
        {
          app::print_parameters(std::cout);
          return 0;
        }
      if (arg == "--version")
        {
          std::cout << app::version_string() << '\n';
          return 0;
        }
      if (arg == "--validate")
        validate_only = true;
      else if (arg == "--progress")
        {
          const std::string value = i + 1 < argc ? argv[++i] : "";
          char             *end   = nullptr;
          const double      s     = std::strtod(value.c_str(), &end);
          if (value.empty() || *end != '\0' || !(s >= 0.0 && s <= 1e6))
            {
              std::cerr << "rc_fdem: error in command line, entry '--progress': '" << value
                        << "' is not a number of seconds from 0 to 1e6\n";
              return 2;
            }
          progress_interval = s;
        }
      else if (arg == "--restart")
        {
          if (i + 1 >= argc || argv[i + 1][0] == '\0')
            {
              std::cerr << "rc_fdem: error in command line, entry '--restart': needs a checkpoint file\n";
              return 2;
            }
          restart_file = argv[++i];
        }
      else if (arg == "--stop-after-steps")
        {
          const std::string value = i + 1 < argc ? argv[++i] : "";
          char             *end   = nullptr;
          const long long   n     = std::strtoll(value.c_str(), &end, 10);
          if (value.empty() || *end != '\0' || n < 1)
            {
              std::cerr << "rc_fdem: error in command line, entry '--stop-after-steps': '" << value
                        << "' is not a positive step count\n";
              return 2;
            }
          stop_after_steps = n;
        }
      else if (arg == "--threads")
        {
          if (i + 1 >= argc)
            {
              std::cerr << "rc_fdem: error in command line, entry '--threads': needs a value "
                           "(a thread count from 1 to 256)\n";
              return 2;
            }
          const std::string value = argv[++i];
          char             *end   = nullptr;
          const long        n     = std::strtol(value.c_str(), &end, 10);
          if (*end != '\0' || n < 1 || n > 256)
            {
              std::cerr << "rc_fdem: error in command line, entry '--threads': '" << value
                        << "' is not a thread count from 1 to 256\n";
              return 2;
            }
          n_threads = n;
        }
      else if (!arg.empty() && arg[0] == '-')
        {
          std::cerr << "rc_fdem: error in command line: unknown option '" << arg << "'\n" << usage;
          return 2;
        }
      else if (scene_file.empty())
        scene_file = arg;
      else
        {
          std::cerr << "rc_fdem: error in command line: more than one scene file given\n" << usage;
          return 2;
        }
    }
  if (scene_file.empty())
    {
      std::cerr << "rc_fdem: error in command line: no scene file given\n" << usage;
      return 2;
    }
  // Our kernels use OpenMP; keep deal.II's own task pool from competing for cores.
  dealii::MultithreadInfo::set_thread_limit(1);

  try
    {
      const app::Scene scene = app::read_scene(scene_file);
      app::Simulation  simulation(scene, n_threads);
      simulation.set_progress_interval(progress_interval);
      simulation.set_stop_after_steps(stop_after_steps);
      if (!restart_file.empty())
        simulation.restart_from(restart_file);
      if (validate_only)
        {
          const auto &m = simulation.model();
          std::cout << "rc_fdem: " << scene_file << " is valid: " << m.mesh.n_triangles
                    << " triangles, " << m.mesh.joints.size() << " joints, dt = "
                    << simulation.time_step() << " s, dt / dt_critical = "
                    << simulation.time_step() / m.critical.dt_critical << '\n';
          return 0;
        }
      checkpoint::install_stop_handlers();
      const app::RunSummary summary = simulation.run();
      if (summary.interrupted)
        {
          std::cerr << "rc_fdem: interrupted at t = " << summary.end_time
                    << " s; the checkpoint is " << summary.checkpoint_file << '\n';
          return 4;
        }
    }
  catch (const InputError &e)
    {
      std::cerr << "rc_fdem: " << app::pointing_into_fragment(e, scene_file).what() << '\n';
      return 1;
    }
  catch (const app::RunError &e)
    {
      std::cerr << "rc_fdem: run failed: " << e.what()
                << " (earlier results left as they were; this run's output is in "
                << e.output_folder << ")\n";
      return 3;
    }
  catch (const dealii::ExceptionBase &e)
    {
      std::cerr << "rc_fdem: error: " << app::deal_ii_message(e) << '\n';
      return 3;
    }
  catch (const std::bad_alloc &)
    {
      std::cerr << "rc_fdem: error: out of memory\n";
      return 3;
    }
  catch (const std::exception &e)
    {
      std::cerr << "rc_fdem: error: " << e.what() << '\n';
      return 3;
    }
  return 0;
}
