# SPDX-License-Identifier: MIT
# The counting build: the core files the benchmark's operations run through, compiled a second
# time with Real = CountedReal (math/real.hpp) and the namespace robomech spelled
# robomech_counted, so that its symbols never meet the normal core's in robomech_bench.
# count_operations (counted_chain.hpp) is its only entry point, in plain doubles.
set(counted_core_sources math/euler_angles.cpp math/homogeneous.cpp model/robot.cpp model/dh.cpp
  kinematics/forward_kinematics.cpp kinematics/ik_solution.cpp
  kinematics/paul_inverse_kinematics.cpp velocity/screw.cpp velocity/velocity.cpp
  velocity/jacobian.cpp velocity/acceleration.cpp velocity/dh_derivatives.cpp
  dynamics/inverse_dynamics.cpp dynamics/mass_matrix.cpp dynamics/joint_space_dynamics.cpp
  dynamics/articulated_body.cpp dynamics/energy.cpp dynamics/pseudo_inertia.cpp
  trajectory/synchronise.cpp trajectory/profile.cpp trajectory/trapezoid.cpp trajectory/shape.cpp
  trajectory/polynomial.cpp trajectory/cycloidal.cpp trajectory/asymmetric.cpp)
list(TRANSFORM counted_core_sources PREPEND ${PROJECT_SOURCE_DIR}/src/)
add_library(robomech_counting STATIC counted_chain.cpp ${counted_core_sources})
# The two layer views hold every core folder these files include, and nothing above the core.
target_include_directories(robomech_counting PRIVATE ${ROBOMECH_LAYER_VIEWS}/dynamics
  ${ROBOMECH_LAYER_VIEWS}/trajectory
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(robomech_counting PRIVATE ROBOMECH_COUNTING_BUILD
  robomech=robomech_counted)
target_link_libraries(robomech_counting PUBLIC Eigen3::Eigen)
