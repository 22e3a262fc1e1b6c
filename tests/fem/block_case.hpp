#pragma once
// The case text the fem case-reader tests share.
#include <string>

namespace awj::fem::test {

// A 4 x 4 x 2 block of 0.25 mm cells, 1 x 1 x 0.5 mm, top face z = 0, with
// `extra` inside its fem section (from line 4 of the text on).
inline std::string block_case(const std::string& extra) {
  return "end_time: 1e-6\nfem {\n  mesh { x { min: 0 max: 1e-3 cells: 4 } y { min: 0 max: 1e-3 cells: 4 } "
         "z { min: -0.5e-3 max: 0 cells: 2 } }\n  " +
         extra + "\n}\n";
}

}  // namespace awj::fem::test
