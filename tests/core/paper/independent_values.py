#!/usr/bin/env python3
"""Values the paper tests expect, computed from the paper's tables without drillcal's code.

Pure Python (own rotation matrices, no project code): run it to check the expected values in
tests/core/paper/reproduction_test.cpp and tests/core/calibration/plate_scale_test.cpp.
"""
import math

# Table 1: plate holes P1..P5 (px); d12..d15 = 10 mm. The scale is the mean of |P1 Pk| / 10 mm.
t1 = [(872.5, 594.5), (437.25, 344.5), (1120.5, 158.25), (623.5, 1028.5), (1307.25, 842)]
print("plate scale from d12..d15: %.5f px/mm" % (sum(math.dist(t1[0], q) for q in t1[1:]) / 4 / 10))


# Table 7 -> Table 8: the pixel scale the conversion used. KUKA's R = Rz(A) Ry(B) Rx(C); the
# camera looks along tool X with head x = tool y, head y = tool z; the hole's lateral offset in
# the head is -(px - (800, 600)) / s, so s = sum(-off . head_xy) / sum(|head_xy|^2).
def rz(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


poses = [(185.09, -2609.33, 1689.50, -89.99, 0.026, 0.0259),
         (215.49, -2609.37, 1689.62, -89.99, 0.021, 0.020),
         (185.57, -2609.41, 1659.88, -90.00, 0.021, 0.024)]
px = [(855.5, 573.5), (881.75, 585.0), (889.5, 590.75)]
t8 = [(183.894, -2608.07, 1690.07), (213.73, -2608.31, 1689.94), (183.64, -2608.34, 1660.08)]
num = den = 0.0
for p, q, h in zip(poses, px, t8):
    r = mul(mul(rz(math.radians(p[3])), ry(math.radians(p[4]))), rx(math.radians(p[5])))
    v = [h[i] - p[i] for i in range(3)]
    tool = [sum(r[k][i] * v[k] for k in range(3)) for i in range(3)]  # R^T v
    head = (tool[1], tool[2])
    off = (q[0] - 800.0, q[1] - 600.0)
    num += -(off[0] * head[0] + off[1] * head[1])
    den += head[0] ** 2 + head[1] ** 2
print("Table 7 -> 8 pixel scale: %.5f px/mm" % (num / den))
