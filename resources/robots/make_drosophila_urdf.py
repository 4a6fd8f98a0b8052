#!/usr/bin/env python3
"""Writes drosophila.urdf: the Drosophila-inspired hexapod of docs/MODEL.md §5 (units mm, mg, s).

Run it again after changing a number below; the URDF is what the simulator reads.
Geometry follows docs/MODEL.md §4-§5 (NeuroMechFly proportions): the leg plane yaws about a
vertical axis at the coxa base; the coxa link is rigid at -60 deg elevation; femur and tibia
pitch in the leg plane; the tarsus is rigid, bent +35 deg from the tibia.

The URDF's zero pose is the primitives' neutral pose (their offsets), so every joint works
in a range well inside (-180, 180) deg. The <hexafly:command> element of each joint says how
the controller's command maps to the joint: q = command_deg - zero_deg (docs/MODEL.md §4 joint
convention: coxa = psi, femur = alpha_f + 60, tibia = -kappa). Capsules are a hexafly
extension of URDF (<capsule radius length/>, axis along the shape's local z like URDF's
<cylinder>; length is the cylindrical part, the caps add a radius at each end).
"""
import math

BODY_LENGTH = 2.5                 # mm, head tip to abdomen tip (BL)
BASE_Z = -0.35                    # mm, coxa bases below the thorax origin (coplanar)
SEGMENT_MASS = 0.005              # mg per leg segment (>= 0.003, docs/MODEL.md §5)
LEG_RADIUS = {"coxa": 0.045, "femur": 0.04, "tibia": 0.03}
FOOT_RADIUS = 0.03                # mm, tarsus-tip contact sphere
TARSUS_BEND = 35.0
COXA_ELEVATION = -60.0
SERVO_EFFORT = 5.0e4              # nN*mm (mg mm^2 / s^2), ~5x body-weight torque
SERVO_VELOCITY = 12.0             # rad/s
Y_FROM_Z = -math.pi / 2           # roll that turns a z-axis capsule onto the y axis
MARGIN = 15.0                     # deg beyond the primitives' range for the joint stops

LEGS = {  # base x, base y (left), coxa, femur, tibia, tarsus lengths (mm)
    "front": (-0.161, 0.172, 0.365, 0.705, 0.518, 0.68),
    "middle": (-0.557, 0.125, 0.181, 0.784, 0.667, 0.72),
    "hind": (-0.784, 0.087, 0.199, 0.836, 0.684, 0.80),
}
# Primitive table (docs/MODEL.md §4): offset, |gains| sum, lift; used for the neutral pose and stops.
PRIM = {
    "front": dict(psi=(10.0, 43.32, 0), af=(73.17, 11.10 + 11.47, 20), k=(144.86, 15.16 + 15.22, 0)),
    "middle": dict(psi=(0.0, 34.70, 0), af=(51.52, 6.80, 20), k=(119.22, 10.66, 0)),
    "hind": dict(psi=(-15.0, 30.33, 0), af=(41.34, 12.45 + 15.96, 20), k=(100.98, 19.31 + 25.05, 0)),
}
LEG_IDS = [("L1", "front", 1), ("R1", "front", -1), ("L2", "middle", 1),
           ("R2", "middle", -1), ("L3", "hind", 1), ("R3", "hind", -1)]

# Fused body: (name, shape, centre x, z, radius, length along x, mass mg). The fly's own
# distribution (thorax 0.307, head 0.148, abdomen 0.450 mg) puts the centre of mass at
# x = -0.86 mm, behind the middle of the feet's workspace (x = -0.57 mm): at a 1.5 s step
# the robot walks quasi-statically and tips backwards onto its abdomen. The robot keeps the
# fly's total mass but carries more of it in the thorax: centre of mass at x = -0.6 mm.
BODY_PARTS = [
    ("head", "sphere", 0.20, 0.05, 0.25, 0.0, 0.170),
    ("thorax", "capsule", -0.45, 0.0, 0.30, 0.90, 0.500),
    ("abdomen", "capsule", -1.55, 0.05, 0.25, 0.50, 0.240),
]


def f(x):
    return f"{x:.6g}"


def capsule_inertia(m, r, l):
    """Solid cylinder of length l + 4r/3 approximation; axis y. Returns ixx, iyy, izz."""
    L = l + 4.0 * r / 3.0
    ia = 0.5 * m * r * r
    it = m * (3 * r * r + L * L) / 12.0
    return it, ia, it


def body_link():
    mass = sum(p[6] for p in BODY_PARTS)
    cx = sum(p[6] * p[2] for p in BODY_PARTS) / mass
    cz = sum(p[6] * p[3] for p in BODY_PARTS) / mass
    ixx = iyy = izz = 0.0
    for name, shape, x, z, r, l, m in BODY_PARTS:
        if shape == "sphere":
            a = b = c = 0.4 * m * r * r
        else:  # capsule along x: axial = ixx
            t, ax, _ = capsule_inertia(m, r, l)
            a, b, c = ax, t, t
        dx, dz = x - cx, z - cz
        ixx += a + m * dz * dz
        iyy += b + m * (dx * dx + dz * dz)
        izz += c + m * dx * dx
    out = ['  <link name="body">',
           f'    <inertial><origin xyz="{f(cx)} 0 {f(cz)}" rpy="0 0 0"/><mass value="{f(mass)}"/>'
           f'<inertia ixx="{f(ixx)}" ixy="0" ixz="0" iyy="{f(iyy)}" iyz="0" izz="{f(izz)}"/></inertial>']
    for name, shape, x, z, r, l, m in BODY_PARTS:
        rpy = "0 1.5707963 0" if shape == "capsule" else "0 0 0"  # capsule axis z -> x
        geo = f'<sphere radius="{f(r)}"/>' if shape == "sphere" else f'<capsule radius="{f(r)}" length="{f(l)}"/>'
        for kind in ("visual", "collision"):
            out.append(f'    <{kind} name="{name}"><origin xyz="{f(x)} 0 {f(z)}" rpy="{rpy}"/>'
                       f'<geometry>{geo}</geometry></{kind}>')
    out.append("  </link>")
    return out


def segment_link(name, length, radius, side, extra=()):
    """Link along local +y (left) or -y (right), capsule from the joint to the tip."""
    it, ia, _ = capsule_inertia(SEGMENT_MASS, radius, length)
    cy = side * length / 2
    out = [f'  <link name="{name}">',
           f'    <inertial><origin xyz="0 {f(cy)} 0" rpy="0 0 0"/><mass value="{f(SEGMENT_MASS)}"/>'
           f'<inertia ixx="{f(it)}" ixy="0" ixz="0" iyy="{f(ia)}" iyz="0" izz="{f(it)}"/></inertial>',
           f'    <visual><origin xyz="0 {f(cy)} 0" rpy="{f(Y_FROM_Z)} 0 0"/><geometry><capsule radius="{f(radius)}" '
           f'length="{f(length)}"/></geometry></visual>']
    out.extend(extra)
    out.append("  </link>")
    return out


def joint(name, parent, child, xyz, rpy, axis, lo, hi, command, zero):
    return [f'  <joint name="{name}" type="revolute">',
            f'    <parent link="{parent}"/><child link="{child}"/>',
            f'    <origin xyz="{" ".join(f(v) for v in xyz)}" rpy="{" ".join(f(v) for v in rpy)}"/>',
            f'    <axis xyz="{" ".join(f(v) for v in axis)}"/>',
            f'    <limit lower="{f(math.radians(lo))}" upper="{f(math.radians(hi))}" effort="{f(SERVO_EFFORT)}" '
            f'velocity="{f(SERVO_VELOCITY)}"/>',
            f'    <hexafly:command name="{command}" zero_deg="{f(zero)}"/>',
            "  </joint>"]


def leg(leg_id, kind, side):
    bx, by, lc, lf, lt, ls = LEGS[kind]
    p = PRIM[kind]
    psi0, apsi, _ = p["psi"]
    af0, aaf, lift = p["af"]
    k0, ak, _ = p["k"]
    out = []
    ac = math.radians(COXA_ELEVATION)
    # coxa link: along (0, side*cos ac, sin ac), rigid with the yaw joint
    coxa_dir = (0.0, side * math.cos(ac), math.sin(ac))
    it, ia, _ = capsule_inertia(SEGMENT_MASS, LEG_RADIUS["coxa"], lc)
    c = [v * lc / 2 for v in coxa_dir]
    roll_c = side * COXA_ELEVATION
    out += [f'  <link name="{leg_id}_coxa">',
            f'    <inertial><origin xyz="{f(c[0])} {f(c[1])} {f(c[2])}" rpy="{f(math.radians(roll_c))} 0 0"/>'
            f'<mass value="{f(SEGMENT_MASS)}"/><inertia ixx="{f(it)}" ixy="0" ixz="0" iyy="{f(ia)}" iyz="0" '
            f'izz="{f(it)}"/></inertial>',
            f'    <visual><origin xyz="{f(c[0])} {f(c[1])} {f(c[2])}" rpy="{f(math.radians(roll_c) + Y_FROM_Z)} 0 0"/>'
            f'<geometry><capsule radius="{f(LEG_RADIUS["coxa"])}" length="{f(lc)}"/></geometry></visual>',
            "  </link>"]
    out += joint(f"{leg_id}_coxa", "body", f"{leg_id}_coxa", (bx, side * by, BASE_Z),
                 (0, 0, -side * math.radians(psi0)), (0, 0, -side), -(apsi + MARGIN), apsi + MARGIN,
                 f"{leg_id}.coxa", psi0)
    out += segment_link(f"{leg_id}_femur", lf, LEG_RADIUS["femur"], side)
    zero_f = af0 - COXA_ELEVATION
    out += joint(f"{leg_id}_femur", f"{leg_id}_coxa", f"{leg_id}_femur",
                 [v * lc for v in coxa_dir], (side * math.radians(af0), 0, 0), (side, 0, 0),
                 -(aaf + MARGIN), aaf + lift + MARGIN, f"{leg_id}.femur", zero_f)
    # tibia + rigid tarsus; collision: the foot sphere only (ground contact happens at the tarsus
    # tip in every commanded posture; fewer contacts keep the exact LCP solver fast)
    bend = math.radians(TARSUS_BEND)
    tdir = (0.0, side * math.cos(bend), math.sin(bend))
    tc = (0.0, side * lt + tdir[1] * ls / 2, tdir[2] * ls / 2)
    tip = (0.0, side * lt + tdir[1] * ls, tdir[2] * ls)
    roll_t = side * TARSUS_BEND
    extra = [
        f'    <visual name="tarsus"><origin xyz="0 {f(tc[1])} {f(tc[2])}" rpy="{f(math.radians(roll_t) + Y_FROM_Z)} 0 0"/>'
        f'<geometry><capsule radius="{f(0.025)}" length="{f(ls)}"/></geometry></visual>',
        f'    <collision name="foot"><origin xyz="0 {f(tip[1])} {f(tip[2])}" rpy="0 0 0"/>'
        f'<geometry><sphere radius="{f(FOOT_RADIUS)}"/></geometry></collision>',
    ]
    out += segment_link(f"{leg_id}_tibia", lt, LEG_RADIUS["tibia"], side, extra)
    out += joint(f"{leg_id}_tibia", f"{leg_id}_femur", f"{leg_id}_tibia", (0, side * lf, 0),
                 (-side * math.radians(k0), 0, 0), (side, 0, 0), -(ak + MARGIN), ak + MARGIN,
                 f"{leg_id}.tibia", -k0)
    return out


def main():
    lines = ['<?xml version="1.0"?>',
             "<!-- Generated by make_drosophila_urdf.py: edit that script, not this file. -->",
             "<!-- Units: mm, mg, s (force nN, torque nN*mm). Body length 2.5 mm. -->",
             '<robot name="drosophila" xmlns:hexafly="https://hexafly.invalid/urdf">',
             f'  <hexafly:model body_length="{f(BODY_LENGTH)}" length_unit="mm" mass_unit="mg"/>']
    lines += body_link()
    for leg_id, kind, side in LEG_IDS:
        lines += leg(leg_id, kind, side)
    lines.append("</robot>")
    with open("drosophila.urdf", "w") as fh:
        fh.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
