#pragma once
// sph_solver's coupling adapter: the particles role of protocol v1 over the
// SPH physics library, plus its output (snapshots, summary). The same object
// runs a case alone (protocol::run_alone) or coupled (protocol::run_participant).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "protocol/channel.hpp"
#include "protocol/output/history_table.hpp"
#include "protocol/output/snapshot_series.hpp"
#include "protocol/solver_participant.hpp"
#include "sph_solver/impact_record.hpp"
#include "sph_solver/solver.hpp"

namespace awj::sph {

class SphParticipant : public protocol::SolverParticipant {
 public:
  SphParticipant(std::string name, std::string out_dir);

  wire::Role role() const override { return wire::PARTICLES; }
  std::vector<std::string> capabilities() const override { return {"subcycling", protocol::kCheckpointCapability}; }
  void configure(const wire::Welcome& welcome) override;
  void write_state(wire::State& state, const wire::Box& region) override;
  void read_forces(const wire::Advance& advance) override;
  int advance_to(double t_end) override;
  std::string finish(bool ok, const std::string& why) override;

 protected:
  /// The solver's state (solver_state.hpp), the history, the snapshot index
  /// and the adapter's own running values; what only buffers the last
  /// window's messages (sent_, plane_of_, planes_) the first write_state and
  /// read_forces after the restart fill again.
  void save_model(protocol::output::CheckpointWriter& archive) const override;
  void restore_model(const protocol::output::CheckpointReader& archive) override;

 private:
  template <class Visitor>
  void visit_outputs(Visitor& v);  // the adapter's running values (sph_participant.cpp)
  void write_snapshot();
  void append_history();
  void record_impacts(const wire::Advance& advance);  // first contacts of the abrasive
  void write_impacts(protocol::output::RunSummary& out) const;

  std::unique_ptr<Solver> solver_;
  std::unique_ptr<protocol::output::SnapshotSeries> series_;
  std::unique_ptr<protocol::output::HistoryTable> history_;  // one row per advance
  std::vector<int> sent_;  // particle index of each entry of the last State
  std::vector<Solver::SurfacePlane> planes_;  // of the last Advance (buffer)
  ImpactRecord impacts_;
  std::vector<int> plane_of_;  // the support plane of each entry of the last State, or -1 (buffer)
  double peak_pressure_ = 0, peak_pressure_time_ = 0;
  double last_snapshot_time_ = -1;
  Eigen::Vector3d momentum0_ = Eigen::Vector3d::Zero();
  double kinetic0_ = 0, energy0_ = 0;
  std::vector<double> scratch_, material_;  // field buffers for output
  std::vector<double> row_;                 // history row buffer
  // Kinetic and internal energy of the last history row and its time: the
  // State of the same time sends them instead of summing the particles again.
  double kinetic_ = 0, internal_ = 0, energy_time_ = -1;
  std::optional<cases::CuttingConditions> cutting_;  // the case's cutting block, for the summary
};

}  // namespace awj::sph
