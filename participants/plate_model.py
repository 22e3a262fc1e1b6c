"""The rigid plate of rigid_plate.py: its grid, its States and the forces it
records. Nothing moves, so the plate's own step is no limit: it reports the
case's end time as its stable step (docs/protocol.md, "Windows")."""
import csv
import os

from participant_loop import BadInput, safe_name
from region import contains
from wire import coupling_pb2 as wire

FACE_REVISION = 1  # the faces never change


class RigidPlate:
    def __init__(self, top, extent, cells, node_mass):
        self.top, self.extent, self.cells, self.node_mass = top, extent, cells, node_mass
        self.rows = []            # one per window: window, start, end, force x y z (N, on the plate)
        self.impulse = [0.0, 0.0, 0.0]
        self.sent = []            # node indices of the last State, in its order

    # ------------------------------------------------------------------ grid
    def _grid(self, fem_case):
        """Top face from the options, else from the case's box mesh."""
        mesh = fem_case.mesh if fem_case.HasField("mesh") else None
        if mesh is None and (self.top is None or self.extent is None or self.cells is None):
            raise BadInput("the case's fem section has no box mesh (fem.mesh): give the plate's "
                           "--top, --extent and --cells")
        top = self.top if self.top is not None else mesh.z.max
        x0, x1, y0, y1 = self.extent or (mesh.x.min, mesh.x.max, mesh.y.min, mesh.y.max)
        nx, ny = self.cells or (mesh.x.cells, mesh.y.cells)
        self.nx, self.ny = nx, ny
        self.xyz = [(x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny, top)
                    for j in range(ny + 1) for i in range(nx + 1)]
        node = lambda i, j: j * (nx + 1) + i  # noqa: E731
        # Counter-clockwise seen from +z: (x2 - x0) x (x3 - x1) points up, out of the plate.
        self.faces = [(node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1))
                      for j in range(ny) for i in range(nx)]
        self.faces_of = [[] for _ in self.xyz]
        for f, quad in enumerate(self.faces):
            for n in quad:
                self.faces_of[n].append(f)
        self.ids = [n + 1 for n in range(len(self.xyz))]

    def _state(self, time, region, first):
        """The nodes in the region and every node of a face that has one there."""
        chosen = set()
        for n, (x, y, z) in enumerate(self.xyz):
            if contains(region, x, y, z):
                chosen.add(n)
                for f in self.faces_of[n]:
                    chosen.update(self.faces[f])
        self.sent = sorted(chosen)
        s = wire.State(time=time, stable_dt=self.end_time, substeps=0 if first else 1)
        surf = s.surface
        surf.node_id.extend(self.ids[n] for n in self.sent)
        for n in self.sent:
            surf.position.extend(self.xyz[n])
        surf.velocity.extend([0.0] * (3 * len(self.sent)))
        surf.mass.extend([self.node_mass] * len(self.sent))
        surf.face_revision = FACE_REVISION
        if first:  # the whole surface, once: the revision never changes
            for quad in self.faces:
                surf.face_node.extend(self.ids[n] for n in quad)
        surf.max_speed = 0.0
        xs, ys, zs = zip(*self.xyz)
        b = surf.bounds
        b.lo_x, b.lo_y, b.lo_z, b.hi_x, b.hi_y, b.hi_z = min(xs), min(ys), min(zs), max(xs), max(ys), max(zs)
        # At rest: no kinetic energy, and forces on nodes that do not move do no work.
        s.energy.kinetic = 0.0
        s.energy.coupling_work = 0.0
        s.progress = f"plate force {-self.last_force_z():.4g} N"
        return s

    def last_force_z(self):
        return self.rows[-1][5] if self.rows else 0.0

    # -------------------------------------------------------------- protocol
    def start(self, welcome):
        self.end_time = welcome.end_time
        self._grid(welcome.surface_case)
        return self._state(0.0, welcome.region, True)

    def advance(self, advance):
        f = [sum(advance.force[k::3]) for k in range(3)]
        dt = advance.window_end - advance.window_start
        for k in range(3):
            self.impulse[k] += f[k] * dt
        self.rows.append((advance.window, advance.window_start, advance.window_end, *f))
        return self._state(advance.window_end, advance.region, False)

    def finish(self, out_dir, name, ok):
        path = os.path.join(out_dir, f"{safe_name(name)}_force.csv")
        with open(path + ".tmp", "w", newline="") as out:
            w = csv.writer(out, lineterminator="\n")
            w.writerow(["window", "window_start", "window_end", "force_x", "force_y", "force_z"])
            w.writerows((r[0], *(repr(v) for v in r[1:])) for r in self.rows)
        os.replace(path + ".tmp", path)
        return {"participant": name, "role": "surface", "completed": ok,
                "nodes": len(self.xyz), "faces": len(self.faces), "cells": [self.nx, self.ny],
                "node_mass": self.node_mass, "windows": len(self.rows),
                "end_time": self.rows[-1][2] if self.rows else 0.0,
                "impulse": self.impulse, "force_file": os.path.basename(path)}
