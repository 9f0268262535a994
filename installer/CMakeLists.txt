# CPack: a Debian package of what exists (binaries, README, licence), dependencies from dpkg-shlibdeps,
# and what commissioning a cell needs (docs/COMMISSIONING.md): the KRL helper program, the
# documentation and a template cell configuration.
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION share/doc/drillcal)
file(GLOB DRILLCAL_DOCS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${DRILLCAL_DOCS} DESTINATION share/doc/drillcal)
install(FILES ${PROJECT_SOURCE_DIR}/resources/krl/drillcal_move.src
              ${PROJECT_SOURCE_DIR}/resources/krl/drillcal_move.dat DESTINATION share/drillcal/krl)
if(TARGET drillcal-cli)
  # The template is the virtual cell's configuration, written by the CLI at build time.
  set(DRILLCAL_CELL_TEMPLATE ${PROJECT_BINARY_DIR}/cell_config_template.json)
  add_custom_command(OUTPUT ${DRILLCAL_CELL_TEMPLATE}
                     COMMAND $<TARGET_FILE:drillcal-cli> sim cell-config > ${DRILLCAL_CELL_TEMPLATE}
                     DEPENDS drillcal-cli
                     COMMENT "Writing the cell configuration template")
  add_custom_target(drillcal_cell_template ALL DEPENDS ${DRILLCAL_CELL_TEMPLATE})
  install(FILES ${DRILLCAL_CELL_TEMPLATE} DESTINATION share/drillcal)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME drillcal)
set(CPACK_PACKAGE_VENDOR "drillcal")
set(CPACK_PACKAGE_CONTACT "drillcal team <drillcal@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Vision-based base detection for robot drilling cells")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
set(CPACK_STRIP_FILES ON)
include(CPack)
