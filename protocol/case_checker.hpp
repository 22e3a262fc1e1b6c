#pragma once
// What the case checks share (case_checks*.cpp): an allowed interval for a
// number (Range), one message of the case with where it stands in the file
// (Scope), and the Checker that reads, checks and completes fields through
// Protobuf reflection and refuses with file:line, field, value and what is
// allowed. Not part of the reader's interface (protocol/case_file.hpp).
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include <google/protobuf/message.h>
#include <google/protobuf/text_format.h>

#include "protocol/case.pb.h"

namespace awj::protocol {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// An allowed interval for a number, with its unit, as the user reads it:
/// the field's domain (lo, hi: a density > 0) and, within it, the physical
/// range no scene needs to leave (phys_lo, phys_hi: from liquid hydrogen to
/// osmium), with why (protocol/case_limits.hpp).
struct Range {
  double lo = -kInf;
  bool lo_open = false;
  double hi = kInf;
  bool hi_open = false;
  const char* unit = "";
  double phys_lo = -kInf, phys_hi = kInf;
  const char* why = "";

  /// This range, narrowed to [lo, hi] for the reason `why`.
  Range physical(double lo, double hi, const char* why) const;
  bool contains(double v) const;
  std::string describe() const;
};

inline Range positive(const char* unit) { return {0, true, kInf, false, unit}; }
inline Range non_negative(const char* unit) { return {0, false, kInf, false, unit}; }
inline Range any(const char* unit) { return {-kInf, false, kInf, false, unit}; }
inline Range between(double lo, double hi, const char* unit = "") { return {lo, false, hi, false, unit}; }

/// A number as messages show it (10 significant digits).
std::string show(double v);
std::string show(const std::array<double, 3>& v);

/// One message of the case, where it stands in the file, and its dotted name.
struct Scope {
  google::protobuf::Message* msg;
  const google::protobuf::TextFormat::ParseInfoTree* tree;  // null when the message was not written in the file
  std::string path;
  int line;  // 1-based line where the message starts (1 for the top level)
};

class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(int line, const std::string& field, const std::string& value,
                         const std::string& problem) const;

  const google::protobuf::FieldDescriptor* field(const Scope& s, const char* name) const;
  std::string dotted(const Scope& s, const char* name, int index = -1) const;
  int line_of(const Scope& s, const char* name, int index = -1) const;
  bool has(const Scope& s, const char* name) const;
  int count(const Scope& s, const char* name) const;

  /// A nested message; when `required` and absent, refuses with `hint`.
  Scope child(const Scope& s, const char* name, bool required, const char* hint = "") const;
  Scope element(const Scope& s, const char* name, int index) const;

  /// A number: required when `fallback` is empty, else the fallback is filled in.
  double number(const Scope& s, const char* name, const Range& r,
                std::optional<double> fallback = std::nullopt) const;
  void set(const Scope& s, const google::protobuf::FieldDescriptor* fd, double v) const;

  /// The same for a number that may also be exactly 0 (which means "off" or
  /// "the default" for the field); any other value must lie in `r`.
  double zero_or_number(const Scope& s, const char* name, const Range& r, double fallback) const;

  /// A 3-vector whose components lie in `component`; every component must be
  /// given when the vector is; absent and not required, it is filled with 0.
  void vec3(const Scope& s, const char* name, bool required, const Range& component, bool nonzero = false) const;

  /// The line and the value (as messages show it) of the field at a dotted
  /// path from `top` ("sph.jet[0].spacing"); the nearest enclosing message's
  /// line where the field is not in the file.
  std::pair<int, std::string> locate(const Scope& top, const std::string& path) const;

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// A Box field `name` of s: both corners required, and hi > lo on every axis
/// (hi >= lo where a flat box, a plane, is allowed).
struct Corners {
  double lo[3], hi[3];
};
Corners check_region(const Checker& k, const Scope& s, const char* name, const char* hint, bool flat_allowed);
// The same for a Box scope itself (an element of a repeated Box field).
Corners check_box_corners(const Checker& k, const Scope& box, bool flat_allowed);
void check_box(const Checker& k, const Scope& s, const char* name);

/// A direction field of s: given (every component, not all zero) or, absent,
/// filled with `fallback`. Returns it scaled so that its largest component
/// is +-1 (so that its norm cannot overflow).
std::array<double, 3> direction(const Checker& k, const Scope& s, const char* name, std::array<double, 3> fallback);
/// A direction field of s, required when `fallback` is empty, completed to
/// the unit vector: (1e-300, 0, 0) would otherwise underflow to a zero norm
/// in the solver and give no direction at all.
std::array<double, 3> unit_direction(const Checker& k, const Scope& s, const char* name,
                                     std::optional<std::array<double, 3>> fallback = std::nullopt);

/// The ranges most fields share (protocol/case_limits.hpp says why).
Range length_range();      // [kMinLength, kMaxLength] m: spacings, diameters, extents
Range position_range();    // [-kMaxLength, kMaxLength] m: every coordinate
Range velocity_range();    // [-kMaxSpeed, kMaxSpeed] m/s: every velocity component
Range density_range();     // [kMinDensity, kMaxDensity] kg/m^3
Range sound_speed_range(); // [kMinSoundSpeed, kMaxSoundSpeed] m/s
Range step_fraction();     // [kMinStepFraction, 1]

/// Whether `s` is well-formed UTF-8 (RFC 3629: no overlong forms, no
/// surrogates, nothing above U+10FFFF).
bool is_utf8(const std::string& s);

/// Every string field of the case, wherever it stands, is valid UTF-8: the
/// wire messages (proto3) that carry the title and the parts refuse anything
/// else, and a solver would abort on the Welcome.
void check_strings_are_utf8(const Checker& k, const Scope& top);
/// Every number of the completed case is finite (a last net under the field
/// checks, which refuse NaN and infinities with their ranges).
void check_numbers_are_finite(const Checker& k, const Scope& top);

/// The smallest cell of a box mesh's axis: graded cells grow linearly with
/// the distance from the focus from s to size_ratio s (fem_solver/box_mesher.cpp),
/// about (1 + size_ratio) s / 2 on average, so s = 2 (max - min) / (cells (1 + size_ratio)).
double smallest_graded_cell(const cases::Axis& a);

/// What the completed case needs against what a run may take and this
/// machine has (case_checks_estimate.cpp, protocol/case_estimate.hpp).
void check_estimate(const Checker& k, const Scope& top);

/// The parts of a case (case_checks_coupling.cpp, case_checks_sph.cpp,
/// case_checks_fem.cpp).
void check_coupling(const Checker& k, const Scope& coupling);
void check_sph(const Checker& k, const Scope& sph);
void check_fem(const Checker& k, const Scope& fem);

}  // namespace awj::protocol
