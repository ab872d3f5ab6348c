# The FMI 2.0 co-simulation FMU (src/fmu/, docs/fmu.md), written on the C
# API: <build>/fmu/f111sim.fmu, installed as share/f111sim/fmu/f111sim.fmu.
# The archive holds
#   modelDescription.xml         written by f111sim_fmu_description from the
#                                variable table the binary reads
#   binaries/linux64/f111sim.so  the C API's static library linked in, only
#                                the fmi2* functions exported; beside it the
#                                shared fmt library it needs where fmt is one
#                                (and with BUILD_SHARED_LIBS the f111sim
#                                libraries), found through RUNPATH $ORIGIN,
#                                so that nothing outside the archive but the
#                                C/C++ runtime is needed
#   resources/database/          the aircraft database, read through
#                                fmuResourceLocation
set(F111_FMU_STAGE ${PROJECT_BINARY_DIR}/fmu/stage)
set(F111_FMU_FILE ${PROJECT_BINARY_DIR}/fmu/f111sim.fmu)
set(F111_FMU_BINARY_DIR ${F111_FMU_STAGE}/binaries/linux64)

add_library(f111sim_fmu_model OBJECT ${PROJECT_SOURCE_DIR}/src/fmu/fmu_model.cc)
set_target_properties(f111sim_fmu_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(f111sim_fmu_model PRIVATE ${PROJECT_SOURCE_DIR}/include)
f111_set_warnings(f111sim_fmu_model)

add_executable(f111sim_fmu_description ${PROJECT_SOURCE_DIR}/src/fmu/fmu_description_main.cc
  $<TARGET_OBJECTS:f111sim_fmu_model>)
target_link_libraries(f111sim_fmu_description PRIVATE f111sim_c_static f111sim fmt::fmt)
f111_set_warnings(f111sim_fmu_description)

add_library(f111sim_fmu MODULE ${PROJECT_SOURCE_DIR}/src/fmu/fmu.cc
  ${PROJECT_SOURCE_DIR}/src/fmu/fmu_instance.cc $<TARGET_OBJECTS:f111sim_fmu_model>)
# The static library inside. With BUILD_SHARED_LIBS the f111sim libraries
# are shared: they are then copied beside the binary (below).
target_link_libraries(f111sim_fmu PRIVATE f111sim_c_static f111sim fmt::fmt)
set(F111_FMU_VERSION_SCRIPT ${PROJECT_SOURCE_DIR}/src/fmu/f111sim_fmu.map)
set_target_properties(f111sim_fmu PROPERTIES
  OUTPUT_NAME f111sim PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${F111_FMU_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  # The archive is packed from the build tree's binary: its RUNPATH must
  # be $ORIGIN alone, never a build folder.
  BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "$ORIGIN"
  LINK_DEPENDS ${F111_FMU_VERSION_SCRIPT})
target_link_options(f111sim_fmu PRIVATE "LINKER:--version-script=${F111_FMU_VERSION_SCRIPT}"
  "LINKER:--no-undefined" "LINKER:--as-needed")
f111_set_warnings(f111sim_fmu)

get_target_property(f111_fmt_type fmt::fmt TYPE)
set(F111_FMU_BUNDLE_COMMANDS "")
if(f111_fmt_type STREQUAL "SHARED_LIBRARY")
  set(F111_FMU_BUNDLE_COMMANDS COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:fmt::fmt>
    ${F111_FMU_BINARY_DIR}/$<TARGET_SONAME_FILE_NAME:fmt::fmt>)
endif()

if(BUILD_SHARED_LIBS)
  foreach(f111_library f111sim f111sim_core)
    list(APPEND F111_FMU_BUNDLE_COMMANDS COMMAND ${CMAKE_COMMAND} -E copy
      $<TARGET_FILE:${f111_library}> ${F111_FMU_BINARY_DIR}/$<TARGET_SONAME_FILE_NAME:${f111_library}>)
  endforeach()
endif()

file(GLOB F111_FMU_DATABASE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/database/*)
add_custom_command(OUTPUT ${F111_FMU_FILE}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${F111_FMU_STAGE}/resources ${F111_FMU_STAGE}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E make_directory ${F111_FMU_STAGE}/resources/database
  COMMAND ${CMAKE_COMMAND} -E copy ${F111_FMU_DATABASE_FILES} ${F111_FMU_STAGE}/resources/database/
  COMMAND f111sim_fmu_description ${F111_FMU_STAGE}/modelDescription.xml ${PROJECT_SOURCE_DIR}/data
  ${F111_FMU_BUNDLE_COMMANDS}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${F111_FMU_FILE}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${F111_FMU_FILE} --format=zip modelDescription.xml binaries resources
  WORKING_DIRECTORY ${F111_FMU_STAGE}
  DEPENDS f111sim_fmu f111sim_fmu_description ${F111_FMU_DATABASE_FILES}
  COMMENT "Packing the FMU f111sim.fmu"
  VERBATIM)
add_custom_target(f111sim_fmu_archive ALL DEPENDS ${F111_FMU_FILE})
install(FILES ${F111_FMU_FILE} DESTINATION ${F111_INSTALL_DATADIR}/fmu)
