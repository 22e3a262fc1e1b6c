#pragma once
// Small builders shared by the contact tests: grid surfaces and particles.

#include <random>

#include <Eigen/Core>

#include "coupler/contact/interface_data.hpp"

namespace awj::coupler::testing {

// An nx-by-ny grid of square faces of side `spacing` in the plane z = 0
// (outward normal +z), each node displaced in z by up to +-warp, with node
// mass `node_mass` and node velocities up to +-speed per component.
inline SurfaceInterface make_grid_surface(int nx, int ny, double spacing, double warp, double node_mass,
                                          double speed, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  SurfaceInterface s;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      s.x.push_back(i * spacing);
      s.y.push_back(j * spacing);
      s.z.push_back(warp * unit(rng));
      s.vx.push_back(speed * unit(rng));
      s.vy.push_back(speed * unit(rng));
      s.vz.push_back(speed * unit(rng));
      s.mass.push_back(node_mass);
    }
  const auto node = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s.faces.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  return s;
}

// A surface node at rest at x.
inline void add_node(SurfaceInterface& s, const Eigen::Vector3d& x, double mass) {
  s.x.push_back(x.x());
  s.y.push_back(x.y());
  s.z.push_back(x.z());
  s.vx.push_back(0.0);
  s.vy.push_back(0.0);
  s.vz.push_back(0.0);
  s.mass.push_back(mass);
}

inline void add_particle(ParticleInterface& p, const Eigen::Vector3d& x, const Eigen::Vector3d& v, double mass,
                         double radius) {
  p.x.push_back(x.x());
  p.y.push_back(x.y());
  p.z.push_back(x.z());
  p.vx.push_back(v.x());
  p.vy.push_back(v.y());
  p.vz.push_back(v.z());
  p.mass.push_back(mass);
  p.radius.push_back(radius);
}

// `count` particles of the given radius spread uniformly over the grid's
// footprint, centres between z = -radius and z = 2 radius (half of them in
// contact), velocities up to +-speed per component.
inline ParticleInterface make_particles_over_grid(int count, double length_x, double length_y, double radius,
                                                  double mass, double speed, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ParticleInterface p;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d x(length_x * unit(rng), length_y * unit(rng), radius * (3.0 * unit(rng) - 1.0));
    const Eigen::Vector3d v = speed * (2.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).array() - 1.0).matrix();
    add_particle(p, x, v, mass, radius);
  }
  return p;
}

}  // namespace awj::coupler::testing
