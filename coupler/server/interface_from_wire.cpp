#include "coupler/server/interface_from_wire.hpp"

#include <algorithm>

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
  out.id.assign(s.id().begin(), s.id().end());
  if (s.solid_size() > 0) check_size(s.solid_size(), n, "particles.solid", "none or 1 per id");
  out.solid.assign(s.solid().begin(), s.solid().end());
}

void SurfaceFromWire::update(const wire::SurfaceState& s, SurfaceInterface& out) {
  const std::size_t n = s.node_id_size();
  check_size(s.position_size(), 3 * n, "surface.position", "3 per node_id");
  check_size(s.velocity_size(), 3 * n, "surface.velocity", "3 per node_id");
  check_size(s.mass_size(), n, "surface.mass", "1 per node_id");
  split3(s.position(), out.x, out.y, out.z);
  split3(s.velocity(), out.vx, out.vy, out.vz);
  out.mass.assign(s.mass().begin(), s.mass().end());

  if (!have_revision_ || s.face_revision() != revision_) {
    if (s.face_node_size() == 0) {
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
  // Local index of each node id of this State: a dense table while the ids
  // are small (the usual case: the solver's node numbers), a hash map otherwise.
  long long max_id = -1;
  for (long long id : s.node_id()) {
    if (id < 0) throw ProtocolViolation("surface.node_id " + std::to_string(id) + " is negative");
    max_id = std::max(max_id, id);
  }
  const bool dense = max_id < static_cast<long long>(16 * (n + face_node_ids_.size()) + 1024);
  if (dense) {
    dense_.assign(static_cast<std::size_t>(max_id + 1), -1);
    for (std::size_t i = 0; i < n; ++i) dense_[s.node_id(i)] = static_cast<int>(i);
  } else {
    local_.clear();
    local_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) local_.emplace(s.node_id(i), static_cast<int>(i));
  }
  dense_ids_ = dense;
  max_id_ = max_id;
  auto local = [&](long long id) { return local_index(id); };
  // Faces with a node outside this State's region are out of reach this window.
  out.faces.clear();
  out.face_revision = revision_;
  for (std::size_t f = 0; 4 * f < face_node_ids_.size(); ++f) {
    std::array<int, 4> q;
    bool whole = true;
    for (int a = 0; a < 4 && whole; ++a) whole = (q[a] = local(face_node_ids_[4 * f + a])) >= 0;
    if (!whole) continue;
    out.faces.push_back(q);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int a : q) {
      const double x[3] = {out.x[a], out.y[a], out.z[a]};
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], x[d]), hi[d] = std::max(hi[d], x[d]);
    }
    max_face_extent_ = std::max({max_face_extent_, hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  }
}

int SurfaceFromWire::local_index(long long id) const {
  if (dense_ids_) return id <= max_id_ && id >= 0 ? dense_[static_cast<std::size_t>(id)] : -1;
  auto it = local_.find(id);
  return it == local_.end() ? -1 : it->second;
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
