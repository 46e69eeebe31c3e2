#!/usr/bin/env python3
"""Writes the plain-XML sources of parkrl's SUMO lot templates.

For each lot in sumo_net/<lot>/: <lot>.nod.xml and <lot>.edg.xml (built into
<lot>.net.xml by netconvert, see build_nets.sh) and <lot>.add.xml with the
parkingArea, space, wall (poly) and marker (poi) definitions.

Geometry conventions (parkrl's ground frame = SUMO's x, y in metres):
a <space x y angle> puts the front of a parked car at (x, y), heading
(angle - 90) degrees counter-clockwise from +x (measured against libsumo
1.15; see src/sumo/placement.h).
"""
import math
import os
import sys

HEADER = '<?xml version="1.0" encoding="UTF-8"?>\n'
SCHEMA = 'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/{}"'


def num(v):
    text = f"{v:.4f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def space(cx, cy, heading_deg, width, length, name=None):
    """A <space> for a slot centred at (cx, cy) whose parked car faces heading_deg."""
    h = math.radians(heading_deg)
    fx, fy = cx + 0.5 * length * math.cos(h), cy + 0.5 * length * math.sin(h)
    angle = (heading_deg + 90.0) % 360.0
    extra = f' name="{name}"' if name else ""
    return f'        <space x="{num(fx)}" y="{num(fy)}" width="{num(width)}" length="{num(length)}" angle="{num(angle)}"{extra}/>\n'


def wall(id_, kind, cx, cy, length_x, width_y):
    x0, x1, y0, y1 = cx - length_x / 2, cx + length_x / 2, cy - width_y / 2, cy + width_y / 2
    shape = f"{num(x0)},{num(y0)} {num(x1)},{num(y0)} {num(x1)},{num(y1)} {num(x0)},{num(y1)}"
    return f'    <poly id="{id_}" type="parkrl.{kind}" color="gray" fill="1" shape="{shape}"/>\n'


def write(dirname, name, nodes, edges, additional):
    os.makedirs(dirname, exist_ok=True)
    with open(os.path.join(dirname, f"{name}.nod.xml"), "w") as f:
        f.write(HEADER + f"<nodes {SCHEMA.format('nodes_file.xsd')}>\n")
        for nid, x, y in nodes:
            f.write(f'    <node id="{nid}" x="{num(x)}" y="{num(y)}" type="dead_end"/>\n')
        f.write("</nodes>\n")
    with open(os.path.join(dirname, f"{name}.edg.xml"), "w") as f:
        f.write(HEADER + f"<edges {SCHEMA.format('edges_file.xsd')}>\n")
        for e in edges:
            f.write("    " + e + "\n")
        f.write("</edges>\n")
    with open(os.path.join(dirname, f"{name}.add.xml"), "w") as f:
        f.write(HEADER + f"<additional {SCHEMA.format('additional_file.xsd')}>\n")
        f.write(additional)
        f.write("</additional>\n")


def bay(root):
    # A two-way aisle (2 x 3.25 m = 6.5 m) with a row of 20 perpendicular
    # 2.5 x 5.0 m slots on each side; walls behind both rows.
    add = '    <parkingArea id="north" lane="aisle_w_0" roadsideCapacity="0" width="2.5" length="5">\n'
    for k in range(20):
        add += space(6.25 + 2.5 * k, 5.75, 90.0, 2.5, 5.0)
    add += "    </parkingArea>\n"
    add += '    <parkingArea id="south" lane="aisle_e_0" roadsideCapacity="0" width="2.5" length="5">\n'
    for k in range(20):
        add += space(6.25 + 2.5 * k, -5.75, -90.0, 2.5, 5.0)
    add += "    </parkingArea>\n"
    add += wall("wall_north", "wall", 30, 8.5, 60, 0.5)
    add += wall("wall_south", "wall", 30, -8.5, 60, 0.5)
    write(os.path.join(root, "bay"), "bay", [("w", 0, 0), ("e", 60, 0)],
          ['<edge id="aisle_e" from="w" to="e" numLanes="1" width="3.25" speed="3"/>',
           '<edge id="aisle_w" from="e" to="w" numLanes="1" width="3.25" speed="3"/>'], add)


def parallel(root):
    # A two-way street (2 x 3.5 m). South: curbside parking from
    # roadsideCapacity (10 spaces of 6 m, 2.2 m wide). North: the same as
    # explicit <space> elements, cars facing the westbound traffic.
    add = '    <parkingArea id="curb_south" lane="street_e_0" startPos="10" endPos="70" roadsideCapacity="10" width="2.2"/>\n'
    add += '    <parkingArea id="curb_north" lane="street_w_0" startPos="10" endPos="70" roadsideCapacity="0" width="2.2" length="6">\n'
    for k in range(10):
        add += space(13.0 + 6.0 * k, 4.6, 180.0, 2.2, 6.0)
    add += "    </parkingArea>\n"
    add += wall("curb_south", "curb", 40, -5.85, 80, 0.3)
    add += wall("curb_north", "curb", 40, 5.85, 80, 0.3)
    write(os.path.join(root, "parallel"), "parallel", [("w", 0, 0), ("e", 80, 0)],
          ['<edge id="street_e" from="w" to="e" numLanes="1" width="3.5" speed="8"/>',
           '<edge id="street_w" from="e" to="w" numLanes="1" width="3.5" speed="8"/>'], add)


def angled(root):
    # A one-way fishbone aisle (4.0 m) with 45-degree stalls (2.5 x 5.0 m) on
    # both sides. South: roadsideCapacity with angle 135 (stalls entered by a
    # 45-degree right turn). North: the mirror image as explicit spaces.
    w, l, n, start = 2.5, 5.0, 14, 5.0
    spacing = w / math.sin(math.radians(45))
    end = start + n * spacing
    add = (f'    <parkingArea id="south" lane="aisle_0" startPos="{num(start)}" endPos="{num(end)}" '
           f'roadsideCapacity="{n}" angle="135" width="{num(w)}" length="{num(l)}"/>\n')
    add += f'    <parkingArea id="north" lane="aisle_0" startPos="{num(start)}" endPos="{num(end)}" roadsideCapacity="0" width="{num(w)}" length="{num(l)}">\n'
    # Mirror of the south stalls: SUMO puts their fronts at y = -(2 + w/2) + (w/2)(1 - cos 45).
    front_y = 2.0 + w / 2 - (w / 2) * (1 - math.cos(math.radians(45)))
    h = math.radians(-135.0)
    for k in range(n):
        fx = start + spacing * (k + 0.5)
        cx, cy = fx - 0.5 * l * math.cos(h), front_y - 0.5 * l * math.sin(h)
        add += space(cx, cy, -135.0, w, l)
    add += "    </parkingArea>\n"
    add += wall("wall_north", "wall", 32, 7.6, 64, 0.5)
    add += wall("wall_south", "wall", 32, -7.6, 64, 0.5)
    write(os.path.join(root, "angled"), "angled", [("w", 0, 0), ("e", 64, 0)],
          ['<edge id="aisle" from="w" to="e" numLanes="1" width="4.0" speed="3" spreadType="center"/>'], add)


def rarlap(root):
    # The reference paper's Unity scene (docs/rarlap/paper.md): four
    # walls, six parked cars (1.8 x 4.5 m, nose +Y), the target between the
    # cars at x = -5.34 and 2.04, the milestone and the start pose.
    cars = [(-5.34, -6.51), (2.04, -6.86), (5.144, -6.53), (8.37, -7.49), (11.33, -7.49), (14.6, -7.49)]
    add = '    <parkingArea id="row" lane="aisle_0" roadsideCapacity="0" width="2.9" length="5">\n'
    add += space(cars[0][0], cars[0][1], 90.0, 2.9, 5.0, "p0")
    add += space(-1.5, -7.21, 90.0, 3.5, 5.0, "target")
    for i, (x, y) in enumerate(cars[1:], start=1):
        add += space(x, y, 90.0, 2.9, 5.0, f"p{i}")
    add += "    </parkingArea>\n"
    add += wall("wall_bottom", "wall", 5.16, -15.04, 37.3, 1.0)
    add += wall("wall_top", "wall", 5.68, 13.91, 39.0, 1.0)
    add += wall("wall_left", "wall", -13.08, -0.76, 5.0, 30.0)
    add += wall("wall_right", "wall", 23.26, -0.72, 4.0, 29.0)
    # SUMO POI angles are navigation degrees: 270 = west = the paper's 180 deg.
    add += '    <poi id="start" type="parkrl.start" x="16.67" y="3.16" angle="270"/>\n'
    add += ('    <poi id="milestone" type="parkrl.milestone" x="5.34" y="2.79">\n'
            '        <param key="radius_m" value="0.5"/>\n    </poi>\n')
    write(os.path.join(root, "rarlap"), "rarlap", [("e", 20.5, 3.16), ("w", -10.0, 3.16)],
          ['<edge id="aisle" from="e" to="w" numLanes="1" width="7.0" speed="3" spreadType="center"/>'], add)


if __name__ == "__main__":
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "sumo_net")
    for make in (bay, parallel, angled, rarlap):
        make(root)
