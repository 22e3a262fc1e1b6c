#pragma once
// Nodes-to-surface penalty contact (LS-DYNA CONTACT_NODES_TO_SURFACE style;
// Hallquist, Goudreau & Benson 1985, CMAME 51:107): SPH particles are the
// slave nodes, the target's exterior quads the master segments.

#include <cstdint>
#include <vector>

#include "coupler/contact/contact_result.hpp"
#include "coupler/contact/face_hash.hpp"
#include "coupler/contact/interface_data.hpp"

namespace awj::coupler {

class PenaltyContact {
 public:
  // Contact forces to be held constant over a coupling window of length
  // `window` (s); the penalty stiffness is k = s m* / window^2. They are
  // evaluated where both sides will be at mid-window, x + v window / 2: a
  // force held over the window then does the work of the spring's midpoint
  // rule, which is exact for a linear spring, instead of lagging half a window
  // behind the motion and feeding energy into every bounce. The returned
  // reference stays valid until the next call; buffers are reused between
  // windows. Throws std::invalid_argument on bad input.
  const ContactResult& compute(const ParticleInterface& particles, const SurfaceInterface& surface,
                               const ContactParameters& parameters, double window);

  // Largest window for which a spring of fixed stiffness k on mass m* stays
  // stable under central differences: dt_crit = 2/omega = 2 sqrt(m*/k)
  // (LS-DYNA Theory Manual, time step control).
  static double stability_limit(double effective_mass, double stiffness);

  const ContactResult& result() const { return result_; }

 private:
  void resize_buffers(std::size_t particle_count, std::size_t node_count);
  void find_and_resolve_contacts(const ParticleInterface& particles, const SurfaceInterface& surface,
                                 const ContactParameters& parameters, double window);
  void carry_penetrations(const ParticleInterface& particles);
  void scatter_reactions(const SurfaceInterface& surface);

  FaceHash hash_;
  // Both sides moved to mid-window; buffers reused from window to window.
  ParticleInterface predicted_particles_;
  SurfaceInterface predicted_surface_;
  // Penetration a particle (by id) had at the last window, and the part of
  // it that is ignored: a penetration that appears faster than the particle
  // approaches the surface (a face exposed by erosion under it, a particle
  // arriving already inside) is not pushed back, like LS-DYNA's IGNORE
  // option for initial penetrations; only what it penetrates further is.
  struct Carried {
    std::int64_t id;
    double penetration, ignored;
  };
  std::vector<Carried> carried_, carried_next_;  // sorted by id
  std::vector<double> penetration_, ignored_;     // per particle of this window
  ContactResult result_;
  // Per particle, written by the parallel pass and summed by the serial one.
  std::vector<double> normal_force_;
  std::vector<double> energy_;
};

}  // namespace awj::coupler
