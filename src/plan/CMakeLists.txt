# Planning: collision checking, Reeds-Shepp (OMPL), Hybrid A*, path tracking.
# No ODE and no env: the plan is made on the Scenario alone (docs/architecture.md).
add_library(parkrl_plan
  footprint_checker.cpp
  reeds_shepp.cpp
  grid_heuristic.cpp
  hybrid_astar.cpp
  fallback_planner.cpp
  parallel_gap.cpp
  route_planner.cpp
  traffic_escape.cpp
  traffic_yield.cpp
  path_tracker.cpp
  checked_generator.cpp
  manoeuvre_path.cpp
)
target_link_libraries(parkrl_plan PUBLIC parkrl_scenario parkrl_core PRIVATE ${OMPL_LIBRARIES})
# OMPL's headers (and the Boost they pull in) only inside reeds_shepp.cpp.
target_include_directories(parkrl_plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
