import math
# (a, b, rest, min, max) of the human's bends: a, b the attachments (half each bone), degrees.
BENDS = {
    'elbow': (0.165, 0.2599 / 2, 170.0, 35.0, 180.0),
    'knee': (0.225, 0.4116 / 2, 174.9819, 40.0, 180.0),
    'ankle': (0.4116 / 2, 0.205 / 2, 102.0025, 82.0, 152.0),
    'clavicle': (0.16 / 2, 0.1811 / 2, 83.6598, 74.0, 124.0),
}
def d(a, b, deg):
    return math.sqrt(a * a + b * b - 2 * a * b * math.cos(math.radians(deg)))
def command(joint, angle, rest=None):
    """(muscle action, command) that holds the bend at joint angle `angle` (degrees)."""
    a, b, r, lo, hi = BENDS[joint]
    r = rest if rest is not None else r
    dr = d(a, b, r)
    if angle <= r:
        return 'flex', (dr - d(a, b, angle)) / (dr - d(a, b, lo))
    return 'extend', (d(a, b, angle) - dr) / (d(a, b, hi) - dr)
