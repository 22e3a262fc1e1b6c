#include "sph_solver/adapter/config_from_case.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sph_solver/jet_conditions.hpp"

namespace awj::sph {
namespace {

Eigen::Vector3d vec(const cases::Vec3& v) { return {v.x(), v.y(), v.z()}; }

template <class... Numbers>
std::string format(const char* pattern, Numbers... numbers) {
  char line[256];
  std::snprintf(line, sizeof line, pattern, static_cast<double>(numbers)...);
  return line;
}

FluidMaterial water_from_case(const cases::FluidMaterial& w) {
  FluidMaterial m;
  const auto& eos = w.eos();
  m.name = w.name();
  m.eos = {eos.rho0(), eos.c0(), eos.gamma0(), eos.a(), eos.s1(), eos.s2(), eos.s3()};
  m.pressure_cutoff = w.pressure_cutoff();
  m.particle_diameter = w.particle_diameter();
  return m;
}

FluidMaterial abrasive_from_case(const cases::AbrasiveMaterial& a) {
  FluidMaterial m = abrasive_material();
  m.name = a.name();
  m.linear = {a.solid_density(), a.moisture_fraction(), a.moisture_density(), a.sound_speed()};
  m.pressure_cutoff = a.pressure_cutoff();
  m.particle_diameter = a.particle_diameter();
  m.grain_diameter = a.grain_diameter();
  return m;
}

Numerics numerics_from_case(const cases::SphNumerics& n) {
  Numerics k;
  k.h_over_spacing = n.h_over_spacing();
  k.cfl = n.cfl();
  k.alpha = n.alpha();
  k.beta = n.beta();
  k.kernel = n.kernel() == cases::SphNumerics::WENDLAND_C2 ? Numerics::Kernel::WendlandC2 : Numerics::Kernel::CubicSpline;
  k.scheme = n.scheme() == cases::SphNumerics::RIEMANN ? Numerics::Scheme::Riemann : Numerics::Scheme::ArtificialViscosity;
  k.delta = n.density_diffusion();
  k.xsph = n.xsph();
  k.shifting = n.shifting();
  k.ballistic_skip = n.has_ballistic_skip();
  k.ballistic_tolerance = n.ballistic_skip().velocity_tolerance();
  switch (n.smoothing_length()) {
    case cases::SphNumerics::DENSITY: k.smoothing_length = Numerics::SmoothingLength::Density; break;
    case cases::SphNumerics::RATE: k.smoothing_length = Numerics::SmoothingLength::Rate; break;
    default: k.smoothing_length = Numerics::SmoothingLength::Fixed; break;
  }
  k.hmin = n.hmin();
  k.hmax = n.hmax();
  return k;
}

// Diameter of a full-density column carrying the mass flows at `speed`.
double full_density_diameter(const Config& k, double water_flow, double abrasive_flow, double speed) {
  double q = water_flow / k.water().reference_density();
  if (abrasive_flow > 0 && k.has_abrasive()) q += abrasive_flow / k.materials[kAbrasive].reference_density();
  return sph::full_density_diameter(q, speed);
}

}  // namespace

CuttingConditions cutting_inputs(const cases::CuttingConditions& c, const Config& k) {
  CuttingConditions in;
  in.pump_pressure = c.pump_pressure();
  in.orifice_diameter = c.orifice_diameter();
  in.mixing_tube_diameter = c.mixing_tube_diameter();
  in.abrasive_mass_flow = c.abrasive_mass_flow();
  in.velocity_coefficient = c.velocity_coefficient();
  in.discharge_coefficient = c.discharge_coefficient();
  in.momentum_transfer_efficiency = c.momentum_transfer_efficiency();
  in.water_density = k.water().reference_density();
  if (k.has_abrasive()) in.abrasive_density = k.materials[kAbrasive].reference_density();
  return in;
}

namespace {

// Wang et al. 2010 sect. 4: the jet from the cutting conditions (Table 1).
void add_cutting_jet(const cases::CuttingConditions& c, Config& k, std::vector<std::string>* report) {
  const CuttingConditions in = cutting_inputs(c, k);
  const JetConditions jet = jet_conditions(in);
  const Eigen::Vector3d direction = vec(c.direction()).normalized();
  const Eigen::Vector3d traverse = c.traverse_speed() * vec(c.traverse_direction()).normalized();
  if (report) {
    report->push_back(format("cutting: pump pressure %.4g MPa: water velocity %.5g m/s (ideal %.5g), water mass flow %.5g g/s",
                             in.pump_pressure / 1e6, jet.water_velocity, jet.ideal_water_velocity, jet.water_mass_flow * 1e3));
    report->push_back(format("cutting: abrasive %.5g g/s, loading ratio %.4g, mixture velocity %.5g m/s, abrasive volume fraction %.4g",
                             jet.abrasive_mass_flow * 1e3, jet.loading_ratio, jet.mixture_velocity, jet.abrasive_volume_fraction));
  }
  if (c.form() == cases::CuttingConditions::INLET) {
    JetInlet inlet;
    inlet.centre = vec(c.nozzle_exit());
    inlet.direction = direction;
    inlet.speed = jet.mixture_velocity;
    inlet.spacing = c.spacing();
    inlet.water_mass_flow = jet.water_mass_flow;
    inlet.abrasive_mass_flow = jet.abrasive_mass_flow;
    inlet.diameter = std::max(jet.equivalent_column_diameter, c.spacing());
    inlet.traverse_velocity = traverse;
    k.inlets.push_back(inlet);
    if (report)
      report->push_back(format("cutting: inlet of the full-density diameter %.4g mm carries the physical mass flows exactly",
                               inlet.diameter * 1e3));
    return;
  }
  JetColumn column;
  column.tip = vec(c.nozzle_exit());
  column.direction = direction;
  column.diameter = in.mixing_tube_diameter;
  column.length = c.column_length();
  column.speed = jet.mixture_velocity;
  column.spacing = c.spacing();
  column.abrasive_volume_fraction = jet.abrasive_volume_fraction;
  column.traverse_velocity = traverse;
  k.jets.push_back(column);
  if (report)
    report->push_back(format("cutting: column %.4g mm x %.4g mm at full density carries %.5g g/s water, %.5g g/s abrasive: "
                             "%.3g times the physical flows",
                             column.diameter * 1e3, column.length * 1e3, jet.mixing_tube_column_water_mass_flow * 1e3,
                             jet.mixing_tube_column_abrasive_mass_flow * 1e3, jet.mixing_tube_column_excess));
}

}  // namespace

Config config_from_case(const cases::SphCase& c, std::vector<std::string>* report) {
  Config k;
  k.materials = {water_from_case(c.water())};
  if (c.has_abrasive()) k.materials.push_back(abrasive_from_case(c.abrasive()));
  k.numerics = numerics_from_case(c.numerics());
  for (const auto& j : c.jet()) {
    JetColumn col;
    col.tip = vec(j.tip());
    col.direction = vec(j.direction()).normalized();
    col.diameter = j.diameter();
    col.length = j.length();
    col.speed = j.speed();
    col.spacing = j.spacing();
    col.abrasive_volume_fraction = j.abrasive_volume_fraction();
    col.traverse_velocity = vec(j.traverse_velocity());
    k.jets.push_back(col);
  }
  for (const auto& b : c.block()) {
    FluidBlock block;
    block.lo = vec(b.region().lo());
    block.hi = vec(b.region().hi());
    block.spacing = b.spacing();
    block.velocity = vec(b.velocity());
    k.blocks.push_back(block);
  }
  for (const auto& w : c.wall()) k.walls.push_back(Wall{vec(w.origin()), vec(w.edge_u()), vec(w.edge_v()), w.spacing(), w.no_slip()});
  for (const auto& i : c.inlet()) {
    JetInlet inlet;
    inlet.centre = vec(i.centre());
    inlet.direction = vec(i.direction()).normalized();
    inlet.speed = i.speed();
    inlet.spacing = i.spacing();
    inlet.water_mass_flow = i.water_mass_flow();
    inlet.abrasive_mass_flow = i.abrasive_mass_flow();
    inlet.diameter = i.has_diameter() ? i.diameter()
                                      : std::max(i.spacing(), full_density_diameter(k, inlet.water_mass_flow, inlet.abrasive_mass_flow, inlet.speed));
    inlet.traverse_velocity = vec(i.traverse_velocity());
    if (i.has_stop_time()) inlet.stop_time = i.stop_time();
    k.inlets.push_back(inlet);
  }
  if (c.has_cutting()) add_cutting_jet(c.cutting(), k, report);
  if (c.has_region_of_interest()) {
    k.region.enabled = true;
    k.region.lo = vec(c.region_of_interest().lo());
    k.region.hi = vec(c.region_of_interest().hi());
  }
  k.gravity = vec(c.gravity());
  k.gravity_ramp_time = c.gravity_ramp_time();
  k.seed = c.seed();
  return k;
}

}  // namespace awj::sph
