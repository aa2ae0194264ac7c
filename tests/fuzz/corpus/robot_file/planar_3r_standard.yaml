# SPDX-License-Identifier: MIT
# A planar 3R arm in the standard (distal) DH convention, the course's:
#   M(i-1,i) = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), frame i at the far end of link i.
# The same arm as planar_3r_modified.yaml (Craig's convention): both files give the same tool
# pose and the same dynamics for every q. Links are uniform thin rods of length L and mass m:
# about the centre of mass Iyy = Izz = m L²/12, Ixx (the rod's own axis) small.
# The arm moves in the vertical x0-y0 plane (joint axes along z0), gravity along -y0.
# Format: docs/robot-file.md. No meshes: a viewer draws the links from the DH frames.

name: planar_3r
description: Planar 3R arm, link lengths 0.5, 0.4, 0.3 m, standard DH (distal) convention.
dh_convention: standard
angle_unit: deg
gravity: [0, -9.81, 0]

joints:
  # Link 1: L = 0.5 m, m = 4.8 kg -> m L²/12 = 0.1 kg m². Frame 1 is at the elbow, so the
  # centre of the rod is at x1 = -L/2.
  - name: shoulder
    type: revolute
    theta: 0
    d: 0
    a: 0.5
    alpha: 0
    range: [-180, 180]
    v_max: 180
    a_max: 360
    link:
      name: upper arm
      mass: 4.8
      com: [-0.25, 0, 0]
      inertia: {xx: 0.001, yy: 0.1, zz: 0.1}
  # Link 2: L = 0.4 m, m = 3.0 kg -> m L²/12 = 0.04 kg m².
  - name: elbow
    type: revolute
    theta: 0
    d: 0
    a: 0.4
    alpha: 0
    range: [-180, 180]
    v_max: 180
    a_max: 360
    link:
      name: forearm
      mass: 3.0
      com: [-0.2, 0, 0]
      inertia: {xx: 0.0005, yy: 0.04, zz: 0.04}
  # Link 3: L = 0.3 m, m = 1.2 kg -> m L²/12 = 0.009 kg m². Frame 3 is at the arm's tip.
  - name: wrist
    type: revolute
    theta: 0
    d: 0
    a: 0.3
    alpha: 0
    range: [-180, 180]
    v_max: 180
    a_max: 360
    link:
      name: hand
      mass: 1.2
      com: [-0.15, 0, 0]
      inertia: {xx: 0.0002, yy: 0.009, zz: 0.009}

# Frame 3 already sits at the tip: the tool frame is frame 3.
tool: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
