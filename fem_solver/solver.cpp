#include "fem_solver/solver.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fem_solver/box_mesher.hpp"
#include "fem_solver/element_loop.hpp"
#include "fem_solver/erosion.hpp"
#include "fem_solver/hex8.hpp"
#include "fem_solver/hourglass.hpp"
#include "fem_solver/johnson_cook.hpp"
#include "fem_solver/parallel.hpp"
#include "fem_solver/plastic_kinematic.hpp"
#include "fem_solver/surface.hpp"

namespace awj::fem {
namespace {

void validate_controls(const Config& c) {
  if (!(c.time_step_scale > 0 && c.time_step_scale <= 1))
    throw std::invalid_argument("time_step_scale must lie in (0, 1] (got " +
                                std::to_string(c.time_step_scale) + ")");
  if (!(c.hourglass_coefficient >= 0) || !std::isfinite(c.hourglass_coefficient))
    throw std::invalid_argument("hourglass_coefficient must be >= 0 (got " +
                                std::to_string(c.hourglass_coefficient) + ")");
  if (!c.initial_velocity.allFinite())
    throw std::invalid_argument("initial_velocity must be finite");
  for (std::size_t i = 0; i < c.initial_velocity_regions.size(); ++i) {
    const VelocityRegion& r = c.initial_velocity_regions[i];
    if (!r.velocity.allFinite() || !r.region.lo.allFinite() || !r.region.hi.allFinite() ||
        (r.region.lo.array() > r.region.hi.array()).any())
      throw std::invalid_argument("initial_velocity_regions[" + std::to_string(i) +
                                  "]: region must be finite with lo <= hi, velocity finite");
  }
  if (c.max_time_level < 0 || c.max_time_level > kMaxTimeLevel)
    throw std::invalid_argument("max_time_level must lie in [0, " + std::to_string(kMaxTimeLevel) + "] (got " +
                                std::to_string(c.max_time_level) + ")");
  if (c.max_time_level > 0 && !c.walls.empty())
    throw std::invalid_argument(
        "the mixed time integration (max_time_level " + std::to_string(c.max_time_level) +
        ") does not take rigid walls: their contact needs every node's full step; remove the walls or set "
        "max_time_level to 0");
  for (std::size_t i = 0; i < c.non_reflecting.size(); ++i) {
    const Box& box = c.non_reflecting[i].region;
    if (!box.lo.allFinite() || !box.hi.allFinite() || (box.lo.array() > box.hi.array()).any())
      throw std::invalid_argument("non_reflecting[" + std::to_string(i) +
                                  "].region must be finite with lo <= hi in each component");
  }
}

void gather_corners(const std::array<int, 8>& element, const double* x, const double* y,
                    const double* z, HexVectors& out) {
  for (int a = 0; a < 8; ++a) {
    out.x[a] = x[element[a]];
    out.y[a] = y[element[a]];
    out.z[a] = z[element[a]];
  }
}

// Half kick of node k: a = a_int + f_ext / m, v += dt/2 a (the acceleration
// is kept in n.a* for the wall's work until the step end).
inline void half_kick_node(Nodes& n, const double* ax_int, const double* ay_int, const double* az_int, int k,
                           double half, double inv_mass) {
  n.ax[k] = ax_int[k] + n.fx_ext[k] * inv_mass;
  n.ay[k] = ay_int[k] + n.fy_ext[k] * inv_mass;
  n.az[k] = az_int[k] + n.fz_ext[k] * inv_mass;
  n.vx[k] += half * n.ax[k];
  n.vy[k] += half * n.ay[k];
  n.vz[k] += half * n.az[k];
}

}  // namespace

Solver::Solver(const Config& config)
    : Solver(config, config.hex_mesh ? *config.hex_mesh : build_box_mesh(config.mesh)) {}

Solver::Solver(const Config& config, const Mesh& mesh) : config_(config) {
  validate(config.material, "material");
  validate(config.material.plastic, config.material.young, "material.plastic");
  validate_erosion(config.material.plastic, "material.plastic");
  validate(config.material.johnson_cook, "material.johnson_cook");
  if (config.material.plastic.enabled && config.material.johnson_cook.enabled)
    throw std::invalid_argument(
        "material.plastic and material.johnson_cook are both enabled: the target takes one plasticity model, "
        "disable one of them");
  validate_controls(config);
  lame_ = lame_constants(config.material);
  wave_speed_ = p_wave_speed(config.material);
  // Impedances of the elastic material: rho c_p = sqrt(rho (lambda + 2 mu)),
  // rho c_s = sqrt(rho mu) (c_s = sqrt(mu / rho)).
  rho_cp_ = config.material.density * wave_speed_;
  rho_cs_ = std::sqrt(config.material.density * lame_.mu);
  if (mesh.num_elements() < 1) throw std::invalid_argument("mesh.elements must not be empty");
  for (const auto& element : mesh.elements)
    for (int node : element)
      if (node < 0 || node >= mesh.num_nodes())
        throw std::invalid_argument("mesh.elements: node index " + std::to_string(node) +
                                    " out of range");
  const int num_nodes = mesh.num_nodes();
  const int num_elements = mesh.num_elements();
  nodes_.resize(num_nodes);
  nodes_.x = nodes_.x0 = mesh.x;
  nodes_.y = nodes_.y0 = mesh.y;
  nodes_.z = nodes_.z0 = mesh.z;
  std::fill(nodes_.vx.begin(), nodes_.vx.end(), config.initial_velocity.x());
  std::fill(nodes_.vy.begin(), nodes_.vy.end(), config.initial_velocity.y());
  std::fill(nodes_.vz.begin(), nodes_.vz.end(), config.initial_velocity.z());
  elements_ = mesh.elements;

  // Node -> (element, corner) adjacency in CSR form for the force gather.
  node_slot_offset_.assign(static_cast<std::size_t>(num_nodes) + 1, 0);
  for (const auto& element : elements_)
    for (int n : element) ++node_slot_offset_[n + 1];
  for (int n = 0; n < num_nodes; ++n) node_slot_offset_[n + 1] += node_slot_offset_[n];
  node_slot_.resize(static_cast<std::size_t>(num_elements) * 8);
  {
    std::vector<int> fill(node_slot_offset_.begin(), node_slot_offset_.end() - 1);
    for (int e = 0; e < num_elements; ++e)
      for (int a = 0; a < 8; ++a) node_slot_[fill[elements_[e][a]]++] = 8 * e + a;
  }
  element_force_.assign(static_cast<std::size_t>(num_elements) * 24, 0.0);

  // Element volumes; lumped mass rho V0 / 8 per corner (row-sum lumping).
  state_.resize(num_elements);
  if (config.material.johnson_cook.enabled)
    std::fill(state_.temperature.begin(), state_.temperature.end(), config.material.johnson_cook.room_temperature);
  std::vector<double> corner_mass(static_cast<std::size_t>(num_elements) * 8);
  for (int e = 0; e < num_elements; ++e) {
    HexVectors corners;
    gather_corners(elements_[e], nodes_.x.data(), nodes_.y.data(), nodes_.z.data(), corners);
    const double volume = hex_volume(corners);
    if (!(volume > 0))
      throw std::invalid_argument("mesh.elements[" + std::to_string(e) +
                                  "] has non-positive volume " + std::to_string(volume));
    state_.volume[e] = state_.volume0[e] = volume;
    for (int a = 0; a < 8; ++a) corner_mass[8 * e + a] = config.material.density * volume / 8.0;
  }
  select_full_integration(config);
  for (int n = 0; n < num_nodes; ++n) {
    double mass = 0;
    for (int k = node_slot_offset_[n]; k < node_slot_offset_[n + 1]; ++k)
      mass += corner_mass[node_slot_[k]];
    nodes_.mass[n] = mass;
  }

  ax_int_.assign(num_nodes, 0.0);
  ay_int_.assign(num_nodes, 0.0);
  az_int_.assign(num_nodes, 0.0);
  node_live_.assign(num_nodes, 1);

  // Region tolerance: a small fraction of the box size, so nodes on a region
  // face are selected despite coordinate round-off.
  const auto [x_lo, x_hi] = std::minmax_element(mesh.x.begin(), mesh.x.end());
  const auto [y_lo, y_hi] = std::minmax_element(mesh.y.begin(), mesh.y.end());
  const auto [z_lo, z_hi] = std::minmax_element(mesh.z.begin(), mesh.z.end());
  const double extent = std::max({*x_hi - *x_lo, *y_hi - *y_lo, *z_hi - *z_lo});
  const double tolerance = 1e-9 * extent;
  for (std::size_t i = 0; i < config.initial_velocity_regions.size(); ++i) {
    const VelocityRegion& r = config.initial_velocity_regions[i];
    int inside = 0;
    for (int k = 0; k < num_nodes; ++k) {
      if (!r.region.contains(Eigen::Vector3d(nodes_.x0[k], nodes_.y0[k], nodes_.z0[k]), tolerance)) continue;
      nodes_.vx[k] = r.velocity.x();
      nodes_.vy[k] = r.velocity.y();
      nodes_.vz[k] = r.velocity.z();
      ++inside;
    }
    if (inside == 0)
      throw std::invalid_argument("initial_velocity_regions[" + std::to_string(i) +
                                  "].region holds no node of the mesh");
  }
  dof_index_.assign(3 * static_cast<std::size_t>(num_nodes), -1);
  for (const PrescribedDof& dof : fixed_dofs(config.fixed, nodes_, tolerance))
    set_prescribed(dof.node, dof.component, dof.velocity);
  apply_prescribed_velocity(prescribed_, nodes_);

  for (std::size_t w = 0; w < config.walls.size(); ++w)
    wall_unit_normal_.push_back(
        unit_wall_normal(config.walls[w], "walls[" + std::to_string(w) + "]"));
  wall_force_.assign(config.walls.size(), Eigen::Vector3d::Zero());
  wall_impulse_normal_.assign(config.walls.size(), 0.0);

  std::vector<int> owner;
  surface_faces_ = exterior_faces(elements_, nullptr, &owner);
  surface_nodes_ = nodes_of_faces(surface_faces_);

  // Non-reflecting faces: exterior faces with all four nodes inside a region.
  for (std::size_t i = 0; i < config.non_reflecting.size(); ++i) {
    int selected = 0;
    for (std::size_t f = 0; f < surface_faces_.size(); ++f) {
      bool inside = true;
      for (int k : surface_faces_[f])
        inside = inside && config.non_reflecting[i].region.contains(
                               Eigen::Vector3d(nodes_.x0[k], nodes_.y0[k], nodes_.z0[k]), tolerance);
      if (!inside) continue;
      ++selected;
      if (std::find(dashpot_faces_.begin(), dashpot_faces_.end(), surface_faces_[f]) !=
          dashpot_faces_.end())
        continue;  // already chosen by an earlier region
      dashpot_faces_.push_back(surface_faces_[f]);
      dashpot_owner_.push_back(owner[f]);
    }
    if (selected == 0)
      throw std::invalid_argument("non_reflecting[" + std::to_string(i) +
                                  "].region holds no exterior face: a face is chosen when all "
                                  "four of its nodes lie inside the region");
  }
  index_dashpots();

  update_stable_dt();
  max_level_ = config.max_time_level;
  if (max_level_ > 0) {
    const std::size_t block = 3 * static_cast<std::size_t>(num_nodes);
    level_acc_.assign(max_level_ * block, 0.0);
    level_start_x_.assign(max_level_ * block, 0.0);
    mean_velocity_.assign(block, 0.0);
    node_loaded_.assign(num_nodes, 0);
    loaded_element_.assign(num_elements, 0);
    full_block_.assign(num_elements, -1);
    for (std::size_t b = 0; b < full_elements_.size(); ++b) full_block_[full_elements_[b]] = static_cast<int>(b);
    assign_levels();
  }
}

void Solver::update_stable_dt() {
  const double* x = nodes_.x.data();
  const double* y = nodes_.y.data();
  const double* z = nodes_.z.data();
  const int count = num_elements();
  double smallest = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : smallest) schedule(static) if (count >= kMinParallelLoop)
  for (int e = 0; e < count; ++e) {
    if (state_.eroded[e]) continue;
    HexVectors corners;
    gather_corners(elements_[e], x, y, z, corners);
    // Characteristic length L = V / A_max (LS-DYNA Theory Manual, solid time
    // step); Courant limit dt = L / c_p.
    const double length = hex_volume(corners) / hex_max_face_area(corners);
    const double critical = config_.time_step_scale * length / wave_speed_;
    state_.critical_step[e] = critical;
    smallest = std::min(smallest, critical);
  }
  if (std::isfinite(smallest)) stable_dt_ = smallest;  // else every element eroded: keep the last
}

void Solver::select_full_integration(const Config& config) {
  if (!config.full_integration) return;
  const int count = num_elements();
  one_point_skip_.assign(static_cast<std::size_t>(count), 0);
  for (int e = 0; e < count; ++e) {
    HexVectors corners;
    gather_corners(elements_[e], nodes_.x.data(), nodes_.y.data(), nodes_.z.data(), corners);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int a = 0; a < 8; ++a) centre += Eigen::Vector3d(corners.x[a], corners.y[a], corners.z[a]) / 8.0;
    const auto& regions = config.full_integration_regions;
    const bool inside = regions.empty() || std::any_of(regions.begin(), regions.end(),
                                                       [&](const Box& b) { return b.contains(centre, 0.0); });
    if (!inside) continue;
    HexPointGradients g;
    if (!hex_point_gradients(corners, g))
      throw std::invalid_argument("mesh.elements[" + std::to_string(e) +
                                  "] has a non-positive Jacobian at a Gauss point: too distorted for "
                                  "full_integration; mend the mesh or leave this element out of its regions");
    full_elements_.push_back(e);
    one_point_skip_[e] = 1;
  }
  points_.resize(static_cast<int>(full_elements_.size()),
                 config.material.johnson_cook.enabled ? config.material.johnson_cook.room_temperature : 0.0);
}

int Solver::compute_element_forces(double dt) {
  // The element loop (element_loop.hpp), kLanes elements per SIMD batch.
  ElementLoopInput in;
  in.elements = elements_.data();
  in.count = num_elements();
  in.x = nodes_.x.data(), in.y = nodes_.y.data(), in.z = nodes_.z.data();
  in.vx = nodes_.vx.data(), in.vy = nodes_.vy.data(), in.vz = nodes_.vz.data();
  in.x0 = nodes_.x0.data(), in.y0 = nodes_.y0.data(), in.z0 = nodes_.z0.data();
  in.dt = dt;
  in.lame = lame_;
  in.density = config_.material.density;
  in.wave_speed = wave_speed_;
  in.hourglass_coefficient = config_.hourglass_coefficient;
  in.time_step_scale = config_.time_step_scale;
  in.plastic = config_.material.plastic;
  in.hardening_modulus =
      in.plastic.enabled ? plastic_hardening_modulus(in.plastic, config_.material.young) : 0.0;
  in.johnson_cook = config_.material.johnson_cook;
  in.skip = full_elements_.empty() ? nullptr : one_point_skip_.data();
  ElementLoopTotals totals;
  if (max_level_ > 0) {
    totals = update_ending_levels(in, dt);
  } else {
    totals = element_loop(in, state_, element_force_.data());
    if (!full_elements_.empty())
      totals.add(selective_reduced_loop(in, full_elements_.data(), static_cast<int>(full_elements_.size()), state_,
                                        points_, element_force_.data()));
    element_updates_ += num_elements() - eroded_elements_;
  }
  internal_energy_ += totals.internal_work;
  hourglass_energy_ += totals.hourglass_work;
  plastic_work_ += totals.plastic_work;
  // The fine step every level meets (time_levels.hpp), or the smallest
  // critical step; else every element eroded: keep the last.
  const double limit =
      max_level_ > 0 ? fine_stable_step(state_.critical_step, state_.eroded, element_level_) : totals.smallest_step;
  if (std::isfinite(limit)) stable_dt_ = limit;
  if (totals.inverted > 0) throw_inverted(totals);
  return totals.failed;
}

void Solver::throw_inverted(const ElementLoopTotals& totals) const {
  // What, where, when and what to change (docs/stability.md, run-time guards).
  const int e = totals.first_inverted;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const int node : elements_[e]) centre += Eigen::Vector3d(nodes_.x[node], nodes_.y[node], nodes_.z[node]) / 8.0;
  char text[640];
  std::snprintf(text, sizeof text,
                "fem: element %d inverted (non-positive volume) at t = %.6g s (step %lld), centre (%g, %g, %g) m%s: "
                "the target is deformed faster than its elements can follow; lower fem.time_step_scale (now %g), "
                "or where the jet strikes coupling.window.scale, or let the material erode "
                "(fem.plastic.failure_strain, or fem.johnson_cook)",
                e, time_, steps_ + 1, centre.x(), centre.y(), centre.z(),
                totals.inverted > 1 ? (" and " + std::to_string(totals.inverted - 1) + " more").c_str() : "",
                config_.time_step_scale);
  throw std::runtime_error(text);
}

void Solver::set_prescribed(int node, int component, double velocity) {
  int& index = dof_index_[3 * static_cast<std::size_t>(node) + component];
  if (index >= 0) {
    prescribed_[index].velocity = velocity;
    return;
  }
  index = static_cast<int>(prescribed_.size());
  prescribed_.push_back({node, component, velocity});
}

template <bool Levels>
double Solver::gather_and_kick(double half) {
  const double* force = element_force_.data();
  const int* offset = node_slot_offset_.data();
  const int* slot = node_slot_.data();
  const unsigned char* live = node_live_.data();
  const unsigned char* level = element_level_.data();
  Nodes& n = nodes_;
  const int count = n.size();
  const std::size_t block = 3 * static_cast<std::size_t>(count);
  // The levels >= 1 whose interval ends at this step, as bits.
  unsigned ending = 0;
  if constexpr (Levels)
    for (int k = 1; k <= max_level_; ++k)
      if (level_ends(k)) ending |= 1u << k;
  double external_power = 0;
#pragma omp parallel for reduction(+ : external_power) schedule(static) if (count >= kMinParallelLoop)
  for (int k = 0; k < count; ++k) {
    double fx = 0, fy = 0, fz = 0;
    [[maybe_unused]] double level_force[kMaxTimeLevel + 1][3] = {};
    for (int s = offset[k]; s < offset[k + 1]; ++s) {
      const double* f = force + 3 * static_cast<std::size_t>(slot[s]);
      if constexpr (Levels) {
        // Level 0 at every step; a coarser element's force only when its
        // interval ends (it is held in level_acc_ in between).
        const int l = level[slot[s] / 8];
        if (l > 0) {
          if (ending >> l & 1u)
            for (int i = 0; i < 3; ++i) level_force[l][i] += f[i];
          continue;
        }
      }
      fx += f[0];
      fy += f[1];
      fz += f[2];
    }
    const double inv_mass = 1.0 / n.mass[k];
    ax_int_[k] = fx * inv_mass;
    ay_int_[k] = fy * inv_mass;
    az_int_[k] = fz * inv_mass;
    if constexpr (Levels)
      for (int l = 1; l <= max_level_; ++l)
        if (ending >> l & 1u)
          for (int i = 0; i < 3; ++i) level_acc_[(l - 1) * block + i * count + k] = level_force[l][i] * inv_mass;
    // Prescribed dofs keep their internal acceleration: the velocity reset
    // after each kick removes it, and its impulse is the constraint's work.
    if (!live[k]) continue;
    // Second half kick: v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}. The external
    // force does the work dt f_ext . v^{n+1/2} over the step.
    external_power += n.fx_ext[k] * n.vx[k] + n.fy_ext[k] * n.vy[k] + n.fz_ext[k] * n.vz[k];
    half_kick_node(n, ax_int_.data(), ay_int_.data(), az_int_.data(), k, half, inv_mass);
    // The end half of each ending level's impulse (time_levels.hpp).
    if constexpr (Levels)
      for (int l = 1; l <= max_level_; ++l) {
        if (!(ending >> l & 1u)) continue;
        const double* a = level_acc_.data() + (l - 1) * block;
        n.vx[k] += level_half_[l] * a[k];
        n.vy[k] += level_half_[l] * a[count + k];
        n.vz[k] += level_half_[l] * a[2 * count + k];
      }
  }
  return external_power;
}

template double Solver::gather_and_kick<false>(double);
template double Solver::gather_and_kick<true>(double);

double Solver::kick_and_drift(double dt) {
  const double half = 0.5 * dt;
  const unsigned char* live = node_live_.data();
  const int* dof_index = dof_index_.data();
  const PrescribedDof* prescribed = prescribed_.data();
  Nodes& n = nodes_;
  double* const v[3] = {n.vx.data(), n.vy.data(), n.vz.data()};
  const int count = n.size();
  const std::size_t block = 3 * static_cast<std::size_t>(count);
  const bool levels = max_level_ > 0;
  double constraint_work = 0;
#pragma omp parallel for reduction(+ : constraint_work) schedule(static) if (count >= kMinParallelLoop)
  for (int k = 0; k < count; ++k) {
    if (!live[k]) continue;
    half_kick_node(n, ax_int_.data(), ay_int_.data(), az_int_.data(), k, half, 1.0 / n.mass[k]);
    // The start half of each starting level's impulse (time_levels.hpp); a
    // loaded node keeps its elements at level 0 from the next cycle on.
    for (int j = 0; j < starting_count_; ++j) {
      const int l = starting_levels_[j];
      const double* a = level_acc_.data() + (l - 1) * block;
      for (int c = 0; c < 3; ++c) v[c][k] += level_half_[l] * a[c * count + k];
    }
    if (levels && (n.fx_ext[k] != 0 || n.fy_ext[k] != 0 || n.fz_ext[k] != 0)) node_loaded_[k] = 1;
    // Prescribed components reset, with the work of their impulse as
    // apply_prescribed_velocity_work books it.
    for (int c = 0; c < 3; ++c) {
      const int d = dof_index[3 * static_cast<std::size_t>(k) + c];
      if (d < 0) continue;
      const double held = prescribed[d].velocity;
      constraint_work += n.mass[k] * (held - v[c][k]) * held;
      v[c][k] = held;
    }
    // Drift: x^{n+1} = x^n + dt v^{n+1/2}.
    n.x[k] += dt * n.vx[k];
    n.y[k] += dt * n.vy[k];
    n.z[k] += dt * n.vz[k];
  }
  return constraint_work;
}

void Solver::step(double dt) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("dt must be > 0 and finite (got " + std::to_string(dt) + ")");
  Nodes& n = nodes_;
  const double half = 0.5 * dt;
  const unsigned char* live = node_live_.data();
  if (steps_ == 0) {
    kinetic0_ = kinetic_energy();
    internal0_ = internal_energy_;
  }
  begin_level_intervals(dt);

  // Central differences, synchronised (velocity-Verlet) form, e.g. Belytschko,
  // Liu & Moran 2000, Box 6.1: v^{n+1/2} = v^n + dt/2 a^n, with a^n from the
  // stored internal force and the external force as set now (kept in n.a* for
  // the wall's work until the step end); prescribed velocities reset; drift
  // x^{n+1} = x^n + dt v^{n+1/2}. One pass over the nodes.
  double constraint_work = kick_and_drift(dt);
  for (std::size_t w = 0; w < wall_unit_normal_.size(); ++w) {
    const WallContact contact = enforce_rigid_wall(
        config_.walls[w].point, wall_unit_normal_[w], {n.ax.data(), n.ay.data(), n.az.data()}, half,
        live, n);
    wall_force_[w] = contact.impulse / dt;
    wall_impulse_normal_[w] += contact.impulse.dot(wall_unit_normal_[w]);
    constraint_work += contact.work;
  }

  // Dashpots: the force of the last step end, paired with v^{n+1/2}.
  double absorbed = 0;
  for (std::size_t s = 0; s < dashpot_nodes_.size(); ++s) {
    const int k = dashpot_nodes_[s];
    double* u = &dashpot_mid_velocity_[3 * s];
    u[0] = n.vx[k], u[1] = n.vy[k], u[2] = n.vz[k];
    const double* f = &dashpot_force_[3 * s];
    absorbed -= half * (f[0] * u[0] + f[1] * u[1] + f[2] * u[2]);
  }

  if (compute_element_forces(dt) > 0) process_erosion();
  // Internal acceleration a^{n+1} from the element forces and the second half
  // kick, in one pass over the nodes.
  const double external_power = max_level_ > 0 ? gather_and_kick<true>(half) : gather_and_kick<false>(half);
  if (max_level_ > 0 && level_ends(max_level_)) {
    last_fine_step_ = dt;
    end_level_cycle();
  }
  if (!dashpot_nodes_.empty()) {
    dashpot_kick(half);
    // The new dashpot force, paired with v^{n+1/2}, and kept in the
    // internal acceleration for the next first half kick.
    for (std::size_t s = 0; s < dashpot_nodes_.size(); ++s) {
      const int k = dashpot_nodes_[s];
      const double* f = &dashpot_force_[3 * s];
      const double* u = &dashpot_mid_velocity_[3 * s];
      absorbed -= half * (f[0] * u[0] + f[1] * u[1] + f[2] * u[2]);
      const double inv_mass = 1.0 / n.mass[k];
      ax_int_[k] += f[0] * inv_mass;
      ay_int_[k] += f[1] * inv_mass;
      az_int_[k] += f[2] * inv_mass;
      n.ax[k] += f[0] * inv_mass;
      n.ay[k] += f[1] * inv_mass;
      n.az[k] += f[2] * inv_mass;
    }
  }
  boundary_absorbed_ += absorbed;
  zero_prescribed_acceleration(prescribed_, n.ax.data(), n.ay.data(), n.az.data());
  constraint_work += apply_prescribed_velocity_work(prescribed_, n);
  external_work_ += dt * external_power + constraint_work;
  coupling_work_ += dt * external_power;

  time_ += dt;
  ++steps_;
  if (max_level_ > 0) cycle_step_ = (cycle_step_ + 1) & ((1 << max_level_) - 1);
}

int Solver::advance_to(double t_end) {
  if (!std::isfinite(t_end) || t_end < time_)
    throw std::invalid_argument("advance_to: t_end must be >= time() (got " +
                                std::to_string(t_end) + ", time " + std::to_string(time_) + ")");
  // Equal steps to the window end, planned once: the fewest n with
  // (t_end - t) / n within the stable step. Step sizes that keep changing
  // destabilise velocity Verlet for modes near the stability limit (Skeel
  // 1993, BIT 33:172): a short last step per window made the free bar of
  // cases/bar_on_wall double its vibration energy every window, and
  // re-planning at every step flips n when a window is an exact multiple of
  // a stable step that drifts by round-off (cases/jet_on_plate blew up). So
  // the plan changes only if the stable step falls 0.1 % below the planned
  // step, well inside the margin of time_step_scale.
  int taken = 0, planned = 0;
  double planned_dt = 0;
  while (time_ < t_end) {
    const double remaining = t_end - time_;
    if (planned == 0 || planned_dt > stable_dt_ * (1.0 + 1e-3)) {
      planned = static_cast<int>(std::max(1.0, std::ceil(remaining / stable_dt_ * (1.0 - 1e-9))));
      planned_dt = remaining / planned;
    }
    if (planned == 1) {
      step(remaining);
      time_ = t_end;
    } else {
      step(planned_dt);
    }
    --planned;
    ++taken;
  }
  return taken;
}

void Solver::clear_external_forces() {
  std::fill(nodes_.fx_ext.begin(), nodes_.fx_ext.end(), 0.0);
  std::fill(nodes_.fy_ext.begin(), nodes_.fy_ext.end(), 0.0);
  std::fill(nodes_.fz_ext.begin(), nodes_.fz_ext.end(), 0.0);
}

void Solver::prescribe_velocity(int node, const Eigen::Vector3d& velocity) {
  if (node < 0 || node >= nodes_.size())
    throw std::invalid_argument("prescribe_velocity: node " + std::to_string(node) +
                                " out of range");
  if (!node_live_[node]) return;
  for (int c = 0; c < 3; ++c) set_prescribed(node, c, velocity[c]);
  nodes_.vx[node] = velocity.x();
  nodes_.vy[node] = velocity.y();
  nodes_.vz[node] = velocity.z();
}

}  // namespace awj::fem
