#pragma once
// fem_solver's coupling adapter: the surface role of protocol v1 over the FEM
// physics library, plus its output (snapshots, summary). The same object runs
// a case alone (protocol::run_alone) or coupled (protocol::run_participant).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fem_solver/penetration.hpp"
#include "fem_solver/mesh_quality.hpp"
#include "fem_solver/solver.hpp"
#include "protocol/channel.hpp"
#include "protocol/output/history_table.hpp"
#include "protocol/output/snapshot_series.hpp"
#include "protocol/solver_participant.hpp"

namespace awj::fem {

class FemParticipant : public protocol::SolverParticipant {
 public:
  FemParticipant(std::string name, std::string out_dir);

  wire::Role role() const override { return wire::SURFACE; }
  std::vector<std::string> capabilities() const override { return {"subcycling", protocol::kCheckpointCapability}; }
  void configure(const wire::Welcome& welcome) override;
  void write_state(wire::State& state, const wire::Box& region) override;
  void read_forces(const wire::Advance& advance) override;
  int advance_to(double t_end) override;
  std::string finish(bool ok, const std::string& why) override;

 protected:
  // The solver's state, this adapter's evolving values and its output's
  // (history rows, snapshot index, crater profile text), under keys
  // "solver.*", "adapter.*", "history.*", "snapshots.*".
  void save_model(protocol::output::CheckpointWriter& archive) const override;
  void restore_model(const protocol::output::CheckpointReader& archive) override;

 private:
  // The adapter's own evolving values (and, nested, the solver's) for both
  // directions of a checkpoint (fem_solver/state_visit.hpp).
  template <class Visitor>
  void visit_state(Visitor& v);
  void write_snapshot();
  void append_history(int substeps);
  // With a probe: the crater profile now, appended to fem_crater_profile.csv.
  void write_crater_profile();
  // Writes profile_csv_ as the whole fem_crater_profile.csv.
  void rewrite_crater_profile() const;
  // The State's progress text: the depth (with a probe) and the eroded count.
  std::string progress() const;
  // Initial volume of the eroded elements (m^3): their mass rho V0 over rho.
  double eroded_volume() const;

  // One row per window of <name>_history.h5/.csv: the energy account
  // (energy_balance.hpp) and the erosion counts; with a probe, then the
  // column "penetration_depth" (history_columns_).
  static const std::vector<std::string> kHistoryColumns;

  MeshQuality quality_;  // of the initial mesh
  std::unique_ptr<Solver> solver_;
  std::unique_ptr<protocol::output::SnapshotSeries> series_;
  std::unique_ptr<protocol::output::HistoryTable> history_;
  long long sent_revision_ = -1;  // face revision last sent to the coupler
  std::vector<int> sent_;          // node of each entry of the last State
  std::vector<char> in_region_;    // per node, scratch of write_state
  double last_snapshot_time_ = -1;
  std::vector<double> peak_wall_force_;
  Eigen::Vector3d momentum0_ = Eigen::Vector3d::Zero();
  std::vector<int> connectivity_;
  std::vector<double> displacement_, velocity_, stress_, von_mises_, eroded_;
  // The energy account of the last history row and its time: the State of
  // the same time sends it instead of summing the nodes again.
  EnergyBalance balance_;
  double balance_time_ = -1;

  // Depth of penetration (penetration.hpp), when the case gives fem.penetration.
  std::vector<std::string> history_columns_;
  std::optional<PenetrationProbe> probe_;
  bool johnson_cook_ = false;  // material.johnson_cook: snapshots carry damage and temperature
  double through_depth_ = 0;             // the depth of a cut through (m)
  double depth_ = 0, depth_max_ = 0;     // at the last window, and the largest so far (m)
  std::vector<double> profile_;          // depth at each profile point, reused
  std::string profile_path_;             // <out>/fem_crater_profile.csv
  std::string profile_csv_;              // what it holds: a restart rewrites it, cutting off what came later
};

}  // namespace awj::fem
