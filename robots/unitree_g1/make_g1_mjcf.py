#!/usr/bin/env python3
"""Writes robots/unitree_g1/g1.xml, the project's own MJCF of the 29-DoF Unitree G1.

Only figures are read from the published model (reference/unitree_g1/g1.xml): the body tree, body
frames, joint axes and ranges, and each link's inertial (mass, centre of mass, principal inertia and its
frame). Everything else is this project's: primitive collision geometry (no meshes), the contact sites,
torque motors with the SPEC §4.2 limits, the floor, solver options and the standing keyframe.

Usage: make_g1_mjcf.py REFERENCE_G1_XML OUT_XML [STAND_HEIGHT]
       make_g1_mjcf.py --check REFERENCE_G1_XML OUT_XML   (exit 1 when OUT_XML is not the generated text)
"""
import sys
import xml.etree.ElementTree as ET

# SPEC §4.2 torque limits (N·m), by joint-name suffix. The SPEC wins over any figure in the reference.
TORQUE_LIMITS = {
    "hip_pitch": 88, "hip_roll": 139, "hip_yaw": 88, "knee": 139, "ankle_pitch": 50, "ankle_roll": 50,
    "waist_yaw": 88, "waist_roll": 50, "waist_pitch": 50,
    "shoulder_pitch": 25, "shoulder_roll": 25, "shoulder_yaw": 25, "elbow": 25,
    "wrist_roll": 25, "wrist_pitch": 5, "wrist_yaw": 5,
}

# Primitive collision shapes per link, in the link frame, for the right side; the left side mirrors y.
# Sized to the published collision meshes' bounding boxes in the link frame (measured once; the shoulder
# cylinders are the published model's own primitives). They only touch the floor (class body_collision).
SHAPES = {
    "pelvis": [("box", "pos", "0.001 0 -0.09", "0.06 0.068 0.062")],
    "hip_pitch_link": [("capsule", "fromto", "0 -0.02 -0.02 0 -0.08 -0.02", "0.045")],
    "hip_roll_link": [("capsule", "fromto", "0.03 0 0 0.03 0 -0.08", "0.05")],
    "hip_yaw_link": [("capsule", "fromto", "0 0 -0.04 -0.075 0 -0.17", "0.05")],
    "knee_link": [("capsule", "fromto", "0.012 0 0 0.012 0 -0.24", "0.045")],
    "torso_link": [("box", "pos", "0.008 0 0.15", "0.075 0.105 0.155"),            # chest
                   ("capsule", "fromto", "0.008 0 0.34 0.008 0 0.42", "0.07")],     # head
    "shoulder_pitch_link": [("cylinder", "pos", "0 -0.04 -0.01", "0.03 0.025", "0.707107 0 0.707107 0")],
    "shoulder_roll_link": [("cylinder", "pos", "-0.004 -0.006 -0.053", "0.03 0.015")],
    "shoulder_yaw_link": [("capsule", "fromto", "0.008 0 0 0.008 0 -0.08", "0.038")],
    "elbow_link": [("capsule", "fromto", "0 0 -0.005 0.07 0 -0.005", "0.035")],
    "wrist_roll_link": [("capsule", "fromto", "0.02 0 0 0.035 0 0", "0.03")],
    "wrist_pitch_link": [("capsule", "fromto", "0 0 0 0.047 0 0", "0.028")],
    "wrist_yaw_link": [("capsule", "fromto", "0.01 0 0 0.12 0 0", "0.03")],  # wrist and rubber hand
}

# The four contact spheres of each foot: as in the published model (radius 5 mm, friction 0.6), listed
# heel pair first, then toe pair (the profile's order). Positions in the left ankle-roll-link frame.
# "in"/"out" name the side towards / away from the other foot (the published spheres are not mirrored).
FOOT_SPHERES = [("heel_in", "-0.05 -0.025 -0.03"), ("heel_out", "-0.05 0.025 -0.03"),
                ("toe_in", "0.12 -0.03 -0.03"), ("toe_out", "0.12 0.03 -0.03")]

# Extra sites (link frame): IMUs as in the published model, a palm point for tracking hands, a head top.
SITES = {
    "pelvis": [("imu_in_pelvis", "0.04525 0 -0.08339")],
    "torso_link": [("imu_in_torso", "-0.03959 -0.00224 0.14792"), ("head", "0.008 0 0.38")],
    "wrist_yaw_link": [("{side}_palm", "0.08 0 0")],
}

# Nominal standing pose (also in profile.json): slightly bent knees, feet flat; arms relaxed.
STAND_JOINTS = {"hip_pitch": -0.1, "knee": 0.3, "ankle_pitch": -0.2, "shoulder_roll": 0.2, "elbow": 0.9}
# Pelvis height that puts the bottoms of the foot spheres on the floor in that pose (measured).
STAND_HEIGHT = 0.7842


def link_key(body_name):
    for side in ("left_", "right_"):
        if body_name.startswith(side):
            return side[:-1], body_name[len(side):]
    return "", body_name


def flip_y(vec):
    v = [float(x) for x in vec.split()]
    for i in range(1, len(v), 3):  # y of each point in a position or fromto list
        v[i] = -v[i] + 0.0  # + 0.0 turns -0 into 0
    return " ".join(f"{x:g}" for x in v)


def mirror(vec, side):
    """SHAPES are written for the right side; the left side is their mirror image in y."""
    return flip_y(vec) if side == "left" else vec


def joint_suffix(joint_name):
    base = joint_name[:-len("_joint")]
    return base.split("_", 1)[1] if base.startswith(("left_", "right_")) else base


def shape_elements(body_name):
    side, key = link_key(body_name)
    out = []
    for spec in SHAPES.get(key, []):
        kind, place, where, size = spec[:4]
        el = ET.Element("geom", {"class": "body_collision", "type": kind, place: mirror(where, side),
                                 "size": size})
        if len(spec) > 4:
            el.set("quat", spec[4])
        out.append(el)
    return out


def site_elements(body_name):
    side, key = link_key(body_name)
    out = []
    for name, pos in SITES.get(key, []):
        out.append(ET.Element("site", {"name": name.format(side=side), "pos": pos}))
    if key == "ankle_roll_link":
        out.append(ET.Element("site", {"name": f"{side}_foot", "pos": "0 0 0"}))
        for corner, pos in FOOT_SPHERES:
            pos = pos if side == "left" else flip_y(pos)
            out.append(ET.Element("geom", {"class": "foot_contact", "name": f"{side}_{corner}", "pos": pos}))
            out.append(ET.Element("site", {"name": f"{side}_{corner}", "pos": pos, "size": "0.005"}))
    return out


def copy_body(ref_body, joints):
    """Our body: same name, frame, inertial and joint figures; our own geoms and sites."""
    attrs = {k: ref_body.attrib[k] for k in ("name", "pos", "quat") if k in ref_body.attrib}
    body = ET.Element("body", attrs)
    inertial = ref_body.find("inertial")
    body.append(ET.Element("inertial", dict(inertial.attrib)))
    for j in ref_body.findall("joint"):
        body.append(ET.Element("joint", {k: j.attrib[k] for k in ("name", "axis", "range")}))
        joints.append(j.attrib["name"])
    if ref_body.find("freejoint") is not None:
        body.append(ET.Element("freejoint", {"name": "floating_base_joint"}))
    for el in shape_elements(attrs["name"]) + site_elements(attrs["name"]):
        body.append(el)
    for child in ref_body.findall("body"):
        body.append(copy_body(child, joints))
    return body


def defaults():
    top = ET.Element("default")
    # Armature and friction loss as the published model; it sets no joint damping.
    ET.SubElement(top, "joint", {"armature": "0.01", "frictionloss": "0.3", "damping": "0", "limited": "true"})
    ET.SubElement(top, "motor", {"ctrllimited": "true", "forcelimited": "true"})
    ET.SubElement(top, "site", {"size": "0.01", "group": "4", "rgba": "1 0 0 1"})
    # Mass comes only from <inertial>; geoms are massless so the approximated shapes cannot skew it.
    ET.SubElement(top, "geom", {"density": "0", "rgba": "0.7 0.7 0.7 1"})
    body = ET.SubElement(top, "default", {"class": "body_collision"})
    # contype 2 / conaffinity 0: collides with the floor (conaffinity 3) but never with another link.
    ET.SubElement(body, "geom", {"contype": "2", "conaffinity": "0", "condim": "3", "group": "3"})
    foot = ET.SubElement(top, "default", {"class": "foot_contact"})
    ET.SubElement(foot, "geom", {"type": "sphere", "size": "0.005", "friction": "0.6", "priority": "1",
                                 "condim": "3", "contype": "1", "conaffinity": "0", "group": "3"})
    return top


def actuators(joints):
    act = ET.Element("actuator")
    for name in joints:
        lim = TORQUE_LIMITS[joint_suffix(name)]
        ET.SubElement(act, "motor", {"name": name, "joint": name, "gear": "1",
                                     "ctrlrange": f"-{lim} {lim}", "forcerange": f"-{lim} {lim}"})
    return act


def stand_key(joints, height):
    q = [0.0, 0.0, height, 1.0, 0.0, 0.0, 0.0]
    for name in joints:
        side = "left" if name.startswith("left_") else "right" if name.startswith("right_") else ""
        v = STAND_JOINTS.get(joint_suffix(name), 0.0)
        if joint_suffix(name) == "shoulder_roll" and side == "right":
            v = -v
        q.append(v)
    return ET.Element("key", {"name": "stand", "qpos": " ".join(f"{x:g}" for x in q)})


def build(ref_path, stand_height):
    ref_root = ET.parse(ref_path).getroot()
    root = ET.Element("mujoco", {"model": "han_unitree_g1_29dof"})
    ET.SubElement(root, "compiler", {"angle": "radian", "autolimits": "true", "inertiafromgeom": "false"})
    ET.SubElement(root, "option", {"timestep": "0.002", "integrator": "implicit"})
    root.append(defaults())
    world = ET.SubElement(root, "worldbody")
    # The floor: conaffinity 3 so both the foot spheres (contype 1) and the links (contype 2) touch it.
    ET.SubElement(world, "geom", {"name": "floor", "type": "plane", "size": "0 0 0.05", "friction": "1 0.005 0.0001",
                                  "contype": "1", "conaffinity": "3", "rgba": "0.3 0.4 0.5 1"})
    ET.SubElement(world, "light", {"pos": "0 0 3.5", "dir": "0 0 -1", "directional": "true"})
    joints = []
    world.append(copy_body(ref_root.find("worldbody/body"), joints))
    root.append(actuators(joints))
    ET.SubElement(root, "keyframe").append(stand_key(joints, stand_height))
    ET.indent(root, space="  ")
    header = ("<!-- Generated by robots/unitree_g1/make_g1_mjcf.py from figures of the published G1 model "
              "(BSD-3, Unitree); do not edit by hand. -->\n")
    return header + ET.tostring(root, encoding="unicode") + "\n"


def main(argv):
    if len(argv) == 4 and argv[1] == "--check":
        with open(argv[3], encoding="utf-8") as f:
            current = f.read() == build(argv[2], STAND_HEIGHT)
        if not current:
            print(f"{argv[3]} differs from what make_g1_mjcf.py generates; regenerate it", file=sys.stderr)
        return 0 if current else 1
    if len(argv) not in (3, 4):
        sys.exit(__doc__)
    height = float(argv[3]) if len(argv) == 4 else STAND_HEIGHT
    with open(argv[2], "w", encoding="utf-8") as f:
        f.write(build(argv[1], height))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
