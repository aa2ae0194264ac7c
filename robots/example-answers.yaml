# SPDX-License-Identifier: MIT
# A student's hand-computed answers for the course robot (robots/cylindrical.yaml), to be marked
# by `build/bin/robomech_report --check robots/example-answers.yaml`. The format is described in
# docs/answers-format.md. Joint values are typed as in the course tables: degrees for revolute
# joints, metres for prismatic ones; rates in °/s and m/s, accelerations in °/s² and m/s².
#
# One answer is wrong on purpose (exercise 5): the checker reports it as WRONG, with the correct
# value and the relative error, and exits with 1.
tolerance: 1e-3   # relative error accepted for every answer unless an answer says otherwise

answers:
  - name: "Exercise 1: M06 at the worked example's Qin"
    kind: pose
    q: [-90, 0.10, 0.40, 60, 50, 20]
    frame: 6
    M:
      - [-0.7944, -0.2429,  0.5567,  0.0000]
      - [-0.6040,  0.2198, -0.7660, -0.9000]
      - [ 0.0637, -0.9448, -0.3214,  0.9000]
      - [ 0.0000,  0.0000,  0.0000,  1.0000]

  - name: "Exercise 2: the tool frame M0t at Qin"
    kind: pose
    q: [-90, 0.10, 0.40, 60, 50, 20]
    frame: tool
    M:
      - [-0.7944, -0.2429,  0.5567,  0.0557]
      - [-0.6040,  0.2198, -0.7660, -0.9766]
      - [ 0.0637, -0.9448, -0.3214,  0.8679]
      - [ 0.0000,  0.0000,  0.0000,  1.0000]

  - name: "Exercise 3: the four inverse-kinematics solutions of the worked example's goal"
    kind: inverse_kinematics
    goal:
      pose: [0.12, 1.23, 1.30, 180, 0, 11]   # x y z in m, then Euler angles in degrees
      euler: XYZ
    q_current: [-90, 0.10, 0.40, 60, 50, 20]
    solutions:                                 # in any order
      - [84.4278, 0.6, 0.7358, -180, -180, -84.5722]
      - [84.4278, 0.6, 0.7358, 0, 0, 95.4278]
      - [-95.5722, 0.6, -1.7358, -180, -180, 95.4278]
      - [-95.5722, 0.6, -1.7358, 0, 0, -84.5722]

  - name: "Exercise 4: T of the synchronised trapezoidal motion from Qin to NS2"
    kind: motion_time
    profile: trapezoidal
    q_initial: [-90, 0.10, 0.40, 60, 50, 20]
    q_final: [84.4278, 0.6, 0.7358, 0, 0, 95.4278]
    T: 2.4381
    T_joints: [2.4381, 1.5, 1.1716, 0.8165, 0.7454, 0.7928]

  - name: "Exercise 5: T of the carriage lift (joint 2) over 0.5 m, trapezoid"
    kind: joint_time
    joint: 2
    profile: trapezoidal
    displacement: 0.5
    # The planted mistake: sqrt(2 S (1/a + 1/d)) is the triangular case's formula, but here
    # S = 0.5 m > S_lim = 0.25 m, so v_max is reached and T = S/v_max + v_max/2 (1/a + 1/d).
    T: 1.4142

  - name: "Exercise 6: the joint actions holding the robot still at Qin"
    kind: joint_actions
    q: [-90, 0.10, 0.40, 60, 50, 20]
    qd: [0, 0, 0, 0, 0, 0]
    qdd: [0, 0, 0, 0, 0, 0]
    phi: [0, 262.9, 0, 1.620, 1.045, 0]      # N m for revolute joints, N for prismatic

  - name: "Exercise 7: the joint actions at Qin while moving (lesson 4's rates)"
    kind: joint_actions
    q: [-90, 0.10, 0.40, 60, 50, 20]
    qd: [30, 0.2, -0.1, 45, -60, 90]
    qdd: [60, 0.3, -0.2, 90, -120, 150]
    phi: [8.041, 271.5, -6.739, 1.824, 0.7533, 0.006188]
