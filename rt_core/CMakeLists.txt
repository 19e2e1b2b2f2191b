# shipsim::rt_core — models, seakeeping and the loop. Standard library, Eigen and SuiteSparse only: no I/O.
add_library(shipsim_rt_core
  ship_model.cc
  step.cc
  forces/mmg.cc
  forces/son_nomoto.cc
  maneuver.cc
)
add_library(shipsim::rt_core ALIAS shipsim_rt_core)
target_include_directories(shipsim_rt_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipsim_rt_core PUBLIC shipsim_eigen SuiteSparse::SuiteSparse)

# the fixed-rate loop (issue #3): std::thread for the worker, clock_nanosleep for the deadlines
target_sources(shipsim_rt_core PRIVATE loop/clock.cc loop/histogram.cc loop/worker.cc loop/loop.cc)
find_package(Threads REQUIRED)
target_link_libraries(shipsim_rt_core PUBLIC Threads::Threads)
# bit-identical results on every x86-64 (rt_core/det_math.h): no fused multiply-add, whatever -march says; PUBLIC,
# since rt_core's inline code (kinematics.h, Eigen expressions) is compiled into io, bridge and tools too
target_sources(shipsim_rt_core PRIVATE det_math.cc)
target_compile_options(shipsim_rt_core PUBLIC -ffp-contract=off)
target_sources(shipsim_rt_core PRIVATE geodesy.cc)  # WGS84 <-> local north/east plane (issue #4)
target_sources(shipsim_rt_core PRIVATE panel/spline_gradient.cc)  # B-spline derivatives on panel grids (issue #6)
target_sources(shipsim_rt_core PRIVATE panel/influence.cc panel/bvp.cc panel/time_domain.cc panel/radiation.cc panel/free_decay.cc)  # Rankine panel solver (issue #6)
target_sources(shipsim_rt_core PRIVATE panel/mesh.cc)  # panel meshes and hydrostatics (issue #6)
