#!/usr/bin/env python3
"""Draws examples/avoid/cave.png: a 400 x 400 px Stage bitmap for a 16 x 16 m world (4 cm/px).

Black is rock, white is free. The free space is one cave: a large irregular main chamber, two
side chambers joined to it by winding corridors, and a few rock pillars. Deterministic (fixed
seed, standard library only). Before writing, it checks the map is drivable for a 0.45 m robot:
all space that a 1.5 m wide robot-free corridor can reach is one connected region, and almost
no free space is narrower than 1.5 m. Run from the repository root:

    python3 tools/make-cave.py [output.png]
"""

import math
import random
import struct
import sys
import zlib

SIZE_PX = 400
WORLD_M = 16.0
PX = WORLD_M / SIZE_PX          # metres per pixel
MIN_CORRIDOR_M = 1.5             # narrowest passage the checks allow
SEED = 20090601


def world(i, j):
    """Centre of pixel (row i, column j) in world metres, origin at the image centre, +y up."""
    return ((j + 0.5) * PX - WORLD_M / 2, WORLD_M / 2 - (i + 0.5) * PX)


class Blob:
    """A star-shaped region: radius around a centre varies smoothly with the angle."""

    def __init__(self, rng, cx, cy, radius, roughness, lobes=5):
        self.cx, self.cy, self.radius = cx, cy, radius
        self.waves = [(k, rng.uniform(0, 2 * math.pi), roughness * radius * rng.uniform(0.4, 1.0) / k)
                      for k in range(2, 2 + lobes)]

    def edge(self, angle):
        return self.radius + sum(a * math.cos(k * angle + phase) for k, phase, a in self.waves)

    def inside(self, x, y):
        dx, dy = x - self.cx, y - self.cy
        return math.hypot(dx, dy) < self.edge(math.atan2(dy, dx))


class Corridor:
    """A curved tunnel: a quadratic Bezier centre line swept with a constant half-width."""

    def __init__(self, a, control, b, half_width):
        self.points = [self._bezier(a, control, b, t / 40) for t in range(41)]
        self.half_width = half_width
        xs = [p[0] for p in self.points]
        ys = [p[1] for p in self.points]
        self.box = (min(xs) - half_width, max(xs) + half_width, min(ys) - half_width, max(ys) + half_width)

    @staticmethod
    def _bezier(a, c, b, t):
        return ((1 - t) ** 2 * a[0] + 2 * (1 - t) * t * c[0] + t * t * b[0],
                (1 - t) ** 2 * a[1] + 2 * (1 - t) * t * c[1] + t * t * b[1])

    def inside(self, x, y):
        if not (self.box[0] <= x <= self.box[1] and self.box[2] <= y <= self.box[3]):
            return False
        for (ax, ay), (bx, by) in zip(self.points, self.points[1:]):
            ex, ey = bx - ax, by - ay
            t = max(0.0, min(1.0, ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)))
            if math.hypot(x - ax - t * ex, y - ay - t * ey) < self.half_width:
                return True
        return False


def build_cave():
    rng = random.Random(SEED)
    free_parts = [
        Blob(rng, -1.6, 0.6, 4.6, 0.22, lobes=7),  # main chamber
        Blob(rng, 4.7, -4.4, 2.1, 0.12, lobes=3),  # south-east chamber
        Blob(rng, 4.9, 4.6, 1.9, 0.12, lobes=3),   # north-east chamber
        Corridor((1.5, -1.6), (4.2, -1.0), (4.4, -3.2), 0.95),
        Corridor((1.8, 2.2), (3.2, 4.6), (4.6, 4.4), 0.95),
        Corridor((-4.0, -3.2), (-2.5, -6.2), (1.2, -6.0), 0.9),   # a dead-end gallery
    ]
    # Rock pillars inside the main chamber.
    pillars = [Blob(rng, px, py, r, 0.25, lobes=3)
               for px, py, r in ((-3.2, 1.7, 0.6), (-0.5, 2.5, 0.5), (0.4, -0.6, 0.65), (-3.0, -1.5, 0.5))]

    rock = [[True] * SIZE_PX for _ in range(SIZE_PX)]
    for i in range(SIZE_PX):
        for j in range(SIZE_PX):
            x, y = world(i, j)
            if max(abs(x), abs(y)) > WORLD_M / 2 - 0.3:
                continue  # a solid rim all round
            if any(part.inside(x, y) for part in free_parts) and not any(p.inside(x, y) for p in pillars):
                rock[i][j] = False
    return rock


def distance_transform(blocked):
    """Exact Euclidean distance (pixels) from every pixel to the nearest blocked one
    (Felzenszwalb & Huttenlocher's two-pass lower-envelope method)."""
    inf = 1e20
    n = SIZE_PX

    def one_d(f):
        d = [0.0] * n
        v = [0] * n
        z = [0.0] * (n + 1)
        k = 0
        z[0], z[1] = -inf, inf
        for q in range(1, n):
            s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2 * q - 2 * v[k])
            while s <= z[k]:
                k -= 1
                s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2 * q - 2 * v[k])
            k += 1
            v[k] = q
            z[k], z[k + 1] = s, inf
        k = 0
        for q in range(n):
            while z[k + 1] < q:
                k += 1
            d[q] = (q - v[k]) ** 2 + f[v[k]]
        return d

    columns = [one_d([0.0 if blocked[i][j] else inf for i in range(n)]) for j in range(n)]
    rows = [one_d([columns[j][i] for j in range(n)]) for i in range(n)]
    return [[math.sqrt(value) for value in row] for row in rows]


def labels(cells):
    """4-connected components of a boolean grid: (label grid with -1 for unset cells, sizes)."""
    label = [[-1] * SIZE_PX for _ in range(SIZE_PX)]
    sizes = []
    for i in range(SIZE_PX):
        for j in range(SIZE_PX):
            if not cells[i][j] or label[i][j] >= 0:
                continue
            stack, size = [(i, j)], 0
            label[i][j] = len(sizes)
            while stack:
                a, b = stack.pop()
                size += 1
                for c, d in ((a + 1, b), (a - 1, b), (a, b + 1), (a, b - 1)):
                    if 0 <= c < SIZE_PX and 0 <= d < SIZE_PX and cells[c][d] and label[c][d] < 0:
                        label[c][d] = len(sizes)
                        stack.append((c, d))
            sizes.append(size)
    return label, sizes


def check(rock):
    """Exits with a message unless a robot can drive the whole cave through passages of at least
    MIN_CORRIDOR_M: one free region; discs of that width, moving through one connected region,
    sweep nearly all free space; every two separate rock masses (pillars, cave wall) are at least
    that far apart."""
    half = MIN_CORRIDOR_M / 2 / PX
    clearance = distance_transform(rock)
    wide = [[clearance[i][j] >= half for j in range(SIZE_PX)] for i in range(SIZE_PX)]
    wide_label, wide_sizes = labels(wide)
    main = max(range(len(wide_sizes)), key=lambda k: wide_sizes[k])
    reach = distance_transform([[wide_label[i][j] == main for j in range(SIZE_PX)] for i in range(SIZE_PX)])
    free = sum(not cell for row in rock for cell in row)
    swept = sum(1 for i in range(SIZE_PX) for j in range(SIZE_PX) if not rock[i][j] and reach[i][j] <= half)
    _, free_sizes = labels([[not cell for cell in row] for row in rock])
    rock_label, rock_sizes = labels(rock)
    narrowest = float("inf")
    for k in range(len(rock_sizes)):
        gap = distance_transform([[rock_label[i][j] == k for j in range(SIZE_PX)] for i in range(SIZE_PX)])
        narrowest = min([narrowest] + [gap[i][j] for i in range(SIZE_PX) for j in range(SIZE_PX)
                                       if rock_label[i][j] not in (-1, k)])
    narrowest_m = (narrowest - 1) * PX  # pixel centres to pixel edges
    area = free * PX * PX
    print(f"free area {area:.1f} m^2 in {len(free_sizes)} region(s); {100.0 * swept / free:.1f}% of it swept "
          f"by a {MIN_CORRIDOR_M} m disc; {len(rock_sizes)} rock masses, at least {narrowest_m:.2f} m apart")
    if len(free_sizes) != 1 or swept < 0.97 * free or narrowest_m < MIN_CORRIDOR_M or area < 60:
        sys.exit("make-cave: the cave fails the drivability checks; change the shapes")
    return clearance


def write_png(path, rock):
    raw = b"".join(b"\x00" + bytes(0 if cell else 255 for cell in row) for row in rock)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", SIZE_PX, SIZE_PX, 8, 0, 0, 0, 0)  # 8-bit greyscale
    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9))
                  + chunk(b"IEND", b""))


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "examples/avoid/cave.png"
    rock = build_cave()
    clearance = check(rock)
    for name, (x, y) in (("main chamber", (-1.6, 0.6)), ("south-east chamber", (4.7, -4.4)),
                         ("north-east chamber", (4.9, 4.6))):
        i, j = int((WORLD_M / 2 - y) / PX), int((x + WORLD_M / 2) / PX)
        print(f"{name} at [{x} {y}]: {clearance[i][j] * PX:.2f} m from rock")
    write_png(path, rock)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
