#include "protocol/solver_main.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "protocol/case_file.hpp"
#include "protocol/case_limits.hpp"
#include "protocol/channel.hpp"
#include "protocol/command_line.hpp"

namespace awj::protocol {

int run_alone(Participant& p, const cases::Case& c) {
  wire::Welcome w;
  w.set_protocol_version(kProtocolVersion);
  w.set_case_title(c.title());
  w.set_end_time(c.end_time());
  w.set_output_interval(c.output_interval());
  if (p.role() == wire::PARTICLES) *w.mutable_particles_case() = c.sph();
  if (p.role() == wire::SURFACE) *w.mutable_surface_case() = c.fem();
  try {
    p.configure(w);
    double t = 0;
    while (t < c.end_time()) {
      const double next = std::min(t + c.output_interval(), c.end_time());
      p.advance_to(next);
      t = next;
      std::cerr << p.name() << ": t = " << t << " s (" << int(100 * t / c.end_time()) << " %)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << p.name() << ": error: " << e.what() << "\n";
    p.finish(false, e.what());
    return 1;
  }
  p.finish(true, "end time reached");
  return 0;
}

int solver_main(int argc, char** argv, const std::string& program, const ParticipantFactory& make) {
  CommandLine cl(argc, argv, program,
                 "(--connect ENDPOINT | --case FILE) [--out DIR] [--name NAME] [--join-timeout S]",
                 "Joins a coupler as its " + std::string(program == "sph_solver" ? "particles" : "surface") +
                     " participant (the case comes from the coupler), or runs a case that has only its part\n"
                     "alone. ./run_coupled.sh starts it with the coupler (docs/protocol.md).",
                 {{"--connect", "ENDPOINT", "the coupler's endpoint, e.g. tcp://127.0.0.1:5555 (coupled)"},
                  {"--case", "FILE", "a case with only this solver's part, run without a coupler (alone)"},
                  {"--out", "DIR", "output folder (log, history, snapshots, summary); default ."},
                  {"--name", "NAME", "the participant's name in Hello, unique in the run; default " + program},
                  {"--join-timeout", "S", "seconds to wait for the coupler's answer to Hello, in [" +
                                              std::to_string(static_cast<int>(kMinTimeout)) + ", " +
                                              std::to_string(static_cast<int>(kMaxTimeout)) + "]; default 30"}});
  if (!cl.ok()) return cl.exit_code();
  if (cl.has("--connect") == cl.has("--case")) {
    cl.refuse("give exactly one of --connect ENDPOINT (coupled) or --case FILE (alone)");
    return cl.exit_code();
  }
  const std::string out = cl.value("--out", ".");
  std::filesystem::create_directories(out);
  auto p = make(cl.value("--name", program), out);

  if (cl.has("--case")) {
    cases::Case c;
    try {
      c = load_case(cl.value("--case"));
    } catch (const CaseError& e) {
      std::cerr << program << ": refused case: " << e.what() << "\n";
      return kExitBadInput;
    }
    const bool mine = p->role() == wire::PARTICLES ? c.has_sph() : c.has_fem();
    if (!mine || is_coupled(c)) {
      std::cerr << program << ": refused case: " << cl.value("--case") << ": "
                << (mine ? "this case couples an sph and an fem part; run it with ./run_coupled.sh"
                         : "this case has no part for " + program)
                << "\n";
      return kExitBadInput;
    }
    if (c.coupling().has_checkpoint()) {
      // Checkpoints are asked for by the coupler; alone, none would be written.
      std::cerr << program << ": refused case: " << cl.value("--case")
                << ": coupling.checkpoint: a solver run alone (--case) writes no checkpoints; run the case with "
                   "./run_coupled.sh, which writes them and can --restart, or remove the block\n";
      return kExitBadInput;
    }
    return run_alone(*p, c);
  }

  ParticipantOptions o;
  o.endpoint = cl.value("--connect");
  if (cl.has("--join-timeout")) {
    // As coupling.join_timeout: a second to a day (1e300 s would overflow the milliseconds).
    double seconds = 0;
    try {
      seconds = std::stod(cl.value("--join-timeout"));
    } catch (const std::exception&) {
      seconds = -1;
    }
    if (!(seconds >= kMinTimeout && seconds <= kMaxTimeout)) {
      std::cerr << program << ": --join-timeout needs seconds in [" << kMinTimeout << ", " << kMaxTimeout << "], got '"
                << cl.value("--join-timeout") << "'\n";
      return kExitBadInput;
    }
    o.join_timeout = std::chrono::milliseconds(std::llround(seconds * 1000));
  }
  return run_participant(*p, o);
}

}  // namespace awj::protocol
