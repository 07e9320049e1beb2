# The installable package: the layer libraries (gnplab::sim ... gnplab::experiment and the
# umbrella gnplab::gnplab), their headers under include/gnplab/, the gnplab command, the shipped
# scenarios, and gnplabConfig.cmake with its version file, so that another project can write
#
#   find_package(gnplab CONFIG REQUIRED)
#   target_link_libraries(my_experiment PRIVATE gnplab::experiment)
#   #include <gnplab/tools/experiment/evolution_run.hpp>
#
# tests/package/consumer is such a project; the package.consumer test builds it against an install.
include(CMakePackageConfigHelpers)

set(GNPLAB_LIBRARIES gnplab_distributed gnplab_sim gnplab_controllers gnplab_evolution gnplab_scenario gnplab_experiment gnplab_all)
if(TARGET gnplab_render)
  list(APPEND GNPLAB_LIBRARIES gnplab_render)
endif()
install(TARGETS ${GNPLAB_LIBRARIES} EXPORT gnplabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS gnplab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Headers keep their paths inside the repository: <gnplab/sim/world.hpp>. The CLI's own headers
# and the library's private JSON helpers are not installed.
set(GNPLAB_HEADER_FOLDERS distributed sim controllers evolution tools/scenario tools/experiment)
if(TARGET gnplab_render)
  list(APPEND GNPLAB_HEADER_FOLDERS render)
endif()
if(NOT TARGET gnplab_render)
  install(FILES ${PROJECT_SOURCE_DIR}/render/picture_config.hpp ${PROJECT_SOURCE_DIR}/render/render_error.hpp ${PROJECT_SOURCE_DIR}/render/replay_page.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gnplab/render)
  set(GNPLAB_HEADER_EXCLUDES PATTERN "pictures.hpp" EXCLUDE)
endif()
foreach(folder IN LISTS GNPLAB_HEADER_FOLDERS)
  get_filename_component(parent "${folder}" DIRECTORY)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gnplab/${parent}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "summary_json.hpp" EXCLUDE ${GNPLAB_HEADER_EXCLUDES})
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/gnplab)

set(GNPLAB_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gnplab)
install(EXPORT gnplabTargets NAMESPACE gnplab:: DESTINATION ${GNPLAB_CONFIG_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gnplabConfig.cmake.in ${PROJECT_BINARY_DIR}/gnplabConfig.cmake
                              INSTALL_DESTINATION ${GNPLAB_CONFIG_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gnplabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gnplabConfig.cmake ${PROJECT_BINARY_DIR}/gnplabConfigVersion.cmake DESTINATION ${GNPLAB_CONFIG_DIR})
