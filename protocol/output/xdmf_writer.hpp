#pragma once
// Builds the XDMF 3 index of a snapshot series: one Temporal Collection of
// Uniform grids whose heavy data lives in per-snapshot HDF5 files referenced
// by relative name, so the output directory can be moved as a whole.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "protocol/output/field.hpp"

namespace awj::protocol::output {

class CheckpointWriter;
class CheckpointReader;

class XdmfWriter {
 public:
  XdmfWriter(std::string collection_name, Topology topology);

  // Adds one grid. h5_file is the snapshot's file name relative to the XDMF
  // file. The snapshot file holds /coordinates (n_points x 3, float64),
  // /connectivity (int32; n_cells x 8 for Hexahedra, n_points x 1 for Points)
  // and one (count x components) float64 dataset per field.
  void add_grid(double time, std::string_view h5_file, std::size_t n_points, std::size_t n_cells,
                std::span<const Field> fields);

  std::size_t grid_count() const { return grid_count_; }
  std::string document() const;
  void write(const std::string& path) const;  // atomically
  // Checkpoint and restart: the grids so far, under keys "<prefix>.*".
  void save(CheckpointWriter& archive, const std::string& prefix) const;
  void restore(const CheckpointReader& archive, const std::string& prefix);

 private:
  std::string name_;
  Topology topology_;
  std::string grids_;  // grid elements so far; the document wraps them
  std::size_t grid_count_ = 0;
};

// XDMF AttributeType for a component count, or nullptr if XDMF has none.
const char* xdmf_attribute_type(int components);

}  // namespace awj::protocol::output
