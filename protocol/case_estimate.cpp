#include "protocol/case_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "protocol/case_checker.hpp"
#include "protocol/case_checks_gmsh.hpp"

namespace awj::protocol {
namespace {

// --- bytes, from the solvers' structures of arrays
// sph_solver/particles.hpp: 22 doubles, an int64 id and a uint8 material
// (185 B); neighbour_grid.hpp: cell, slot and sorted index (12 B), positions
// in slot order (24 B) and about two hash buckets (16 B); fluid_dynamics.hpp:
// the gathered FluidSlots (11 doubles, 88 B), max_abs_mu and the XSPH
// velocity (32 B); sph_participant.cpp and snapshot_series.cpp: the
// snapshot's buffers (about 8 doubles, 64 B).
constexpr double kBytesPerFluidParticle = 185 + 52 + 88 + 32 + 64;
// A coupled run sends the particles in the coupler's region every window:
// id, x, v, m, r (72 B) in the State as built, serialised, parsed and in the
// coupler's contact arrays; counted for every particle.
constexpr double kBytesPerCoupledParticle = 4 * 72;
// wall_boundary.hpp: x, y, z, volume, h, p, rho, wall and slip codes (59 B),
// their grid (52 B) and WallSlots (35 B); while the walls are built, each
// candidate (64 B) is sorted with a buffer as large (wall_boundary.cpp).
constexpr double kBytesPerWallParticle = 59 + 52 + 35 + 2 * 64;
// fem_solver/element_state.hpp: 18 doubles and a flag (145 B); connectivity
// in the mesh and in the solver (2 x 32 B); solver.hpp: element forces (24
// doubles, 192 B) and node slots (8 ints, 32 B); fem_participant.cpp: the
// snapshot's stress, von Mises and eroded flag (64 B); surface.cpp: six face
// records (about 40 B each) while the exterior faces are found.
constexpr double kBytesPerElement = 145 + 64 + 192 + 32 + 64 + 240;
// fem_solver/selective_reduced_hex.hpp: a fully integrated brick's Gauss
// points, 8 x 15 doubles of history (960 B); its index and skip flag (5 B).
constexpr double kBytesPerFullyIntegratedElement = 8 * 15 * 8 + 5;
// fem_solver/nodes.hpp: 16 doubles (128 B); the mesh's coordinates (24 B);
// solver.hpp: internal accelerations (24 B), prescribed-dof index (12 B), slot
// offset and live flag (5 B); the snapshot's displacement, velocity and
// coordinates (72 B). The surface nodes a coupled run sends are a small part
// (the surface of a block of N nodes has about 6 N^(2/3)) and are not counted.
constexpr double kBytesPerNode = 128 + 24 + 24 + 12 + 5 + 72;
// fem_solver/gmsh_reader.cpp while it reads: the file's text, and per node its
// tag, coordinates and map entry (about 80 B); per element its tags (40 B).
constexpr double kBytesPerGmshNode = 80, kBytesPerGmshElement = 40;
// protocol/output/history_table.hpp keeps every row of a history in memory
// (8 B per value) and renders the whole CSV on each flush (up to 25
// characters per value, "%.17g,"). Values per row: the coupler's history
// about 30, sph_history 20 and 6 per wall, fem_solver_history 16.
constexpr double kBytesPerHistoryValue = 8 + 25;
constexpr double kCouplerValues = 30, kSphValues = 20, kSphValuesPerWall = 6, kFemValues = 16;
// Each program with its libraries (Protobuf, ZeroMQ, HDF5, OpenMP) and
// output buffers: about 50 MB.
constexpr double kBytesPerProcess = 50e6;

// sph_solver/solver.cpp: kernels of support 2h.
constexpr double kSupport = 2;

double norm(const cases::Vec3& v) { return std::hypot(v.x(), v.y(), v.z()); }

/// Lattice points of spacing dp in a disc of diameter d centred on one of
/// them (jet_generator.hpp, disc_lattice): about the disc's area in lattice
/// cells (Gauss's circle problem), and the centre.
double disc_points(double d, double dp) {
  const double n = d / dp;
  return std::numbers::pi / 4 * n * n + 1;
}

/// The reference density of the abrasive material (rho_mix, Wang et al. 2010, Eq. 12).
double abrasive_density(const cases::SphCase& s) {
  const auto& a = s.abrasive();
  return (1 - a.moisture_fraction()) * a.solid_density() + a.moisture_fraction() * a.moisture_density();
}

/// The jet of the cutting conditions (sph_solver/jet_conditions.hpp):
/// mixture velocity and the volume flows of water and abrasive.
struct CuttingJet {
  double speed, volume_flow;
  double abrasive_volume_fraction;  // Q_a / (Q_a + Q_w) (sph_solver/jet_conditions.hpp)
};
CuttingJet cutting_jet(const cases::SphCase& s) {
  const auto& c = s.cutting();
  const double rho_w = s.water().eos().rho0();
  const double v0 = std::sqrt(2 * c.pump_pressure() / rho_w);
  const double water_flow = c.discharge_coefficient() * rho_w * std::numbers::pi / 4 * c.orifice_diameter() *
                            c.orifice_diameter() * v0;
  const double v_mix = c.momentum_transfer_efficiency() * c.velocity_coefficient() * v0 /
                       (1 + c.abrasive_mass_flow() / water_flow);
  const double q_a = s.has_abrasive() ? c.abrasive_mass_flow() / abrasive_density(s) : 0;
  const double q = water_flow / rho_w + q_a;
  return {v_mix, q, q_a / q};
}

/// Particles an inlet emits by `end`: a disc per layer, a layer every dp / v.
double inlet_particles(double diameter, double dp, double speed, double duration) {
  return disc_points(diameter, dp) * (std::floor(duration * speed / dp) + 1);
}

struct Sph {
  double fluid = 0, walls = 0, max_speed = 0, min_spacing = kInf, max_spacing = 0, min_radius = kInf;
};

void add(CaseEstimate& e, const std::string& what, const std::string& field, double count, double bytes_each) {
  e.demands.push_back({what, field, count, count * bytes_each});
}

// The fluid particles of every source, their fastest speed and finest spacing.
Sph estimate_particles(const cases::Case& c, CaseEstimate& e) {
  const cases::SphCase& s = c.sph();
  Sph out;
  const double bytes = kBytesPerFluidParticle + (c.has_fem() ? kBytesPerCoupledParticle : 0);
  auto source = [&](const std::string& name, double count, double dp, double speed) {
    out.fluid += count;
    out.max_speed = std::max(out.max_speed, speed);
    out.min_spacing = std::min(out.min_spacing, dp);
    out.max_spacing = std::max(out.max_spacing, dp);
    add(e, name + ": fluid particles", name + ".spacing", count, bytes);
  };
  // Abrasive grains (sph_solver/jet_generator.hpp, jet_inlet.hpp), besides
  // the water sites: the abrasive volume of a source over V_g = pi d^3 / 6,
  // phi V in a column of volume V, m_a t / rho_a from an inlet.
  const double grain = s.has_abrasive() ? s.abrasive().grain_diameter() : 0.0;
  auto add_grains = [&](const std::string& name, double abrasive_volume) {
    if (!(grain > 0) || !(abrasive_volume > 0)) return;
    const double count = std::round(abrasive_volume / (std::numbers::pi / 6 * grain * grain * grain));
    out.fluid += count;
    add(e, name + ": abrasive grains", "sph.abrasive.grain_diameter", count, bytes);
  };
  auto column_volume = [](double diameter, double length) { return std::numbers::pi / 4 * diameter * diameter * length; };
  for (int i = 0; i < s.jet_size(); ++i) {
    const auto& j = s.jet(i);
    source("sph.jet[" + std::to_string(i) + "]", disc_points(j.diameter(), j.spacing()) * std::round(j.length() / j.spacing()),
           j.spacing(), j.speed() + norm(j.traverse_velocity()));
    add_grains("sph.jet[" + std::to_string(i) + "]", j.abrasive_volume_fraction() * column_volume(j.diameter(), j.length()));
  }
  for (int i = 0; i < s.inlet_size(); ++i) {
    const auto& j = s.inlet(i);
    double q = j.water_mass_flow() / s.water().eos().rho0();
    if (s.has_abrasive()) q += j.abrasive_mass_flow() / abrasive_density(s);
    const double d = j.has_diameter() ? j.diameter() : std::max(j.spacing(), std::sqrt(4 * q / (std::numbers::pi * j.speed())));
    const double duration = j.has_stop_time() ? std::min(j.stop_time(), c.end_time()) : c.end_time();
    source("sph.inlet[" + std::to_string(i) + "]", inlet_particles(d, j.spacing(), j.speed(), duration), j.spacing(),
           j.speed() + norm(j.traverse_velocity()));
    if (s.has_abrasive()) add_grains("sph.inlet[" + std::to_string(i) + "]", j.abrasive_mass_flow() * duration / abrasive_density(s));
  }
  if (s.has_cutting()) {
    const auto& cut = s.cutting();
    const CuttingJet jet = cutting_jet(s);
    const double dp = cut.spacing();
    const double count =
        cut.form() == cases::CuttingConditions::INLET
            ? inlet_particles(std::max(dp, std::sqrt(4 * jet.volume_flow / (std::numbers::pi * jet.speed))), dp, jet.speed,
                              c.end_time())
            : disc_points(cut.mixing_tube_diameter(), dp) * std::round(cut.column_length() / dp);
    source("sph.cutting", count, dp, jet.speed + cut.traverse_speed());
    if (cut.form() == cases::CuttingConditions::COLUMN)
      add_grains("sph.cutting", jet.abrasive_volume_fraction * column_volume(cut.mixing_tube_diameter(), cut.column_length()));
    else if (s.has_abrasive())
      add_grains("sph.cutting", cut.abrasive_mass_flow() * c.end_time() / abrasive_density(s));
  }
  for (int i = 0; i < s.block_size(); ++i) {
    const auto& b = s.block(i);
    const auto& lo = b.region().lo();
    const auto& hi = b.region().hi();
    const double dp = b.spacing();
    auto along = [dp](double a, double z) { return std::floor((z - a) / dp + 0.5); };
    source("sph.block[" + std::to_string(i) + "]",
           along(lo.x(), hi.x()) * along(lo.y(), hi.y()) * along(lo.z(), hi.z()), dp, norm(b.velocity()));
  }
  // Walls (wall_boundary.cpp): layers deep enough for the largest support.
  const double h_over = s.numerics().h_over_spacing();
  double reach = 0;
  for (const auto& w : s.wall()) reach = std::max(reach, kSupport * h_over * w.spacing());
  reach = std::max(reach, kSupport * h_over * out.max_spacing);
  for (int i = 0; i < s.wall_size(); ++i) {
    const auto& w = s.wall(i);
    const double dp = w.spacing();
    const double layers = std::ceil(reach / dp - 1e-9);
    const double nu = std::max(1.0, std::round(norm(w.edge_u()) / dp)), nv = std::max(1.0, std::round(norm(w.edge_v()) / dp));
    const double count = layers * (nu + 2 * layers) * (nv + 2 * layers);
    out.walls += count;
    add(e, "sph.wall[" + std::to_string(i) + "]: wall particles", "sph.wall[" + std::to_string(i) + "].spacing", count,
        kBytesPerWallParticle);
  }
  // Contact radius: particle_diameter / 2, or half the lattice spacing; a grain's is its own.
  const bool grains = s.has_abrasive() && s.abrasive().grain_diameter() > 0;
  const double abrasive_d = grains ? s.abrasive().grain_diameter()
                            : s.has_abrasive() && s.abrasive().particle_diameter() > 0 ? s.abrasive().particle_diameter()
                                                                                       : out.min_spacing;
  const double d = std::min(s.water().particle_diameter() > 0 ? s.water().particle_diameter() : out.min_spacing, abrasive_d);
  out.min_radius = d / 2;
  return out;
}

// The stable step of the particles at the start (sph_solver/time_step.cpp):
// cfl h / (c + v), and sqrt(h / g) under gravity, for the finest lattice,
// the fastest sound and the fastest particle.
double sph_step(const cases::SphCase& s, const Sph& p, double extra_speed) {
  double c = s.water().eos().c0();
  // Grains have no sound speed (sph_solver/material_eos.hpp).
  if (s.has_abrasive() && !(s.abrasive().grain_diameter() > 0)) c = std::max(c, s.abrasive().sound_speed());
  const double h = s.numerics().h_over_spacing() * p.min_spacing;
  double limit = h / (c + p.max_speed + extra_speed);
  const double g = norm(s.gravity());
  if (g > 0) limit = std::min(limit, std::sqrt(h / g));
  return s.numerics().cfl() * limit;
}

struct Fem {
  double smallest_cell = 0;  // m; 0 when not known (Gmsh)
  double max_speed = 0;
};

// Elements and nodes of the mesh, and its smallest cell.
Fem estimate_mesh(const cases::FemCase& f, CaseEstimate& e) {
  Fem out;
  double elements = 0, nodes = 0;
  std::string field;
  if (f.has_mesh()) {
    const cases::Axis* axes[3] = {&f.mesh().x(), &f.mesh().y(), &f.mesh().z()};
    const char* names[3] = {"x", "y", "z"};
    elements = 1, nodes = 1;
    int most = 0;
    out.smallest_cell = kInf;
    for (int d = 0; d < 3; ++d) {
      elements *= axes[d]->cells();
      nodes *= axes[d]->cells() + 1.0;
      if (axes[d]->cells() > axes[most]->cells()) most = d;
      out.smallest_cell = std::min(out.smallest_cell, smallest_graded_cell(*axes[d]));
    }
    field = std::string("fem.mesh.") + names[most] + ".cells";
  } else if (f.has_cylinder()) {
    const auto& c = f.cylinder();
    const double n = c.core_cells(), m = c.ring_cells(), k = c.axial_cells();
    // fem_solver/cylinder_mesher.hpp: a core of n x n cells per quadrant and
    // a ring of m cells over 2n core edges per quadrant.
    const double quads = c.quarter() ? n * n + 2 * n * m : 4 * n * n + 8 * n * m;
    const double layer_nodes = c.quarter() ? (n + 1) * (n + 1) + (2 * n + 1) * m : (2 * n + 1) * (2 * n + 1) + 8 * n * m;
    elements = quads * k, nodes = layer_nodes * (k + 1);
    const double a = std::min(0.6 * c.radius(), c.radius() * n / (n + m));
    out.smallest_cell = std::min({a / n, (c.radius() - a) / m, c.length() / k});
    field = "fem.cylinder.axial_cells";
  } else if (f.has_gmsh()) {
    const GmshCounts g = read_gmsh_counts(f.gmsh().file());
    elements = g.elements, nodes = g.nodes;
    e.gmsh_bytes = g.bytes;
    e.gmsh_counts_fit = g.fit_the_file();
    field = "fem.gmsh.file";
    add(e, "fem.gmsh: the file and its reader", field, g.bytes, 1.0);
    e.demands.back().bytes += nodes * kBytesPerGmshNode + elements * kBytesPerGmshElement;
  }
  e.elements = elements, e.nodes = nodes;
  add(e, "fem: elements", field, elements, kBytesPerElement);
  // Every element counted where regions select fewer: an upper bound.
  if (f.has_full_integration())
    add(e, "fem: Gauss points of the fully integrated bricks", "fem.full_integration", elements,
        kBytesPerFullyIntegratedElement);
  add(e, "fem: nodes", field, nodes, kBytesPerNode);
  out.max_speed = norm(f.initial_velocity());
  for (const auto& r : f.initial_velocity_region()) out.max_speed = std::max(out.max_speed, norm(r.velocity()));
  return out;
}

// The stable step of the target (fem_solver: time_step_scale L / c_p).
double fem_step(const cases::FemCase& f, const Fem& m) {
  const auto& mat = f.material();
  const double nu = mat.poisson();
  const double cp = std::sqrt(mat.young() * (1 - nu) / (mat.density() * (1 + nu) * (1 - 2 * nu)));
  return m.smallest_cell > 0 ? f.time_step_scale() * m.smallest_cell / cp : 0;
}

// The coupling window (coupler/coupling/window_policy.hpp): scale x the
// larger (or smaller) stable step, at most approach_fraction r / v of the
// closing speed (coupled runs), at most max_window. run_coupled.sh runs a
// case of one part through the coupler too, with windows of its own step.
void estimate_window(const cases::Case& c, const Sph& p, const Fem& m, CaseEstimate& e) {
  const auto& w = c.coupling().window();
  std::vector<double> steps;
  if (e.sph_step > 0) steps.push_back(e.sph_step);
  if (e.fem_step > 0) steps.push_back(e.fem_step);
  if (steps.empty()) return;  // a Gmsh mesh alone: its step is not estimated
  const bool largest = w.base() == cases::WindowPolicy::LARGEST_STABLE_STEP;
  e.window = w.scale() * (largest ? *std::max_element(steps.begin(), steps.end()) : *std::min_element(steps.begin(), steps.end()));
  e.window_set_by = "coupling.window.scale";
  const double closing = p.max_speed + m.max_speed;
  if (c.has_sph() && c.has_fem() && closing > 0) {
    const double approach = c.coupling().contact().approach_fraction() * p.min_radius / closing;
    if (approach < e.window) e.window = approach, e.window_set_by = "coupling.contact.approach_fraction";
  }
  if (w.has_max_window() && w.max_window() < e.window) e.window = w.max_window(), e.window_set_by = "coupling.window.max_window";
}

}  // namespace

CaseEstimate estimate_case(const cases::Case& c) {
  CaseEstimate e;
  const double end = c.end_time();
  e.snapshots = std::ceil(end / c.output_interval()) + 1;
  Sph particles;
  Fem mesh;
  if (c.has_sph()) {
    particles = estimate_particles(c, e);
    e.fluid_particles = particles.fluid, e.wall_particles = particles.walls;
  }
  if (c.has_fem()) mesh = estimate_mesh(c.fem(), e);
  if (c.has_sph()) e.sph_step = sph_step(c.sph(), particles, mesh.max_speed);
  if (c.has_fem()) e.fem_step = fem_step(c.fem(), mesh);
  estimate_window(c, particles, mesh, e);
  if (e.window > 0) e.windows = std::ceil(end / e.window);
  // Each solver steps at least once per window.
  if (e.sph_step > 0) e.sph_steps = std::max(e.windows, std::ceil(end / e.sph_step));
  if (e.fem_step > 0) e.fem_steps = std::max(e.windows, std::ceil(end / e.fem_step));
  // Under the coupler every history gains a row per window (a solver run
  // alone, one per output interval: fewer).
  e.history_rows = std::max(e.windows, e.snapshots);
  double values = kCouplerValues;
  if (c.has_sph()) values += kSphValues + kSphValuesPerWall * c.sph().wall_size();
  if (c.has_fem()) values += kFemValues;
  add(e, "histories: a row per window", "end_time", e.history_rows, values * kBytesPerHistoryValue);
  add(e, "the programs", "", 1.0 + (c.has_sph() ? 1 : 0) + (c.has_fem() ? 1 : 0), kBytesPerProcess);
  std::sort(e.demands.begin(), e.demands.end(), [](const Demand& a, const Demand& b) { return a.bytes > b.bytes; });
  for (const Demand& d : e.demands) e.bytes += d.bytes;
  return e;
}

}  // namespace awj::protocol
