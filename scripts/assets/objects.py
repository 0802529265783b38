"""The objects and supports (dimensions in metres) and the header line of each file."""
import math

from .mesh import Mesh
from .shapes import arc, box, cylinder_z, ellipsoid, revolve, tube

N_AROUND = 48  # facets around revolved bodies; divisible by 4 -> exact bounding boxes


def make_mug():
    m = Mesh("mug")
    R, H, wall, bottom = 0.0375, 0.080, 0.004, 0.008
    m.add(revolve([(0.0, 0.0), (R - 0.0035, 0.0), (R, 0.0035), (R, H), (R - wall, H),
                   (R - wall, bottom + 0.002), (R - wall - 0.002, bottom), (0.0, bottom)], N_AROUND))
    # Handle on +y: a D-shaped tube in the y-z plane whose ends sit inside the wall.
    y_attach = R - wall / 2.0
    path = arc((0.0, y_attach, 0.042), 0.028, 0.024, math.pi / 2, -math.pi / 2, 20, "yz")
    m.add(tube(path, 0.0055, 16, first_normal=(1.0, 0.0, 0.0)))
    return m


def make_bottle():
    m = Mesh("bottle")
    m.add(revolve([(0.0, 0.0), (0.029, 0.0), (0.0315, 0.001), (0.0325, 0.0035), (0.0325, 0.150),
                   (0.0315, 0.158), (0.028, 0.166), (0.022, 0.174), (0.017, 0.180), (0.014, 0.185),
                   (0.0135, 0.190), (0.0135, 0.196), (0.0150, 0.1965), (0.0150, 0.2190),
                   (0.0140, 0.2200), (0.0, 0.2200)], N_AROUND))
    return m


def make_toy_horse():
    m = Mesh("toy_horse")
    m.add(ellipsoid((-0.004, 0.0, 0.060), (0.036, 0.019, 0.017), 24, 12))  # body
    for x in (0.020, -0.028):  # legs: front pair, hind pair
        for y in (0.010, -0.010):
            m.add(cylinder_z(x, y, 0.0, 0.058, 0.0055, 16))
    m.add(tube([(0.018, 0.0, 0.062), (0.031, 0.0, 0.076), (0.042, 0.0, 0.087)],
               [0.0095, 0.0085, 0.0070], 16, first_normal=(0.0, 1.0, 0.0)))  # neck
    m.add(ellipsoid((0.049, 0.0, 0.088), (0.013, 0.0075, 0.008), 16, 8))  # head, toward +x
    for y in (0.004, -0.004):  # ears
        m.add(cylinder_z(0.043, y, 0.091, 0.100, 0.0022, 8))
    m.add(tube([(-0.034, 0.0, 0.066), (-0.046, 0.0, 0.058), (-0.052, 0.0, 0.047),
                (-0.0545, 0.0, 0.036)], [0.0040, 0.0035, 0.0030, 0.0025], 12,
               first_normal=(0.0, 1.0, 0.0)))  # tail
    return m


def make_kettle():
    m = Mesh("kettle")
    m.add(revolve([(0.0, 0.0), (0.084, 0.0), (0.092, 0.006), (0.098, 0.020), (0.100, 0.045),
                   (0.099, 0.065), (0.094, 0.090), (0.084, 0.112), (0.070, 0.130), (0.056, 0.142),
                   (0.058, 0.146), (0.050, 0.150), (0.035, 0.156), (0.016, 0.160), (0.012, 0.162),
                   (0.012, 0.170), (0.018, 0.174), (0.016, 0.180), (0.0, 0.180)], N_AROUND))
    # Handle on -x, in the x-z plane: grasped across its 22 mm tube.
    path = [(-0.055, 0.0, 0.120)] + arc((-0.085, 0.0, 0.075), 0.065, 0.045,
                                        math.pi / 2, 3 * math.pi / 2, 24, "xz")
    path.append((-0.075, 0.0, 0.030))
    m.add(tube(path, 0.011, 16, first_normal=(0.0, 1.0, 0.0)))
    # Spout toward +x (the front), rising from inside the belly.
    m.add(tube([(0.060, 0.0, 0.030), (0.090, 0.0, 0.040), (0.112, 0.0, 0.057), (0.129, 0.0, 0.080),
                (0.141, 0.0, 0.101), (0.149, 0.0, 0.118)],
               [0.016, 0.015, 0.013, 0.011, 0.0095, 0.008], 16, first_normal=(0.0, 1.0, 0.0)))
    return m


def make_small_box():
    m = Mesh("small_box")
    m.add(box((-0.050, -0.030, 0.0), (0.050, 0.030, 0.040)))
    return m


def make_table():
    m = Mesh("table")
    m.add(box((-0.60, -0.40, 0.70), (0.60, 0.40, 0.74)))  # top, 4 cm thick
    for x in (0.52, -0.57):
        for y in (0.32, -0.37):
            m.add(box((x, y, 0.0), (x + 0.05, y + 0.05, 0.705)))  # legs 5 x 5 cm, 3 cm inset
    return m


def make_support_box():
    m = Mesh("box")
    m.add(box((-0.15, -0.15, 0.0), (0.15, 0.15, 0.20)))
    return m


# name -> builder; each mesh's file goes under objects/ or supports/
OBJECTS = {
    "mug": make_mug,
    "bottle": make_bottle,
    "toy_horse": make_toy_horse,
    "kettle": make_kettle,
    "small_box": make_small_box,
}
SUPPORTS = {"table": make_table, "box": make_support_box}

HEADERS = {
    "mug": "Mug, 8 cm tall, 7.5 cm outer diameter, hollow (4 mm wall, 8 mm bottom); handle on +y.",
    "bottle": "Bottle, 22 cm tall, 6.5 cm diameter, shoulder, neck and cap; solid.",
    "toy_horse": "Toy horse, 12 cm long (x), 10 cm tall: body, 4 legs, neck, head toward +x, ears, tail.",
    "kettle": "Kettle, 20 cm body diameter, 18 cm tall (lid knob); spout toward +x, side handle on -x.",
    "small_box": "Small box, 10 x 6 x 4 cm (x, y, z).",
    "table": "Table: top 1.2 x 0.8 m, 4 cm thick, surface at 0.74 m; four 5 x 5 cm legs. Origin at floor centre.",
    "box": "Support box 0.30 x 0.30 x 0.20 m; origin at the bottom centre.",
}
