#pragma once
// The limits of what a case may ask for, each with why: values outside them
// are no scene's (they describe no material, jet or target), and would crash
// the solvers or exhaust the machine. The checks (case_checks*.cpp) build their
// ranges from these; docs/cases.md lists them per field.
#include <cstdint>

namespace awj::protocol {

// --- files
// The largest case in cases/ has 3.5 kB; 16 MiB is thousands of walls or
// regions, more than anyone writes or generates for one scene.
inline constexpr std::uintmax_t kMaxCaseFileBytes = 16ull << 20;
// A Gmsh MSH 4.1 ASCII file takes about 130 bytes per hexahedron with its
// node, so 2 GiB is some 15 million hexahedra: 150 times bench_block_100k; at
// the 6.3 million element-cycles per second of docs/performance.md a thousand
// of its cycles take 40 minutes. fem_solver/gmsh_reader.hpp has the same limit.
inline constexpr std::uintmax_t kMaxGmshFileBytes = 2ull << 30;

// --- lengths (m)
// Below a micrometre no continuum model here holds (garnet grains are
// 0.18 mm, steel grains 10-50 um), and a 1 mm jet at 1 um spacing would be
// 1e9 particles: the least spacing, cell size, diameter or length.
inline constexpr double kMinLength = 1e-6;
// The largest scene here is the 1.6 m dam-break tank; a cutting target is
// well under 1 m: every coordinate and extent.
inline constexpr double kMaxLength = 100;
// A contact diameter beyond 0.1 m is no particle's (the coarsest lattice
// here is the 10 mm of the hydrostatic column).
inline constexpr double kMaxParticleDiameter = 0.1;
// Abrasive grits for waterjet cutting run from #220 (about 0.06 mm) to #16
// (about 1.2 mm; Momber & Kovacevic 1998, ch. 3, garnet size classes): a grain
// diameter outside 10 um - 2 mm is no cutting abrasive's.
inline constexpr double kMinGrainDiameter = 1e-5;
inline constexpr double kMaxGrainDiameter = 2e-3;

// --- speeds (m/s)
// The fastest waterjets (pumps of 700 MPa) leave at about 1.2 km/s
// (Bernoulli, sqrt(2 p / rho)); abrasive jets are below 1 km/s and Taylor
// bars strike at 0.2 km/s: every jet speed and velocity component.
inline constexpr double kMaxSpeed = 2000;
// An inlet's default disc grows as 1 / sqrt(speed) at a given mass flow;
// below 0.1 m/s it is no jet.
inline constexpr double kMinInletSpeed = 0.1;
// Diamond's longitudinal wave speed, 18 km/s, is the fastest sound of any
// solid or liquid.
inline constexpr double kMaxSoundSpeed = 20000;
// Weakly compressible scenes lower c0 to about 10 times their flow speed
// (14 m/s for the hydrostatic column); below 1 m/s nothing flows.
inline constexpr double kMinSoundSpeed = 1;
// Gravity or any body acceleration: 100 g (these scenes use 1 g).
inline constexpr double kMaxAcceleration = 1000;

// --- materials
// Densities (kg/m^3) from liquid hydrogen (71) to osmium (22 590).
inline constexpr double kMinDensity = 50, kMaxDensity = 30000;
// Young's moduli (Pa) from soft elastomers and foams (0.1 MPa) to diamond
// (1.2 TPa).
inline constexpr double kMinYoung = 1e5, kMaxYoung = 1.2e12;
// Yield stresses (Pa) from pure lead (5 MPa) to maraging steel (2.5 GPa);
// 10 GPa is above any metal.
inline constexpr double kMinYield = 1e5, kMaxYield = 1e10;
// Mie-Gruneisen constants of liquids and metals (Steinberg, UCRL-MA-106439):
// gamma0 and its volume correction a below 4, the shock slope s1 below 4,
// the cubic fit's s2 and s3 within +-20; ten and a hundred leave room.
inline constexpr double kMaxGruneisen = 10, kMaxShockSlope = 10, kMaxShockCurvature = 100;
// Cowper-Symonds constants: C from 40 1/s (mild steel) to 1e6 1/s, p from 1
// to 10 (Jones, "Structural Impact", table 8.1); a p below 0.1 raises the
// yield stress to overflow.
inline constexpr double kMinCowperSymondsC = 1e-3, kMaxCowperSymondsC = 1e10;
inline constexpr double kMinCowperSymondsP = 0.1, kMaxCowperSymondsP = 100;
// Johnson-Cook constants (fem.johnson_cook; Johnson & Cook 1983, 1985).
// Fits of metals have hardening exponents n below 1, rate coefficients C
// below 0.1 (at C = 1 the flow stress would double for each factor e of
// rate) and thermal exponents m near 1; twice, ten and a hundred times
// that leave room for any fit.
inline constexpr double kMaxJohnsonCookN = 2, kMaxJohnsonCookC = 1, kMaxJohnsonCookM = 10;
// The fracture constants D1..D5 of Johnson & Cook 1985 are all below 6 in
// size; beyond 100, exp(D3 sigma*) overflows at the triaxialities of a shock.
inline constexpr double kMaxJohnsonCookD = 100;
// Reference strain rates: tensile tests run from 1e-6 1/s (creep-slow) to
// split Hopkinson bars at 1e4 1/s; 1e6 1/s leaves room.
inline constexpr double kMinStrainRate = 1e-6, kMaxStrainRate = 1e6;
// Temperatures (K): tungsten, the metal that melts highest, melts at 3695 K.
inline constexpr double kMinTemperature = 1, kMaxTemperature = 5000;
// Specific heats of metals (J/(kg K)) lie between lead's 129 and lithium's
// 3580.
inline constexpr double kMinSpecificHeat = 50, kMaxSpecificHeat = 10000;
// A strain of 100 (e^100 in stretch) is reached by no element: a failure
// strain above it never erodes.
inline constexpr double kMaxStrain = 100;
// Coulomb coefficients of water or grit on steel are below 1; clean metals in
// contact reach 1.5.
inline constexpr double kMaxFriction = 2;

// --- jets
// Pumps of cutting heads deliver up to 690 MPa (100 000 psi); below 1 MPa
// (a 45 m/s jet) nothing is cut.
inline constexpr double kMinPumpPressure = 1e6, kMaxPumpPressure = 1e9;
// Mass flows (kg/s): the largest pumps pass about 0.1 kg/s of water and
// abrasive feeds 0.02 kg/s; ten times more than the largest of either.
inline constexpr double kMinMassFlow = 1e-6, kMaxMassFlow = 10;
// Orifice and mixing-tube diameters of cutting heads are 0.1-2 mm.
inline constexpr double kMaxNozzleDiameter = 0.1;
// Traverse speeds of cutting heads are mm/min to a few m/min.
inline constexpr double kMaxTraverseSpeed = 10;

// --- times (s)
// Nothing of these scenes happens in under a nanosecond (the water hammer's
// first contact takes 0.15 us), and the contact stiffness k = s m* / window^2
// grows without bound as the window shrinks.
inline constexpr double kMinEndTime = 1e-9;
// The longest scene here is the 1 s hydrostatic settling; a jet crosses any
// target in milliseconds: end_time, output interval, ramps, stop times.
inline constexpr double kMaxTime = 10;
// A wait of more than a day is a hang; one of under a second stops healthy
// runs: a process takes up to a second to start and a window of a large case
// seconds to compute (join_timeout, silence_timeout).
inline constexpr double kMinTimeout = 1, kMaxTimeout = 86400;
// A peer is lost after 5 silent heartbeat intervals. Under 0.5 s of silence
// the scheduling delays of a loaded machine end healthy runs: a coupled run
// at 0.01 s lost its solver after 93 windows while the test suite ran.
inline constexpr double kMinHeartbeat = 0.1, kMaxHeartbeat = 60;
// A step or window at a small fraction of the stable one (cfl,
// time_step_scale, window.scale, approach_fraction) buys nothing below a
// hundredth: that is a hundred times the steps already.
inline constexpr double kMinStepFraction = 0.01;
// The largest SPH CFL number whose coupled runs keep their energy
// (case_checks_sph.cpp, docs/stability.md).
inline constexpr double kMaxSphCfl = 0.5;
// The smallest artificial viscosity of a coupled jet (case_checks.cpp), and
// with the surface support and particle shifting of at least
// kMinShiftingForLowAlpha: there jet_on_plate's steady force was +1.6 % at
// alpha 0.05 and +3.5 % at 0.01 (shifting 5; docs/stability.md).
inline constexpr double kMinCoupledAlpha = 0.1;
inline constexpr double kMinCoupledAlphaShifted = 0.05;
inline constexpr double kMinShiftingForLowAlpha = 1.0;
// The largest particle shifting coefficient (case_checks_sph.cpp).
inline constexpr double kMaxShifting = 2.0;
// The fewest particles across a jet with the surface support (case_checks.cpp):
// jet_on_plate's steady force was +5.5 % at 5 across, +4.3 % at 6, +2.4 % at
// 8 and +0.9 % at 10 (docs/stability.md).
inline constexpr double kMinSupportedParticlesAcross = 8;
// The smallest stable step of an accepted lattice: cfl 0.01 x 1.3 um / 22 km/s.
inline constexpr double kMinWindow = 1e-13;
// The penalty stiffness is s m* / window^2 (LS-DYNA SOFT=1, whose default
// scale is 0.1); at a thousandth of that it stops no particle.
inline constexpr double kMinPenaltyScale = 1e-3;

// --- what a run may need
// Snapshots: 1e5 (the scenes here write 1 to 30) fill any disk before the end.
inline constexpr double kMaxSnapshots = 1e5;
// Steps of a solver or coupling windows: 1e9 at even 10 us each is four months.
inline constexpr double kMaxSteps = 1e9;

}  // namespace awj::protocol
