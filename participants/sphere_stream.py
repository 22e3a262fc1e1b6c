#!/usr/bin/python3
"""A particles-role participant: a stream of rigid spheres.

The spheres fill the case's first sph jet column (its tip, direction,
diameter, length, speed and lattice spacing), one per lattice site, each of
the water's rest density times spacing^3 in mass. They move ballistically
and feel only the contact forces the coupler returns. NAME_summary.json in
--out holds their momentum at the start and the end and the impulse they
received. Written from docs/protocol.md alone: see participants/README.md.
"""
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the sources: the tree holds nothing generated
import command_line  # noqa: E402

DESCRIPTION = ("Joins a coupler as its particles participant: rigid spheres on the lattice of the case's first "
               "sph jet column, moving ballistically under the contact forces alone (docs/protocol.md).")


def parse(argv):
    p = command_line.parser("sphere_stream.py", DESCRIPTION, "sphere_stream")
    p.add_argument("--radius", metavar="M", type=float,
                   help="contact radius of every sphere, m, > 0; default half the jet's spacing")
    p.add_argument("--density", metavar="KG_PER_M3", type=float,
                   help="a sphere's mass is density * spacing^3, > 0; default the water's rest density")
    args = p.parse_args(argv)
    command_line.check_common(p, args)
    for option, value in (("--radius", args.radius), ("--density", args.density)):
        if value is not None and not (math.isfinite(value) and value > 0):
            p.error(f"{option} {value}: must be positive and finite")
    return args


def main(argv):
    args = parse(argv)
    import participant_loop  # after the command line: --help needs no build
    from stream_model import SphereStream
    from wire import coupling_pb2
    model = SphereStream(args.radius, args.density)
    return participant_loop.run(coupling_pb2.PARTICLES, args.name, args.connect, args.join_timeout,
                                os.path.abspath(args.out), model)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
