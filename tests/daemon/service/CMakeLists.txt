# The service shell: sd_notify against a socket the test binds, the watchdog gate, signals.
hoop_test(hoop_service_tests
  notify_test.cpp
  signals_test.cpp
  watchdog_gate_test.cpp
)
target_link_libraries(hoop_service_tests PRIVATE hoop_service)

# The files in systemd/, as configured for this tree's prefix (the build's systemd/ holds them
# as they are installed). A check whose tool is missing exits 77 and shows as skipped.
set(HOOP_UNIT_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.sh)
set(HOOP_UNITS ${PROJECT_BINARY_DIR}/systemd)
add_test(NAME systemd.unit_settings COMMAND ${HOOP_UNIT_CHECK} settings ${HOOP_UNITS})
add_test(NAME systemd.verify_unit
         COMMAND ${HOOP_UNIT_CHECK} verify ${HOOP_UNITS} ${CMAKE_CURRENT_BINARY_DIR}/verify_unit
                 $<TARGET_FILE:hoopd>)
add_test(NAME systemd.sysusers_tmpfiles
         COMMAND ${HOOP_UNIT_CHECK} sysusers ${HOOP_UNITS} ${CMAKE_CURRENT_BINARY_DIR}/sysusers
                 ${CMAKE_INSTALL_FULL_SYSCONFDIR}/hoopd)
add_test(NAME systemd.udev_rules COMMAND ${HOOP_UNIT_CHECK} udev ${HOOP_UNITS})
set_tests_properties(systemd.verify_unit systemd.sysusers_tmpfiles PROPERTIES SKIP_RETURN_CODE 77)
