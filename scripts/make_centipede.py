#!/usr/bin/env python3
"""Writes models/centipede.xml: a 70-bone giant centipede (Scolopendra-like), the big rig of the
crowd benchmark and tests. Run from the repository root: python3 scripts/make_centipede.py"""
import math

SEGMENTS = 10        # trunk segments, each with one pair of legs: 10 + 10 * 2 * 3 = 70 bones
SEGMENT = 0.022      # m, trunk segment length (a 22 cm animal)
HEIGHT = 0.012       # m, trunk above the ground
COXA, FEMUR, TIBIA = 0.006, 0.016, 0.019  # m, leg bone lengths


def fmt(v):
    return " ".join(f"{x:.5f}".rstrip("0").rstrip(".") if abs(x) > 5e-6 else "0" for x in v)


def add(p, d, length):
    n = math.sqrt(sum(x * x for x in d))
    return tuple(p[i] + d[i] * length / n for i in range(3))


bones, tendons, muscles = [], [], []
z0 = SEGMENTS * SEGMENT / 2
end = (0.0, HEIGHT, z0)
for i in range(SEGMENTS):
    tid = f"trunk_{i}"
    start = end
    end = (0.0, HEIGHT, z0 - (i + 1) * SEGMENT)
    if i == 0:
        bones.append(f'  <bone id="{tid}" start="{fmt(start)}" end="{fmt(end)}"/>')
    else:
        bones.append(f'  <bone id="{tid}" parent="trunk_{i - 1}" end="{fmt(end)}"/>')
        # Straight joints bend one way only: alternate the axis so the body can make an S.
        axis = "0 1 0" if i % 2 else "0 -1 0"
        tendons.append(f'  <tendon id="{tid}_bend" start="trunk_{i - 1}" end="{tid}" axis="{axis}" '
                       f'min_angle="155" max_angle="180"/>')
        muscles.append(f'  <muscle id="{tid}_lateral" bone="trunk_{i - 1}" tendon="{tid}_bend" '
                       f'radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>')
        muscles.append(f'  <muscle id="{tid}_return" bone="{tid}" tendon="{tid}_bend" action="extend" '
                       f'radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>')
    # Legs sweep further back along the body, as in the real animal.
    sweep = math.radians(-10 + 30 * i / (SEGMENTS - 1))
    for side, sx in (("l", 1.0), ("r", -1.0)):
        out = (sx * math.cos(sweep), 0.0, -math.sin(sweep))  # horizontal, away from the body
        coxa = add(end, (out[0], -0.15, out[2]), COXA)
        femur = add(coxa, (0.55 * out[0], 0.83, 0.55 * out[2]), FEMUR)
        tibia = add(femur, (0.35 * out[0], -0.94, 0.35 * out[2]), TIBIA)
        leg = f"{side}{i}"
        bones.append(f'  <bone id="coxa_{leg}" parent="{tid}" end="{fmt(coxa)}"/>')
        bones.append(f'  <bone id="femur_{leg}" parent="coxa_{leg}" end="{fmt(femur)}"/>')
        bones.append(f'  <bone id="tibia_{leg}" parent="femur_{leg}" end="{fmt(tibia)}"/>')
        # Rest angles (degrees), computed so that the limits bracket them.
        def angle(a, b, c):
            u = [a[k] - b[k] for k in range(3)]
            v = [c[k] - b[k] for k in range(3)]
            d = sum(u[k] * v[k] for k in range(3)) / math.sqrt(sum(x * x for x in u) * sum(x * x for x in v))
            return math.degrees(math.acos(d))
        for joint, (a, b, c, lo, hi, pb, cb, fl, ex) in {
            "swing": (start, end, coxa, 35, 40, tid, f"coxa_{leg}", "promotor", "remotor"),
            "lift": (end, coxa, femur, 30, 30, f"coxa_{leg}", f"femur_{leg}", "levator", "depressor"),
            "knee": (coxa, femur, tibia, 35, 30, f"femur_{leg}", f"tibia_{leg}", "flexor", "extensor"),
        }.items():
            rest = angle(a, b, c)
            lo_a, hi_a = max(5.0, rest - lo), min(180.0, rest + hi)
            name = f"{joint}_{leg}"
            tendons.append(f'  <tendon id="{name}" start="{pb}" end="{cb}" '
                           f'min_angle="{lo_a:.1f}" max_angle="{hi_a:.1f}"/>')
            muscles.append(f'  <muscle id="{name}_{fl}" bone="{cb}" tendon="{name}" radius="0.0012" '
                           f'activation_time="0.03" deactivation_time="0.05"/>')
            muscles.append(f'  <muscle id="{name}_{ex}" bone="{cb}" tendon="{name}" action="extend" '
                           f'radius="0.001" activation_time="0.03" deactivation_time="0.05"/>')

header = f"""<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled model: a giant centipede (Scolopendra-like), 22 cm long, 70 bones. Written by
  scripts/make_centipede.py; edit the script and run it again rather than this file.

  Conventions (docs/format.md): Y up, right-handed, metres, degrees. The head is at +z; legs
  ending in _l are on the left (+x), _r on the right (-x); the number is the trunk segment.

  Trunk: {SEGMENTS} segments in a straight chain, {HEIGHT * 100:.1f} cm above the ground. A hinge cannot pass
  through straight, so each trunk joint bends one way; the axes alternate up and down the body so
  that the lateral muscles together make the S-shaped wave of a running centipede.
  Legs: one pair a segment, each coxa -> femur -> tibia, swept further back toward the tail. Three
  hinges a leg: swing (trunk -> coxa, in the horizontal plane: promotor forward, remotor back),
  lift (coxa -> femur: levator, depressor) and knee (femur -> tibia: flexor, extensor).
-->
<skeleton name="centipede" version="1">"""
with open("models/centipede.xml", "w") as f:
    f.write("\n".join([header, *bones, "", *tendons, "", *muscles, "</skeleton>", ""]))
