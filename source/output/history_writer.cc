#include <rc_fdem/output/history_writer.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace rc_fdem::output
{
  HistoryWriter::HistoryWriter(const std::string &file, const std::vector<std::string> &probe_names,
                               const bool with_fracture, const std::vector<std::string> &pass_columns)
    : out(file)
    , with_fracture(with_fracture)
  {
    if (!out)
      throw std::runtime_error("cannot write '" + file + "'");
    out << "time_s,step,kinetic_J,strain_J,bond_J,viscous_dissipation_J,external_work_J,"
           "energy_residual_J,relative_energy_residual";
    if (with_fracture)
      out << ",fracture_dissipation_J,damaged_joints,broken_joints";
    for (const auto &name : pass_columns)
      out << ',' << name;
    for (const auto &name : probe_names)
      out << ',' << name;
    out << '\n';
  }

  HistoryWriter::HistoryWriter(const std::string &file, const unsigned long keep_bytes,
                               const bool with_fracture)
    : with_fracture(with_fracture)
  {
    std::error_code error;
    if (std::filesystem::file_size(file, error) < keep_bytes || error)
      throw std::runtime_error("'" + file + "' is shorter than the checkpoint says");
    std::filesystem::resize_file(file, keep_bytes);
    out.open(file, std::ios::app);
    if (!out)
      throw std::runtime_error("cannot write '" + file + "'");
  }

  unsigned long
  HistoryWriter::bytes_written()
  {
    out.flush();
    return static_cast<unsigned long>(out.tellp());
  }

  void
  HistoryWriter::write(const unsigned long step, const energy::EnergyLedger &ledger,
                       const std::vector<double> &probe_values, const JointCounts &counts,
                       const std::vector<double> &pass_values)
  {
    char buffer[64];
    auto put = [&](const double value) {
      std::snprintf(buffer, sizeof buffer, ",%.9e", value);
      out << buffer;
    };
    std::snprintf(buffer, sizeof buffer, "%.9e,%lu", ledger.time, step);
    out << buffer;
    for (const double v : {ledger.kinetic, ledger.strain, ledger.bond, ledger.viscous,
                           ledger.external_work, ledger.residual(), ledger.relative_residual()})
      put(v);
    if (with_fracture)
      {
        put(ledger.fracture);
        std::snprintf(buffer, sizeof buffer, ",%lu,%lu", counts.damaged, counts.broken);
        out << buffer;
      }
    for (const double v : pass_values)
      put(v);
    for (const double v : probe_values)
      put(v);
    out << '\n';
  }
} // namespace rc_fdem::output
