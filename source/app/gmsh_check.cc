#include <rc_fdem/app/gmsh_check.h>
#include <rc_fdem/base/input_error.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace rc_fdem::app
{
  namespace
  {
    // Reads one Gmsh text file line by line, knowing where it is.
    class MshReader
    {
    public:
      MshReader(const std::string &mesh_file, const std::string &scene_file, const std::string &entry)
        : in(mesh_file)
        , mesh_file(mesh_file)
        , scene_file(scene_file)
        , entry(entry)
      {}

      bool
      next(std::string &line)
      {
        if (!std::getline(in, line))
          return false;
        ++number;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
        return true;
      }

      // The next line, which must be there (`what` names what was expected).
      std::string
      expect(const std::string &what)
      {
        std::string line;
        if (!next(line))
          fail("the file ends where " + what + " should follow");
        return line;
      }

      [[noreturn]] void
      fail(const std::string &problem) const
      {
        throw InputError(scene_file, entry,
                         "cannot read mesh '" + mesh_file + "': line " + std::to_string(number) +
                           ": " + problem + " (Gmsh MSH 2.2 ASCII expected)");
      }

      // A count on a line of its own.
      unsigned long
      count(const std::string &what)
      {
        const std::string line = expect("the number of " + what);
        char             *end  = nullptr;
        const long        n    = std::strtol(line.c_str(), &end, 10);
        if (end == line.c_str() || n < 0 || line.find_first_not_of(" \t", end - line.c_str()) != std::string::npos)
          fail("'" + line + "' is not the number of " + what);
        if (n > 100000000L)
          fail("announces " + std::to_string(n) + " " + what + ", more than rc_fdem can take");
        return n;
      }

      std::ifstream in;
      unsigned long number = 0;

    private:
      std::string mesh_file, scene_file, entry;
    };

    std::vector<std::string>
    words(const std::string &line)
    {
      std::istringstream       s(line);
      std::vector<std::string> w;
      for (std::string x; s >> x;)
        w.push_back(x);
      return w;
    }

    bool
    integer(const std::string &text, long &value)
    {
      char *end = nullptr;
      value     = std::strtol(text.c_str(), &end, 10);
      return !text.empty() && *end == '\0';
    }

    // Gmsh element type -> number of nodes, for the types deal.II's 2D reader takes.
    int
    nodes_of_type(const long type)
    {
      switch (type)
        {
          case 1: // 2-node line
            return 2;
          case 2: // 3-node triangle
            return 3;
          case 3: // 4-node quadrangle (refused later: not a triangle)
            return 4;
          case 15: // point
            return 1;
          default:
            return -1;
        }
    }
  } // namespace

  unsigned long
  check_gmsh_file(const std::string &mesh_file, const std::string &scene_file,
                  const std::string &entry)
  {
    MshReader r(mesh_file, scene_file, entry);
    if (!r.in)
      throw InputError(scene_file, entry, "cannot open '" + mesh_file + "'");
    std::string   line;
    bool          seen_format = false, seen_nodes = false, seen_elements = false;
    std::set<long> node_ids;
    unsigned long n_triangles = 0;
    while (r.next(line))
      {
        const auto w = words(line);
        if (w.empty())
          continue;
        if (w[0] == "$MeshFormat")
          {
            const auto f = words(r.expect("the format line (e.g. '2.2 0 8')"));
            if (f.size() < 3)
              r.fail("the format line needs version, file type and data size, e.g. '2.2 0 8'");
            if (f[0].empty() || f[0][0] != '2')
              r.fail("the file is in Gmsh format " + f[0] + "; rc_fdem reads format 2.2: "
                     "write it with 'gmsh -2 -format msh22' or File > Export, Version 2 ASCII");
            if (f[1] != "0")
              r.fail("the file is binary; rc_fdem reads ASCII files: write it with "
                     "'gmsh -2 -format msh22' (without -bin)");
            seen_format = true;
          }
        else if (w[0] == "$Nodes")
          {
            if (!seen_format)
              r.fail("$Nodes before $MeshFormat");
            const unsigned long n = r.count("nodes");
            for (unsigned long i = 0; i < n; ++i)
              {
                const std::string text = r.expect("node " + std::to_string(i + 1) + " of " + std::to_string(n));
                const auto        v    = words(text);
                if (!v.empty() && v[0][0] == '$')
                  r.fail("the $Nodes section announces " + std::to_string(n) + " nodes but holds " +
                         std::to_string(i));
                long id = 0;
                if (v.size() != 4 || !integer(v[0], id))
                  r.fail("'" + text + "' is not a node (number x y z)");
                for (int c = 1; c < 4; ++c)
                  {
                    char        *end = nullptr;
                    const double x   = std::strtod(v[c].c_str(), &end);
                    if (*end != '\0' || !std::isfinite(x))
                      r.fail("node " + v[0] + ": '" + v[c] + "' is not a finite coordinate");
                  }
                if (!node_ids.insert(id).second)
                  r.fail("node number " + v[0] + " appears twice");
              }
            if (words(r.expect("$EndNodes")) != std::vector<std::string>{"$EndNodes"})
              r.fail("the $Nodes section announces " + std::to_string(n) +
                     " nodes but holds more (expected $EndNodes)");
            seen_nodes = true;
          }
        else if (w[0] == "$Elements")
          {
            if (!seen_nodes)
              r.fail("$Elements before $Nodes");
            const unsigned long n = r.count("elements");
            for (unsigned long i = 0; i < n; ++i)
              {
                const std::string text = r.expect("element " + std::to_string(i + 1) + " of " + std::to_string(n));
                const auto        v    = words(text);
                if (!v.empty() && v[0][0] == '$')
                  r.fail("the $Elements section announces " + std::to_string(n) +
                         " elements but holds " + std::to_string(i));
                long id = 0, type = 0, n_tags = 0;
                if (v.size() < 3 || !integer(v[0], id) || !integer(v[1], type) ||
                    !integer(v[2], n_tags) || n_tags < 0)
                  r.fail("'" + text + "' is not an element (number type tag-count tags... nodes...)");
                const int n_nodes = nodes_of_type(type);
                if (n_nodes < 0)
                  r.fail("element " + v[0] + " has Gmsh type " + v[1] +
                         ", which rc_fdem does not read (3-node triangles are type 2)");
                if (long(v.size()) != 3 + n_tags + n_nodes)
                  r.fail("element " + v[0] + " (type " + v[1] + ") should have " + v[2] +
                         " tags and " + std::to_string(n_nodes) + " nodes");
                for (long k = 3 + n_tags; k < long(v.size()); ++k)
                  {
                    long node = 0;
                    if (!integer(v[k], node) || node_ids.count(node) == 0)
                      r.fail("element " + v[0] + " names node " + v[k] + ", which $Nodes does not list");
                  }
                if (type == 2)
                  ++n_triangles;
              }
            if (words(r.expect("$EndElements")) != std::vector<std::string>{"$EndElements"})
              r.fail("the $Elements section announces " + std::to_string(n) +
                     " elements but holds more (expected $EndElements)");
            seen_elements = true;
          }
        else if (w[0] == "$NOD")
          return 0; // the old format 1: left to deal.II's reader
      }
    if (!seen_format)
      r.fail("no $MeshFormat section: this is not a Gmsh mesh file");
    if (!seen_nodes || !seen_elements)
      r.fail(std::string("no ") + (seen_nodes ? "$Elements" : "$Nodes") + " section");
    return n_triangles;
  }
} // namespace rc_fdem::app
