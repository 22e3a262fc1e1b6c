#pragma once
// Nodes-to-surface penalty contact (LS-DYNA CONTACT_NODES_TO_SURFACE style;
// Hallquist, Goudreau & Benson 1985, CMAME 51:107): SPH particles are the
// slave nodes, the target's exterior quads the master segments.

#include <cstdint>
#include <optional>
#include <vector>

#include "coupler/contact/contact_result.hpp"
#include "coupler/contact/face_hash.hpp"
#include "coupler/contact/interface_data.hpp"
#include "coupler/contact/reaction_patch.hpp"

namespace awj::coupler {

// The window limits of the particles that may touch the surface in the next
// window (WindowInputs): approach, min r_i/(|v_i| + v_surface), the time to
// close one contact radius; stiffness, min sqrt(mu_i/m_i) r_i/(|v_i| +
// v_surface), for which the stop stiffness m_i v^2/r_i^2 a particle gets on
// arrival keeps k dt^2/mu <= 1 on the lightest node (mu_i the reduced mass of
// the particle and that node). 0: no particle moves.
struct ArrivalTimes {
  double approach = 0.0, stiffness = 0.0;
};
ArrivalTimes arrival_times(const ParticleInterface& particles, double lightest_node_mass, double surface_speed);

class PenaltyContact {
 public:
  // Contact forces to be held constant over a coupling window of length
  // `window` (s); the penalty stiffness of a new contact is the larger of
  // s m* / reference^2 and the stiffness that stops the particle within its
  // radius, and stays with the contact while it lasts. `reference` (0: the
  // window) is the window before the contact's own limits shortened it
  // (WindowChoice::reference): a stiffness that followed the windows it
  // shortens would shorten them further, without end. The forces are
  // evaluated where both sides will be at mid-window, x + v window / 2: a
  // force held over the window then does the work of the spring's midpoint
  // rule, which is exact for a linear spring, instead of lagging half a window
  // behind the motion and feeding energy into every bounce. The returned
  // reference stays valid until the next call; buffers are reused between
  // windows. Throws std::invalid_argument on bad input.
  const ContactResult& compute(const ParticleInterface& particles, const SurfaceInterface& surface,
                               const ContactParameters& parameters, double window, double reference = 0.0);

  const ContactResult& result() const { return result_; }

  /// Checkpoint and restart (protocol/output/checkpoint_archive.hpp): what a
  /// window carries to the next, the contacts' penetrations and stiffnesses
  /// and the face revision they were measured against. The rest is rebuilt
  /// by every compute().
  template <class Visitor>
  void visit_state(Visitor& v) {
    std::vector<std::int64_t> id;
    std::vector<double> penetration, ignored, stiffness;
    if constexpr (Visitor::saving) {
      for (const Carried& c : carried_) {
        id.push_back(c.id);
        penetration.push_back(c.penetration);
        ignored.push_back(c.ignored);
        stiffness.push_back(c.stiffness);
      }
    }
    v.array("carried_id", id);
    v.array("carried_penetration", penetration);
    v.array("carried_ignored", ignored);
    v.array("carried_stiffness", stiffness);
    bool has_revision = last_revision_.has_value();
    std::uint64_t revision = last_revision_.value_or(0);
    v.scalar("has_last_revision", has_revision);
    v.scalar("last_revision", revision);
    if constexpr (!Visitor::saving) {
      carried_.resize(id.size());
      for (std::size_t i = 0; i < id.size(); ++i) carried_[i] = {id[i], penetration[i], ignored[i], stiffness[i]};
      last_revision_ = has_revision ? std::optional<std::uint64_t>(revision) : std::nullopt;
    }
  }

 private:
  void resize_buffers(std::size_t particle_count, std::size_t node_count);
  void find_and_resolve_contacts(const ParticleInterface& particles, const SurfaceInterface& surface,
                                 const ContactParameters& parameters, double window, double reference);
  void carry_penetrations(const ParticleInterface& particles);
  void scatter_reactions(const ParticleInterface& particles, const SurfaceInterface& surface,
                         const ContactParameters& parameters);
  // With solid_particle_mass: particle i's window bound, stiffness_time_[i],
  // from the mobility of the patch its reaction was just spread over
  // (patch_.nodes(), patch_.shares()) instead of its face's.
  void bound_by_patch(std::size_t i, double particle_mass, const SurfaceInterface& surface, double zeta);
  void count_particles_behind(const ParticleInterface& particles);

  FaceHash hash_;
  // The faces within a patch's radius of a point, for the reactions spread
  // wider than the contact radius (reaction_patch.hpp): a fluid particle's
  // over fluid_patch_radius, any other over reaction_radius_scale r.
  FaceHash fluid_patch_hash_, scaled_patch_hash_;
  // Both sides moved to mid-window; buffers reused from window to window.
  ParticleInterface predicted_particles_;
  SurfaceInterface predicted_surface_;
  // Penetration a particle (by id) had at the last window, and the part of
  // it that is ignored: a penetration that appears faster than the particle
  // approaches the surface (a face exposed by erosion under it, a particle
  // arriving already inside) is not pushed back, like LS-DYNA's IGNORE
  // option for initial penetrations; only what it penetrates further is.
  // The stiffness a contact was given is carried with it too.
  struct Carried {
    std::int64_t id;
    double penetration, ignored, stiffness;
  };
  std::vector<Carried> carried_, carried_next_;  // sorted by id
  // The face revision of the last window: a penetration can appear without
  // the particle's approach only when it changes (erosion exposed a face) or
  // for a particle new to the contact. Within a revision a jump is real: a
  // particle in a crease, switching between the faces it touches, or moved
  // by particle shifting, and ignoring each jump let it sink through the
  // crater's floor unresisted.
  std::optional<std::uint64_t> last_revision_;
  bool surface_changed_ = true;
  std::vector<double> penetration_, ignored_, stiffness_;  // per particle of this window
  std::vector<double> stiffness_time_;  // sqrt(mu/k) of its spring, 0: none
  std::vector<double> tangent_;         // its spring's tangent stiffness this window (N/m), 0: none
  std::vector<double> closing_time_;    // half the time to close the gap left to it (s), 0: not closing
  std::vector<double> behind_depth_;    // > r: the centre is this far behind a face
  // The contact point and normal of each active pair, for the reaction patch.
  std::vector<double> point_x_, point_y_, point_z_, normal_x_, normal_y_, normal_z_;
  ReactionPatch patch_;
  std::vector<int> behind_face_;        // that face, -1: none
  ContactResult result_;
  // Per particle, written by the parallel pass and summed by the serial one.
  std::vector<double> normal_force_;
  std::vector<double> energy_;
};

}  // namespace awj::coupler
