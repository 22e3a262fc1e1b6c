#pragma once
// OpenMP loops over fewer items than this run serially: for small meshes the
// fork/join cost exceeds the work (and hurts badly on a loaded machine).

namespace awj::fem {
inline constexpr int kMinParallelLoop = 2048;
}  // namespace awj::fem
