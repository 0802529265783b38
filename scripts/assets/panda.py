"""The Panda's published kinematic, limit and inertial parameters, its hand and finger
frames, and the primitive envelopes of its links (sources cited next to each number)."""
import math

from .linalg import mat_mul, rotx, rotz, trans

PI = math.pi

# Franka's Denavit-Hartenberg parameters, Craig's (modified) convention:
# frame i from frame i-1 is RotX(alpha) * TransX(a) * RotZ(theta_i) * TransZ(d).
# Source: Franka Control Interface documentation, "Robot and interface specifications",
# section "Denavit-Hartenberg parameters" (https://frankaemika.github.io/docs/control_parameters.html;
# repository frankaemika/docs, source/control_parameters.rst).
DH = [  # (a, d, alpha) for joint 1..7, then the flange
    (0.0, 0.333, 0.0),
    (0.0, 0.0, -PI / 2),
    (0.0, 0.316, PI / 2),
    (0.0825, 0.0, PI / 2),
    (-0.0825, 0.384, -PI / 2),
    (0.0, 0.0, PI / 2),
    (0.088, 0.0, PI / 2),
    (0.0, 0.107, 0.0),  # flange (panda_link8), fixed
]

# Joint limits, Franka documentation "Limits for Panda" (same page): position (rad),
# velocity (rad/s), torque (N m).
Q_LIMITS = [(-2.8973, 2.8973), (-1.7628, 1.7628), (-2.8973, 2.8973), (-3.0718, -0.0698),
            (-2.8973, 2.8973), (-0.0175, 3.7525), (-2.8973, 2.8973)]
DQ_MAX = [2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100]
TAU_MAX = [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0]

# Inertial parameters of links 1..7 in the DH link frames (COM in m; inertia about the
# COM in kg m^2, axes parallel to the link frame), from C. Gaz, M. Cognetti, A. Oliva,
# P. Robuffo Giordano, A. De Luca, "Dynamic Identification of the Franka Emika Panda Robot
# With Retrieval of Feasible Parameters Using Penalty-Based Optimization", IEEE RA-L 4(4),
# 2019, supplementary material tables VIII and IX, as listed in the authors' repository
# marcocognetti/FrankaEmikaPandaDynModel, file matlab/ConvertDynPars2VREP/DynPars2VREP.m.
# Inertia order: Ixx, Ixy, Ixz, Iyy, Iyz, Izz.
GAZ = [
    (4.970684, (3.875e-03, 2.081e-03, 0.0),
     (7.0337e-01, -1.3900e-04, 6.7720e-03, 7.0661e-01, 1.9169e-02, 9.1170e-03)),
    (0.646926, (-3.141e-03, -2.872e-02, 3.495e-03),
     (7.9620e-03, -3.9250e-03, 1.0254e-02, 2.8110e-02, 7.0400e-04, 2.5995e-02)),
    (3.228604, (2.7518e-02, 3.9252e-02, -6.6502e-02),
     (3.7242e-02, -4.7610e-03, -1.1396e-02, 3.6155e-02, -1.2805e-02, 1.0830e-02)),
    (3.587895, (-5.317e-02, 1.04419e-01, 2.7454e-02),
     (2.5853e-02, 7.7960e-03, -1.3320e-03, 1.9552e-02, 8.6410e-03, 2.8323e-02)),
    (1.225946, (-1.1953e-02, 4.1065e-02, -3.8437e-02),
     (3.5549e-02, -2.1170e-03, -4.0370e-03, 2.9474e-02, 2.2900e-04, 8.6270e-03)),
    (1.666555, (6.0149e-02, -1.4117e-02, -1.0517e-02),
     (1.9640e-03, 1.0900e-04, -1.1580e-03, 4.3540e-03, 3.4100e-04, 5.4330e-03)),
    (7.35522e-01, (1.0517e-02, -4.252e-03, 6.1597e-02),
     (1.2516e-02, -4.2800e-04, -1.1960e-03, 1.0027e-02, -7.4100e-04, 4.8150e-03)),
]

HAND_YAW = -PI / 4     # hand about link8 z, as on the real robot
TCP_OFFSET = 0.1034    # m along the hand z axis: the TCP between the finger pads
FINGER_BASE = 0.0584   # m along the hand z axis: finger joint origin
FINGER_TRAVEL = 0.04   # m per finger (80 mm maximum opening)

WHITE = ("panda_white", (0.95, 0.95, 0.95, 1.0))
GREY = ("panda_grey", (0.55, 0.55, 0.58, 1.0))
DARK = ("panda_dark", (0.18, 0.18, 0.2, 1.0))


def dh_transform(a, d, alpha, theta=0.0):
    return mat_mul(mat_mul(rotx(alpha), trans(a, 0, 0)), mat_mul(rotz(theta), trans(0, 0, d)))


def dh_origin(a, d, alpha):
    """URDF origin (xyz, rpy) equal to RotX(alpha) TransX(a) TransZ(d), joint about z."""
    xyz = (a, -d * math.sin(alpha), d * math.cos(alpha))
    T = mat_mul(trans(*xyz), rotx(alpha))
    ref = dh_transform(a, d, alpha)
    for i in range(4):
        for j in range(4):
            assert abs(T[i][j] - ref[i][j]) < 1e-12
    return xyz, (alpha, 0.0, 0.0)


def arm_frames_q0():
    """World poses at q = 0 of panda_link0..panda_link8."""
    T = [trans(0, 0, 0)]
    for a, d, alpha in DH:
        T.append(mat_mul(T[-1], dh_transform(a, d, alpha)))
    return T


# Collision/visual envelopes, written in the WORLD frame with the arm at q = 0 (straight
# up: joint 2 at z 0.333, elbow joint 4 at x 0.0825 z 0.649, wrist joint 6 at z 1.033,
# joint 7 axis at x 0.088 pointing down, flange at z 0.926) and converted to link frames.
# ("cyl", p0, p1, r) | ("sph", c, r) | ("box", lo, hi). Links are about 0.06 m in radius.
ENVELOPES = {
    "panda_link0": [("cyl", (-0.03, 0.0, 0.0), (-0.03, 0.0, 0.14), 0.095, GREY)],
    "panda_link1": [("cyl", (0.0, 0.0, 0.13), (0.0, 0.0, 0.333), 0.065, WHITE),
                    ("sph", (0.0, 0.0, 0.333), 0.068, WHITE)],
    "panda_link2": [("cyl", (0.0, -0.07, 0.333), (0.0, 0.07, 0.333), 0.065, WHITE),
                    ("cyl", (0.0, 0.0, 0.333), (0.0, 0.0, 0.46), 0.06, WHITE)],
    "panda_link3": [("cyl", (0.0, 0.0, 0.44), (0.0, 0.0, 0.649), 0.06, WHITE),
                    ("sph", (0.0, 0.0, 0.649), 0.06, WHITE),
                    ("cyl", (0.0825, -0.06, 0.649), (0.0825, 0.06, 0.649), 0.06, GREY)],
    "panda_link4": [("cyl", (0.0825, -0.06, 0.649), (0.0825, 0.06, 0.649), 0.06, GREY),
                    ("cyl", (0.0825, 0.0, 0.649), (0.0, 0.0, 0.735), 0.058, WHITE)],
    "panda_link5": [("cyl", (0.0, 0.0, 0.715), (0.0, 0.0, 0.845), 0.06, WHITE),
                    ("cyl", (-0.01, 0.0, 0.835), (-0.01, 0.0, 1.033), 0.045, WHITE)],
    "panda_link6": [("cyl", (-0.01, -0.055, 1.033), (-0.01, 0.055, 1.033), 0.05, GREY),
                    ("cyl", (-0.01, 0.0, 1.033), (0.088, 0.0, 1.033), 0.045, WHITE),
                    ("cyl", (0.088, 0.0, 0.995), (0.088, 0.0, 1.078), 0.045, WHITE)],
    "panda_link7": [("cyl", (0.088, 0.0, 0.928), (0.088, 0.0, 0.995), 0.045, WHITE)],
}
