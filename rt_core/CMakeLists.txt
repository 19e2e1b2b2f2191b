# rt_core: three libraries, so that the links themselves keep the rule "the step and the loop never use the panel
# solver or the offline analysis" (docs/ARCHITECTURE.md):
#   shipsim_rt_core   model, forces, step, waves, the seakeeping seam, the loop: standard library and Eigen (fixed
#                     size, header-only) only; what io, bridge and config link
#   shipsim_analysis  offline maneuver analysis (indices, IMO criteria): allocates, never on the real-time path
#   shipsim_panel     the Rankine panel solver: Eigen on OpenBLAS/LAPACKE, SuiteSparse
find_package(Threads REQUIRED)

add_library(shipsim_rt_core
  det_math.cc
  geodesy.cc
  heading_pid.cc
  rudder_program.cc
  sea_state.cc
  traffic.cc
  seakeeping/reduced_order.cc
  ship_model.cc
  step.cc
  forces/mmg.cc
  forces/son_nomoto.cc
  loop/clock.cc
  loop/histogram.cc
  loop/loop.cc
  loop/worker.cc
)
add_library(shipsim::rt_core ALIAS shipsim_rt_core)
target_include_directories(shipsim_rt_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipsim_rt_core PUBLIC Eigen3::Eigen Threads::Threads)
# bit-identical results on every x86-64 (rt_core/det_math.h): no fused multiply-add, whatever -march says; PUBLIC,
# since rt_core's inline code (kinematics.h, waves.h, Eigen expressions) is compiled into its users too
target_compile_options(shipsim_rt_core PUBLIC -ffp-contract=off)

add_library(shipsim_analysis
  analysis/maneuver.cc
)
add_library(shipsim::analysis ALIAS shipsim_analysis)
target_link_libraries(shipsim_analysis PUBLIC shipsim_rt_core)

add_library(shipsim_panel
  panel/analytic_hydrostatics.cc
  panel/body_meshes.cc
  panel/convection.cc
  panel/bvp.cc
  panel/det_linalg.cc
  panel/drift.cc
  panel/far_field.cc
  panel/free_decay.cc
  panel/free_surface_mesh.cc
  panel/hull_mesh.cc
  panel/hydrostatics.cc
  panel/influence.cc
  panel/mesh_internal.cc
  panel/mesh_quality.cc
  panel/mesh_types.cc
  panel/radiation.cc
  panel/spline_gradient.cc
  panel/step_spectrum.cc
  panel/surface_gradient.cc
  panel/time_domain.cc
  panel/time_domain_maneuvering.cc
  panel/turning_response.cc
  panel/live_worker.cc
  panel/wave_response.cc
)
add_library(shipsim::panel ALIAS shipsim_panel)
target_link_libraries(shipsim_panel PUBLIC shipsim_rt_core shipsim_eigen_blas SuiteSparse::SuiteSparse)
