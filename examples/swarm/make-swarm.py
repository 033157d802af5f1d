#!/usr/bin/env python3
"""Writes the swarm example: a 140 x 60 m hospital-like floor plan (swarm.png), a world with
1000 small robots in it (swarm.world) and their controller (swarm.xml). The variables
(swarm.var) and the experiment (swarm.exp) are written by hand.

    python3 examples/swarm/make-swarm.py [--robots N]

Everything is generated from fixed numbers and a fixed seed: running it again gives the same
files byte for byte. Python 3 standard library only.
"""

import argparse
import os
import random
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

WIDTH_M, HEIGHT_M = 140.0, 60.0  # the floor plan, metres
PIXEL_M = 0.1                    # metres per pixel
W, H = int(WIDTH_M / PIXEL_M), int(HEIGHT_M / PIXEL_M)
WALL = 3                          # wall thickness, pixels (0.3 m)
SPACING = 0.3                     # metres between robots in a group
CLEARANCE = 0.25                  # metres of free floor a robot needs around its centre


def floor_plan():
    """A grid of free (255) and wall (0) pixels: outer walls, two east-west corridors, one
    north-south corridor, rows of 10 m rooms with doors, and beds in some rooms."""
    img = [bytearray([255] * W) for _ in range(H)]

    def wall(x0, y0, x1, y1):
        """Fills the rectangle [x0, x1) x [y0, y1) given in metres (y down from the top)."""
        for y in range(max(0, int(y0 / PIXEL_M)), min(H, int(round(y1 / PIXEL_M)))):
            row = img[y]
            for x in range(max(0, int(x0 / PIXEL_M)), min(W, int(round(x1 / PIXEL_M)))):
                row[x] = 0

    def free(x0, y0, x1, y1):
        for y in range(max(0, int(y0 / PIXEL_M)), min(H, int(round(y1 / PIXEL_M)))):
            row = img[y]
            for x in range(max(0, int(x0 / PIXEL_M)), min(W, int(round(x1 / PIXEL_M)))):
                row[x] = 255

    t = WALL * PIXEL_M
    # Outer walls.
    wall(0, 0, WIDTH_M, t)
    wall(0, HEIGHT_M - t, WIDTH_M, HEIGHT_M)
    wall(0, 0, t, HEIGHT_M)
    wall(WIDTH_M - t, 0, WIDTH_M, HEIGHT_M)
    # Corridor walls: corridors at y 17-21 and 39-43 m; a north-south corridor at x 68-72 m.
    for y in (17, 21, 39, 43):
        wall(0, y, WIDTH_M, y + t)
    # Room walls every 10 m in the three rows of rooms.
    for x in range(10, 140, 10):
        for y0, y1 in ((0, 17), (21, 39), (43, 60)):
            wall(x, y0, x + t, y1)
    # Doors (1.4 m) from every room onto its corridor(s), a little off the room's middle.
    for x in range(0, 140, 10):
        d = x + 3.5 + (x // 10 % 3)
        free(d, 17, d + 1.4, 17 + t)      # top row -> corridor A
        free(d + 2, 21, d + 3.4, 21 + t)  # middle row -> corridor A
        free(d, 39, d + 1.4, 39 + t)      # middle row -> corridor B
        free(d + 2, 43, d + 3.4, 43 + t)  # bottom row -> corridor B
    # The north-south corridor through every row, and wide openings at the corridor ends.
    free(68, 0 + t, 72, HEIGHT_M - t)
    wall(68, 0, 68 + t, 17)
    wall(72 - t, 0, 72, 17)
    wall(68, 43, 68 + t, 60)
    wall(72 - t, 43, 72, 60)
    wall(68, 21, 68 + t, 39)
    wall(72 - t, 21, 72, 39)
    free(68, 21, 72, 39)
    wall(68, 21, 68 + t, 26)
    wall(68, 34, 68 + t, 39)
    wall(72 - t, 21, 72, 26)
    wall(72 - t, 34, 72, 39)
    # Beds (2 x 1 m) along the walls of the top and bottom rooms, two per room.
    for x in range(0, 140, 10):
        if 60 <= x < 80:
            continue
        for y in (2, 56.5):
            wall(x + 1.5, y, x + 2.5, y + 1.5)
            wall(x + 6.5, y, x + 7.5, y + 1.5)
    return img


def write_png(path, img):
    raw = b"".join(b"\x00" + bytes(row) for row in img)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def is_free(img, wx, wy):
    """True if the floor is free within CLEARANCE of world point (wx, wy)."""
    r = int(CLEARANCE / PIXEL_M) + 1
    cx, cy = (wx + WIDTH_M / 2) / PIXEL_M, (HEIGHT_M / 2 - wy) / PIXEL_M
    for y in range(int(cy) - r, int(cy) + r + 1):
        for x in range(int(cx) - r, int(cx) + r + 1):
            if not (0 <= x < W and 0 <= y < H) or img[y][x] == 0:
                return False
    return True


def place(img, count, rng):
    """Groups of robots on a SPACING grid, in rooms and corridors spread over the map."""
    # Group centres (world metres, origin at the map's centre, y up).
    centres = []
    for x in range(-65, 70, 10):
        centres += [(x, 21.5), (x, 0.0), (x, -21.5)]
    centres += [(x, 11.0) for x in range(-60, 70, 20)] + [(x, -11.0) for x in range(-50, 70, 20)]
    rng.shuffle(centres)
    per_group = 5 * 5
    robots = []
    for cx, cy in centres:
        side = 5
        for i in range(per_group):
            if len(robots) >= count:
                return robots
            x = cx + (i % side - (side - 1) / 2) * SPACING
            y = cy + (i // side - (side - 1) / 2) * SPACING
            if is_free(img, x, y):
                robots.append((round(x, 3), round(y, 3), rng.randrange(0, 360, 5)))
    if len(robots) < count:
        raise SystemExit(f"only {len(robots)} free places for {count} robots")
    return robots


def write_world(path, robots):
    with open(path, "w") as f:
        f.write(f"""# A swarm of {len(robots)} small robots in a 140 x 60 m hospital-like floor plan: each has three
# infrared range sensors and wanders, turning away from what it sees (swarm.xml).
# Generated by make-swarm.py (after the layout of Stage's hospital benchmark; our own map).
include "bebal/map.inc"

interval_sim 100      # ms of simulated time per step
interval_real 100     # ms of wall time per step when watched in the studio
quit_time 600

window
(
  size [ 1400 600 ]
  center [ 0 0 ]
  scale 10
)

bebal_floorplan
(
  name "hospital"
  bitmap "swarm.png"
  size [ {WIDTH_M:g} {HEIGHT_M:g} 0.5 ]
  pose [ 0 0 0 0 ]
)

# An infrared range sensor: one ray, 0-1.5 m.
define ir sensor
(
  samples 1
  range [ 0 1.5 ]
  fov 20
)

# Each robot gets its own colour (\"random\" is seeded by the robot's name).
define swarmbot position
(
  size [ 0.1 0.1 0.1 ]
  color "random"
  velocity_bounds [ -0.3 0.3 0 0 0 0 -90 90 ]
  ranger
  (
    ir ( pose [ 0 0 0 0 ] )
    ir ( pose [ 0 0 0 40 ] )
    ir ( pose [ 0 0 0 -40 ] )
  )
)

""")
        for i, (x, y, a) in enumerate(robots):
            f.write(f'swarmbot ( name "r{i}" pose [ {x:g} {y:g} 0 {a} ] )\n')


def write_controller(path, count):
    robots = "\n".join(f'    <Robot name="r{i}" host="localhost" port="{6665 + i}"/>' for i in range(count))

    def behaviour(name, condition, speed, turn):
        return f"""    <Behaviour name="{name}">
      <Conditions>
{condition}
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="{speed}"/>
          <Argument value="{turn}"/>
        </Call>
      </Calls>
    </Behaviour>"""

    def sonar(direction, test, value):
        return f"""        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_{direction}"/>
          <Constraint value="SONAR_MIN_RANGE_{test}"/>
          <Constraint value="{value}"/>
        </Condition>"""

    always = """        <Condition type="simulation">
          <Constraint value="SIM_TIME_GREATER_THAN"/>
          <Constraint value="-1"/>
        </Condition>"""
    behaviours = "\n".join([
        behaviour("avoid_front", sonar("FRONT", "SMALLER_THAN", "VAR_AVOID_RANGE"), "0", "VAR_TURN_LEFT"),
        behaviour("avoid_left", sonar("NW", "SMALLER_THAN", "VAR_AVOID_RANGE"), "VAR_AVOID_SPEED", "VAR_TURN_RIGHT"),
        behaviour("avoid_right", sonar("NE", "SMALLER_THAN", "VAR_AVOID_RANGE"), "VAR_AVOID_SPEED", "VAR_TURN_LEFT"),
        behaviour("wander", always, "VAR_WANDER_SPEED", "0"),
    ])
    with open(path, "w") as f:
        f.write(f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- The swarm example: every robot turns away from what its three infrared sensors see, else
     drives straight on. Generated by make-swarm.py. -->
<bbl>
  <Robots>
{robots}
  </Robots>
  <Behaviours>
{behaviours}
  </Behaviours>
</bbl>
""")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=1000)
    args = parser.parse_args()
    img = floor_plan()
    write_png(os.path.join(HERE, "swarm.png"), img)
    robots = place(img, args.robots, random.Random(1))
    write_world(os.path.join(HERE, "swarm.world"), robots)
    write_controller(os.path.join(HERE, "swarm.xml"), len(robots))
    print(f"wrote swarm.png ({W} x {H}), swarm.world and swarm.xml with {len(robots)} robots")


if __name__ == "__main__":
    main()
