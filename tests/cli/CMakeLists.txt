# End-to-end checks of the parkrl binary: exit status 2 and one-line errors
# for bad input, and no partial output folder.
add_test(NAME cli.generate_errors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate_errors_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.generate_deterministic
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate_deterministic_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.scan
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scan_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.drive
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drive_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.train
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/train_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.plan
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.generate_errors cli.generate_deterministic cli.scan cli.drive cli.train cli.plan PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
add_test(NAME cli.eval_render
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/eval_render_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.shipped_model
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shipped_model_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.planner_free
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/planner_free_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.artefacts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/artefacts_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.train_chain
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/train_chain_test.sh $<TARGET_FILE:parkrl> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.eval_render cli.shipped_model cli.planner_free cli.train_chain PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
