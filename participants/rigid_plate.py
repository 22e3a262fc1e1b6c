#!/usr/bin/python3
"""A surface-role participant: a rigid flat plate held in place.

Its top face is a grid of quadrilaterals at z = top, by default the top face
of the case's fem box mesh (its x and y extent and cell counts, the cells made
uniform). It sends its nodes at rest with a large mass (docs/protocol.md,
"A rigid surface"), adds up the contact forces of every window and writes
NAME_summary.json (the impulse) and NAME_force.csv (the force per window)
into --out. Written from docs/protocol.md alone: see participants/README.md.
"""
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the sources: the tree holds nothing generated
import command_line  # noqa: E402

DESCRIPTION = ("Joins a coupler as its surface participant: a rigid plate, the top face of the case's fem box mesh "
               "(or the options below), that stays put and records the contact forces (docs/protocol.md).")


def parse(argv):
    p = command_line.parser("rigid_plate.py", DESCRIPTION, "rigid_plate")
    p.add_argument("--top", metavar="Z", type=float, help="z of the top face, m; default the fem mesh's z max")
    p.add_argument("--extent", metavar="XMIN,XMAX,YMIN,YMAX",
                   help="the top face's extent, m; default the fem mesh's x and y ranges")
    p.add_argument("--cells", metavar="NX,NY", help="cells along x and y, each in [1, 2000]; default the fem mesh's")
    p.add_argument("--node-mass", metavar="KG", type=float, default=1.0,
                   help="mass sent for every node, > 0; default 1 kg, far above any particle's, so that the "
                        "contact's reduced masses are the particles' own")
    args = p.parse_args(argv)
    command_line.check_common(p, args)
    try:
        args.extent = _numbers(args.extent, 4, "--extent", float) if args.extent else None
        args.cells = _numbers(args.cells, 2, "--cells", int) if args.cells else None
    except ValueError as error:
        p.error(str(error))
    if args.extent and (args.extent[0] >= args.extent[1] or args.extent[2] >= args.extent[3]):
        p.error(f"--extent {args.extent}: needs XMIN < XMAX and YMIN < YMAX")
    if args.cells and not all(1 <= c <= 2000 for c in args.cells):
        p.error(f"--cells {args.cells}: each count must be in [1, 2000]")
    if args.top is not None and not math.isfinite(args.top):
        p.error(f"--top {args.top}: must be a finite number of metres")
    if not (math.isfinite(args.node_mass) and args.node_mass > 0):
        p.error(f"--node-mass {args.node_mass}: must be positive and finite")
    return args


def _numbers(text, count, option, kind):
    """`count` comma-separated values of `kind` (float: finite ones)."""
    try:
        values = [kind(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != count or not all(math.isfinite(v) for v in values):
        what = "finite numbers" if kind is float else "whole numbers"
        raise ValueError(f"{option} {text}: expected {count} {what} separated by commas")
    return values


def main(argv):
    args = parse(argv)
    import participant_loop  # after the command line: --help needs no build
    from plate_model import RigidPlate
    from wire import coupling_pb2
    model = RigidPlate(args.top, args.extent, args.cells, args.node_mass)
    return participant_loop.run(coupling_pb2.SURFACE, args.name, args.connect, args.join_timeout,
                                os.path.abspath(args.out), model)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
