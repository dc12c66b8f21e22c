#include <rc_fdem/app/scene_file_scan.h>
#include <rc_fdem/base/input_error.h>

#include <filesystem>
#include <fstream>
#include <functional>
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

    // The fragment named by an include line (already collapsed), or "" if the line is
    // no include line. deal.II matches the keyword at the start of the line.
    std::string
    include_target(const std::string &line)
    {
      if (line.rfind("include ", 0) != 0)
        return "";
      return collapsed(line.substr(8));
    }

    std::string
    resolved(const std::string &including_file, const std::string &target)
    {
      const std::filesystem::path p(target);
      if (p.is_absolute())
        return target;
      return (std::filesystem::path(including_file).parent_path() / p).lexically_normal().string();
    }

    // One logical line of a scene file (comments removed, continuations joined).
    struct Line
    {
      const std::string &file;
      unsigned int       number; // of its first physical line
      std::string        text;
    };

    // Calls `visit` for every logical line of `file`, entering included fragments
    // where they are included.
    void
    for_each_line(const std::string &file, const std::function<void(const Line &)> &visit,
                  const bool inside_fragment = false)
    {
      std::ifstream in(file);
      std::string   raw, line;
      unsigned int  number = 0, first_of_line = 0;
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
          if (const std::string target = include_target(here); !target.empty())
            {
              const std::string fragment = resolved(file, target);
              const std::string entry    = "include " + target + " (line " + std::to_string(first_of_line) + ")";
              if (inside_fragment)
                throw InputError(file, entry, "an included fragment may not include another file");
              if (!std::filesystem::is_regular_file(fragment) || !std::ifstream(fragment))
                throw InputError(file, entry, "cannot open the fragment '" + fragment + "'");
              for_each_line(fragment, visit, true);
              continue;
            }
          visit(Line{file, first_of_line, here});
        }
    }
  } // namespace

  void
  check_for_repetitions(const std::string &file)
  {
    std::vector<std::string>                                          path; // the open subsections
    std::map<std::string, std::pair<std::string, unsigned int>> section_line, entry_line;
    // "line 12" in the scene itself, "line 12 of <fragment>" elsewhere
    auto where = [&](const std::string &in, const unsigned int number) {
      return "line " + std::to_string(number) + (in == file ? "" : " of " + in);
    };
    for_each_line(file, [&](const Line &l) {
      const std::string &here = l.text;
      std::string        prefix;
      for (const auto &p : path)
        prefix += p + "/";
      if (here.rfind("subsection ", 0) == 0)
        {
          const std::string name = collapsed(here.substr(11));
          const std::string full = prefix + name;
          if (const auto it = section_line.find(full); it != section_line.end())
            throw InputError(file, full,
                             "subsection opened again on " + where(l.file, l.number) + " (first on " +
                               where(it->second.first, it->second.second) +
                               "): write each subsection once, or its later entries would "
                               "silently replace the earlier ones");
          section_line[full] = {l.file, l.number};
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
                             "set again on " + where(l.file, l.number) + " (first on " +
                               where(it->second.first, it->second.second) +
                               "): the second value would silently replace the first");
          entry_line[full] = {l.file, l.number};
        }
      // anything else is left to ParameterHandler, which names the line
    });
  }

  std::optional<SceneLine>
  where_set(const std::string &file, const std::string &path)
  {
    std::optional<SceneLine> found;
    std::vector<std::string> open; // the open subsections
    for_each_line(file, [&](const Line &l) {
      std::string prefix;
      for (const auto &p : open)
        prefix += p + "/";
      const std::string &here = l.text;
      if (here.rfind("subsection ", 0) == 0)
        {
          open.push_back(collapsed(here.substr(11)));
          if (!found && prefix + open.back() == path)
            found = SceneLine{l.file, l.number};
        }
      else if (here == "end")
        {
          if (!open.empty())
            open.pop_back();
        }
      else if (here.rfind("set ", 0) == 0 && !found)
        {
          const auto eq = here.find('=');
          if (prefix + collapsed(here.substr(4, eq == std::string::npos ? std::string::npos : eq - 4)) == path)
            found = SceneLine{l.file, l.number};
        }
    });
    return found;
  }

  InputError
  pointing_into_fragment(const InputError &e, const std::string &file)
  {
    if (e.file != file || e.entry.empty())
      return e;
    // "Bar top/Start point, End point" names two entries: the first one locates them
    std::string path = e.entry;
    if (const auto slash = path.rfind('/'), comma = path.find(", ", slash == std::string::npos ? 0 : slash);
        comma != std::string::npos)
      path.erase(comma);
    std::optional<SceneLine> at;
    try
      {
        at = where_set(file, path);
        // a missing entry: the subsection that lacks it
        if (const auto slash = path.rfind('/'); !at && slash != std::string::npos)
          at = where_set(file, path.substr(0, slash));
      }
    catch (const InputError &)
      {
        return e; // an unreadable fragment: the original error says enough
      }
    if (!at || at->file == file)
      return e;
    return InputError(file + ", included fragment " + at->file + " line " + std::to_string(at->line), e.entry,
                      e.problem);
  }

  std::vector<std::string>
  top_level_subsections(const std::string &file)
  {
    std::vector<std::string> names;
    unsigned int             depth = 0;
    for_each_line(file, [&](const Line &l) {
      if (l.text.rfind("subsection ", 0) == 0)
        {
          if (depth == 0)
            names.push_back(collapsed(l.text.substr(11)));
          ++depth;
        }
      else if (l.text == "end" && depth > 0)
        --depth;
    });
    return names;
  }

  std::string
  text_with_resolved_includes(const std::string &file)
  {
    std::ifstream in(file);
    std::string   out, raw;
    bool          any = false;
    while (std::getline(in, raw))
      {
        std::string code = raw;
        if (const auto hash = code.find('#'); hash != std::string::npos)
          code.erase(hash);
        if (const std::string target = include_target(collapsed(code)); !target.empty())
          {
            raw = "include " + resolved(file, target);
            any = true;
          }
        out += raw + "\n";
      }
    return any ? out : std::string();
  }
} // namespace rc_fdem::app
