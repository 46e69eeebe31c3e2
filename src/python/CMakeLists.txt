# The Python package parkrl (docs/python.md): the extension module
# parkrl._core built here, and the pure-Python files of python/parkrl
# copied beside it, so that PYTHONPATH=<build>/python imports the package
# from the build tree (tools/python.sh).
pybind11_add_module(parkrl_python_core MODULE
  module.cpp
  env_source.cpp
  env.cpp
  vec_env.cpp
  scenarios.cpp
  policy.cpp
)
set_target_properties(parkrl_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PARKRL_PYTHON_DIR}/parkrl)
target_link_libraries(parkrl_python_core PRIVATE parkrl_onnx_export parkrl_trainer parkrl_env parkrl_plan parkrl_render parkrl_scenario)
target_include_directories(parkrl_python_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)

file(GLOB parkrl_python_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/parkrl/*.py)
set(parkrl_python_copies "")
foreach(f IN LISTS parkrl_python_files)
  get_filename_component(name ${f} NAME)
  set(out ${PARKRL_PYTHON_DIR}/parkrl/${name})
  add_custom_command(OUTPUT ${out} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${out} DEPENDS ${f})
  list(APPEND parkrl_python_copies ${out})
endforeach()
# Where the shipped scenarios and models are (parkrl.tiers(), make("bay_normal")).
file(GENERATE OUTPUT ${PARKRL_PYTHON_DIR}/parkrl/_paths.py CONTENT
  "# Written by CMake: the checkout this build came from.\nSOURCE_DIR = \"${PROJECT_SOURCE_DIR}\"\n")
add_custom_target(parkrl_python ALL DEPENDS parkrl_python_core ${parkrl_python_copies})
