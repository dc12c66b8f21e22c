#pragma once

#include <rc_fdem/energy/energy_ledger.h>

#include <fstream>
#include <string>
#include <vector>

namespace rc_fdem::output
{
  /**
   * history.csv: one row per history time with the energy ledger and the probes,
   * in fixed scientific notation so that numdiff can compare runs. A scene with
   * fracture gets three more columns before the probes: the fracture dissipation and
   * the counts of damaged (softening) and broken joints; force passes (contact, bars)
   * add theirs after those. A scene without either keeps the header it always had.
   */
  /** Joint counts of a fracture scene at a history row's time. */
  struct JointCounts
  {
    unsigned long damaged = 0, broken = 0;
  };

  class HistoryWriter
  {
  public:
    /** pass_columns: the columns of the force passes, written after the fracture ones. */
    HistoryWriter(const std::string &file, const std::vector<std::string> &probe_names,
                  bool with_fracture = false, const std::vector<std::string> &pass_columns = {});

    /**
     * Continues `file` after a restart: keeps its first `keep_bytes` (the rows written
     * up to the checkpoint) and appends after them.
     */
    HistoryWriter(const std::string &file, unsigned long keep_bytes, bool with_fracture);

    /** Bytes written so far (flushed), for a checkpoint. */
    unsigned long
    bytes_written();

    void
    write(unsigned long step, const energy::EnergyLedger &ledger,
          const std::vector<double> &probe_values, const JointCounts &counts = {},
          const std::vector<double> &pass_values = {});

  private:
    std::ofstream out;
    bool          with_fracture;
  };
} // namespace rc_fdem::output
