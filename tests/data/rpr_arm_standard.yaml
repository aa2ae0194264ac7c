# A 3-joint R-P-R arm in standard DH, written by hand: a robot that is not the course robot, for
# the tests that lessons print and evaluate the symbolic forms of any chain.
name: hand-written RPR arm
dh_convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
joints:
  - {type: revolute, theta: 0, d: 0.4, a: 0.2, alpha: 90, range: [-170, 170], v_max: 90, a_max: 180,
     link: {mass: 4, com: [0, 0, -0.1], inertia: {xx: 0.05, yy: 0.05, zz: 0.02}}}
  - {type: prismatic, theta: 90, d: 0.1, a: 0, alpha: -90, range: [0, 0.5], v_max: 0.3, a_max: 1,
     link: {mass: 2, com: [0, 0, -0.2], inertia: {xx: 0.02, yy: 0.02, zz: 0.004}}}
  - {type: revolute, theta: 30, d: 0, a: 0.15, alpha: 0, range: [-120, 120], v_max: 120, a_max: 240,
     link: {mass: 1, com: [-0.07, 0, 0], inertia: {xx: 0.001, yy: 0.003, zz: 0.003}}}
