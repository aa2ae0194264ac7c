// SPDX-License-Identifier: MIT
#include "kinematics/chain_workspace.hpp"

namespace robomech {

ChainWorkspace& chain_workspace(int n) {
    thread_local ChainWorkspace workspace;
    const std::size_t frames = static_cast<std::size_t>(n) + 1;
    if (workspace.M_0.size() < frames) {
        workspace.M_0.resize(frames);
        workspace.L_0.resize(frames);
        workspace.W_0.resize(frames);
        workspace.H_0.resize(frames);
        workspace.J_0.resize(frames);
        workspace.J_hat.resize(frames + 1);
    }
    return workspace;
}

}  // namespace robomech
