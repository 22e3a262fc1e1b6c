// Surface support at the coupler (docs/protocol.md, "Surface support"): the
// tangent planes sent to the particles participant with each Advance, and
// the reactions of the impulses it reports, given to the surface nodes of
// each plane's patch over the next window.
#include <cmath>
#include <string>

#include "coupler/server/coupling_server.hpp"

namespace awj::coupler {

void CouplingServer::apply_support_reactions(const Peer* sph, double window) {
  const std::size_t nodes = surface_.node_count();
  for (auto* f : {&support_fx_, &support_fy_, &support_fz_}) f->assign(nodes, 0.0);
  for (double& f : support_force_) f = 0.0;
  const std::size_t entries = support_first_.size() - 1;
  if (!sph || entries == 0) return;
  const auto& impulse = sph->state.particles().support_impulse();
  if (impulse.size() != 3 * static_cast<int>(entries)) {
    abort_run("a participant broke protocol v1: particles.support_impulse has " + std::to_string(impulse.size()) +
              " values for " + std::to_string(entries) + " support planes; expected 3 per plane");
  }
  // The surface takes -J over the plane's patch, f_n = -w_n J / window
  // (surface_support.hpp), so the momentum the planes gave the particles is
  // taken from the surface.
  for (std::size_t e = 0; e < entries; ++e) {
    const double j[3] = {impulse[3 * e], impulse[3 * e + 1], impulse[3 * e + 2]};
    if (!std::isfinite(j[0]) || !std::isfinite(j[1]) || !std::isfinite(j[2]))
      abort_run("the particles participant reported a support impulse that is not finite (plane " +
                std::to_string(e) + ")");
    for (std::uint32_t k = support_first_[e]; k < support_first_[e + 1]; ++k) {
      const int node = surface_from_wire_.local_index(support_node_id_[k]);
      const double w = support_share_[k] / window;
      if (node < 0) {
        support_impulse_lost_ += std::abs(support_share_[k]) * std::sqrt(j[0] * j[0] + j[1] * j[1] + j[2] * j[2]);
        continue;
      }
      support_fx_[node] -= w * j[0];
      support_fy_[node] -= w * j[1];
      support_fz_[node] -= w * j[2];
      support_force_[0] -= w * j[0];
      support_force_[1] -= w * j[1];
      support_force_[2] -= w * j[2];
    }
  }
}

void CouplingServer::send_support_planes(const Peer* sph, const Peer* fem, wire::Advance& to_sph) {
  support_first_.assign(1, 0);
  support_node_id_.clear();
  support_share_.clear();
  const double reach = sph ? sph->state.particles().support_reach() : 0.0;
  if (!support_enabled_ || !fem || !(reach > 0.0)) return;
  const double patch = contact_params_.spread_reaction ? SurfaceSupport::patch_radius(reach) : 0.0;
  const SupportPlanes& planes = support_.find(particles_, surface_, reach, patch);
  const auto& ids = fem->state.surface().node_id();
  const int n = static_cast<int>(planes.size());
  to_sph.mutable_support_particle()->Reserve(n);
  for (auto* v : {to_sph.mutable_support_point(), to_sph.mutable_support_normal(), to_sph.mutable_support_velocity()})
    v->Reserve(3 * n);
  for (std::size_t e = 0; e < planes.size(); ++e) {
    to_sph.add_support_particle(planes.particle[e]);
    for (double v : {planes.px[e], planes.py[e], planes.pz[e]}) to_sph.add_support_point(v);
    for (double v : {planes.nx[e], planes.ny[e], planes.nz[e]}) to_sph.add_support_normal(v);
    for (double v : {planes.vx[e], planes.vy[e], planes.vz[e]}) to_sph.add_support_velocity(v);
    for (std::uint32_t k = planes.first[e]; k < planes.first[e + 1]; ++k) {
      support_node_id_.push_back(ids[planes.node[k]]);
      support_share_.push_back(planes.share[k]);
    }
    support_first_.push_back(static_cast<std::uint32_t>(support_node_id_.size()));
  }
}

}  // namespace awj::coupler
