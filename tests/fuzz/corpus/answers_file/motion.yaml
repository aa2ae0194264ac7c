answers:
  - {kind: motion_time, q_initial: [0, 0.1], q_final: [90, 0.5], T: 2}
  - {kind: joint_time, joint: 1, displacement: 90, T: 1.5, profile: cycloidal}
