#include <rc_fdem/base/input_error.h>
#include <rc_fdem/output/crack_pictures.h>
#include <rc_fdem/output/output_directory.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <linux/magic.h>
#include <sys/statfs.h>
#include <sys/statvfs.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace rc_fdem::output
{
  namespace fs = std::filesystem;

  namespace
  {
    const char *const entry       = "Output/Directory";
    const char *const marker_head = "rc_fdem output folder";
    const char *const lock_head   = "rc_fdem lock, process ";
    const char *const advice      = "; it is left as it is: move it away or choose another 'Output/Directory'";

    // The folder without trailing slashes and without '.' and 'x/..' steps.
    std::string
    normalised(const std::string &given)
    {
      std::string p = fs::path(given).lexically_normal().string();
      while (p.size() > 1 && p.back() == '/')
        p.pop_back();
      return p;
    }

    // Whether `inner` is `outer` or lies inside it (both made absolute, symlinks resolved
    // as far as they exist).
    bool
    lies_in(const fs::path &inner, const fs::path &outer)
    {
      std::error_code ec;
      const fs::path  a = fs::weakly_canonical(fs::absolute(inner), ec);
      const fs::path  b = fs::weakly_canonical(fs::absolute(outer), ec);
      if (ec)
        return false;
      auto ai = a.begin();
      for (auto bi = b.begin(); bi != b.end(); ++bi, ++ai)
        {
          if (bi->empty()) // a trailing separator
            continue;
          if (ai == a.end() || *ai != *bi)
            return false;
        }
      return true;
    }

    /**
     * The files the marker of folder `dir` lists, and whether it has a list at all (a
     * staging folder gets its list when the run ends). nullopt-like: false if `dir`
     * holds no readable marker of ours.
     */
    bool
    read_marker(const fs::path &dir, std::set<std::string> &listed, bool &has_list)
    {
      std::error_code ec;
      const fs::path  marker = dir / OutputDirectory::marker_name;
      if (!fs::is_regular_file(fs::symlink_status(marker, ec)))
        return false;
      std::ifstream in(marker);
      std::string   line;
      if (!std::getline(in, line) || line.rfind(marker_head, 0) != 0)
        return false;
      has_list = false;
      while (std::getline(in, line))
        if (line == "files:")
          has_list = true;
        else if (has_list && !line.empty())
          listed.insert(line);
      return true;
    }

    /**
     * Why rc_fdem may not delete or replace what stands at `p`: empty if nothing is
     * there or it is a folder of ours holding only files it wrote, and perhaps the
     * pictures/ folder of scripts/crack_pictures.py, itself a folder of ours with its own
     * marker and list (`is_pictures`: `p` is such a folder, which holds no folder).
     */
    std::string
    why_not_ours(const fs::path &p, const bool is_pictures = false)
    {
      std::error_code ec;
      const auto      status = fs::symlink_status(p, ec);
      if (ec || status.type() == fs::file_type::not_found)
        return "";
      const std::string name = "'" + p.string() + "'";
      switch (status.type())
        {
          case fs::file_type::directory:
            break;
          case fs::file_type::regular:
            return name + " is a file, not an output folder of rc_fdem";
          case fs::file_type::symlink:
            return name + " is a symbolic link, not an output folder of rc_fdem";
          default:
            return name + " is a device or another special file, not an output folder of rc_fdem";
        }
      std::set<std::string> listed;
      bool                  has_list = false;
      if (!read_marker(p, listed, has_list))
        return name + " is a folder that rc_fdem did not write (it holds no " +
               OutputDirectory::marker_name + ")";
      if (is_pictures && !has_list)
        return name + " is a folder that rc_fdem did not write (its " +
               OutputDirectory::marker_name + " lists no files)";
      for (const auto &e : fs::directory_iterator(p, ec))
        {
          const std::string file = e.path().filename().string();
          if (file == OutputDirectory::marker_name)
            continue;
          const bool regular = fs::is_regular_file(e.symlink_status(ec));
          if (!is_pictures && file == pictures_folder && fs::is_directory(e.symlink_status(ec)))
            {
              if (const std::string why = why_not_ours(e.path(), true); !why.empty())
                return why;
              continue;
            }
          if (!regular || (has_list && listed.count(file) == 0))
            return name + " holds '" + file + "', which rc_fdem did not write";
        }
      if (ec)
        return name + " cannot be read: " + ec.message();
      return "";
    }

    // Removes a folder of ours file by file (never recursively, but for its pictures/
    // folder of ours): whatever appeared in it meanwhile keeps it from being removed.
    void
    remove_our_folder(const fs::path &p, const bool is_pictures = false)
    {
      if (!fs::exists(fs::symlink_status(p)))
        return;
      if (const std::string why = why_not_ours(p, is_pictures); !why.empty())
        throw std::runtime_error("will not remove " + why);
      std::vector<fs::path> files;
      for (const auto &e : fs::directory_iterator(p))
        if (e.path().filename() != OutputDirectory::marker_name)
          files.push_back(e.path());
      for (const auto &f : files)
        if (!is_pictures && f.filename() == pictures_folder && fs::is_directory(fs::symlink_status(f)))
          remove_our_folder(f, true);
        else
          fs::remove(f);
      fs::remove(p / OutputDirectory::marker_name);
      fs::remove(p); // an empty folder only
    }

    bool
    process_alive(const long pid)
    {
      return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
    }

    // The process id in a lock file of ours, 0 if it is not one.
    long
    lock_owner(const std::string &lock_file)
    {
      std::ifstream in(lock_file);
      std::string   line;
      if (!std::getline(in, line) || line.rfind(lock_head, 0) != 0)
        return 0;
      try
        {
          return std::stol(line.substr(std::strlen(lock_head)));
        }
      catch (const std::exception &)
        {
          return 0;
        }
    }
  } // namespace

  OutputDirectory::OutputDirectory(const std::string &directory, const std::string &scene_file)
    : scene_file(scene_file)
    , final_directory(normalised(directory))
  {
    const fs::path dir(final_directory);
    if (directory.empty() || final_directory.empty())
      throw InputError(scene_file, entry, "is empty; name a folder for the results, e.g. out");
    if (final_directory == "/" || dir.filename() == "." || dir.filename() == "..")
      throw InputError(scene_file, entry,
                       "'" + directory + "' is not a folder rc_fdem may write its results into "
                       "(it would replace the folder itself); name a new folder, e.g. out");
    if (lies_in(fs::current_path(), dir))
      throw InputError(scene_file, entry,
                       "'" + directory + "' is the working folder or holds it; name a new "
                       "folder for the results, e.g. out");
    const fs::path scene_folder = fs::path(scene_file).parent_path().empty() ?
                                    fs::path(".") :
                                    fs::path(scene_file).parent_path();
    if (lies_in(scene_folder, dir))
      throw InputError(scene_file, entry,
                       "'" + directory + "' is the folder that holds the scene file, or holds "
                       "it; name a new folder for the results, e.g. out");
    staging   = final_directory + ".partial";
    failed    = final_directory + ".failed";
    lock_file = final_directory + ".lock";
    check_paths();
  }

  OutputDirectory::~OutputDirectory()
  {
    release_lock();
  }

  void
  OutputDirectory::check_paths() const
  {
    for (const auto &p : {final_directory, staging, failed})
      if (const std::string why = why_not_ours(p); !why.empty())
        throw InputError(scene_file, entry, why + advice);
    {
      std::error_code ec;
      const auto      s = fs::symlink_status(lock_file, ec);
      if (fs::exists(s) && (!fs::is_regular_file(s) || lock_owner(lock_file) == 0))
        throw InputError(scene_file, entry,
                         "'" + lock_file + "' is in the way of the lock file and is not one of "
                         "rc_fdem" + advice);
    }
    // The nearest folder that exists must be a folder we may write into.
    fs::path parent = fs::path(final_directory).parent_path();
    if (parent.empty())
      parent = ".";
    std::error_code ec;
    while (!fs::exists(fs::symlink_status(parent, ec)) && parent.has_parent_path() &&
           parent != parent.parent_path())
      parent = parent.parent_path();
    if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
      throw InputError(scene_file, entry,
                       "'" + parent.string() + "' is not a folder, so '" + final_directory +
                         "' cannot be made in it");
    if (fs::is_directory(parent, ec) && ::access(parent.c_str(), W_OK | X_OK) != 0)
      throw InputError(scene_file, entry,
                       "cannot write into '" + parent.string() + "': " + std::strerror(errno));
    // access() asks only the permissions: a read-only mount or the kernel's /proc and
    // /sys refuse a new folder even to root, which --validate must say before the run
    if (struct statfs fs_info; fs::is_directory(parent, ec) && ::statfs(parent.c_str(), &fs_info) == 0)
      {
        const bool virtual_fs = fs_info.f_type == PROC_SUPER_MAGIC || fs_info.f_type == SYSFS_MAGIC;
        if (virtual_fs || (fs_info.f_flags & ST_RDONLY))
          throw InputError(scene_file, entry,
                           "cannot write into '" + parent.string() + "': it lies on " +
                             (virtual_fs ? "the kernel's virtual file system (/proc or /sys)" :
                                           "a file system mounted read-only"));
      }
  }

  void
  OutputDirectory::take_lock()
  {
    for (int attempt = 0; attempt < 3; ++attempt)
      {
        const int fd = ::open(lock_file.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
        if (fd >= 0)
          {
            const std::string text = lock_head + std::to_string(::getpid()) +
                                     " is writing into '" + final_directory + "'\n";
            const bool written = ::write(fd, text.data(), text.size()) == ssize_t(text.size());
            ::close(fd);
            lock_held = true;
            if (!written)
              throw InputError(scene_file, entry, "cannot write the lock file '" + lock_file + "'");
            return;
          }
        if (errno != EEXIST)
          throw InputError(scene_file, entry,
                           "cannot create the lock file '" + lock_file + "': " + std::strerror(errno));
        const long owner = lock_owner(lock_file);
        if (owner == 0)
          {
            // Just created by another run that has not written its id yet, or not ours.
            ::usleep(100000);
            if (lock_owner(lock_file) == 0 && fs::exists(lock_file))
              throw InputError(scene_file, entry,
                               "'" + lock_file + "' is in the way of the lock file and is not one "
                               "of rc_fdem" + advice);
            continue;
          }
        if (process_alive(owner))
          throw InputError(scene_file, entry,
                           "another run (process " + std::to_string(owner) + ") is writing into '" +
                             final_directory + "' (lock file '" + lock_file +
                             "'); wait until it ends or choose another 'Output/Directory'");
        // a lock left by a run that was killed: take it over
        std::error_code ec;
        fs::remove(lock_file, ec);
      }
    throw InputError(scene_file, entry, "cannot take the lock file '" + lock_file + "'");
  }

  void
  OutputDirectory::release_lock() noexcept
  {
    if (!lock_held)
      return;
    lock_held = false;
    if (lock_owner(lock_file) == ::getpid())
      {
        std::error_code ec;
        fs::remove(lock_file, ec);
      }
  }

  bool
  OutputDirectory::create(const bool keep_stale_as_failed)
  {
    bool kept = false;
    std::error_code ec;
    const fs::path  parent = fs::path(final_directory).parent_path();
    if (!parent.empty())
      fs::create_directories(parent, ec);
    take_lock();
    check_paths(); // again: something may have appeared since the scene was read
    try
      {
        if (keep_stale_as_failed && fs::is_directory(staging))
          {
            remove_our_folder(failed);
            seal_staging();
            fs::rename(staging, failed);
            kept = true;
          }
        else
          remove_our_folder(staging); // left by a killed run
        if (!fs::create_directory(staging))
          throw std::runtime_error("it exists");
        std::ofstream marker(fs::path(staging) / marker_name);
        marker << marker_head << " (in progress): rc_fdem may delete or replace this folder\n";
        if (!marker)
          throw std::runtime_error("cannot write " + std::string(marker_name));
      }
    catch (const std::exception &e)
      {
        throw InputError(scene_file, entry,
                         "cannot create the output folder '" + staging + "': " + e.what());
      }
    return kept;
  }

  void
  OutputDirectory::seal_staging() const
  {
    std::vector<std::string> files;
    for (const auto &e : fs::directory_iterator(staging))
      if (e.path().filename() != marker_name)
        files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    std::ofstream marker(fs::path(staging) / marker_name);
    marker << marker_head << ": rc_fdem wrote the files listed below and may delete or "
                             "replace this folder; add no files of your own to it\nfiles:\n";
    for (const auto &f : files)
      marker << f << '\n';
    if (!marker)
      throw std::runtime_error("cannot write " + staging + "/" + marker_name);
  }

  void
  OutputDirectory::commit()
  {
    seal_staging();
    remove_our_folder(final_directory);
    fs::rename(staging, final_directory);
    std::error_code ec;
    try
      {
        remove_our_folder(failed); // the earlier failure is superseded
      }
    catch (const std::exception &)
      {
        // something not ours appeared in it: leave it
      }
    release_lock();
  }

  std::string
  OutputDirectory::abandon() noexcept
  {
    std::string where = staging;
    try
      {
        seal_staging();
        remove_our_folder(failed);
        fs::rename(staging, failed);
        where = failed;
      }
    catch (const std::exception &)
      {
        // '<dir>.failed' is not ours (or cannot be replaced): the files stay in .partial
      }
    release_lock();
    return where;
  }
} // namespace rc_fdem::output
