# The web monitor in headless Chromium (monitor.spec.mjs, playwright-core from npm, Debian's
# /usr/bin/chromium): skipped (exit 77) where node, chromium or node_modules are missing, so
# that the suite passes without them. `cd tests/browser && npm ci` installs playwright-core.
find_program(AIBO_NODE node)
if(AIBO_NODE)
  add_test(NAME monitor_browser_test
           COMMAND ${AIBO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/monitor.spec.mjs
                   --demo $<TARGET_FILE:aibo-monitor-demo>
                   --screenshot ${CMAKE_BINARY_DIR}/monitor.png
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # The CPU tables (cpu.spec.mjs): a live world with a SlowEye robot run with --cpu ers210.
  add_test(NAME monitor_cpu_browser_test
           COMMAND ${AIBO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/cpu.spec.mjs
                   --bin ${CMAKE_BINARY_DIR}/bin --ms ${CMAKE_BINARY_DIR}/sample_robots
                   --screenshot ${CMAKE_BINARY_DIR}/monitor_cpu.png
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
else()
  add_test(NAME monitor_browser_test COMMAND sh -c "echo 'SKIP: node is not installed'; exit 77")
  add_test(NAME monitor_cpu_browser_test COMMAND sh -c "echo 'SKIP: node is not installed'; exit 77")
endif()
set_tests_properties(monitor_browser_test monitor_cpu_browser_test
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
