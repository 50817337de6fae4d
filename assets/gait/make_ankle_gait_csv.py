#!/usr/bin/env python3
"""Writes ankle_gait.csv (t,theta) from the key values of the normal-gait sagittal
ankle angle below (README.md says where they come from). A periodic Catmull-Rom
curve through the key values, sampled at 101 points over one stride."""
import math

STRIDE_S = 1.1  # one stride at natural cadence (about 105 steps/min)
# (percent of stride from heel strike, ankle angle in degrees, dorsiflexion positive)
KEY_VALUES = [
    (0, 0.0), (7, -5.5), (15, 0.0), (30, 5.5), (45, 10.0), (52, 7.5), (57, 0.0),
    (62, -17.0), (70, -9.0), (77, -1.0), (85, 1.5), (92, 1.0),
]


def angle_at(percent):
    """Periodic Catmull-Rom interpolation of KEY_VALUES at `percent` in [0, 100]."""
    n = len(KEY_VALUES)
    xs = [p for p, _ in KEY_VALUES]
    i = max(k for k in range(n) if xs[k] <= percent)
    def point(k):
        p, a = KEY_VALUES[k % n]
        return p + 100.0 * (k // n), a
    x0, y0 = point(i - 1 + n) if i == 0 else point(i - 1)
    if i == 0:
        x0 -= 100.0
    x1, y1 = point(i)
    x2, y2 = point(i + 1)
    x3, y3 = point(i + 2)
    s = (percent - x1) / (x2 - x1)
    # Non-uniform knots: tangents from the neighbours' slopes.
    m1 = ((y2 - y1) / (x2 - x1) + (y1 - y0) / (x1 - x0)) / 2.0 * (x2 - x1)
    m2 = ((y3 - y2) / (x3 - x2) + (y2 - y1) / (x2 - x1)) / 2.0 * (x2 - x1)
    h00 = 2 * s**3 - 3 * s**2 + 1
    h10 = s**3 - 2 * s**2 + s
    h01 = -2 * s**3 + 3 * s**2
    h11 = s**3 - s**2
    return h00 * y1 + h10 * m1 + h01 * y2 + h11 * m2


def main():
    with open("ankle_gait.csv", "w") as out:
        out.write("t,theta\n")
        for k in range(101):
            percent = float(k)
            degrees = angle_at(percent) if k < 100 else KEY_VALUES[0][1]
            out.write(f"{STRIDE_S * percent / 100.0:.4f},{math.radians(degrees):.6f}\n")


if __name__ == "__main__":
    main()
