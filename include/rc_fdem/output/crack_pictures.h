#pragma once

#include <string>

namespace rc_fdem::output
{
  /** The subfolder of a run folder the pictures go into, with its own marker (listing
   *  its files): OutputDirectory counts it as ours. */
  constexpr const char *pictures_folder = "pictures";

  /** What scripts/crack_pictures.py needs to picture a run (doc/output.md). */
  struct CrackPictureRequest
  {
    std::string run_folder;       // where the run's files are now (its staging folder)
    std::string final_folder;     // where they end up: named in the messages and the command
    std::string deflection_probe; // history.csv column of the midspan probe; empty: the script guesses
    std::string drop_weight;      // the drop-weight body; empty: the script guesses
  };

  /** The interpreter: $RC_FDEM_PYTHON if set, else /usr/bin/python3 (the system's, with
   *  Debian's python3-matplotlib). */
  std::string
  crack_picture_python();

  /** The command that makes the pictures of `request.final_folder` by hand. */
  std::string
  crack_picture_command(const CrackPictureRequest &request);

  /**
   * Runs scripts/crack_pictures.py on the run folder, which writes `pictures/` into it.
   * Whether python3 and matplotlib are there is found out at run time, by running it.
   * Returns the line for the log: where the pictures are, or why there are none (no
   * interpreter, no matplotlib: then the command to make them later; a failure of the
   * script: a warning). Never throws: the pictures never fail a run.
   */
  std::string
  make_crack_pictures(const CrackPictureRequest &request);
} // namespace rc_fdem::output
