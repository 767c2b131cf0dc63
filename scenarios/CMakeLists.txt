# The scenarios, for `hoopsim trials --scenario` on an installed system: the public ones and
# the robustness suite, with their READMEs, under <prefix>/share/hoopd/scenarios.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/hoopd/scenarios
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.md")
