// SPDX-License-Identifier: MIT
#include "velocity/tcp_motion.hpp"

namespace robomech {

TcpVelocity make_tcp_velocity(const ChainPoses& poses, const ChainVelocities& velocities) {
    const MotionMatrix& W_0_t = velocities.W_0.back();
    TcpVelocity tcp;
    tcp.P_0 = poses.M_0_t.p;
    tcp.P_dot_0 = W_0_t.apply(tcp.P_0);
    tcp.omega_0 = W_0_t.omega;
    return tcp;
}

TcpAcceleration make_tcp_acceleration(const ChainPoses& poses,
                                      const ChainAccelerations& accelerations) {
    const AccelerationMatrix& H_0_t = accelerations.H_0.back();
    TcpAcceleration tcp;
    tcp.P_ddot_0 = H_0_t.apply(poses.M_0_t.p);
    tcp.omega_dot_0 = make_angular_acceleration(H_0_t);
    return tcp;
}

Eigen::Matrix<double, 6, 1> to_twist(const TcpVelocity& tcp) {
    Eigen::Matrix<double, 6, 1> twist;
    twist << tcp.omega_0, tcp.P_dot_0;
    return twist;
}

Eigen::Matrix<double, 6, 1> to_twist_rate(const TcpAcceleration& tcp) {
    Eigen::Matrix<double, 6, 1> rate;
    rate << tcp.omega_dot_0, tcp.P_ddot_0;
    return rate;
}

}  // namespace robomech
