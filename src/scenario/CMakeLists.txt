add_library(parkrl_scenario
  spec_yaml.cpp
  occupancy.cpp
  generator.cpp
  traffic_departures.cpp
  parking_manoeuvres.cpp
  scenario_json.cpp
  scenario_export.cpp
  vehicle_presets.cpp
  vehicle_yaml.cpp
  episode_json.cpp
)
target_link_libraries(parkrl_scenario PUBLIC parkrl_core parkrl_sumo
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
parkrl_internal_headers(parkrl_scenario)
