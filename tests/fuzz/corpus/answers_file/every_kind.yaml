tolerance: 0.001
answers:
  - name: M03 at Qin
    kind: pose
    q: [-90, 0.1, 0.4, 60, 50, 20]
    frame: 3
    M:
      - [0, 0, 1, 0]
      - [-1, 0, 0, -1.3]
      - [0, -1, 0, 1.3]
      - [0, 0, 0, 1]
  - kind: pose
    q: [-90, 0.1, 0.4, 60, 50, 20]
    frame: tool
    M: [[1, 0, 0, 0.1], [0, 1, 0, 0.2], [0, 0, 1, 0.3], [0, 0, 0, 1]]
    tolerance: 0.01
  - kind: inverse_kinematics
    goal: {pose: [0.12, 1.23, 1.30, 180, 0, 11], euler: XYZ}
    q_current: [-90, 0.1, 0.4, 60, 50, 20]
    solutions:
      - [10, 0.5, 0.4, 0, 90, 0]
      - [10, 0.5, 0.4, 180, -90, 180]
  - kind: inverse_kinematics
    goal:
      matrix: [[1, 0, 0, 0.5], [0, -1, 0, 0.5], [0, 0, -1, 1.0], [0, 0, 0, 1]]
    solutions: [[0, 0.2, 0.3, 0, 0, 0]]
  - kind: motion_time
    profile: trapezoidal
    q_initial: [-90, 0.1, 0.4, 60, 50, 20]
    q_final: [0, 0.5, 0.5, 0, 0, 0]
    T: 1.5
    T_joints: [1.0, 1.5, 0.2, 0.7, 0.6, 0.3]
  - kind: joint_time
    joint: 2
    profile: quintic
    displacement: 0.4
    T: 1.2
  - kind: joint_actions
    q: [-90, 0.1, 0.4, 60, 50, 20]
    qd: [10, 0.1, 0, 0, 0, 0]
    qdd: [0, 0, 0, 0, 0, 0]
    gravity: true
    armature: false
    payload: 0.5
    phi: [1, 200, 30, 0.4, 5, 0.06]
