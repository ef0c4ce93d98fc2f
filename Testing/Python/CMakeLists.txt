# pvpython tests: load the plugin from the build tree and check numbers (no X needed), plus the
# tests that render (image baseline) or drive the real GUI, run under Xvfb.
find_program(METRICALIGN_PVPYTHON pvpython REQUIRED)
find_program(METRICALIGN_PARAVIEW paraview)
find_program(METRICALIGN_XVFB_RUN xvfb-run)

set(python_env
  "METRICALIGN_PLUGIN=$<TARGET_FILE:MetricAlign>"
  "METRICALIGN_CLI=$<TARGET_FILE:metricalign>"
  "METRICALIGN_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")

file(GLOB metricalign_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach (test_script IN LISTS metricalign_python_tests)
  get_filename_component(test_name "${test_script}" NAME_WE)
  set(work_dir "${CMAKE_CURRENT_BINARY_DIR}/${test_name}")
  file(MAKE_DIRECTORY "${work_dir}")
  if (test_name MATCHES "^test_(image|gui)_")
    if (NOT METRICALIGN_XVFB_RUN)
      message(WARNING "xvfb-run not found: ${test_name} is not registered")
      continue ()
    endif ()
    set(runner "${METRICALIGN_XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset")
  else ()
    set(runner "")
  endif ()
  if (test_name MATCHES "^test_pvbatch_")
    # pvbatch under MPI, 2 ranks (ParaView is MPI-enabled).
    find_program(METRICALIGN_PVBATCH pvbatch)
    find_program(METRICALIGN_MPIRUN mpirun)
    if (NOT METRICALIGN_PVBATCH OR NOT METRICALIGN_MPIRUN)
      message(WARNING "pvbatch or mpirun not found: ${test_name} is not registered")
      continue ()
    endif ()
    add_test(NAME "python.${test_name}"
      COMMAND "${METRICALIGN_MPIRUN}" --allow-run-as-root --oversubscribe -np 2
        "${METRICALIGN_PVBATCH}" "${test_script}"
      WORKING_DIRECTORY "${work_dir}")
    set_tests_properties("python.${test_name}" PROPERTIES
      ENVIRONMENT "${python_env}" LABELS "python" TIMEOUT 300)
    continue ()
  endif ()
  if (test_name MATCHES "^test_gui_")
    # The real ParaView GUI: plugin auto-loaded through PV_PLUGIN_PATH, script run as a test.
    add_test(NAME "python.${test_name}"
      COMMAND ${runner} "${METRICALIGN_PVPYTHON}" "${test_script}"
      WORKING_DIRECTORY "${work_dir}")
    set_tests_properties("python.${test_name}" PROPERTIES
      ENVIRONMENT "${python_env};METRICALIGN_PARAVIEW=${METRICALIGN_PARAVIEW};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MetricAlign>"
      LABELS "gui" TIMEOUT 600)
  else ()
    add_test(NAME "python.${test_name}"
      COMMAND ${runner} "${METRICALIGN_PVPYTHON}" "${test_script}"
      WORKING_DIRECTORY "${work_dir}")
    set_tests_properties("python.${test_name}" PROPERTIES
      ENVIRONMENT "${python_env}" LABELS "python" TIMEOUT 600)
  endif ()
endforeach ()
