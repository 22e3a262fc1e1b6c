#include "coupler/server/interface_from_wire.hpp"

namespace awj::coupler {
namespace {

void check_size(std::size_t got, std::size_t n, const char* field, const char* per) {
  if (got != n) {
    throw ProtocolViolation(std::string("State.") + field + " has " + std::to_string(got) + " values; expected " +
                            std::to_string(n) + " (" + per + ")");
  }
}

template <class Repeated>
void split3(const Repeated& v, std::vector<double>& x, std::vector<double>& y, std::vector<double>& z) {
  const std::size_t n = v.size() / 3;
  x.resize(n);
  y.resize(n);
  z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = v[3 * i];
    y[i] = v[3 * i + 1];
    z[i] = v[3 * i + 2];
  }
}

}  // namespace

void particles_from_wire(const wire::ParticleState& s, ParticleInterface& out) {
  const std::size_t n = s.id_size();
  check_size(s.position_size(), 3 * n, "particles.position", "3 per id");
  check_size(s.velocity_size(), 3 * n, "particles.velocity", "3 per id");
  check_size(s.mass_size(), n, "particles.mass", "1 per id");
  check_size(s.radius_size(), n, "particles.radius", "1 per id");
  split3(s.position(), out.x, out.y, out.z);
  split3(s.velocity(), out.vx, out.vy, out.vz);
  out.mass.assign(s.mass().begin(), s.mass().end());
  out.radius.assign(s.radius().begin(), s.radius().end());
}

void SurfaceFromWire::update(const wire::SurfaceState& s, SurfaceInterface& out) {
  const std::size_t n = s.node_id_size();
  check_size(s.position_size(), 3 * n, "surface.position", "3 per node_id");
  check_size(s.velocity_size(), 3 * n, "surface.velocity", "3 per node_id");
  check_size(s.mass_size(), n, "surface.mass", "1 per node_id");
  split3(s.position(), out.x, out.y, out.z);
  split3(s.velocity(), out.vx, out.vy, out.vz);
  out.mass.assign(s.mass().begin(), s.mass().end());

  const bool new_revision = !have_revision_ || s.face_revision() != revision_;
  if (new_revision) {
    if (s.face_node_size() == 0 && n > 0) {
      throw ProtocolViolation("surface face_revision " + std::to_string(s.face_revision()) +
                              " is new but the State carries no face_node list");
    }
    if (s.face_node_size() % 4 != 0) {
      throw ProtocolViolation("surface.face_node has " + std::to_string(s.face_node_size()) +
                              " ids; expected 4 per quadrilateral");
    }
    face_node_ids_.assign(s.face_node().begin(), s.face_node().end());
    revision_ = s.face_revision();
    have_revision_ = true;
  }
  const bool same_nodes = node_ids_.size() == n && std::equal(node_ids_.begin(), node_ids_.end(), s.node_id().begin());
  if (new_revision || !same_nodes) {
    node_ids_.assign(s.node_id().begin(), s.node_id().end());
    local_.clear();
    local_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) local_.emplace(node_ids_[i], static_cast<int>(i));
    out.faces.resize(face_node_ids_.size() / 4);
    for (std::size_t f = 0; f < out.faces.size(); ++f) {
      for (int a = 0; a < 4; ++a) {
        auto it = local_.find(face_node_ids_[4 * f + a]);
        if (it == local_.end()) {
          throw ProtocolViolation("surface face " + std::to_string(f) + " names node id " +
                                  std::to_string(face_node_ids_[4 * f + a]) +
                                  " that the State does not send; send every node its faces use");
        }
        out.faces[f][a] = it->second;
      }
    }
  }
}

void forces_to_wire(const std::vector<double>& fx, const std::vector<double>& fy, const std::vector<double>& fz,
                    wire::Advance& out) {
  auto* f = out.mutable_force();
  f->Resize(static_cast<int>(3 * fx.size()), 0.0);
  for (std::size_t i = 0; i < fx.size(); ++i) {
    (*f)[3 * i] = fx[i];
    (*f)[3 * i + 1] = fy[i];
    (*f)[3 * i + 2] = fz[i];
  }
}

}  // namespace awj::coupler
