#pragma once
// Reading a case file (Protobuf text format against protocol/case.proto):
// parse, check every value against its allowed range, fill in defaults.
#include <string>

#include "protocol/case.pb.h"
#include "protocol/case_error.hpp"

namespace awj::protocol {

/// Reads, checks and completes the case in `path`. Throws CaseError with a
/// message that names file:line, field, value and what is allowed.
cases::Case load_case(const std::string& path);

/// The same for text already in memory; `name` stands for the file in messages.
cases::Case parse_case(const std::string& text, const std::string& name);

/// Puts the text of the FEM part's Gmsh file into gmsh.content, so that the
/// case travels with its mesh (the coupler does it for the Welcome: nothing
/// is read by path on a participant's machine). Nothing without a gmsh
/// mesh or with content already there. Throws CaseError naming the file when
/// it can no longer be read as the checker read it.
void embed_mesh_file(cases::FemCase& fem);

/// Which participants a case needs.
inline bool needs_particles(const cases::Case& c) { return c.has_sph(); }
inline bool needs_surface(const cases::Case& c) { return c.has_fem(); }
inline bool is_coupled(const cases::Case& c) { return c.has_sph() && c.has_fem(); }

}  // namespace awj::protocol
