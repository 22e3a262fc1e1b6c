#include "coupler/contact/interface_data.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "coupler/contact/bilinear_quad.hpp"

namespace awj::coupler {
namespace {

[[noreturn]] void reject(const std::string& message) { throw std::invalid_argument(message); }

void require_size(const std::vector<double>& field, std::size_t expected, const char* structure,
                  const char* name) {
  if (field.size() != expected) {
    std::ostringstream m;
    m << structure << '.' << name << " has " << field.size() << " entries, expected " << expected
      << " (the size of " << structure << ".x)";
    reject(m.str());
  }
}

enum class Bound { kFinite, kPositive, kNonNegative };

void require_values(const std::vector<double>& field, Bound bound, const char* structure, const char* name) {
  for (std::size_t i = 0; i < field.size(); ++i) {
    const double v = field[i];
    const bool ok = std::isfinite(v) && (bound == Bound::kFinite || (bound == Bound::kPositive && v > 0.0) ||
                                         (bound == Bound::kNonNegative && v >= 0.0));
    if (!ok) {
      std::ostringstream m;
      m << structure << '.' << name << '[' << i << "] = " << v << " must be "
        << (bound == Bound::kFinite ? "finite" : bound == Bound::kPositive ? "positive and finite"
                                                                           : "non-negative and finite");
      reject(m.str());
    }
  }
}

void require_parameter(double value, bool ok, const char* name, const char* requirement) {
  if (!ok) {
    std::ostringstream m;
    m << name << " = " << value << " must be " << requirement;
    reject(m.str());
  }
}

}  // namespace

void validate(const ParticleInterface& p) {
  const std::size_t n = p.size();
  constexpr const char* s = "ParticleInterface";
  require_size(p.y, n, s, "y");
  require_size(p.z, n, s, "z");
  require_size(p.vx, n, s, "vx");
  require_size(p.vy, n, s, "vy");
  require_size(p.vz, n, s, "vz");
  require_size(p.mass, n, s, "mass");
  require_size(p.radius, n, s, "radius");
  require_values(p.x, Bound::kFinite, s, "x");
  require_values(p.y, Bound::kFinite, s, "y");
  require_values(p.z, Bound::kFinite, s, "z");
  require_values(p.vx, Bound::kFinite, s, "vx");
  require_values(p.vy, Bound::kFinite, s, "vy");
  require_values(p.vz, Bound::kFinite, s, "vz");
  require_values(p.mass, Bound::kPositive, s, "mass");
  require_values(p.radius, Bound::kNonNegative, s, "radius");
  if (!p.solid.empty() && p.solid.size() != n)
    throw std::invalid_argument(std::string(s) + ".solid has " + std::to_string(p.solid.size()) +
                                " entries, expected 0 or " + std::to_string(n) + " (one per particle)");
  if (!p.id.empty() && p.id.size() != n)
    throw std::invalid_argument(std::string(s) + ".id has " + std::to_string(p.id.size()) + " entries, expected 0 or " +
                                std::to_string(n) + " (one per particle)");
}

void validate(const SurfaceInterface& surface) {
  const std::size_t n = surface.node_count();
  constexpr const char* s = "SurfaceInterface";
  require_size(surface.y, n, s, "y");
  require_size(surface.z, n, s, "z");
  require_size(surface.vx, n, s, "vx");
  require_size(surface.vy, n, s, "vy");
  require_size(surface.vz, n, s, "vz");
  require_size(surface.mass, n, s, "mass");
  require_values(surface.x, Bound::kFinite, s, "x");
  require_values(surface.y, Bound::kFinite, s, "y");
  require_values(surface.z, Bound::kFinite, s, "z");
  require_values(surface.vx, Bound::kFinite, s, "vx");
  require_values(surface.vy, Bound::kFinite, s, "vy");
  require_values(surface.vz, Bound::kFinite, s, "vz");
  require_values(surface.mass, Bound::kPositive, s, "mass");

  for (std::size_t f = 0; f < surface.face_count(); ++f) {
    QuadCorners corners;
    for (int a = 0; a < 4; ++a) {
      const int node = surface.faces[f][a];
      if (node < 0 || static_cast<std::size_t>(node) >= n) {
        std::ostringstream m;
        m << "SurfaceInterface.faces[" << f << "][" << a << "] = " << node << " is not a node index (node count "
          << n << ')';
        reject(m.str());
      }
      corners[a] = {surface.x[node], surface.y[node], surface.z[node]};
    }
    // A face with no normal at its centre (collapsed or folded) cannot be a
    // master segment.
    if (bilinear_unit_normal(corners, 0.0, 0.0).isZero(0.0)) {
      std::ostringstream m;
      m << "SurfaceInterface.faces[" << f << "] has no normal at its centre (degenerate quad)";
      reject(m.str());
    }
  }
}

void validate(const ContactParameters& c) {
  require_parameter(c.penalty_scale, std::isfinite(c.penalty_scale) && c.penalty_scale > 0.0,
                    "ContactParameters.penalty_scale", "positive and finite");
  require_parameter(c.damping_ratio, std::isfinite(c.damping_ratio) && c.damping_ratio >= 0.0,
                    "ContactParameters.damping_ratio", "non-negative and finite");
  require_parameter(c.solid_damping_ratio, std::isfinite(c.solid_damping_ratio) && c.solid_damping_ratio >= 0.0,
                    "ContactParameters.solid_damping_ratio", "non-negative and finite");
  require_parameter(c.friction, std::isfinite(c.friction) && c.friction >= 0.0, "ContactParameters.friction",
                    "non-negative and finite");
  require_parameter(c.reaction_radius_scale, c.reaction_radius_scale >= 1.0 && c.reaction_radius_scale <= 2.0,
                    "ContactParameters.reaction_radius_scale", "in [1, 2]");
  require_parameter(c.fluid_patch_radius, std::isfinite(c.fluid_patch_radius) && c.fluid_patch_radius >= 0.0,
                    "ContactParameters.fluid_patch_radius", "non-negative and finite");
}

void validate_window(double window) {
  require_parameter(window, std::isfinite(window) && window > 0.0, "window", "positive and finite");
}

}  // namespace awj::coupler
