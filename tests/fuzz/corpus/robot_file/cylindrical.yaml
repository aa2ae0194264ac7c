# SPDX-License-Identifier: MIT
# The course robot: a cylindrical arm (R-P-P) with a spherical wrist (R-R-R).
# Every number is from the course's reference sheet: its "DH table", "Mass properties" and
# "Limits". The format is described in docs/robot-file.md.
# This file is compiled into the library (load_default_robot()): a program run without
# --robot uses it.

name: cylindrical
description: >-
  The robot of the course's worked example: a column turning about Z0 (joint 1), a carriage
  sliding up it (joint 2, zero at h = 0.80 m), a radial arm sliding out (joint 3, zero at
  w = 0.50 m) and a spherical wrist (joints 4-6) carrying the gripper.
dh_convention: standard   # reference sheet: M(i-1,i) = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
angle_unit: deg           # the sheet's angles are in degrees; lengths are m
gravity: [0, 0, -9.81]    # reference sheet, "Gravity": 9.81 m/s² along -Z0

base:
  visual:
    - mesh: ../meshes/base_pedestal.obj
      colour: [0.30, 0.30, 0.32]

joints:
  # Joint 1 -- DH row 1: theta = q1, d = 0, a = 0, alpha = 0.
  # Limits row 1: [-180°, 180°], 90 °/s, 180 °/s². Armature 0.40 kg m².
  - name: column rotation
    type: revolute
    theta: 0
    d: 0
    a: 0
    alpha: 0
    range: [-180, 180]
    v_max: 90
    a_max: 180
    d_max: 180
    armature: 0.40
    link:
      name: column
      mass: 30.0
      com: [0, 0, 0.95]
      inertia: {xx: 9.07, yy: 9.07, zz: 0.096, xy: 0, xz: 0, yz: 0}
      visual:
        - mesh: ../meshes/column.obj
          colour: [0.85, 0.45, 0.10]

  # Joint 2 -- DH row 2: theta = 90°, d = q2 + 0.80 (h), a = 0, alpha = 90°.
  # Limits row 2: [0, 1.0] m, 0.5 m/s, 1.0 m/s². Armature 3.0 kg.
  - name: carriage lift
    type: prismatic
    theta: 90
    d: 0.80
    a: 0
    alpha: 90
    range: [0, 1.0]
    v_max: 0.5
    a_max: 1.0
    d_max: 1.0
    armature: 3.0
    link:
      name: carriage
      mass: 12.0
      com: [0.02, 0.05, -0.10]
      inertia: {xx: 0.20, yy: 0.18, zz: 0.16, xy: 0.01, xz: 0, yz: 0.02}
      visual:
        - mesh: ../meshes/carriage.obj
          colour: [0.20, 0.45, 0.80]

  # Joint 3 -- DH row 3: theta = 0, d = q3 + 0.50 (w), a = 0, alpha = 0.
  # Limits row 3: [0, 0.9] m, 0.5 m/s, 1.0 m/s². Armature 2.0 kg.
  - name: arm extension
    type: prismatic
    theta: 0
    d: 0.50
    a: 0
    alpha: 0
    range: [0, 0.9]
    v_max: 0.5
    a_max: 1.0
    d_max: 1.0
    armature: 2.0
    link:
      name: radial arm
      mass: 8.0
      com: [0, 0.01, -0.45]
      inertia: {xx: 0.55, yy: 0.55, zz: 0.015, xy: 0, xz: 0, yz: 0.004}
      visual:
        - mesh: ../meshes/radial_arm.obj
          colour: [0.75, 0.75, 0.78]

  # Joint 4 -- DH row 4: theta = q4 + 270°, d = 0, a = 0, alpha = 90°.
  # Limits row 4: [-180°, 180°], 180 °/s, 360 °/s². Armature 0.020 kg m².
  - name: wrist roll
    type: revolute
    theta: 270
    d: 0
    a: 0
    alpha: 90
    range: [-180, 180]
    v_max: 180
    a_max: 360
    d_max: 360
    armature: 0.020
    link:
      name: wrist roll
      mass: 2.5
      com: [0.01, -0.04, 0]
      inertia: {xx: 0.008, yy: 0.006, zz: 0.008, xy: 0, xz: 0.0005, yz: 0}
      visual:
        - mesh: ../meshes/wrist_roll.obj
          colour: [0.20, 0.65, 0.35]

  # Joint 5 -- DH row 5: theta = q5 + 90°, d = 0, a = 0, alpha = 90°.
  # Limits row 5: [-180°, 180°], 180 °/s, 360 °/s². Armature 0.015 kg m².
  # Wrist singularity at q5 = ±90° (axes of joints 4 and 6 aligned).
  - name: wrist pitch
    type: revolute
    theta: 90
    d: 0
    a: 0
    alpha: 90
    range: [-180, 180]
    v_max: 180
    a_max: 360
    d_max: 360
    armature: 0.015
    link:
      name: wrist pitch
      mass: 1.5
      com: [0, 0.015, 0.02]
      inertia: {xx: 0.003, yy: 0.003, zz: 0.002, xy: 0.0002, xz: 0, yz: 0}
      visual:
        - mesh: ../meshes/wrist_pitch.obj
          colour: [0.80, 0.20, 0.25]

  # Joint 6 -- DH row 6: theta = q6, d = 0, a = 0, alpha = 0.
  # Limits row 6: [-180°, 180°], 240 °/s, 480 °/s². Armature 0.010 kg m².
  - name: flange roll
    type: revolute
    theta: 0
    d: 0
    a: 0
    alpha: 0
    range: [-180, 180]
    v_max: 240
    a_max: 480
    d_max: 480
    armature: 0.010
    link:
      name: flange and gripper
      mass: 0.8
      com: [0, 0, 0.06]
      inertia: {xx: 0.0015, yy: 0.0015, zz: 0.0008, xy: 0, xz: 0, yz: 0}
      visual:
        - mesh: ../meshes/flange_gripper.obj
          colour: [0.95, 0.80, 0.15]

# Reference sheet: M(6,t) = Tz(0.10), the tool centre point 0.10 m along Z6.
tool: {xyz: [0, 0, 0.10], rpy: [0, 0, 0]}

# Reference sheet, "Payload at full load": 2.0 kg at the TCP, (0, 0, 0.10) in frame 6,
# 0.00128 kg m² about each axis (a 0.04 m sphere). The worked example runs at full load.
payload:
  mass: 2.0
  com: [0, 0, 0.10]
  inertia: {xx: 0.00128, yy: 0.00128, zz: 0.00128}
  ratio: 1.0
