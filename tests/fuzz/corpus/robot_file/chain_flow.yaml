name: chain
dh_convention: modified
angle_unit: rad
gravity: [0, 0, -9.81]
joints:
  - {type: revolute, theta: 0, d: 0.1, a: 0.1, alpha: 1.5707963, range: [-3, 3], v_max: 1, a_max: 2, d_max: 3, armature: 0.01, link: {name: l0, mass: 0.5, com: [-0.05, 0, 0], inertia: {xx: 0.0001, yy: 0.0005, zz: 0.0005, xy: 0, xz: 0, yz: 0}}}
  - {type: prismatic, theta: 0, d: 0.1, a: 0.1, alpha: 1.5707963, range: [-3, 3], v_max: 1, a_max: 2, d_max: 3, armature: 0.01, link: {name: l1, mass: 0.5, com: [-0.05, 0, 0], inertia: {xx: 0.0001, yy: 0.0005, zz: 0.0005, xy: 0, xz: 0, yz: 0}}}
  - {type: revolute, theta: 0, d: 0.1, a: 0.1, alpha: 1.5707963, range: [-3, 3], v_max: 1, a_max: 2, d_max: 3, armature: 0.01, link: {name: l2, mass: 0.5, com: [-0.05, 0, 0], inertia: {xx: 0.0001, yy: 0.0005, zz: 0.0005, xy: 0, xz: 0, yz: 0}}}
tool: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
payload: {mass: 1, com: [0, 0, 0.05], inertia: {xx: 0.001, yy: 0.001, zz: 0.001}, ratio: 0.5}
