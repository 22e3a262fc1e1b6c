#include "protocol/case_checker.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/reflection.h>

#include "protocol/case_error.hpp"
#include "protocol/case_limits.hpp"

namespace awj::protocol {

namespace gp = google::protobuf;
using Tree = gp::TextFormat::ParseInfoTree;

Range Range::physical(double low, double high, const char* reason) const {
  Range r = *this;
  r.phys_lo = low, r.phys_hi = high, r.why = reason;
  return r;
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return v >= phys_lo && v <= phys_hi;
}

std::string Range::describe() const {
  std::ostringstream s;
  s.precision(6);
  const bool physical = phys_lo > -kInf || phys_hi < kInf;
  if (lo > -kInf && hi < kInf) {
    s << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  } else if (lo > -kInf) {
    s << "must be " << (lo_open ? "> " : ">= ") << lo;
  } else if (hi < kInf) {
    s << "must be " << (hi_open ? "< " : "<= ") << hi;
  } else if (physical) {
    s << "must be in [" << phys_lo << ", " << phys_hi << "]";
  } else {
    s << "must be a finite number";
  }
  if (*unit) s << " (" << unit << ")";
  const bool domain = lo > -kInf || hi < kInf;
  if (physical && domain) s << " and in [" << phys_lo << ", " << phys_hi << "]";
  if (physical && *why) s << ": " << why;
  return s.str();
}

std::string show(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string show(const std::array<double, 3>& v) {
  std::string s = "(";
  s += show(v[0]) + ", " + show(v[1]) + ", " + show(v[2]) + ")";
  return s;
}

void Checker::fail(int line, const std::string& field, const std::string& value, const std::string& problem) const {
  throw CaseError(format_case_error(file_, line, field, value, problem));
}

const gp::FieldDescriptor* Checker::field(const Scope& s, const char* name) const {
  const gp::FieldDescriptor* fd = s.msg->GetDescriptor()->FindFieldByName(name);
  assert(fd != nullptr && "case_checks names a field that case.proto lacks");
  return fd;
}

std::string Checker::dotted(const Scope& s, const char* name, int index) const {
  std::string p = s.path.empty() ? name : s.path + "." + name;
  if (index >= 0) {
    p += '[';
    p += std::to_string(index);
    p += ']';
  }
  return p;
}

int Checker::line_of(const Scope& s, const char* name, int index) const {
  if (s.tree == nullptr) return s.line;
  const gp::TextFormat::ParseLocation loc = s.tree->GetLocation(field(s, name), index);
  return loc.line >= 0 ? loc.line + 1 : s.line;
}

bool Checker::has(const Scope& s, const char* name) const {
  return s.msg->GetReflection()->HasField(*s.msg, field(s, name));
}

int Checker::count(const Scope& s, const char* name) const {
  return s.msg->GetReflection()->FieldSize(*s.msg, field(s, name));
}

Scope Checker::child(const Scope& s, const char* name, bool required, const char* hint) const {
  const gp::FieldDescriptor* fd = field(s, name);
  if (required && !has(s, name)) {
    fail(s.line, dotted(s, name), "", std::string("missing. ") + hint);
  }
  gp::Message* m = s.msg->GetReflection()->MutableMessage(s.msg, fd);
  const Tree* t = s.tree ? s.tree->GetTreeForNested(fd, -1) : nullptr;
  return {m, t, dotted(s, name), line_of(s, name)};
}

Scope Checker::element(const Scope& s, const char* name, int index) const {
  const gp::FieldDescriptor* fd = field(s, name);
  gp::Message* m = s.msg->GetReflection()->MutableRepeatedMessage(s.msg, fd, index);
  const Tree* t = s.tree ? s.tree->GetTreeForNested(fd, index) : nullptr;
  return {m, t, dotted(s, name, index), line_of(s, name, index)};
}

double Checker::number(const Scope& s, const char* name, const Range& r, std::optional<double> fallback) const {
  const gp::FieldDescriptor* fd = field(s, name);
  const gp::Reflection* refl = s.msg->GetReflection();
  if (!has(s, name)) {
    if (!fallback) fail(s.line, dotted(s, name), "", "missing; it " + r.describe() + ". Add '" + name + ": <value>'");
    set(s, fd, *fallback);
    return *fallback;
  }
  const double v = fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_INT32 ? refl->GetInt32(*s.msg, fd)
                                                                          : refl->GetDouble(*s.msg, fd);
  if (!r.contains(v)) fail(line_of(s, name), dotted(s, name), show(v), "out of range: it " + r.describe());
  return v;
}

void Checker::set(const Scope& s, const gp::FieldDescriptor* fd, double v) const {
  const gp::Reflection* refl = s.msg->GetReflection();
  if (fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_INT32) {
    refl->SetInt32(s.msg, fd, static_cast<int>(v));
  } else {
    refl->SetDouble(s.msg, fd, v);
  }
}

double Checker::zero_or_number(const Scope& s, const char* name, const Range& r, double fallback) const {
  const double v = number(s, name, any(""), fallback);
  if (v != 0 && !r.contains(v)) {
    std::string allowed = r.describe();
    allowed.replace(0, std::string("must be ").size(), "must be 0 or ");
    fail(line_of(s, name), dotted(s, name), show(v), "out of range: it " + allowed);
  }
  return v;
}

void Checker::vec3(const Scope& s, const char* name, bool required, const Range& component, bool nonzero) const {
  if (!required && !has(s, name)) {
    Scope v = child(s, name, false);
    for (const char* c : {"x", "y", "z"}) number(v, c, component, 0.0);
    return;
  }
  Scope v = child(s, name, true, "Add e.g. '{ x: 0 y: 0 z: 0 }'");
  const double x = number(v, "x", component), y = number(v, "y", component), z = number(v, "z", component);
  if (nonzero && x == 0 && y == 0 && z == 0) {
    fail(v.line, v.path, "(0, 0, 0)", "must not be the zero vector: it gives a direction");
  }
}

std::pair<int, std::string> Checker::locate(const Scope& top, const std::string& path) const {
  Scope s = top;
  std::size_t begin = 0;
  while (begin < path.size()) {
    const std::size_t dot = path.find('.', begin);
    std::string name = path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    int index = -1;
    if (const auto open = name.find('['); open != std::string::npos) {
      index = std::stoi(name.substr(open + 1));
      name.resize(open);
    }
    const gp::FieldDescriptor* fd = s.msg->GetDescriptor()->FindFieldByName(name);
    if (fd == nullptr) return {s.line, ""};
    const bool set = index >= 0 ? index < count(s, name.c_str()) : has(s, name.c_str());
    if (dot == std::string::npos || !set || fd->cpp_type() != gp::FieldDescriptor::CPPTYPE_MESSAGE) {
      const int line = set ? line_of(s, name.c_str(), index) : s.line;
      std::string value;
      const gp::Reflection* refl = s.msg->GetReflection();
      if (set && !fd->is_repeated() && fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_DOUBLE) value = show(refl->GetDouble(*s.msg, fd));
      if (set && !fd->is_repeated() && fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_INT32) value = show(refl->GetInt32(*s.msg, fd));
      if (set && !fd->is_repeated() && fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_STRING) {
        value = '"';
        value += refl->GetString(*s.msg, fd);
        value += '"';
      }
      return {line, value};
    }
    s = index >= 0 ? element(s, name.c_str(), index) : child(s, name.c_str(), false);
    begin = dot + 1;
  }
  return {s.line, ""};
}

Corners check_region(const Checker& k, const Scope& s, const char* name, const char* hint, bool flat_allowed) {
  return check_box_corners(k, k.child(s, name, true, hint), flat_allowed);
}

Corners check_box_corners(const Checker& k, const Scope& box, bool flat_allowed) {
  k.vec3(box, "lo", true, position_range());
  k.vec3(box, "hi", true, position_range());
  const cases::Box& r = *dynamic_cast<const cases::Box*>(box.msg);
  const Corners c{{r.lo().x(), r.lo().y(), r.lo().z()}, {r.hi().x(), r.hi().y(), r.hi().z()}};
  const char* names[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const bool ok = flat_allowed ? c.hi[d] >= c.lo[d] : c.hi[d] > c.lo[d];
    if (ok) continue;
    std::string why = flat_allowed ? "out of range: it must be >= lo." : "out of range: it must be greater than lo.";
    why += names[d];
    why += " = " + show(c.lo[d]);
    k.fail(k.line_of(box, "hi"), box.path + ".hi." + names[d], show(c.hi[d]), why);
  }
  return c;
}

void check_box(const Checker& k, const Scope& s, const char* name) {
  const std::string hint = "Add '" + std::string(name) + " { lo { x: .. y: .. z: .. } hi { .. } }'";
  check_region(k, s, name, hint.c_str(), false);
}

std::array<double, 3> direction(const Checker& k, const Scope& s, const char* name, std::array<double, 3> fallback) {
  if (!k.has(s, name)) {
    Scope v = k.child(s, name, false);
    k.number(v, "x", any(""), fallback[0]);
    k.number(v, "y", any(""), fallback[1]);
    k.number(v, "z", any(""), fallback[2]);
  } else {
    k.vec3(s, name, true, any(""), true);
  }
  const auto& v = *dynamic_cast<const cases::Vec3*>(k.child(s, name, false).msg);
  std::array<double, 3> out{v.x(), v.y(), v.z()};
  const double big = std::max({std::abs(out[0]), std::abs(out[1]), std::abs(out[2])});
  for (double& c : out) c /= big;
  return out;
}

std::array<double, 3> unit_direction(const Checker& k, const Scope& s, const char* name,
                                     std::optional<std::array<double, 3>> fallback) {
  if (!fallback) k.vec3(s, name, true, any(""), true);
  std::array<double, 3> d = direction(k, s, name, fallback.value_or(std::array<double, 3>{0, 0, 1}));
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);  // in [1, sqrt 3]
  for (double& c : d) c /= norm;
  auto& v = *dynamic_cast<cases::Vec3*>(k.child(s, name, false).msg);
  v.set_x(d[0]), v.set_y(d[1]), v.set_z(d[2]);
  return d;
}

Range length_range() {
  return positive("m").physical(kMinLength, kMaxLength, "below 1 um no continuum model holds; no scene is 100 m");
}
Range position_range() { return any("m").physical(-kMaxLength, kMaxLength, "no scene reaches 100 m"); }
Range velocity_range() {
  return any("m/s").physical(-kMaxSpeed, kMaxSpeed, "the fastest waterjets leave at 1.2 km/s");
}
Range density_range() {
  return positive("kg/m^3").physical(kMinDensity, kMaxDensity, "from liquid hydrogen (71) to osmium (22 590)");
}
Range sound_speed_range() {
  return positive("m/s").physical(kMinSoundSpeed, kMaxSoundSpeed,
                                  "no solid or liquid carries sound faster than 20 km/s (diamond: 18)");
}
Range step_fraction() {
  return Range{0, true, 1, false, ""}.physical(kMinStepFraction, 1, "below 0.01 it only multiplies the steps");
}

}  // namespace awj::protocol
