name: one_joint
dh_convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
joints:
  - name: j1
    type: revolute
    theta: 0
    d: 0
    a: 0.5
    alpha: 0
    range: [-180, 180]
    v_max: 90
    a_max: 180
    link:
      mass: 1.0
      com: [-0.25, 0, 0]
      inertia: {xx: 0.001, yy: 0.02, zz: 0.02}
