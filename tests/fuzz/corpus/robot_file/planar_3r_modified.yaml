# SPDX-License-Identifier: MIT
# A planar 3R arm in Craig's modified (proximal) DH convention:
#   M(i-1,i) = Rx(alpha_(i-1)) Tx(a_(i-1)) Rz(theta_i) Tz(d_i), frame i at joint i.
# Each row holds a_(i-1) and alpha_(i-1), as Craig's tables print them.
# The same arm as planar_3r_standard.yaml: frame i here sits at the near end of link i (the
# standard file's frame i sits at its far end), so each centre of mass is at +L/2 instead of
# -L/2, and frame 3 sits at joint 3, so the tool is Tx(0.3) to reach the tip. With these, both
# files give the same tool pose and the same dynamics for every q.
# This file is written in radians (the standard one in degrees) so that both units are used by
# a real robot; in SI the limits are identical. Format: docs/robot-file.md.

name: planar_3r
description: Planar 3R arm, link lengths 0.5, 0.4, 0.3 m, Craig's modified DH convention.
dh_convention: modified
angle_unit: rad
gravity: [0, -9.81, 0]

joints:
  # Row 1: alpha_0 = 0, a_0 = 0, theta_1 = q1, d_1 = 0. Link 1: L = 0.5 m, m = 4.8 kg.
  - name: shoulder
    type: revolute
    theta: 0
    d: 0
    a: 0
    alpha: 0
    range: [-3.141592653589793, 3.141592653589793]   # [-180°, 180°]
    v_max: 3.141592653589793                          # 180 °/s
    a_max: 6.283185307179586                          # 360 °/s²
    link:
      name: upper arm
      mass: 4.8
      com: [0.25, 0, 0]
      inertia: {xx: 0.001, yy: 0.1, zz: 0.1}
  # Row 2: alpha_1 = 0, a_1 = 0.5 (link 1), theta_2 = q2, d_2 = 0. Link 2: L = 0.4 m, m = 3.0 kg.
  - name: elbow
    type: revolute
    theta: 0
    d: 0
    a: 0.5
    alpha: 0
    range: [-3.141592653589793, 3.141592653589793]
    v_max: 3.141592653589793
    a_max: 6.283185307179586
    link:
      name: forearm
      mass: 3.0
      com: [0.2, 0, 0]
      inertia: {xx: 0.0005, yy: 0.04, zz: 0.04}
  # Row 3: alpha_2 = 0, a_2 = 0.4 (link 2), theta_3 = q3, d_3 = 0. Link 3: L = 0.3 m, m = 1.2 kg.
  - name: wrist
    type: revolute
    theta: 0
    d: 0
    a: 0.4
    alpha: 0
    range: [-3.141592653589793, 3.141592653589793]
    v_max: 3.141592653589793
    a_max: 6.283185307179586
    link:
      name: hand
      mass: 1.2
      com: [0.15, 0, 0]
      inertia: {xx: 0.0002, yy: 0.009, zz: 0.009}

# Frame 3 sits at joint 3; the tip is 0.3 m (link 3's length) along x3.
tool: {xyz: [0.3, 0, 0], rpy: [0, 0, 0]}
