#include "protocol/case_checks.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/reflection.h>

#include "protocol/case_error.hpp"

namespace awj::protocol {
namespace {

namespace gp = google::protobuf;
using Tree = gp::TextFormat::ParseInfoTree;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// An allowed interval for a number, with its unit, as the user reads it.
struct Range {
  double lo = -kInf;
  bool lo_open = false;
  double hi = kInf;
  bool hi_open = false;
  const char* unit = "";

  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  std::string describe() const {
    std::ostringstream s;
    s.precision(6);
    if (lo > -kInf && hi < kInf) {
      s << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    } else if (lo > -kInf) {
      s << "must be " << (lo_open ? "> " : ">= ") << lo;
    } else if (hi < kInf) {
      s << "must be " << (hi_open ? "< " : "<= ") << hi;
    } else {
      s << "must be a finite number";
    }
    if (*unit) s << " (" << unit << ")";
    return s.str();
  }
};

Range positive(const char* unit) { return {0, true, kInf, false, unit}; }
Range non_negative(const char* unit) { return {0, false, kInf, false, unit}; }
Range any(const char* unit) { return {-kInf, false, kInf, false, unit}; }
Range between(double lo, double hi, const char* unit = "") { return {lo, false, hi, false, unit}; }

std::string show(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

/// One message of the case, where it stands in the file, and its dotted name.
struct Scope {
  gp::Message* msg;
  const Tree* tree;  // may be null when the message was not written in the file
  std::string path;
  int line;  // 1-based line where the message starts (1 for the top level)
};

class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(int line, const std::string& field, const std::string& value,
                         const std::string& problem) const {
    throw CaseError(format_case_error(file_, line, field, value, problem));
  }

  const gp::FieldDescriptor* field(const Scope& s, const char* name) const {
    const gp::FieldDescriptor* fd = s.msg->GetDescriptor()->FindFieldByName(name);
    assert(fd != nullptr && "case_checks names a field that case.proto lacks");
    return fd;
  }

  std::string dotted(const Scope& s, const char* name, int index = -1) const {
    std::string p = s.path.empty() ? name : s.path + "." + name;
    if (index >= 0) p += "[" + std::to_string(index) + "]";
    return p;
  }

  int line_of(const Scope& s, const char* name, int index = -1) const {
    if (s.tree == nullptr) return s.line;
    const gp::TextFormat::ParseLocation loc = s.tree->GetLocation(field(s, name), index);
    return loc.line >= 0 ? loc.line + 1 : s.line;
  }

  bool has(const Scope& s, const char* name) const {
    return s.msg->GetReflection()->HasField(*s.msg, field(s, name));
  }

  int count(const Scope& s, const char* name) const {
    return s.msg->GetReflection()->FieldSize(*s.msg, field(s, name));
  }

  /// A nested message; when `required` and absent, refuses with `hint`.
  Scope child(const Scope& s, const char* name, bool required, const char* hint = "") const {
    const gp::FieldDescriptor* fd = field(s, name);
    if (required && !has(s, name)) {
      fail(s.line, dotted(s, name), "", std::string("missing. ") + hint);
    }
    gp::Message* m = s.msg->GetReflection()->MutableMessage(s.msg, fd);
    const Tree* t = s.tree ? s.tree->GetTreeForNested(fd, -1) : nullptr;
    return {m, t, dotted(s, name), line_of(s, name)};
  }

  Scope element(const Scope& s, const char* name, int index) const {
    const gp::FieldDescriptor* fd = field(s, name);
    gp::Message* m = s.msg->GetReflection()->MutableRepeatedMessage(s.msg, fd, index);
    const Tree* t = s.tree ? s.tree->GetTreeForNested(fd, index) : nullptr;
    return {m, t, dotted(s, name, index), line_of(s, name, index)};
  }

  /// A number: required when `fallback` is empty, else the fallback is filled in.
  double number(const Scope& s, const char* name, const Range& r,
                std::optional<double> fallback = std::nullopt) const {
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

  void set(const Scope& s, const gp::FieldDescriptor* fd, double v) const {
    const gp::Reflection* refl = s.msg->GetReflection();
    if (fd->cpp_type() == gp::FieldDescriptor::CPPTYPE_INT32) {
      refl->SetInt32(s.msg, fd, static_cast<int>(v));
    } else {
      refl->SetDouble(s.msg, fd, v);
    }
  }

  /// A 3-vector; every component must be given when the vector is.
  void vec3(const Scope& s, const char* name, bool required, bool nonzero = false) const {
    if (!required && !has(s, name)) {
      Scope v = child(s, name, false);
      for (const char* c : {"x", "y", "z"}) number(v, c, any(""), 0.0);
      return;
    }
    Scope v = child(s, name, true, "Add e.g. '{ x: 0 y: 0 z: 0 }'");
    const double x = number(v, "x", any("")), y = number(v, "y", any("")), z = number(v, "z", any(""));
    if (nonzero && x == 0 && y == 0 && z == 0) {
      fail(v.line, v.path, "(0, 0, 0)", "must not be the zero vector: it gives a direction");
    }
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

void check_coupling(const Checker& k, const Scope& s) {
  const gp::FieldDescriptor* ep = k.field(s, "endpoint");
  auto* refl = s.msg->GetReflection();
  if (!k.has(s, "endpoint")) refl->SetString(s.msg, ep, "tcp://127.0.0.1:5555");
  const std::string endpoint = refl->GetString(*s.msg, ep);
  if (endpoint.rfind("tcp://", 0) != 0 && endpoint.rfind("ipc://", 0) != 0) {
    k.fail(k.line_of(s, "endpoint"), k.dotted(s, "endpoint"), "\"" + endpoint + "\"",
           "must be a ZeroMQ tcp:// or ipc:// endpoint, e.g. \"tcp://127.0.0.1:5555\"");
  }
  k.number(s, "join_timeout", positive("s"), 30.0);
  k.number(s, "silence_timeout", positive("s"), 60.0);
  k.number(s, "heartbeat_interval", {0.01, false, 60, false, "s"}, 1.0);
  Scope c = k.child(s, "contact", false);
  k.number(c, "penalty_scale", {0, true, 1, false, ""}, 0.1);
  k.number(c, "damping_ratio", between(0, 1), 0.0);
  k.number(c, "friction", non_negative(""), 0.0);
  k.number(c, "approach_fraction", {0, true, 1, false, ""}, 0.5);
  Scope w = k.child(s, "window", false);
  k.number(w, "scale", {0, true, 100, false, ""}, 1.0);
  if (k.has(w, "max_window")) k.number(w, "max_window", positive("s"));
}

void check_sph(const Checker& k, const Scope& s) {
  Scope water = k.child(s, "water", false);
  auto* refl = water.msg->GetReflection();
  if (!k.has(water, "name")) refl->SetString(water.msg, k.field(water, "name"), "water");
  // Defaults: water, Wang et al. 2010, Table 2.
  Scope eos = k.child(water, "eos", false);
  k.number(eos, "rho0", positive("kg/m^3"), 1000.0);
  k.number(eos, "c0", positive("m/s"), 1480.0);
  k.number(eos, "gamma0", non_negative(""), 0.4934);
  k.number(eos, "a", non_negative(""), 1.397);
  k.number(eos, "s1", non_negative(""), 2.56);
  k.number(eos, "s2", any(""), -1.986);
  k.number(eos, "s3", any(""), 0.2286);
  k.number(water, "pressure_cutoff", {-kInf, false, 0, false, "Pa"}, -1e300);

  Scope num = k.child(s, "numerics", false);
  k.number(num, "h_over_spacing", between(1.0, 3.0), 1.3);
  k.number(num, "cfl", {0, true, 1, false, ""}, 0.2);
  k.number(num, "alpha", between(0, 10), 1.0);
  k.number(num, "beta", between(0, 10), 2.0);
  k.number(num, "density_diffusion", between(0, 1), 0.0);
  k.number(num, "xsph", between(0, 1), 0.0);

  if (k.count(s, "jet") == 0) {
    k.fail(s.line, k.dotted(s, "jet"), "", "missing: the SPH part needs at least one 'jet { ... }'");
  }
  for (int i = 0; i < k.count(s, "jet"); ++i) {
    Scope j = k.element(s, "jet", i);
    k.vec3(j, "tip", true);
    k.vec3(j, "direction", true, true);
    const double d = k.number(j, "diameter", positive("m"));
    k.number(j, "length", positive("m"));
    k.number(j, "speed", non_negative("m/s"));
    const double dp = k.number(j, "spacing", positive("m"));
    if (dp > d) {
      k.fail(k.line_of(j, "spacing"), k.dotted(j, "spacing"), show(dp),
             "out of range: the particle spacing must not exceed the jet diameter " + show(d) + " m");
    }
  }
  k.vec3(s, "gravity", false);
}

void check_axis(const Checker& k, const Scope& mesh, const char* name) {
  Scope a = k.child(mesh, name, true, "Add e.g. '{ min: 0 max: 0.01 cells: 10 }'");
  const double lo = k.number(a, "min", any("m"));
  const double hi = k.number(a, "max", {lo, true, kInf, false, "m; greater than min"});
  k.number(a, "cells", between(1, 2000, "cells"));
  k.number(a, "size_ratio", between(1, 1000), 1.0);
  if (k.has(a, "focus")) k.number(a, "focus", between(lo, hi, "m; between min and max"));
}

void check_fem(const Checker& k, const Scope& s) {
  // Defaults: AISI 1018, Wang et al. 2010, Table 3.
  Scope m = k.child(s, "material", false);
  k.number(m, "density", positive("kg/m^3"), 7860.0);
  k.number(m, "young", positive("Pa"), 210e9);
  k.number(m, "poisson", {-1, true, 0.5, true, ""}, 0.284);
  if (k.has(s, "plastic")) {
    const double young = m.msg->GetReflection()->GetDouble(*m.msg, k.field(m, "young"));
    Scope pl = k.child(s, "plastic", false);
    k.number(pl, "yield_stress", positive("Pa"), 260e6);
    // Bilinear fit through the yield point (260 MPa at 260/210000 strain) and the
    // tensile strength 350 MPa at the failure strain 0.33 (Wang et al. 2010,
    // Table 3): 90 MPa / (0.33 - 0.00124) = 273.8 MPa.
    k.number(pl, "tangent_modulus", {0, false, young, true, "Pa; below young"}, 273.8e6);
    k.number(pl, "beta", between(0, 1), 0.0);
    const double c = k.number(pl, "cowper_symonds_c", non_negative("1/s"), 0.0);
    const double p = k.number(pl, "cowper_symonds_p", non_negative(""), 0.0);
    if ((c > 0) != (p > 0)) {
      k.fail(pl.line, pl.path + ".cowper_symonds_c, cowper_symonds_p", show(c) + ", " + show(p),
             "give both (> 0) to scale the yield stress with the strain rate, or neither");
    }
  }
  Scope mesh = k.child(s, "mesh", true, "Add 'mesh { x { min: .. max: .. cells: .. } y { .. } z { .. } }'");
  for (const char* axis : {"x", "y", "z"}) check_axis(k, mesh, axis);
  for (int i = 0; i < k.count(s, "fixed"); ++i) {
    Scope f = k.element(s, "fixed", i);
    Scope box = k.child(f, "region", true, "Add 'region { lo { x: .. y: .. z: .. } hi { .. } }'");
    k.vec3(box, "lo", true);
    k.vec3(box, "hi", true);
  }
  for (int i = 0; i < k.count(s, "wall"); ++i) {
    Scope w = k.element(s, "wall", i);
    k.vec3(w, "point", true);
    k.vec3(w, "normal", true, true);
  }
  k.vec3(s, "initial_velocity", false);
  // Flanagan-Belytschko viscous form: above 0.15 may destabilise (LS-DYNA manual, *HOURGLASS).
  k.number(s, "hourglass_coefficient", between(0, 0.15), 0.1);
  k.number(s, "time_step_scale", {0, true, 1, false, ""}, 0.9);
}

}  // namespace

void check_and_complete(cases::Case& c, const Tree& tree, const std::string& file) {
  Checker k(file);
  Scope top{&c, &tree, "", 1};
  const double end = k.number(top, "end_time", positive("s"));
  k.number(top, "output_interval", positive("s"), end / 20);
  if (!c.has_sph() && !c.has_fem()) {
    k.fail(1, "sph, fem", "", "missing: a case needs an 'sph { ... }' part, an 'fem { ... }' part, or both");
  }
  if (c.has_sph()) check_sph(k, k.child(top, "sph", false));
  if (c.has_fem()) check_fem(k, k.child(top, "fem", false));
  check_coupling(k, k.child(top, "coupling", false));
  if (!c.has_title()) c.set_title(file);
}

}  // namespace awj::protocol
