#pragma once
// A time series of one process's mesh fields: one HDF5 file per snapshot
// (<dir>/<prefix>_000000.h5, ...) plus <dir>/<prefix>.xdmf indexing them for
// ParaView. One file per snapshot, each renamed into place when complete,
// is what keeps every file on disk readable if the process is SIGKILLed.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "protocol/output/field.hpp"
#include "protocol/output/xdmf_writer.hpp"

namespace awj::protocol::output {

class SnapshotSeries {
 public:
  // Creates directory if missing. prefix must be a plain file name stem.
  SnapshotSeries(std::string directory, std::string prefix, Topology topology);

  // Writes one snapshot and rewrites the XDMF index. x, y, z hold n_points
  // coordinates; hex_connectivity holds 8 point indices per cell (ignored for
  // Points, where every point is its own cell). Throws std::invalid_argument
  // on inconsistent input (nothing is written then) and std::runtime_error
  // on I/O failure.
  void write(double time, const double* x, const double* y, const double* z, std::size_t n_points,
             const int* hex_connectivity, std::size_t n_cells, const std::vector<Field>& fields);

  std::size_t count() const { return xdmf_.grid_count(); }
  const std::string& xdmf_path() const { return xdmf_path_; }
  // Path of snapshot number index (whether or not it has been written).
  std::string snapshot_path(std::size_t index) const;
  // Checkpoint and restart: the snapshots written so far. restore() rewrites
  // the index as it was at the checkpoint; the next snapshot overwrites any
  // file a killed run wrote after it.
  void save(CheckpointWriter& archive, const std::string& prefix) const { xdmf_.save(archive, prefix); }
  void restore(const CheckpointReader& archive, const std::string& prefix) {
    xdmf_.restore(archive, prefix);
    xdmf_.write(xdmf_path_);
  }

 private:
  std::string snapshot_name(std::size_t index) const;
  void validate(double time, const double* x, const double* y, const double* z,
                std::size_t n_points, const int* hex_connectivity, std::size_t n_cells,
                const std::vector<Field>& fields) const;

  std::string directory_;
  std::string prefix_;
  Topology topology_;
  std::string xdmf_path_;
  XdmfWriter xdmf_;
  // Reused between snapshots so steady-state writes allocate nothing big.
  std::vector<double> xyz_;
  std::vector<std::int32_t> point_cells_;
};

}  // namespace awj::protocol::output
