#pragma once
// Particle state as a structure of arrays: one contiguous vector per field.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace awj::sph {

/// SPH particle state. All vectors always have size() entries.
/// a* is the internal (SPH) acceleration only; gravity and the coupling
/// force f*_ext [N] are added when the velocity is kicked.
struct Particles {
  std::vector<std::int64_t> id;
  std::vector<double> x, y, z;           ///< position [m]
  std::vector<double> vx, vy, vz;        ///< velocity [m/s]
  std::vector<double> ax, ay, az;        ///< internal SPH acceleration [m/s^2]
  std::vector<double> fx_ext, fy_ext, fz_ext;  ///< external force set by the coupling [N]
  std::vector<double> rho, drho_dt;      ///< density [kg/m^3] and its rate
  std::vector<double> e, de_dt;          ///< specific internal energy [J/kg] and its rate
  std::vector<double> p, c;              ///< pressure [Pa], sound speed [m/s]
  std::vector<double> mass;              ///< [kg]
  std::vector<double> h;                 ///< smoothing length [m]
  std::vector<double> h0;                ///< initial smoothing length [m] (variable h, Eq. 8)
  std::vector<double> radius;            ///< contact radius [m]
  std::vector<std::uint8_t> material;    ///< index into Config::materials
  std::vector<std::int32_t> surface_plane;  ///< entry of the solver's SurfacePlanes acting on it, or -1

  std::size_t size() const { return id.size(); }

  /// Every field, for checkpoints (solver_state.hpp).
  template <class Visitor>
  void visit_state(Visitor& v);

  /// Keeps the particles whose keep[i] is nonzero, in order (every field).
  /// Returns the number removed. No allocation: compacts in place.
  std::size_t compact(const std::vector<std::uint8_t>& keep) {
    std::size_t out = 0;
    const std::size_t n = size();
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      if (out != i) {
        id[out] = id[i];
        material[out] = material[i];
        surface_plane[out] = surface_plane[i];
        for (std::vector<double>* field : double_fields()) (*field)[out] = (*field)[i];
      }
      ++out;
    }
    resize(out);
    return n - out;
  }

  /// Resizes every field; new entries are zero (surface_plane: -1).
  void resize(std::size_t n) {
    id.resize(n, 0);
    material.resize(n, 0);
    surface_plane.resize(n, -1);
    for (std::vector<double>* field : double_fields()) field->resize(n, 0.0);
  }

 private:
  std::array<std::vector<double>*, 22> double_fields() {
    return {&x, &y, &z, &vx, &vy, &vz, &ax, &ay, &az, &fx_ext, &fy_ext, &fz_ext,
            &rho, &drho_dt, &e, &de_dt, &p, &c, &mass, &h, &h0, &radius};
  }
};

}  // namespace awj::sph
