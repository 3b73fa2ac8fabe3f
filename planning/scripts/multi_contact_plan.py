#!/usr/bin/env python3
"""Writes a section 5.2 multi-contact plan (config/plans/multi_contact*.yaml) from a few numbers.

The robot faces +x and moves sideways along +y, its palms on plates over a guardrail in front of
it. Sequence LF -> LH -> RH -> RF, `cycles` times; each move is `quad` s of quadruple support
(interpolating the ratios) then `triple` s of triple support with Table 3's ratios, and every
contact advances `step` m along +y per cycle. The plate is slanted by `slope` degrees about y
(0: horizontal; 45: the paper's), its surface through (plate_x, ±hand_y, plate_z). Each ratio is
a triple (sigma_x, sigma_y, sigma_z) at a phase end, as config/plans/ and docs/planning.md say.

  python3 planning/scripts/multi_contact_plan.py [--slope 45] [--plate-x 0.45] ... > plan.yaml
"""
import argparse
import math
import sys


def fmt(v):
    return "[" + ", ".join(f"{x + 0.0:.12g}" for x in v) + "]"


def palm_rpy(beta, yaw):
    """URDF rpy (R = Rz Ry Rx) of Ry(-beta) Rz(yaw): the plate's frame turned about its normal."""
    cb, sb, cy, sy = math.cos(beta), math.sin(beta), math.cos(yaw), math.sin(yaw)
    # Ry(-b) = [[cb,0,-sb],[0,1,0],[sb,0,cb]], Rz(y) = [[cy,-sy,0],[sy,cy,0],[0,0,1]]
    R = [[cb * cy, -cb * sy, -sb], [sy, cy, 0.0], [sb * cy, -sb * sy, cb]]
    pitch = math.asin(max(-1.0, min(1.0, -R[2][0])))
    roll = math.atan2(R[2][1], R[2][2])
    yaw_out = math.atan2(R[1][0], R[0][0])
    return [roll, pitch, yaw_out]


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--name", default="multi_contact")
    a.add_argument("--slope", type=float, default=45.0, help="plate slope, degrees")
    a.add_argument("--plate-x", type=float, default=0.45)
    a.add_argument("--plate-z", type=float, default=1.25)
    a.add_argument("--hand-y", type=float, default=0.25, help="half distance between the palms")
    a.add_argument("--foot-y", type=float, default=0.085, help="half distance between the soles")
    a.add_argument("--foot-x", type=float, default=0.0)
    a.add_argument("--step", type=float, default=0.15, help="advance of every contact per cycle")
    a.add_argument("--cycles", type=int, default=3)
    a.add_argument("--com-height", type=float, default=0.88)
    a.add_argument("--walk-com-height", type=float,
                   help="CoM height of the walk's phases (the hands placed at --com-height, then "
                        "down or up to this during the first quadruple support): the soles' reach")
    a.add_argument("--hold", type=float, default=1.5, help="feet-only hold at the start (s)")
    a.add_argument("--place", type=float, default=1.0, help="placing the hands (s)")
    a.add_argument("--quad", type=float, default=1.0)
    a.add_argument("--triple", type=float, default=1.5)
    a.add_argument("--end-hold", type=float, default=1.5)
    a.add_argument("--hands-placed", type=float, default=0.1, help="sigma_z of each hand at placement")
    a.add_argument("--two-hands", type=float, default=0.15,
                   help="sigma_z of each hand in one-foot triple support (Table 3: 0.15)")
    a.add_argument("--one-hand", type=float, default=0.3,
                   help="sigma_z of the hand in one-hand triple support (Table 3: 0.3)")
    a.add_argument("--palm-cop", type=float, nargs=2, default=[0.0, 0.0],
                   help="desired local CoP of the palms (palm frame x, y)")
    a.add_argument("--palm-yaw", type=float, default=0.0,
                   help="degrees the left palm turns about the plate normal (the right one mirrors)")
    a.add_argument("--left-palm-turn", type=float, default=0.0,
                   help="degrees the left palm turns about the plate normal on top of --palm-yaw, "
                        "for a robot whose palm frames are not mirror images (TALOS: 180, its right "
                        "palm frame is the left's mirror turned 180 deg about the normal; "
                        "docs/control.md, 'The hands' reach from the walking posture')")
    a.add_argument("--friction", type=float, default=0.7)
    a.add_argument("--palm-friction", type=float,
                   help="the palms' friction coefficient (default --friction): on a plate slanted by "
                        "more than atan(mu), a vertical palm force is outside the pyramid")
    a.add_argument("--palm-size", type=float, nargs=2, default=[0.10, 0.16])
    a.add_argument("--palm-polygon", type=float, nargs="+",
                   help="the left palm's polygon x1 y1 x2 y2 ... (CCW, palm frame; the right one "
                        "mirrors it in y), instead of --palm-size's rectangle")
    a.add_argument("--sole-size", type=float, nargs=2, default=[0.20, 0.10])
    a.add_argument("--no-start-hold", action="store_true",
                   help="start with the hands placed (no feet-only first phase)")
    o = a.parse_args()

    beta = math.radians(o.slope)
    rpy = {"left_palm": palm_rpy(beta, math.radians(o.palm_yaw + o.left_palm_turn)),
           "right_palm": palm_rpy(beta, -math.radians(o.palm_yaw))}
    hx, hy = 0.5 * o.palm_size[0], 0.5 * o.palm_size[1]
    left = [[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]]
    if o.palm_polygon:
        if len(o.palm_polygon) < 6 or len(o.palm_polygon) % 2:
            a.error("--palm-polygon: expected at least three x y pairs")
        left = [o.palm_polygon[i:i + 2] for i in range(0, len(o.palm_polygon), 2)]
    palm_vertices = {"left_palm": left, "right_palm": [[x, -y] for x, y in reversed(left)]}
    sx, sy = 0.5 * o.sole_size[0], 0.5 * o.sole_size[1]
    feet_placed = 0.5 * (1.0 - 2.0 * o.hands_placed)
    one_foot = 1.0 - 2.0 * o.two_hands
    two_feet = 0.5 * (1.0 - o.one_hand)
    pos = {"left_sole": [o.foot_x, o.foot_y, 0.0], "right_sole": [o.foot_x, -o.foot_y, 0.0],
           "left_palm": [o.plate_x, o.hand_y, o.plate_z], "right_palm": [o.plate_x, -o.hand_y, o.plate_z]}
    out = []
    w = out.append
    w(f"# Section 5.2's multi-contact locomotion, written by")
    w("#   " + " ".join(["planning/scripts/multi_contact_plan.py"] + sys.argv[1:]))
    w(f"# (slope {o.slope:g} deg, plate at x = {o.plate_x:g} m, z = {o.plate_z:g} m, palms at y = "
      f"+-{o.hand_y:g} m,")
    w(f"# soles at y = +-{o.foot_y:g} m, {o.cycles} cycles of {o.step:g} m, hands "
      f"{o.hands_placed:g} / {o.two_hands:g} / {o.one_hand:g}). See docs/planning.md.")
    w(f"name: {o.name}")
    w("gravity: 9.81")
    w(f"com_height: {o.com_height:g}")
    w("contacts:")
    for n in ("left_sole", "right_sole"):
        w(f"  - name: {n}")
        w(f"    vertices: [[{sx:g}, {sy:g}], [{-sx:g}, {sy:g}], [{-sx:g}, {-sy:g}], [{sx:g}, {-sy:g}]]")
        w(f"    friction: {o.friction:g}")
        w("    swing: {apex_height: 0.05}")
    for n in ("left_palm", "right_palm"):
        w(f"  - name: {n}")
        w(f"    vertices: [{', '.join(fmt(v) for v in palm_vertices[n])}]")
        w(f"    friction: {o.friction if o.palm_friction is None else o.palm_friction:g}")
        w("    swing: {apex_height: 0.05}")
    w("phases:")

    walking = [False]

    def phase(duration, comment, ratios):
        w(f"  - duration: {duration:g}   # {comment}")
        if walking[0] and o.walk_com_height is not None:
            w(f"    com_height: {o.walk_com_height:g}")
        w("    contacts:")
        for n in ("left_sole", "right_sole", "left_palm", "right_palm"):
            if n not in ratios:
                continue
            extra = ""
            if n.endswith("palm"):
                extra = f", rpy: {fmt(rpy[n])}"
                if any(o.palm_cop):
                    extra += f", local_cop: {fmt(o.palm_cop)}"
            w(f"      - {{name: {n}, position: {fmt(pos[n])}{extra}, ratio: {fmt(ratios[n])}}}")

    z = [0.0, 0.0, 0.0]
    foot = lambda s: [s, s, s]
    if not o.no_start_hold:
        phase(o.hold, "feet only: the hands reach for the plates",
              {"left_sole": foot(0.5), "right_sole": foot(0.5)})
    placed = {"left_sole": [0.5, 0.5, feet_placed], "right_sole": [0.5, 0.5, feet_placed],
              "left_palm": [0, 0, o.hands_placed], "right_palm": [0, 0, o.hands_placed]}
    phase(o.place, "hands placed: RF-LF-RH-LH", placed)
    walking[0] = True
    for c in range(1, o.cycles + 1):
        both_hands = {"left_palm": [0, 0, o.two_hands], "right_palm": [0, 0, o.two_hands]}
        # LF
        r = {"left_sole": z, "right_sole": [1, 1, one_foot], **both_hands}
        phase(o.quad, f"cycle {c}: quadruple support, unload LF", r)
        r = {k: v for k, v in r.items() if k != "left_sole"}
        pos["left_sole"][1] += o.step
        phase(o.triple, f"cycle {c}: triple support RF-RH-LH, LF moves to y = {pos['left_sole'][1]:g}", r)
        # LH
        r = {"left_sole": [0.5, 0.5, two_feet], "right_sole": [0.5, 0.5, two_feet], "left_palm": z,
             "right_palm": [0, 0, o.one_hand]}
        phase(o.quad, f"cycle {c}: quadruple support, unload LH", r)
        r = {k: v for k, v in r.items() if k != "left_palm"}
        pos["left_palm"][1] += o.step
        phase(o.triple, f"cycle {c}: triple support RF-LF-RH, LH moves to y = {pos['left_palm'][1]:g}", r)
        # RH
        r = {"left_sole": [0.5, 0.5, two_feet], "right_sole": [0.5, 0.5, two_feet],
             "left_palm": [0, 0, o.one_hand], "right_palm": z}
        phase(o.quad, f"cycle {c}: quadruple support, unload RH", r)
        r = {k: v for k, v in r.items() if k != "right_palm"}
        pos["right_palm"][1] += o.step
        phase(o.triple, f"cycle {c}: triple support RF-LF-LH, RH moves to y = {pos['right_palm'][1]:g}", r)
        # RF
        r = {"left_sole": [1, 1, one_foot], "right_sole": z, **both_hands}
        phase(o.quad, f"cycle {c}: quadruple support, unload RF", r)
        r = {k: v for k, v in r.items() if k != "right_sole"}
        pos["right_sole"][1] += o.step
        phase(o.triple, f"cycle {c}: triple support LF-RH-LH, RF moves to y = {pos['right_sole'][1]:g}", r)
    phase(o.quad, "stop: quadruple support", placed)
    phase(o.end_hold, "stop: hold", placed)
    print("\n".join(out))


if __name__ == "__main__":
    main()
