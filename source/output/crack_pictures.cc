#include <rc_fdem/output/crack_pictures.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace rc_fdem::output
{
  namespace
  {
    // the script's exit status when it cannot import matplotlib or numpy
    constexpr int exit_no_matplotlib = 3;

    std::string
    script_path()
    {
      return std::string(RC_FDEM_SOURCE_DIR) + "/scripts/crack_pictures.py";
    }

    // A word for /bin/sh: as it is when it holds only harmless characters, else quoted.
    std::string
    shell_word(const std::string &word)
    {
      if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                  "0123456789_-+=.,/:@%") == std::string::npos)
        return word;
      std::string quoted = "'";
      for (const char c : word)
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return quoted + "'";
    }

    std::string
    command_for(const CrackPictureRequest &request, const std::string &folder)
    {
      std::string command = shell_word(crack_picture_python()) + " " + shell_word(script_path()) + " " +
                            shell_word(folder);
      if (!request.deflection_probe.empty())
        command += " --deflection-probe " + shell_word(request.deflection_probe);
      if (!request.drop_weight.empty())
        command += " --drop-weight " + shell_word(request.drop_weight);
      return command;
    }

    // The last line the script printed (its error message).
    std::string
    last_line(const std::string &text)
    {
      std::istringstream lines(text);
      std::string        line, last;
      while (std::getline(lines, line))
        if (!line.empty())
          last = line;
      return last.empty() ? "no message" : last;
    }
  } // namespace

  std::string
  crack_picture_python()
  {
    const char *given = std::getenv("RC_FDEM_PYTHON");
    return given != nullptr && given[0] != '\0' ? given : "/usr/bin/python3";
  }

  std::string
  crack_picture_command(const CrackPictureRequest &request)
  {
    return command_for(request, request.final_folder);
  }

  std::string
  make_crack_pictures(const CrackPictureRequest &request)
  {
    const std::string python = crack_picture_python();
    const std::string later  = "; make them with: " + crack_picture_command(request);
    if (::access(python.c_str(), X_OK) != 0)
      return "  crack pictures: no " + python + " (with python3-matplotlib)" + later;
    if (::access(script_path().c_str(), R_OK) != 0)
      return "  warning: no crack pictures: cannot read " + script_path();
    try
      {
        const auto  start = std::chrono::steady_clock::now();
        std::fflush(nullptr); // the child must not repeat what is buffered here
        FILE *pipe = ::popen((command_for(request, request.run_folder) + " 2>&1").c_str(), "r");
        if (pipe == nullptr)
          return "  warning: no crack pictures: cannot start " + python;
        std::string output;
        char        buffer[4096];
        for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
          output.append(buffer, n);
        const int status = ::pclose(pipe);
        const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0)
          {
            std::ostringstream line;
            line.precision(2);
            line << std::fixed << "  crack pictures in " << request.final_folder << "/pictures ("
                 << seconds << " s)";
            return line.str();
          }
        if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == exit_no_matplotlib)
          return "  crack pictures: matplotlib is missing for " + python +
                 " (apt-get install python3-matplotlib)" + later;
        const std::string how = status != -1 && WIFEXITED(status) ?
                                  "exit status " + std::to_string(WEXITSTATUS(status)) :
                                  std::string("killed");
        return "  warning: the crack pictures failed (" + how + ": " + last_line(output) +
               "); the run's results are complete" + later;
      }
    catch (const std::exception &e)
      {
        return std::string("  warning: no crack pictures: ") + e.what();
      }
  }
} // namespace rc_fdem::output
