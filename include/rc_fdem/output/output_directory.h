#pragma once

#include <string>

namespace rc_fdem::output
{
  /**
   * The output folder of a run, and the rule that keeps a user's files safe: the
   * program deletes or replaces only folders it wrote itself. Each folder it writes
   * holds a marker file, `.rc_fdem-output`, that lists the files it wrote; a folder
   * is "ours" when it has the marker and holds nothing else but the listed files.
   *
   * A run writes into '<dir>.partial'; a run that finishes replaces '<dir>' (only if
   * that is ours or absent); a failed run leaves '<dir>' as it was and puts its files
   * in '<dir>.failed' (only if that is ours or absent). A lock file '<dir>.lock' in
   * the parent folder, holding the process id, keeps a second run out of the folder
   * while the first lasts; a lock left by a process that no longer exists is taken
   * over.
   *
   * Every problem that can be seen before the run (a file or a foreign folder at one
   * of these paths, '.', '..', the scene's own folder, a parent that is not a folder)
   * is an InputError naming the scene file and 'Output/Directory', thrown by the
   * constructor without writing anything.
   */
  class OutputDirectory
  {
  public:
    /** The marker file's name. */
    static constexpr const char *marker_name = ".rc_fdem-output";

    /**
     * `directory`: the folder as the scene gives it (trailing slashes are dropped);
     * `scene_file`: for error messages and to refuse the scene's own folder.
     * Checks, writes nothing.
     */
    OutputDirectory(const std::string &directory, const std::string &scene_file);

    OutputDirectory(const OutputDirectory &) = delete;
    OutputDirectory &
    operator=(const OutputDirectory &) = delete;

    /** Releases the lock, if held. */
    ~OutputDirectory();

    /**
     * Takes the lock (an InputError if another run holds it), checks the paths again,
     * creates the parent folders and an empty staging folder holding the marker, and
     * removes a staging folder that an earlier, killed run left behind, or, with
     * `keep_stale_as_failed` (a restart from a checkpoint in that folder), makes it
     * '<dir>.failed' instead (returns true if it did).
     */
    bool
    create(bool keep_stale_as_failed = false);

    /** '<dir>.failed', where failed and interrupted runs leave their files. */
    const std::string &
    failed_path() const
    {
      return failed;
    }

    /** Where to write while the run lasts. */
    const std::string &
    path() const
    {
      return staging;
    }

    /** The run finished: the staging folder replaces the final one; an earlier
     *  '<dir>.failed' of ours is removed. */
    void
    commit();

    /**
     * The run failed: the staging folder becomes '<dir>.failed' (unless a folder not
     * ours appeared there meanwhile: then it stays '<dir>.partial'). Returns where
     * the failed run's files are; never throws.
     */
    std::string
    abandon() noexcept;

    /** The folder that a finished run's results end up in (normalised). */
    const std::string &
    final_path() const
    {
      return final_directory;
    }

  private:
    std::string scene_file;
    std::string final_directory, staging, failed, lock_file;
    bool        lock_held = false;

    /** Throws InputError unless each of our paths is absent or ours. */
    void
    check_paths() const;

    void
    take_lock();

    void
    release_lock() noexcept;

    /** Writes the marker into the staging folder, listing the files it holds now. */
    void
    seal_staging() const;
  };
} // namespace rc_fdem::output
