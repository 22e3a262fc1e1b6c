#pragma once
// Surface support (docs/protocol.md, "Surface support"): the tangent plane of
// the target's surface at the nearest surface point of each particle within
// the particles participant's kernel reach. The participant mirrors its fluid
// across that plane, so that a particle next to the target has a full kernel
// (its pressure is held and its continuity sum is complete, as at a rigid
// wall of dummy particles), and reports the impulse each plane gave its
// particle; the coupler gives the surface the opposite impulse over the next
// window (coupler/server/coupling_support.cpp), spread over the surface
// nodes within half the reach of the plane's point (reaction_patch.hpp).
//
// Why spread: the fluid's pressure on the surface is resolved at the kernel's
// scale, not at the particle's centre. A plane's impulse given to the four
// nodes of one face is a point load; on a target refined below the particle
// spacing (0.03 mm faces under a 0.1275 mm water lattice) each particle
// pressed its face's corners into the solid, and the coarse AWJM case then
// drilled one column of eroded elements under each particle of the lattice.
// Spread with weights 1 - d^2 / R^2 over R = reach / 2 (about h), the
// patches of a square lattice of spacing s overlap (R about 2 s for
// h = 1.6 s) and their sum is uniform to within a few per cent.

#include <cstdint>
#include <vector>

#include "coupler/contact/face_hash.hpp"
#include "coupler/contact/interface_data.hpp"
#include "coupler/contact/reaction_patch.hpp"

namespace awj::coupler {

/// One entry per supported particle, structure of arrays.
struct SupportPlanes {
  std::vector<std::uint32_t> particle;  ///< index in the ParticleInterface
  std::vector<double> px, py, pz;       ///< nearest surface point (m)
  std::vector<double> nx, ny, nz;       ///< unit normal out of the solid
  std::vector<double> vx, vy, vz;       ///< the surface's velocity at the point (m/s)
  /// The surface nodes that take plane e's reaction, node[k] for k in
  /// [first[e], first[e + 1]), with shares share[k] that sum to 1: the patch
  /// of radius reach / 2 at the point, or the face's shape functions at the
  /// point where the face is not smaller than the patch (reaction_patch.hpp).
  std::vector<std::uint32_t> first{0};
  std::vector<int> node;
  std::vector<double> share;
  std::size_t size() const { return particle.size(); }
  void clear();
};

class SurfaceSupport {
 public:
  /// The planes of the particles whose centre is outside the solid, within
  /// `reach` of the surface and nearest to a point inside a face, not on its
  /// rim (the nearest-face rules of nearest_face.hpp, with the reach as
  /// radius). Each plane's reaction is spread over `patch_radius`, at most
  /// reach / 2 (0: the shape functions of its face at the point). Buffers
  /// are reused.
  const SupportPlanes& find(const ParticleInterface& particles, const SurfaceInterface& surface, double reach,
                            double patch_radius);

  /// The radius of the patch a plane's reaction is spread over when the
  /// contact spreads its reactions: reach / 2.
  static double patch_radius(double reach) { return 0.5 * reach; }

 private:
  FaceHash hash_;
  ReactionPatch patch_;
  SupportPlanes planes_;
  std::vector<int> face_;  // per particle: the selected face, or -1
  std::vector<double> xi_, eta_, point_, normal_;
};

}  // namespace awj::coupler
