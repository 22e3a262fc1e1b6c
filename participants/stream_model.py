"""The spheres of sphere_stream.py: where they start, how they move, what
they send. Ballistic motion has no stable step of its own, so the stream
reports the case's end time (docs/protocol.md, "Windows"); under a force held
constant over a window the update below is exact."""
import math

from participant_loop import BadInput
from region import contains
from wire import coupling_pb2 as wire


def _unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def jet_lattice(jet):
    """Sites of a square lattice of the jet's spacing inside its column, a
    half spacing behind the tip and on, layer by layer against the flow."""
    e = _unit([jet.direction.x, jet.direction.y, jet.direction.z])
    u = _unit(_cross(e, [1.0, 0.0, 0.0] if abs(e[0]) < 0.9 else [0.0, 1.0, 0.0]))
    w = _cross(e, u)
    s, reach = jet.spacing, jet.diameter / 2
    layers = max(1, round(jet.length / s))
    m = int(reach / s)
    tip = [jet.tip.x, jet.tip.y, jet.tip.z]
    sites = []
    for k in range(layers):
        along = -(k + 0.5) * s
        for i in range(-m, m + 1):
            for j in range(-m, m + 1):
                if (i * i + j * j) * s * s <= reach * reach * (1 + 1e-12):
                    sites.append([tip[c] + along * e[c] + i * s * u[c] + j * s * w[c] for c in range(3)])
    velocity = [jet.speed * e[c] for c in range(3)]
    t = jet.traverse_velocity
    return sites, [velocity[0] + t.x, velocity[1] + t.y, velocity[2] + t.z]


class SphereStream:
    def __init__(self, radius, density):
        self.radius_option, self.density_option = radius, density
        self.x, self.v, self.m, self.r = [], [], [], []
        self.sent = []
        self.impulse = [0.0, 0.0, 0.0]
        self.coupling_work = 0.0
        self.windows = 0

    def _build(self, sph):
        if not sph.jet:
            raise BadInput("the case's sph section has no jet column (sph.jet): the sphere stream fills the "
                           "jet columns; give the case one")
        density = self.density_option or sph.water.eos.rho0
        for jet in sph.jet:
            sites, velocity = jet_lattice(jet)
            for p in sites:
                self.x.append(p)
                self.v.append(list(velocity))
                self.m.append(density * jet.spacing ** 3)
                self.r.append(self.radius_option or jet.spacing / 2)
        self.ids = list(range(1, len(self.x) + 1))  # unique, and each stays with its sphere
        self.momentum_initial = self.momentum()

    def momentum(self):
        return [sum(m * v[c] for m, v in zip(self.m, self.v)) for c in range(3)]

    def _state(self, time, region, first):
        self.sent = [i for i, p in enumerate(self.x) if contains(region, *p)]
        s = wire.State(time=time, stable_dt=self.end_time, substeps=0 if first else 1)
        ps = s.particles
        ps.id.extend(self.ids[i] for i in self.sent)
        for i in self.sent:
            ps.position.extend(self.x[i])
            ps.velocity.extend(self.v[i])
        ps.mass.extend(self.m[i] for i in self.sent)
        ps.radius.extend(self.r[i] for i in self.sent)
        ps.solid.extend([True] * len(self.sent))  # rigid spheres: the contact's solid damping
        ps.max_speed = max((math.sqrt(sum(c * c for c in v)) for v in self.v), default=0.0)
        ps.max_radius = max(self.r, default=0.0)
        s.energy.kinetic = sum(0.5 * m * sum(c * c for c in v) for m, v in zip(self.m, self.v))
        s.energy.coupling_work = self.coupling_work
        s.progress = f"spheres {len(self.x)}, {len(self.sent)} sent"
        return s

    # -------------------------------------------------------------- protocol
    def start(self, welcome):
        self.end_time = welcome.end_time
        self._build(welcome.particles_case)
        return self._state(0.0, welcome.region, True)

    def advance(self, advance):
        dt = advance.window_end - advance.window_start
        pushed = {i: advance.force[3 * k:3 * k + 3] for k, i in enumerate(self.sent)}
        for i, (x, v) in enumerate(zip(self.x, self.v)):
            f = pushed.get(i)
            if f is None:
                for c in range(3):
                    x[c] += v[c] * dt
                continue
            for c in range(3):
                a = f[c] / self.m[i]
                step = v[c] * dt + 0.5 * a * dt * dt
                x[c] += step
                v[c] += a * dt
                self.impulse[c] += f[c] * dt
                self.coupling_work += f[c] * step  # exact for a constant force
        self.windows += 1
        return self._state(advance.window_end, advance.region, False)

    def finish(self, out_dir, name, ok):
        return {"participant": name, "role": "particles", "completed": ok, "spheres": len(self.x),
                "windows": self.windows, "momentum_initial": self.momentum_initial,
                "momentum_final": self.momentum(), "impulse_received": self.impulse,
                "coupling_work": self.coupling_work}
