#pragma once
// OpenMP loops whose work per particle is a few operations run serially
// below this many particles: waking a sleeping thread (OMP_WAIT_POLICY=
// PASSIVE, as run_coupled.sh sets it, so that idle threads leave the cores
// to the other processes) costs more than such a loop over a few thousand
// particles, and on a shared core the woken thread may wait for it. The
// pair loops stay parallel at any size (docs/performance.md, "SPH rate
// loop").

namespace awj::sph {
inline constexpr long kMinParallelParticles = 8192;
}  // namespace awj::sph
