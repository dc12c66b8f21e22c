#include <rc_fdem/app/scene_file_scan.h>
#include <rc_fdem/base/input_error.h>

#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace rc_fdem::app
{
  namespace
  {
    // Single spaces between words, none at the ends: how ParameterHandler compares names.
    std::string
    collapsed(const std::string &text)
    {
      std::istringstream in(text);
      std::string        out;
      for (std::string w; in >> w;)
        out += (out.empty() ? "" : " ") + w;
      return out;
    }
  } // namespace

  void
  check_for_repetitions(const std::string &file)
  {
    std::ifstream                      in(file);
    std::vector<std::string>           path; // the open subsections
    std::map<std::string, unsigned int> section_line, entry_line;
    std::string                        raw, line;
    unsigned int                       number = 0, first_of_line = 0;
    while (std::getline(in, raw))
      {
        ++number;
        if (line.empty())
          first_of_line = number;
        if (const auto hash = raw.find('#'); hash != std::string::npos)
          raw.erase(hash);
        // a trailing backslash continues the line
        const std::string trimmed = collapsed(raw);
        if (!trimmed.empty() && trimmed.back() == '\\')
          {
            line += trimmed.substr(0, trimmed.size() - 1) + " ";
            continue;
          }
        line = collapsed(line + trimmed);
        const std::string here = line;
        line.clear();
        if (here.empty())
          continue;
        std::string prefix;
        for (const auto &p : path)
          prefix += p + "/";
        if (here.rfind("subsection ", 0) == 0)
          {
            const std::string name = collapsed(here.substr(11));
            const std::string full = prefix + name;
            if (const auto it = section_line.find(full); it != section_line.end())
              throw InputError(file, full,
                               "subsection opened again on line " + std::to_string(first_of_line) +
                                 " (first on line " + std::to_string(it->second) +
                                 "): write each subsection once, or its later entries would "
                                 "silently replace the earlier ones");
            section_line[full] = first_of_line;
            path.push_back(name);
          }
        else if (here == "end")
          {
            if (!path.empty())
              path.pop_back();
          }
        else if (here.rfind("set ", 0) == 0)
          {
            const auto        eq   = here.find('=');
            const std::string name = collapsed(here.substr(4, eq == std::string::npos ? std::string::npos : eq - 4));
            const std::string full = prefix + name;
            if (const auto it = entry_line.find(full); it != entry_line.end())
              throw InputError(file, full,
                               "set again on line " + std::to_string(first_of_line) +
                                 " (first on line " + std::to_string(it->second) +
                                 "): the second value would silently replace the first");
            entry_line[full] = first_of_line;
          }
        // anything else is left to ParameterHandler, which names the line
      }
  }
} // namespace rc_fdem::app
